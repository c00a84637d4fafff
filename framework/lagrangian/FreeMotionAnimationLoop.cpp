/// FreeMotionAnimationLoop: SOFA's animation loop for Lagrangian constraints
/// (contacts with friction, attachments). Each step:
///   1. the controllers, and every constraint's detection at the current
///      positions (contacts, their normals);
///   2. the free motion: every ODE solver's step without the constraints;
///   3. the constraint problem at the free positions (ConstraintProblem.h),
///      its compliance W from the constraint corrections (formed, or
///      unbuilt as its columns, as the solver asks), and its multipliers
///      from the scene's constraint solver;
///   4. the correction q = q_free + C H^T lambda, v = v_free + dq / h; or,
///      with solveVelocityConstraintFirst, SOFA's velocity level:
///      v = v_free + dv and q = q_0 + h v from the step's start.
/// The two levels pose the same problem: SOFA's velocity violation of a
/// contact, n.v_free + (gap_0 - d) / h, is the position level's gap at
/// q_0 + h v_free divided by h, which is the free position of a backward
/// Euler step. They differ in how positions follow: on rigid frames
/// exp(h (w_free + dw)) R_0 against exp(h dw) exp(h w_free) R_0, and for
/// corrections whose velocity factor is not 1/h.
/// The sweeps start from the last step's multipliers of the constraints that
/// persist, when the solver warm-starts (ConstraintSolver::warmStart).
/// Without any constraint row a step is the default loop's.

#include <memory>

#include "framework/core/ObjectFactory.h"
#include "framework/core/Text.h"
#include "framework/io/ResultReporter.h"
#include "framework/lagrangian/ConstraintAssembly.h"
#include "framework/lagrangian/ConstraintSolver.h"
#include "framework/lagrangian/LagrangianConstraint.h"
#include "framework/mechanics/Controller.h"
#include "framework/simulation/AnimationLoop.h"
#include "framework/simulation/Simulation.h"

namespace flexgraph {

namespace {

class FreeMotionAnimationLoop final : public AnimationLoop, public ResultReporter {
public:
    Data<bool> d_parallelODESolving{this, "parallelODESolving", false,
                                    "compute the free motions of the independent systems in parallel "
                                    "threads; results are the same as in sequence"};
    Data<bool> d_parallelCollision{this, "parallelCollisionDetectionAndFreeMotion", false,
                                   "SOFA overlaps detection with the free motion; flexgraph detects first, "
                                   "which gives the same result"};
    Data<bool> d_velocityFirst{this, "solveVelocityConstraintFirst", false,
                               "SOFA's velocity level: the multipliers correct the free velocities, and the "
                               "positions follow from the step's start, x = x0 + h v (needs backward-Euler "
                               "free motions); otherwise they correct positions and velocities together"};

    void step(Simulation& sim, double dt) override {
        const CompiledScene& scene = sim.compiled();
        const StepInfo begin = sim.stepInfo(dt);
        for (Controller* c : scene.controllers)
            c->onBeginStep(begin);
        for (LagrangianConstraint* c : scene.lagrangianConstraints)
            c->beginConstraintStep();
        if (d_velocityFirst.value() && !scene.lagrangianConstraints.empty())
            assembly(scene).recordStepStart();
        advanceSystems(sim, dt, d_parallelODESolving.value());
        problem_.clear();
        for (LagrangianConstraint* c : scene.lagrangianConstraints)
            c->buildConstraints(problem_);
        if (problem_.rowCount() > 0)
            solveConstraints(sim, dt);
        sim.advanceClock(dt);
        const StepInfo end = sim.stepInfo(dt);
        for (Controller* c : scene.controllers)
            c->onEndStep(end);
    }

    bool solvesLagrangianConstraints() const override { return true; }

    /// The last step's constraint solve, for reports.
    nlohmann::ordered_json result() const override {
        return {{"constraintRows", problem_.rowCount()},
                {"solverIterations", lastSolve_.iterations},
                {"solverError", lastSolve_.error},
                {"solverConverged", lastSolve_.converged}};
    }

private:
    void solveConstraints(Simulation& sim, double dt) {
        const CompiledScene& scene = sim.compiled();
        if (scene.constraintSolver == nullptr)
            throw SceneError(location(), path(),
                             "the scene has Lagrangian constraints but no constraint solver; add one to the root "
                             "(<BlockGaussSeidelConstraintSolver/> or <LCPConstraintSolver/>)");
        assembly(scene).assemble(problem_, dt, scene.constraintSolver->complianceForm(problem_.rowCount()));
        problem_.lambda().setZero(problem_.rowCount());
        if (scene.constraintSolver->warmStart())
            for (const LagrangianConstraint* c : scene.lagrangianConstraints)
                c->startFrom(problem_);
        lastSolve_ = scene.constraintSolver->solve(problem_);
        for (LagrangianConstraint* c : scene.lagrangianConstraints)
            c->keepMultipliers(problem_);
        assembly_->correct(problem_, dt,
                           d_velocityFirst.value() ? ConstraintAssembly::Level::velocity
                                                   : ConstraintAssembly::Level::position);
    }

    ConstraintAssembly& assembly(const CompiledScene& scene) {
        if (assembly_ == nullptr)
            assembly_ = std::make_unique<ConstraintAssembly>(scene);
        return *assembly_;
    }

    ConstraintProblem problem_;
    std::unique_ptr<ConstraintAssembly> assembly_; ///< built at the first constrained step
    ConstraintSolveReport lastSolve_;
};

const bool registered = registerComponent<FreeMotionAnimationLoop>(
    {.tag = "FreeMotionAnimationLoop",
     .description = "Each step: free motion of every system, then SOFA's Lagrangian constraint solve and "
                    "correction (contacts with friction, attachments)"});

} // namespace
} // namespace flexgraph
