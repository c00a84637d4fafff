#pragma once
/// Compiles a scene graph into flat mechanical systems, one per ODE solver.
///
/// The graph is visited once, depth first. Each component declares its roles
/// through Component::compileInto; the builder files it under the system of
/// the nearest ODE solver in its node or an ancestor (SOFA's rule: a solver
/// animates its node's subtree).

#include <memory>
#include <vector>

#include "framework/core/Error.h"
#include "framework/mechanics/MechanicalSystem.h"

namespace flexgraph {

class Node;
class Controller;
class OdeSolver;
class AnimationLoop;
class VisualModel;
class RenderCamera;
class ConstraintCorrection;
class ConstraintSolver;
class LagrangianConstraint;

/// The compiled scene.
struct CompiledScene {
    std::vector<std::unique_ptr<MechanicalSystem>> systems;
    std::vector<Controller*> controllers;
    AnimationLoop* animationLoop = nullptr;
    std::vector<const VisualModel*> visualModels; ///< what off-screen snapshots draw, in graph order
    std::vector<const RenderCamera*> cameras;     ///< the scene's snapshot cameras, in graph order
    /// SOFA's Lagrangian route (FreeMotionAnimationLoop): the constraints, in
    /// graph order, and the solver of their multipliers.
    std::vector<LagrangianConstraint*> lagrangianConstraints;
    ConstraintSolver* constraintSolver = nullptr;
    /// The states no ODE solver animates and the mappings reading them: their
    /// mapped outputs (a visual model of a fixed object) are written once, at
    /// init. Never solved.
    std::unique_ptr<MechanicalSystem> unsolved;
};

class SystemBuilder {
public:
    explicit SystemBuilder(Diagnostics& diagnostics)
        : diagnostics_(diagnostics) {}

    /// Visits the active part of the graph under `root`.
    CompiledScene compile(Node& root);

    void addState(MechanicalState& state);
    void addForceField(const ForceField& forceField);
    void addMass(const Mass& mass);
    /// Files `part`, a force field the current component owns and is not in
    /// the graph itself, under the current component's system: the elastic
    /// half of SOFA's *ForceFieldAndMass components, whose mass half (an
    /// external load) is the component.
    void addOwnedForceField(const ForceField& part);
    void addProjectiveConstraint(ProjectiveConstraint& constraint);
    void addMapping(Mapping& mapping);
    void addController(Controller& controller);
    /// Files a time-dependent part under the system of the current component.
    void addTimeDependent(TimeDependent& part);
    /// Files a step-dependent part under the system of the current component.
    void addStepDependent(StepDependent& part);
    /// Files a step limiter under the system of the current component.
    void addStepLimiter(const StepLimiter& part);
    /// Files a publish listener under the system of the current component.
    void addPublishListener(PublishListener& part);
    /// Asks that the systems animating `states` become one, because
    /// `requester` couples them (contact between bodies of two ODE solvers;
    /// SOFA's collision group managers merge such solvers too). After the
    /// visit, the first state's system takes in the parts of the others,
    /// whose solvers are left out of the compiled scene, with a notice.
    void mergeSystemsOf(const std::vector<const MechanicalState*>& states, const Component& requester);
    void addOdeSolver(OdeSolver& solver);
    /// Gives the current component's system its constraint correction.
    void addConstraintCorrection(ConstraintCorrection& correction);
    void addLagrangianConstraint(LagrangianConstraint& constraint);
    void setConstraintSolver(ConstraintSolver& solver);
    void setAnimationLoop(AnimationLoop& loop);
    void addVisualModel(const VisualModel& model);
    void addCamera(const RenderCamera& camera);

private:
    void visit(Node& node);
    MechanicalSystem* systemFor(const Component& c);
    MechanicalSystem& unsolved();
    void mergeRequestedSystems();
    MechanicalSystem* systemHolding(const MechanicalState& state) const;
    static void checkStates(const MechanicalSystem& own, const Component& c,
                            const std::vector<const MechanicalState*>& states);

    Diagnostics& diagnostics_;
    CompiledScene scene_;
    const Component* current_ = nullptr;
    std::vector<std::pair<const Node*, MechanicalSystem*>> solverNodes_;
    struct MergeRequest {
        std::vector<const MechanicalState*> states;
        const Component* requester = nullptr;
    };
    std::vector<MergeRequest> merges_;
};

} // namespace flexgraph
