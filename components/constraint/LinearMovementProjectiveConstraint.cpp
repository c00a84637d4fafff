/// LinearMovementProjectiveConstraint<Vec3d | Rigid3d | Vec1d | Vec2d>
/// (SOFA's tag and fields): the chosen points follow a prescribed
/// piecewise-linear movement m(t) through the key times t_0 < ... < t_K.
///
/// From t_0 to t_K the points are slaves with no masters (DofMap.h): each
/// solve puts them at
///   x(t) = x0 + m(t)   (relativeMovements, SOFA's default; x0 the initial position)
///   x(t) = m(t)        (absolute)
/// with m linear between key times, so they move and, in dynamics, take the
/// velocity of that motion over each step ((x_n+1 - x_n) / h, SOFA's
/// (m_k+1 - m_k) / (t_k+1 - t_k) within a segment). The solve is at the
/// step's end time. Before t_0 and after t_K the points are free, as in
/// SOFA (the constraint acts only between its first and last key time).
///
/// On Rigid3d frames a movement is 6 numbers: a translation and SOFA's Euler
/// angles (rad) (r_x, r_y, r_z), the rotation Rz(r_z) Ry(r_y) Rx(r_x); the
/// orientation is R0 slerp(R_k, R_k+1, s) (relative) or slerp(R_k, R_k+1, s)
/// (absolute), as SOFA's LinearMovementProjectiveConstraint composes it.

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "framework/core/Messages.h"
#include "framework/core/Node.h"
#include "framework/core/ObjectFactory.h"
#include "framework/core/Text.h"
#include "framework/mechanics/IndexCheck.h"
#include "framework/mechanics/MechanicalState.h"
#include "framework/mechanics/ProjectiveConstraint.h"
#include "framework/mechanics/StateComponent.h"
#include "framework/mechanics/SystemBuilder.h"
#include "framework/mechanics/TimeDependent.h"

namespace flexgraph {

namespace {

/// SOFA's Euler angles (roll, pitch, yaw) as a rotation: Rz(yaw) Ry(pitch) Rx(roll).
Quat fromEuler(const Vec3& angles) {
    return (Eigen::AngleAxisd(angles.z(), Vec3::UnitZ()) * Eigen::AngleAxisd(angles.y(), Vec3::UnitY()) *
            Eigen::AngleAxisd(angles.x(), Vec3::UnitX()))
        .normalized();
}

/// Whether time t has reached T, within the round-off of summed steps.
bool reached(double t, double T) {
    return t >= T - 1e-9 * std::max(1.0, std::abs(T));
}

template <class Types>
class LinearMovementProjectiveConstraint final : public ProjectiveConstraint, public TimeDependent {
public:
    using Coord = typename Types::Coord;
    using Deriv = typename Types::Deriv;

    Data<std::vector<Index>> d_indices{
        this, "indices", {0}, "points that follow the movement; SOFA's default is point 0 alone (a notice says so)"};
    Data<std::vector<double>> d_keyTimes{this, "keyTimes", {}, "key times (s), strictly increasing, at least two"};
    Data<std::vector<Deriv>> d_movements{this,
                                         "movements",
                                         {},
                                         "one movement per key time: a displacement (m) per coordinate; on "
                                         "Rigid3d a translation then Euler angles (rad)"};
    Data<bool> d_relativeMovements{this, "relativeMovements", true,
                                   "true: movements are displacements from the initial positions; false: "
                                   "they are the positions themselves"};
    Link<MechanicalState> l_state{this, "mstate", "the state; default: the one in this node or an ancestor",
                                  "MechanicalState"};

    void init(InitContext& ctx) override {
        state_ = &resolveState<Types>(ctx, *this, l_state);
        if (!d_indices.isSet())
            ctx.diagnostics().notice(location(), path(), "no indices given: moving point 0, as SOFA does");
        requireIndicesIn(d_indices.value(), *state_);
        checkKeys();
        indices_ = d_indices.value();
        times_ = d_keyTimes.value();
        movements_ = d_movements.value();
        relative_ = d_relativeMovements.value();
        std::vector<double> x(static_cast<std::size_t>(state_->coordCount()));
        state_->writePositions(x.data());
        initial_.clear();
        for (Index i : indices_)
            initial_.push_back(Types::read(x.data() + Types::coordSize * static_cast<std::size_t>(i)));
        active_ = false;
    }

    void compileInto(SystemBuilder& builder) override {
        ProjectiveConstraint::compileInto(builder);
        builder.addTimeDependent(*this);
    }

    /// The movement at t: active between the first and last key time, with
    /// the segment and its fraction kept for enforce.
    void setTime(double t) override {
        const double last = times_.back();
        const bool within = reached(t, times_.front()) && t <= last + 1e-9 * std::max(1.0, std::abs(last));
        if (within) {
            const double clamped = std::clamp(t, times_.front(), times_.back());
            segment_ = 0;
            while (segment_ + 2 < times_.size() && clamped >= times_[segment_ + 1])
                ++segment_;
            fraction_ = (clamped - times_[segment_]) / (times_[segment_ + 1] - times_[segment_]);
        }
        if (within != active_) {
            active_ = within;
            ++version_;
        }
    }

    std::uint64_t structureVersion() const override { return version_; }

    void declareDofs(DofMap& map) override {
        if (!active_)
            return;
        for (Index i : indices_) {
            const int d = dofIndex<Types>(state_->layout(), i);
            for (int k = 0; k < Types::dofSize; ++k) {
                if (!map.isFree(d + k))
                    throw std::logic_error("point " + std::to_string(i) + " of " + state_->path() +
                                           " is already constrained (fixed or grasped): it cannot also follow a "
                                           "prescribed movement");
                map.makeSlave(d + k, {});
            }
        }
    }

    void enforce(Configuration& q) const override {
        if (!active_)
            return;
        for (std::size_t k = 0; k < indices_.size(); ++k)
            q.set<Types>(state_->layout(), indices_[k], positionAt(k));
    }

    std::vector<const MechanicalState*> states() const override { return {state_}; }

private:
    void checkKeys() const {
        const std::vector<double>& t = d_keyTimes.value();
        if (t.size() < 2)
            throw ComponentError("keyTimes has " + std::to_string(t.size()) +
                                 " time(s): a movement needs at least two key times");
        for (std::size_t k = 0; k < t.size(); ++k) {
            if (!std::isfinite(t[k]))
                throw ComponentError("keyTimes[" + std::to_string(k) + "] is not finite");
            if (k > 0 && !(t[k] > t[k - 1]))
                throw ComponentError("keyTimes must increase strictly: keyTimes[" + std::to_string(k) + "] = " +
                                     text::formatDouble(t[k]) + " s follows " + text::formatDouble(t[k - 1]) + " s");
        }
        if (d_movements.value().size() != t.size())
            throw ComponentError("movements has " + std::to_string(d_movements.value().size()) + " entries for " +
                                 std::to_string(t.size()) + " key times: give one movement (" +
                                 std::to_string(Types::dofSize) + " numbers) per key time");
    }

    /// Point k of indices_ at the current segment and fraction.
    Coord positionAt(std::size_t k) const {
        const Deriv& a = movements_[segment_];
        const Deriv& b = movements_[segment_ + 1];
        const Deriv m = a + fraction_ * (b - a);
        if constexpr (Types::kind == StateKind::Rigid3) {
            const Quat r = fromEuler(a.template tail<3>()).slerp(fraction_, fromEuler(b.template tail<3>()));
            Coord c;
            c.center = (relative_ ? initial_[k].center : Vec3::Zero()) + m.template head<3>();
            c.orientation = relative_ ? (initial_[k].orientation * r).normalized() : r;
            return c;
        } else {
            return relative_ ? Coord(initial_[k] + m) : Coord(m);
        }
    }

    const MechanicalState* state_ = nullptr;
    // Copied in init (evaluation reads no Data, ForceField.h); the segment in setTime.
    std::vector<Index> indices_;
    std::vector<double> times_;
    std::vector<Deriv> movements_;
    std::vector<Coord> initial_;
    bool relative_ = true;
    bool active_ = false;
    std::size_t segment_ = 0;
    double fraction_ = 0;
    std::uint64_t version_ = 0;
};

const bool registered = registerForAllStateTypes<LinearMovementProjectiveConstraint>(
    {.tag = "LinearMovementProjectiveConstraint",
     .description = "Moves chosen points along a piecewise-linear movement between key times (prescribed "
                    "displacement, with its velocity)",
     .aliases = {"LinearMovementConstraint"}});

} // namespace
} // namespace flexgraph
