/// FixedLagrangianConstraint<Vec1d | Vec2d | Vec3d | Rigid3d>: SOFA's fixed
/// points by Lagrange multipliers. Each point (all of them under fixAll) is
/// held at its rest position, solved with the other constraints after the
/// free motion (FreeMotionAnimationLoop):
///     x - x_rest = 0                         (one row per DOF, m)
/// and on rigid frames the rotation log(R R_rest^T) = 0 (3 rows, rad).
/// Unlike FixedProjectiveConstraint, the point is not removed from the
/// unknowns: its reaction is a multiplier, and its compliance enters W.

#include "components/lagrangian/SameRowsWarmStart.h"
#include "framework/core/ObjectFactory.h"
#include "framework/lagrangian/LagrangianConstraint.h"
#include "framework/math/Rotation.h"
#include "framework/mechanics/IndexCheck.h"
#include "framework/mechanics/StateComponent.h"
#include "framework/mechanics/SystemBuilder.h"

namespace flexgraph {

namespace {

template <class Types>
class FixedLagrangianConstraint final : public Component, public LagrangianConstraint {
public:
    static constexpr bool rigid = Types::kind == StateKind::Rigid3;

    Data<std::vector<Index>> d_indices{this, "indices", {}, "the points held at their rest positions"};
    Data<bool> d_fixAll{this, "fixAll", false, "hold every point"};
    Link<MechanicalState> l_state{this, "mstate", "the state; default: the one in this node or an ancestor",
                                  "MechanicalState"};

    void init(InitContext& ctx) override {
        state_ = &resolveState<Types>(ctx, *this, l_state);
        requireIndicesIn(d_indices.value(), *state_);
        if (!d_fixAll.value() && d_indices.value().empty())
            throw ComponentError("no point to hold: give indices or fixAll=\"true\"");
        rest_.resize(static_cast<std::size_t>(state_->coordCount()));
        state_->writeRestPositions(rest_.data());
    }

    void compileInto(SystemBuilder& builder) override { builder.addLagrangianConstraint(*this); }

    void buildConstraints(ConstraintProblem& problem) override {
        warm_.begin(problem);
        x_.resize(static_cast<std::size_t>(state_->coordCount()));
        state_->writePositions(x_.data());
        if (d_fixAll.value()) {
            for (Index i = 0; i < static_cast<Index>(state_->size()); ++i)
                hold(problem, i);
        } else {
            for (Index i : d_indices.value())
                hold(problem, i);
        }
        warm_.end(problem);
    }

    const Component& owner() const override { return *this; }

    void startFrom(ConstraintProblem& problem) const override { warm_.startFrom(problem); }
    void keepMultipliers(const ConstraintProblem& problem) override { warm_.keep(problem); }

private:
    void hold(ConstraintProblem& problem, Index i) {
        constexpr int n = Types::dofSize;
        const int row = problem.addBlock(ConstraintLaw::Bilateral, n, 0, *this);
        for (int c = 0; c < n; ++c)
            problem.addEntry(row + c, *state_, n * static_cast<int>(i) + c, 1.0);
        const std::size_t at = static_cast<std::size_t>(Types::coordSize) * i;
        if constexpr (rigid) {
            const Rigid3 now = Rigid3Types::read(x_.data() + at);
            const Rigid3 rest = Rigid3Types::read(rest_.data() + at);
            const Vec3 turn = rotation::logMap(now.orientation * rest.orientation.conjugate());
            for (int c = 0; c < 3; ++c) {
                problem.setViolation(row + c, now.center[c] - rest.center[c]);
                problem.setViolation(row + 3 + c, turn[c]);
            }
        } else {
            for (int c = 0; c < n; ++c)
                problem.setViolation(row + c,
                                     x_[at + static_cast<std::size_t>(c)] - rest_[at + static_cast<std::size_t>(c)]);
        }
    }

    const MechanicalState* state_ = nullptr;
    std::vector<double> rest_, x_;
    SameRowsWarmStart warm_;
};

const bool registered = registerForAllStateTypes<FixedLagrangianConstraint>(
    {.tag = "FixedLagrangianConstraint",
     .description = "Holds points at their rest positions by Lagrange multipliers"});

} // namespace
} // namespace flexgraph
