#include "framework/mechanics/SystemBuilder.h"

#include <algorithm>

#include "framework/core/Node.h"
#include "framework/lagrangian/ConstraintCorrection.h"
#include "framework/lagrangian/ConstraintSolver.h"
#include "framework/mechanics/Controller.h"
#include "framework/simulation/AnimationLoop.h"
#include "framework/solvers/OdeSolver.h"

namespace flexgraph {

void MechanicalState::compileInto(SystemBuilder& b) {
    b.addState(*this);
}
void ForceField::compileInto(SystemBuilder& b) {
    b.addForceField(*this);
}
void Mass::compileInto(SystemBuilder& b) {
    b.addMass(*this);
}
void ProjectiveConstraint::compileInto(SystemBuilder& b) {
    b.addProjectiveConstraint(*this);
}
void Controller::compileInto(SystemBuilder& b) {
    b.addController(*this);
}

void SystemBuilder::addTimeDependent(TimeDependent& part) {
    MechanicalSystem* system = systemFor(*current_);
    if (system == nullptr)
        throw SceneError(current_->location(), current_->path(),
                         "a time-dependent component needs an ODE solver in its node or an ancestor");
    system->timeDependent.push_back(&part);
}

void SystemBuilder::addStepDependent(StepDependent& part) {
    if (MechanicalSystem* system = systemFor(*current_))
        system->stepDependent.push_back(&part);
}

void SystemBuilder::addStepLimiter(const StepLimiter& part) {
    if (MechanicalSystem* system = systemFor(*current_))
        system->stepLimiters.push_back(&part);
}

void SystemBuilder::addPublishListener(PublishListener& part) {
    if (MechanicalSystem* system = systemFor(*current_))
        system->publishListeners.push_back(&part);
}

CompiledScene SystemBuilder::compile(Node& root) {
    scene_ = CompiledScene{};
    solverNodes_.clear();
    merges_.clear();
    visit(root);
    mergeRequestedSystems();
    for (auto& s : scene_.systems) {
        for (const ForceField* f : s->forceFields)
            checkStates(*s, *f, f->states());
        for (const ProjectiveConstraint* c : s->constraints)
            checkStates(*s, *c, c->states());
        s->finalize();
    }
    if (scene_.unsolved != nullptr)
        scene_.unsolved->finalize();
    return std::move(scene_);
}

void SystemBuilder::visit(Node& node) {
    if (!node.isActive())
        return;
    // Solvers first, so that every component of the node finds its system.
    for (const auto& c : node.components())
        if (auto* solver = dynamic_cast<OdeSolver*>(c.get())) {
            current_ = c.get();
            addOdeSolver(*solver);
        }
    for (const auto& c : node.components()) {
        if (dynamic_cast<OdeSolver*>(c.get()) != nullptr)
            continue;
        current_ = c.get();
        c->compileInto(*this);
    }
    for (const auto& child : node.children())
        visit(*child);
}

MechanicalSystem* SystemBuilder::systemFor(const Component& c) {
    for (const Node* n = c.node(); n != nullptr; n = n->parent())
        for (const auto& [solverNode, system] : solverNodes_)
            if (solverNode == n)
                return system;
    return nullptr;
}

void SystemBuilder::mergeSystemsOf(const std::vector<const MechanicalState*>& states, const Component& requester) {
    merges_.push_back({states, &requester});
}

MechanicalSystem* SystemBuilder::systemHolding(const MechanicalState& state) const {
    for (const auto& s : scene_.systems)
        if (std::find(s->states.begin(), s->states.end(), &state) != s->states.end())
            return s.get();
    return nullptr;
}

namespace {

template <class T>
void append(std::vector<T>& to, std::vector<T>& from) {
    to.insert(to.end(), from.begin(), from.end());
    from.clear();
}

} // namespace

void SystemBuilder::mergeRequestedSystems() {
    for (const MergeRequest& request : merges_) {
        MechanicalSystem* into = nullptr;
        for (const MechanicalState* state : request.states) {
            MechanicalSystem* from = systemHolding(*state);
            if (from == nullptr || from == into)
                continue;
            if (into == nullptr) {
                into = from;
                continue;
            }
            diagnostics_.notice(from->solver->location(), from->solver->path(),
                                request.requester->path() + " couples this solver's states with those of " +
                                    into->solver->path() + ": both are solved as one system, by " +
                                    into->solver->path() + " (this solver's own settings are not used)");
            append(into->states, from->states);
            append(into->mappings, from->mappings);
            append(into->forceFields, from->forceFields);
            append(into->masses, from->masses);
            append(into->constraints, from->constraints);
            append(into->timeDependent, from->timeDependent);
            append(into->stepDependent, from->stepDependent);
            append(into->publishListeners, from->publishListeners);
            append(into->stepLimiters, from->stepLimiters);
            append(into->corrections, from->corrections);
            for (auto& entry : solverNodes_)
                if (entry.second == from)
                    entry.second = into;
            scene_.systems.erase(std::find_if(scene_.systems.begin(), scene_.systems.end(),
                                              [&](const auto& s) { return s.get() == from; }));
        }
    }
}

void SystemBuilder::addOdeSolver(OdeSolver& solver) {
    for (const auto& entry : solverNodes_)
        if (entry.first == solver.node())
            throw SceneError(solver.location(), solver.path(),
                             "node " + solver.node()->path() + " already has an ODE solver; use one per node");
    auto system = std::make_unique<MechanicalSystem>();
    system->solver = &solver;
    solverNodes_.emplace_back(solver.node(), system.get());
    scene_.systems.push_back(std::move(system));
}

void SystemBuilder::addState(MechanicalState& state) {
    if (MechanicalSystem* s = systemFor(state)) {
        s->states.push_back(&state);
        return;
    }
    diagnostics_.notice(state.location(), state.path(),
                        "no ODE solver in this node or its ancestors: the state will not move");
    unsolved().states.push_back(&state);
}

void SystemBuilder::addMapping(Mapping& mapping) {
    if (MechanicalSystem* s = systemFor(mapping))
        s->mappings.push_back(&mapping);
    else
        unsolved().mappings.push_back(&mapping);
}

MechanicalSystem& SystemBuilder::unsolved() {
    if (scene_.unsolved == nullptr)
        scene_.unsolved = std::make_unique<MechanicalSystem>();
    return *scene_.unsolved;
}

void SystemBuilder::addForceField(const ForceField& f) {
    if (MechanicalSystem* s = systemFor(f))
        s->forceFields.push_back(&f);
    else
        diagnostics_.notice(f.location(), f.path(),
                            "no ODE solver in this node or its ancestors: the force field is inactive");
}

void SystemBuilder::addOwnedForceField(const ForceField& part) {
    if (MechanicalSystem* s = systemFor(*current_))
        s->forceFields.push_back(&part);
}

void SystemBuilder::addMass(const Mass& m) {
    if (MechanicalSystem* s = systemFor(m)) {
        s->forceFields.push_back(&m);
        s->masses.push_back(&m);
    }
}

void SystemBuilder::addProjectiveConstraint(ProjectiveConstraint& c) {
    if (MechanicalSystem* s = systemFor(c))
        s->constraints.push_back(&c);
}

void SystemBuilder::addController(Controller& c) {
    scene_.controllers.push_back(&c);
}

void SystemBuilder::addVisualModel(const VisualModel& model) {
    scene_.visualModels.push_back(&model);
}

void SystemBuilder::addCamera(const RenderCamera& camera) {
    scene_.cameras.push_back(&camera);
}

void SystemBuilder::addConstraintCorrection(ConstraintCorrection& correction) {
    MechanicalSystem* s = systemFor(correction);
    if (s == nullptr)
        throw SceneError(correction.location(), correction.path(),
                         "no ODE solver in this node or its ancestors: a constraint correction needs the system "
                         "it corrects");
    // A whole-system correction is alone; per-state ones cover one state each.
    for (const ConstraintCorrection* other : s->corrections)
        if (correction.coveredState() == nullptr || other->coveredState() == nullptr ||
            other->coveredState() == correction.coveredState())
            throw SceneError(correction.location(), correction.path(),
                             "the system of " + s->solver->path() + " already has the constraint correction " +
                                 other->path() + " for the same DOFs; use one per ODE solver, or one per state");
    s->corrections.push_back(&correction);
}

void SystemBuilder::addLagrangianConstraint(LagrangianConstraint& constraint) {
    scene_.lagrangianConstraints.push_back(&constraint);
}

void SystemBuilder::setConstraintSolver(ConstraintSolver& solver) {
    if (scene_.constraintSolver != nullptr)
        throw SceneError(solver.location(), solver.path(),
                         "the scene already has a constraint solver at " + scene_.constraintSolver->path());
    scene_.constraintSolver = &solver;
}

void SystemBuilder::setAnimationLoop(AnimationLoop& loop) {
    if (scene_.animationLoop != nullptr)
        throw SceneError(loop.location(), loop.path(),
                         "the scene already has an animation loop at " + scene_.animationLoop->path());
    if (loop.node()->parent() != nullptr)
        throw SceneError(loop.location(), loop.path(), "an animation loop belongs in the root node");
    scene_.animationLoop = &loop;
}

void SystemBuilder::checkStates(const MechanicalSystem& own, const Component& c,
                                const std::vector<const MechanicalState*>& states) {
    // Every state a component acts on must be solved by the same system.
    for (const MechanicalState* st : states) {
        if (std::find(own.states.begin(), own.states.end(), st) == own.states.end())
            throw SceneError(c.location(), c.path(),
                             "acts on " + st->path() +
                                 ", which another ODE solver (or none) animates; put both under one solver");
    }
}

} // namespace flexgraph
