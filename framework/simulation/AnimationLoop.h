#pragma once
/// The animation loop decides what one step of the whole scene does: call the
/// controllers, advance every mechanical system, move the clock.

#include <vector>

#include "framework/core/Component.h"
#include "framework/solvers/OdeSolver.h"

namespace flexgraph {

class Simulation;

class AnimationLoop : public Component {
public:
    /// Advances the scene by dt; throws SceneError if a solver fails.
    virtual void step(Simulation& simulation, double dt) = 0;
    void compileInto(SystemBuilder& builder) override;
    /// Whether the loop solves Lagrangian constraints (FreeMotionAnimationLoop).
    virtual bool solvesLagrangianConstraints() const { return false; }

protected:
    /// Every system's ODE solver advances by dt (in parallel threads when
    /// asked: the results are the same as in sequence); the steps are
    /// recorded. Throws SceneError naming the solver whose step failed.
    void advanceSystems(Simulation& simulation, double dt, bool parallel);

private:
    std::vector<StepReport> reports_; ///< one per system, reused every step
};

} // namespace flexgraph
