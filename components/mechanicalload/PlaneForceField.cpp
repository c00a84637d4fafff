/// PlaneForceField<Vec3d> (SOFA's tag and fields): a rigid half-space
/// { x : n . x >= d } that pushes the points below its plane back out with a
/// penalty spring.
///
/// With unit normal n (the `normal` given, normalised) and signed distance
/// s_i = n . x_i - d (m), a point acts when s_i < 0 (or always, `bilateral`),
/// at depth r_i = |s_i|, with
///   E_i = k/2 r^2                          while k r <= F (or F = maxForce = 0)
///   E_i = F r - F^2 / (2 k)                beyond: the force is capped at F
///   f_i = -dE/dr sign(s) n,  K_i = d2E/dr2 n n^T  (k, or 0 in the capped tail)
/// so the energy is C1 and its Hessian exact except on the switching sets.
/// `damping` c (N s/m per m of depth) is SOFA's: a viscous force -c r v on
/// each acting point, here the damping matrix c r I (addDamping), which the
/// implicit solver freezes at the step start (like Rayleigh damping) and the
/// explicit solver applies as -C(x) v. SOFA caps the sum of the spring and
/// damping forces at maxForce; here the cap applies to the spring force (the
/// part with an energy). `localRange` "first last" (-1: no bound) restricts
/// the points considered, as SOFA's does. Reported in summary.json: the
/// points acting at the end and the plane's total spring force on them (N).

#include <cmath>
#include <string>

#include "framework/core/Node.h"
#include "framework/core/ObjectFactory.h"
#include "framework/core/Text.h"
#include "framework/io/ResultReporter.h"
#include "framework/mechanics/Configuration.h"
#include "framework/mechanics/ForceField.h"
#include "framework/mechanics/MechanicalState.h"
#include "framework/mechanics/StateComponent.h"

namespace flexgraph {

namespace {

class PlaneForceField final : public ForceField, public ResultReporter {
public:
    Data<Vec3> d_normal{this, "normal", Vec3(0, 1, 0),
                        "the plane's normal, towards the free side (normalised at init)"};
    Data<double> d_d{this, "d", 0.0, "the plane is normal . x = d (m, along the unit normal)"};
    Data<double> d_stiffness{this, "stiffness", 500.0, "penalty stiffness per point (N/m)", rules::positive<double>()};
    Data<double> d_damping{this, "damping", 5.0,
                           "viscous damping per point and per metre of depth (N s/m^2): force -damping depth v",
                           rules::nonNegative<double>()};
    Data<double> d_maxForce{this, "maxForce", 0.0, "cap on the spring force per point (N); 0: no cap",
                            rules::nonNegative<double>()};
    Data<bool> d_bilateral{this, "bilateral", false, "act on both sides of the plane (a spring to the plane)"};
    Data<Vec2> d_localRange{this, "localRange", Vec2(-1, -1),
                            "first and last point index considered (inclusive); -1: no bound"};
    Link<MechanicalState> l_state{this, "mstate", "the state; default: the one in this node or an ancestor",
                                  "MechanicalState"};

    void init(InitContext& ctx) override {
        state_ = &resolveState<Vec3Types>(ctx, *this, l_state);
        const double length = d_normal.value().norm();
        if (!(length > 0))
            throw ComponentError("normal is the zero vector: give the plane's direction, e.g. normal=\"0 1 0\"");
        normal_ = d_normal.value() / length;
        offset_ = d_d.value();
        k_ = d_stiffness.value();
        c_ = d_damping.value();
        cap_ = d_maxForce.value();
        bilateral_ = d_bilateral.value();
        setRange(d_localRange.value());
    }

    double energy(const Configuration& q) const override {
        double e = 0;
        for (int i = first_; i <= last_; ++i)
            if (const double r = depth(q, i); r > 0)
                e += cap_ > 0 && k_ * r > cap_ ? cap_ * r - 0.5 * cap_ * cap_ / k_ : 0.5 * k_ * r * r;
        return e;
    }

    void addForce(const Configuration& q, DofVector& f) const override {
        for (int i = first_; i <= last_; ++i) {
            const double s = signedDistance(q, i);
            if (!acts(s))
                continue;
            const double r = std::abs(s);
            const double magnitude = cap_ > 0 && k_ * r > cap_ ? cap_ : k_ * r;
            f.segment<3>(dof(i)) += (s < 0 ? magnitude : -magnitude) * normal_;
        }
    }

    void addStiffness(const Configuration& q, MatrixAccumulator& K, double scale) const override {
        const Mat3 block = scale * k_ * normal_ * normal_.transpose();
        for (int i = first_; i <= last_; ++i) {
            const double r = depth(q, i);
            if (r > 0 && !(cap_ > 0 && k_ * r > cap_))
                K.addBlock(dof(i), dof(i), block);
        }
    }

    void addDamping(const Configuration& q, MatrixAccumulator& C, double scale) const override {
        for (int i = first_; i <= last_; ++i)
            if (const double r = depth(q, i); r > 0)
                C.addBlock(dof(i), dof(i), (scale * c_ * r) * Mat3::Identity());
    }
    bool hasDamping() const override { return c_ > 0; }

    std::vector<const MechanicalState*> states() const override { return {state_}; }

    /// The points acting and the spring force along the normal (N), from the state's current positions.
    nlohmann::ordered_json result() const override {
        Configuration now;
        now.q.resize(static_cast<std::size_t>(state_->coordCount()));
        state_->writePositions(now.q.data());
        const StateLayout layout{0, 0, state_->size()};
        int contacts = 0;
        double force = 0;
        for (int i = first_; i <= last_; ++i) {
            const double s = normal_.dot(now.point(layout, static_cast<Index>(i))) - offset_;
            if (!acts(s))
                continue;
            const double r = std::abs(s);
            ++contacts;
            force += (s < 0 ? 1.0 : -1.0) * (cap_ > 0 && k_ * r > cap_ ? cap_ : k_ * r);
        }
        return {{"contacts", contacts}, {"normalForce", force}};
    }

private:
    /// first_..last_ from SOFA's localRange, each bound -1 (none) or a point index.
    void setRange(const Vec2& range) {
        const int n = state_->size();
        for (int k = 0; k < 2; ++k) {
            const double b = range[k];
            if (b != std::floor(b) || b < -1 || b >= n)
                throw ComponentError("localRange bound " + text::formatDouble(b) + " must be -1 (no bound) or a " +
                                     "point index of " + state_->path() + " (0 to " + std::to_string(n - 1) + ")");
        }
        first_ = range[0] < 0 ? 0 : static_cast<int>(range[0]);
        last_ = range[1] < 0 ? n - 1 : static_cast<int>(range[1]);
        if (first_ > last_)
            throw ComponentError("localRange \"" + text::formatDouble(range[0]) + " " + text::formatDouble(range[1]) +
                                 "\" is empty: its first index is after its last");
    }

    int dof(int i) const { return dofIndex<Vec3Types>(state_->layout(), static_cast<Index>(i)); }
    double signedDistance(const Configuration& q, int i) const {
        return normal_.dot(q.point(state_->layout(), static_cast<Index>(i))) - offset_;
    }
    bool acts(double s) const { return bilateral_ || s < 0; }
    /// The depth r >= 0 of point i (its distance to the plane when bilateral); 0 when it does not act.
    double depth(const Configuration& q, int i) const {
        const double s = signedDistance(q, i);
        return acts(s) ? std::abs(s) : 0.0;
    }

    const MechanicalState* state_ = nullptr;
    Vec3 normal_ = Vec3::UnitY();
    double offset_ = 0, k_ = 0, c_ = 0, cap_ = 0;
    bool bilateral_ = false;
    int first_ = 0, last_ = -1;
};

const bool registered = registerComponent<PlaneForceField>(
    {.tag = "PlaneForceField",
     .description = "Penalty half-space: pushes the points below a plane back out (spring, cap, damping)",
     .templateName = "Vec3d"});

} // namespace
} // namespace flexgraph
