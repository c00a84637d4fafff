/// SlidingLagrangianConstraint<Vec3d>: SOFA's point on a segment. Point
/// sliding_point P of object1 stays on the line through points axis_1 (A)
/// and axis_2 (B) of object2, and within the segment:
///     n1 . (P - A) = 0,  n2 . (P - A) = 0     (bilateral; n1, n2 across d)
///     r = d . (P - A) >= 0  and  L - r >= 0   (unilateral, when P is past an end)
/// with d = (B - A) / L and L = |B - A| at the free positions. The rows
/// carry +n on P and -(1 - t) n, -t n on A and B, t = r / L clamped to the
/// segment: the line's point nearest to P moves with the segment.

#include <algorithm>

#include "framework/core/ObjectFactory.h"
#include "framework/core/Text.h"
#include "framework/lagrangian/LagrangianConstraint.h"
#include "framework/mechanics/IndexCheck.h"
#include "framework/mechanics/StateComponent.h"
#include "framework/mechanics/SystemBuilder.h"

namespace flexgraph {

namespace {

class SlidingLagrangianConstraint final : public Component, public LagrangianConstraint {
public:
    Link<MechanicalState> l_object1{this, "object1", "the state of the sliding point", "MechanicalState"};
    Link<MechanicalState> l_object2{this, "object2", "the state of the segment's ends", "MechanicalState"};
    Data<Index> d_point{this, "sliding_point", 0, "the sliding point, in object1"};
    Data<Index> d_axis1{this, "axis_1", 0, "the segment's first end, in object2"};
    Data<Index> d_axis2{this, "axis_2", 1, "the segment's second end, in object2"};

    void init(InitContext& ctx) override {
        object1_ = &resolveState<Vec3Types>(ctx, *this, l_object1);
        object2_ = &resolveState<Vec3Types>(ctx, *this, l_object2);
        requireIndicesIn(std::vector<Index>{d_point.value()}, *object1_, "sliding_point");
        requireIndicesIn(std::vector<Index>{d_axis1.value(), d_axis2.value()}, *object2_, "axis");
        if (d_axis1.value() == d_axis2.value())
            throw ComponentError("axis_1 and axis_2 are the same point: no segment");
    }

    void compileInto(SystemBuilder& builder) override { builder.addLagrangianConstraint(*this); }

    void buildConstraints(ConstraintProblem& problem) override {
        const std::vector<Vec3> x1 = object1_->centers(), x2 = object2_->centers();
        const Vec3 p = x1[d_point.value()], a = x2[d_axis1.value()], b = x2[d_axis2.value()];
        const double length = (b - a).norm();
        if (!(length > 0))
            throw SceneError(location(), path(), "the segment's ends coincide (zero length)");
        const Vec3 d = (b - a) / length;
        const Vec3 helper = std::abs(d.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
        const Vec3 n1 = d.cross(helper).normalized(), n2 = d.cross(n1);
        const double r = d.dot(p - a);
        const double t = std::clamp(r / length, 0.0, 1.0);
        const int row = problem.addBlock(ConstraintLaw::Bilateral, 2, 0, *this);
        addRow(problem, row, n1, t);
        addRow(problem, row + 1, n2, t);
        problem.setViolation(row, n1.dot(p - a));
        problem.setViolation(row + 1, n2.dot(p - a));
        if (r < 0) { // past A: r >= 0
            const int stop = problem.addBlock(ConstraintLaw::Unilateral, 1, 0, *this);
            addRow(problem, stop, d, 0.0);
            problem.setViolation(stop, r);
        } else if (r > length) { // past B: L - r >= 0
            const int stop = problem.addBlock(ConstraintLaw::Unilateral, 1, 0, *this);
            addRow(problem, stop, -d, 1.0);
            problem.setViolation(stop, length - r);
        }
    }

    const Component& owner() const override { return *this; }

private:
    void addRow(ConstraintProblem& problem, int row, const Vec3& n, double t) const {
        problem.addPointEntry(row, *object1_, d_point.value(), n);
        problem.addPointEntry(row, *object2_, d_axis1.value(), -(1 - t) * n);
        problem.addPointEntry(row, *object2_, d_axis2.value(), -t * n);
    }

    const MechanicalState* object1_ = nullptr;
    const MechanicalState* object2_ = nullptr;
};

const bool registered =
    registerComponent<SlidingLagrangianConstraint>({.tag = "SlidingLagrangianConstraint",
                                                    .description = "Keeps a point on a segment by Lagrange multipliers",
                                                    .templateName = Vec3Types::name,
                                                    .aliases = {"SlidingConstraint"}});

} // namespace
} // namespace flexgraph
