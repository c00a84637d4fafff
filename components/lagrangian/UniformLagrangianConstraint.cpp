/// UniformLagrangianConstraint<Vec1d | Vec2d | Vec3d>: SOFA's constraint on
/// every coordinate of a state. Each coordinate j of each point i is one
/// bilateral row, solved with the other constraints after the free motion
/// (FreeMotionAnimationLoop):
///     x_ij - x0_ij = 0                   (one row per coordinate, the state's unit)
/// with x0 the rest position under constrainToRestPos, else 0: SOFA's
/// default holds the coordinates at zero, as on the lengths' changes of a
/// DistanceMapping (an inextensible wire). Under `iterative` (SOFA's default)
/// every row is its own block (SOFA's BilateralConstraintResolution, a
/// scalar update per row); otherwise all rows form one block solved exactly
/// (SOFA's BilateralConstraintResolutionNDof: W_BB^-1, a dense
/// (3n)^2 block). SOFA registers Vec1d only; Vec2d and Vec3d follow the same
/// rule. SOFA's velocity-level violation (solveVelocityConstraintFirst),
/// v_free + (x_start - x0) / h, is this one at x_start + h v_free divided by
/// h, and x_start + h v_free is a backward-Euler step's free position: the
/// loop's velocity level poses it from these rows, as it does the contacts'.

#include "components/lagrangian/SameRowsWarmStart.h"
#include "framework/core/ObjectFactory.h"
#include "framework/lagrangian/ConstraintAssembly.h"
#include "framework/lagrangian/LagrangianConstraint.h"
#include "framework/mechanics/StateComponent.h"
#include "framework/mechanics/SystemBuilder.h"

namespace flexgraph {

namespace {

template <class Types>
class UniformLagrangianConstraint final : public Component, public LagrangianConstraint {
public:
    Data<bool> d_iterative{this, "iterative", true,
                           "one block per coordinate, each solved alone in the sweeps (else one block of all the "
                           "rows, solved exactly: a dense block of (coordinates)^2)"};
    Data<bool> d_restPos{this, "constrainToRestPos", false,
                         "hold every coordinate at its rest value (else at zero, SOFA's default)"};
    Link<MechanicalState> l_state{this, "mstate", "the state; default: the one in this node or an ancestor",
                                  "MechanicalState"};

    void init(InitContext& ctx) override {
        state_ = &resolveState<Types>(ctx, *this, l_state);
        if (!d_iterative.value() && state_->dofCount() > ConstraintAssembly::maxConstraintRows)
            throw ComponentError(std::to_string(state_->dofCount()) + " coordinates of " + state_->path() +
                                 " in one block (iterative=\"false\") exceed the " +
                                 std::to_string(ConstraintAssembly::maxConstraintRows) +
                                 " rows a step may have; set iterative=\"true\"");
        rest_.assign(static_cast<std::size_t>(state_->coordCount()), 0.0);
        if (d_restPos.value())
            state_->writeRestPositions(rest_.data());
    }

    void compileInto(SystemBuilder& builder) override { builder.addLagrangianConstraint(*this); }

    void buildConstraints(ConstraintProblem& problem) override {
        warm_.begin(problem);
        x_.resize(static_cast<std::size_t>(state_->coordCount()));
        state_->writePositions(x_.data());
        const int rows = state_->dofCount();
        int first = 0;
        if (!d_iterative.value())
            first = problem.addBlock(ConstraintLaw::Bilateral, rows, 0, *this);
        for (int r = 0; r < rows; ++r) {
            const int row = d_iterative.value() ? problem.addBlock(ConstraintLaw::Bilateral, 1, 0, *this) : first + r;
            problem.addEntry(row, *state_, r, 1.0);
            problem.setViolation(row, x_[static_cast<std::size_t>(r)] - rest_[static_cast<std::size_t>(r)]);
        }
        warm_.end(problem);
    }

    const Component& owner() const override { return *this; }

    void startFrom(ConstraintProblem& problem) const override { warm_.startFrom(problem); }
    void keepMultipliers(const ConstraintProblem& problem) override { warm_.keep(problem); }

private:
    const MechanicalState* state_ = nullptr;
    std::vector<double> rest_, x_;
    SameRowsWarmStart warm_;
};

template <class Types>
bool registerVariant() {
    return registerComponent<UniformLagrangianConstraint<Types>>(
        {.tag = "UniformLagrangianConstraint",
         .description = "Holds every coordinate of a state at zero (or its rest value) by Lagrange multipliers",
         .templateName = Types::name,
         .aliases = {"UniformConstraint"}});
}

const bool registered = registerVariant<Vec1Types>() && registerVariant<Vec2Types>() && registerVariant<Vec3Types>();

} // namespace
} // namespace flexgraph
