/// FixedPlaneProjectiveConstraint<Vec3d | Rigid3d> (SOFA's tag and fields):
/// the chosen points keep their position along `direction` and slide freely
/// across it, as SOFA's projection dx -= n (n . dx) does.
///
/// The points are `indices` plus, when dmin != dmax, every point whose
/// initial position x has dmin < x . direction < dmax (strictly, with the
/// direction as written: SOFA's selection). The constraint n . (x - x0) = 0
/// (n the unit direction) is imposed by elimination (DofMap.h): along a
/// coordinate axis the point's DOF on that axis is fixed; otherwise the
/// coordinate with the largest |n_a| becomes a slave of the two others,
/// dx_a = -(n_b dx_b + n_c dx_c) / n_a, exact and linear. On Rigid3d frames
/// the constraint acts on the translation; rotations stay free.

#include <algorithm>
#include <array>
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

namespace flexgraph {

namespace {

template <class Types>
class FixedPlaneProjectiveConstraint final : public ProjectiveConstraint {
public:
    Data<Vec3> d_direction{this, "direction", Vec3(0, 0, 1),
                           "normal of the planes: the points keep their position along it (normalised)"};
    Data<double> d_dmin{this, "dmin", 0.0, "select the points with dmin < x . direction < dmax (m), when dmin != dmax"};
    Data<double> d_dmax{this, "dmax", 0.0, "upper bound of the selection (m)"};
    Data<std::vector<Index>> d_indices{this, "indices", {}, "points constrained in any case"};
    Link<MechanicalState> l_state{this, "mstate", "the state; default: the one in this node or an ancestor",
                                  "MechanicalState"};

    void init(InitContext& ctx) override {
        state_ = &resolveState<Types>(ctx, *this, l_state);
        const Vec3 direction = d_direction.value();
        if (!(direction.norm() > 0))
            throw ComponentError("direction is the zero vector: give the planes' normal, e.g. direction=\"0 0 1\"");
        if (d_dmin.value() > d_dmax.value())
            throw ComponentError("dmin " + text::formatDouble(d_dmin.value()) + " is above dmax " +
                                 text::formatDouble(d_dmax.value()) + ": the selection would be empty");
        requireIndicesIn(d_indices.value(), *state_);
        normal_ = direction.normalized();
        selectPoints(direction);
        if (points_.empty())
            ctx.diagnostics().warning(location(), path(),
                                      "no point is constrained: no indices, and none lies strictly between dmin "
                                      "and dmax along the direction");
        chooseSlaveAxis();
    }

    void declareDofs(DofMap& map) override {
        for (std::size_t k = 0; k < points_.size(); ++k) {
            const int d = dofIndex<Types>(state_->layout(), points_[k]);
            if (axisAligned_) {
                if (map.role(d + slave_) != DofMap::Role::Fixed)
                    map.fix(d + slave_);
                continue;
            }
            if (!map.isFree(d + slave_))
                throw std::logic_error("point " + std::to_string(points_[k]) + " of " + state_->path() +
                                       " is already constrained along axis " + std::to_string(slave_) +
                                       "; a tilted FixedPlaneProjectiveConstraint needs that DOF free");
            const int first = map.makeSlave(d + slave_, {d + masters_[0], d + masters_[1]});
            map.setCoefficient(first, -normal_[masters_[0]] / normal_[slave_]);
            map.setCoefficient(first + 1, -normal_[masters_[1]] / normal_[slave_]);
        }
    }

    /// Puts each point back on its plane n . x = n . x0 along the slave axis.
    void enforce(Configuration& q) const override {
        if (axisAligned_)
            return;
        for (std::size_t k = 0; k < points_.size(); ++k) {
            double* x = q.q.data() + state_->layout().coordOffset + Types::coordSize * static_cast<int>(points_[k]);
            x[slave_] = (offsets_[k] - normal_[masters_[0]] * x[masters_[0]] - normal_[masters_[1]] * x[masters_[1]]) /
                        normal_[slave_];
        }
    }

    std::vector<const MechanicalState*> states() const override { return {state_}; }

private:
    /// points_ = indices, then the points of the slab (SOFA's selection), and
    /// their initial offsets n . x0.
    void selectPoints(const Vec3& direction) {
        std::vector<double> x(static_cast<std::size_t>(state_->coordCount()));
        state_->writePositions(x.data());
        const auto center = [&](Index i) {
            const double* c = x.data() + Types::coordSize * static_cast<std::size_t>(i);
            return Vec3(c[0], c[1], c[2]);
        };
        points_ = d_indices.value();
        std::sort(points_.begin(), points_.end());
        points_.erase(std::unique(points_.begin(), points_.end()), points_.end());
        if (d_dmin.value() != d_dmax.value()) {
            for (int i = 0; i < state_->size(); ++i) {
                const double s = center(static_cast<Index>(i)).dot(direction);
                if (s > d_dmin.value() && s < d_dmax.value())
                    points_.push_back(static_cast<Index>(i));
            }
            std::sort(points_.begin(), points_.end());
            points_.erase(std::unique(points_.begin(), points_.end()), points_.end());
        }
        offsets_.clear();
        for (Index i : points_)
            offsets_.push_back(normal_.dot(center(i)));
    }

    /// The axis eliminated: the normal's largest component (exactly the
    /// normal's axis when it is a coordinate axis).
    void chooseSlaveAxis() {
        Eigen::Index axis = 0;
        normal_.cwiseAbs().maxCoeff(&axis);
        slave_ = static_cast<int>(axis);
        masters_ = {(slave_ + 1) % 3, (slave_ + 2) % 3};
        axisAligned_ = normal_[masters_[0]] == 0.0 && normal_[masters_[1]] == 0.0;
    }

    const MechanicalState* state_ = nullptr;
    Vec3 normal_ = Vec3::UnitZ();
    std::vector<Index> points_;
    std::vector<double> offsets_; ///< n . x0 per point of points_ (m)
    int slave_ = 2;
    std::array<int, 2> masters_{0, 1};
    bool axisAligned_ = true;
};

const bool registered = registerForStateTypes<FixedPlaneProjectiveConstraint>(
    {.tag = "FixedPlaneProjectiveConstraint",
     .description = "Keeps chosen points (indices, or those between two planes) fixed along a direction, free "
                    "across it",
     .aliases = {"FixedPlaneConstraint"}});

} // namespace
} // namespace flexgraph
