#include "framework/simulation/Simulation.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <new>
#include <set>

#include "framework/core/Messages.h"
#include "framework/core/ObjectFactory.h"
#include "framework/core/PathResolver.h"
#include "framework/core/Text.h"
#include "framework/core/Threads.h"
#include "framework/lagrangian/LagrangianConstraint.h"
#include "framework/mechanics/MechanicalState.h"
#include "framework/simulation/AnimationLoop.h"

namespace flexgraph {

void AnimationLoop::compileInto(SystemBuilder& b) {
    b.setAnimationLoop(*this);
}

void AnimationLoop::advanceSystems(Simulation& sim, double dt, bool parallel) {
    const auto& systems = sim.compiled().systems;
    reports_.resize(systems.size());
    std::vector<StepReport>& reports = reports_;
    const auto solveOne = [&](std::size_t i) {
        try {
            reports[i] = systems[i]->solver->solve(sim.time(), dt);
        } catch (const std::bad_alloc&) { // a located error, not an unnamed crash of the run
            reports[i] = StepReport{};
            reports[i].converged = false;
            reports[i].failure = "out of memory in this system's step (" + std::to_string(systems[i]->dofCount()) +
                                 " DOFs): the process could not allocate what the step needed";
        }
    };
    if (parallel && systems.size() > 1) {
        try {
            runOnThreads(systems.size(), solveOne, "the parallel ODE solvers");
        } catch (const ComponentError& e) { // a thread that could not start: name this loop
            throw SceneError(location(), path(), e.what());
        }
    } else {
        for (std::size_t i = 0; i < systems.size(); ++i)
            solveOne(i);
    }
    for (std::size_t i = 0; i < systems.size(); ++i) {
        sim.recordStep(reports[i]);
        if (!reports[i].converged)
            throw SceneError(systems[i]->solver->location(), systems[i]->solver->path(),
                             "step " + std::to_string(sim.statistics().steps + 1) +
                                 " at t = " + text::formatDouble(sim.time()) + " s: " + reports[i].failure);
    }
}

/// Initialises components in declaration order, but each one after the
/// components it depends on (link targets, required context objects).
class Simulation::Initializer final : public InitContext {
public:
    explicit Initializer(Diagnostics& diagnostics)
        : diagnostics_(diagnostics) {}

    void run(Node& node) {
        if (!node.isActive())
            return;
        try {
            resolveLinks(node, node);
        } catch (const ComponentError& e) {
            diagnostics_.error(node.location(), node.path(), e.what());
        }
        for (const auto& c : node.components())
            initialize(*c);
        for (const auto& child : node.children())
            run(*child);
    }

    void require(Component& other) override {
        const State s = stateOf(other);
        if (s == State::Failed)
            throw DependencyFailed{};
        if (s == State::InProgress)
            throw ComponentError("circular dependency: " + other.path() + " needs a component that needs it");
        initialize(other);
        if (stateOf(other) == State::Failed)
            throw DependencyFailed{};
    }

    Diagnostics& diagnostics() override { return diagnostics_; }

private:
    enum class State { NotStarted, InProgress, Done, Failed };
    /// Thrown when a dependency failed: its own error is already reported.
    struct DependencyFailed {};

    State stateOf(const Component& c) const {
        const auto it = states_.find(&c);
        return it == states_.end() ? State::NotStarted : it->second;
    }

    void initialize(Component& c) {
        if (stateOf(c) != State::NotStarted)
            return;
        states_[&c] = State::InProgress;
        try {
            resolveLinks(c, *c.node());
            c.init(*this);
            states_[&c] = State::Done;
        } catch (const DependencyFailed&) {
            states_[&c] = State::Failed;
        } catch (const ComponentError& e) {
            fail(c, e.what());
        } catch (const ParseError& e) {
            fail(c, e.what());
        } catch (const SceneError& e) {
            diagnostics_.append(e);
            states_[&c] = State::Failed;
        } catch (const std::bad_alloc&) { // a component that knows what it wanted says so itself
            fail(c, "out of memory while initialising");
        }
    }

    void fail(Component& c, const std::string& why) {
        diagnostics_.error(c.location(), c.path(), c.tag() + ": " + why);
        states_[&c] = State::Failed;
    }

    /// Binds the object links and value links written on `owner`.
    void resolveLinks(Base& owner, const Node& from) {
        for (BaseData* field : owner.fields()) {
            if (BaseLink* link = field->asLink()) {
                if (!link->empty())
                    bindObjectLink(owner, *link, from);
            } else if (field->hasLink()) {
                bindValueLink(owner, *field, from);
            }
        }
    }

    void bindObjectLink(Base& owner, BaseLink& link, const Node& from) {
        Base* target = nullptr;
        for (const std::string& path : link.targetPaths()) { // one path, or several for a MultiLink
            std::string why;
            target = paths::findObject(from, path, why, &owner);
            if (target == nullptr)
                throw ComponentError("unresolved link " + link.name() + "=\"@" + text::abbreviated(path) +
                                     "\": " + why);
            if (const auto* node = dynamic_cast<const Node*>(target); node && !link.accepts(target))
                target = &componentOfNode(link, *node, path);
            link.bind(target);
        }
        if (link.role() != BaseLink::Role::Source)
            return;
        // src="@loader": every unset field with a name the target also has
        // follows it, except the source's placement: a loader's translation,
        // rotation and scale are already applied to its outputs, so following
        // them would place the copy twice (SOFA marks them setAutoLink(false)).
        if (auto* component = dynamic_cast<Component*>(target))
            require(*component);
        static const std::set<std::string, std::less<>> notFollowed = {
            "filename", "printLog", "tags", "translation", "rotation", "scale3d", "scale", "transformation"};
        for (BaseData* f : owner.fields()) {
            if (f == &link || f == &owner.d_name || f->isSet() || f->asLink() != nullptr)
                continue;
            if (notFollowed.count(f->name()) != 0)
                continue;
            if (const BaseData* source = target->findField(f->name()))
                if (source->asLink() == nullptr)
                    f->linkTo(*source);
        }
    }

    /// SOFA's link to a node where a component is expected (object1="@FirstObject"):
    /// the node's one component of the link's type.
    static Component& componentOfNode(const BaseLink& link, const Node& node, const std::string& path) {
        Component* found = nullptr;
        std::string names;
        int count = 0;
        for (const auto& c : node.components())
            if (link.accepts(c.get())) {
                found = c.get();
                names += (count++ ? ", " : "") + c->name();
            }
        const std::string what = "link " + link.name() + "=\"@" + text::abbreviated(path) + "\" names node " +
                                 node.path() + ", which holds ";
        if (count == 0)
            throw ComponentError(what + "no " + link.typeName().substr(8));
        if (count > 1)
            throw ComponentError(what + "several " + link.typeName().substr(8) + " (" + names + "); name one");
        return *found;
    }

    void bindValueLink(Base& owner, BaseData& field, const Node& from) {
        std::string path = field.linkText().substr(1);
        std::string why;
        BaseData* source = paths::findField(from, path, why, &owner);
        if (source == nullptr)
            throw ComponentError("unresolved link " + field.name() + "=\"" + text::abbreviated(field.linkText()) +
                                 "\": " + why);
        if (source->owner() == &owner && source == &field)
            throw ComponentError("field '" + field.name() + "' is linked to itself");
        // The source's owner computes its outputs in init: run it first.
        if (auto* component = dynamic_cast<Component*>(source->owner()); component && component != &owner)
            require(*component);
        field.linkTo(*source);
    }

    Diagnostics& diagnostics_;
    std::map<const Component*, State> states_;
};

namespace {

/// SOFA's default loop: controllers, then every system's solver, then the clock.
class DefaultAnimationLoop final : public AnimationLoop {
public:
    Data<bool> d_parallelODESolving{this, "parallelODESolving", false,
                                    "solve the independent systems (one per ODE solver) in parallel "
                                    "threads; results are the same as in sequence"};

    void step(Simulation& sim, double dt) override {
        StepInfo begin = sim.stepInfo(dt);
        for (Controller* c : sim.compiled().controllers)
            c->onBeginStep(begin);
        advanceSystems(sim, dt, d_parallelODESolving.value());
        sim.advanceClock(dt);
        const StepInfo end = sim.stepInfo(dt);
        for (Controller* c : sim.compiled().controllers)
            c->onEndStep(end);
    }
};

const bool registered = registerComponent<DefaultAnimationLoop>(
    {.tag = "DefaultAnimationLoop",
     .description = "Each step: controllers, then every ODE solver in scene order, then the clock"});

} // namespace

Simulation::Simulation(std::unique_ptr<Node> root)
    : root_(std::move(root)) {
}

Simulation::~Simulation() = default;

void Simulation::init() {
    if (initialized_)
        return;
    Initializer initializer(diagnostics_);
    initializer.run(*root_);
    diagnostics_.throwIfErrors();

    SystemBuilder builder(diagnostics_);
    compiled_ = builder.compile(*root_);
    if (compiled_.animationLoop == nullptr) {
        const auto variants = ObjectFactory::instance().variants("DefaultAnimationLoop");
        defaultLoop_.reset(static_cast<AnimationLoop*>(ObjectFactory::instance().create(*variants.front()).release()));
        compiled_.animationLoop = defaultLoop_.get();
        diagnostics_.notice(root_->location(), root_->path(),
                            "no animation loop in the scene: using DefaultAnimationLoop, as SOFA does");
    }
    if (!compiled_.lagrangianConstraints.empty() && !compiled_.animationLoop->solvesLagrangianConstraints()) {
        const Component& c = compiled_.lagrangianConstraints.front()->owner();
        throw SceneError(c.location(), c.path(),
                         "Lagrangian constraints are solved by FreeMotionAnimationLoop; the scene's loop is " +
                             compiled_.animationLoop->path() + " (add <FreeMotionAnimationLoop/> to the root)");
    }
    for (const auto& system : compiled_.systems) {
        if (system->states.empty())
            diagnostics_.warning(system->solver->location(), system->solver->path(),
                                 "this solver has no mechanical state to advance");
        system->solver->setup(*system);
        system->setTime(time_); // the model at the start, for outputs written before the first step
    }
    std::size_t scratch = 0;
    for (const auto& system : compiled_.systems)
        for (const MechanicalState* state : system->states)
            scratch = std::max<std::size_t>(scratch, std::max(state->coordCount(), state->dofCount()));
    stateScratch_.resize(scratch);
    refreshOutputs(); // element outputs of the initial state, for frames and exports before the first step
    for (const Diagnostic& d : diagnostics_.all())
        messages::emit(d);

    initialized_ = true;
}

void Simulation::step() {
    if (!initialized_)
        throw std::logic_error("Simulation::step before init");
    if (!started_) {
        started_ = true;
        const StepInfo info = stepInfo(dt());
        for (Controller* c : compiled_.controllers)
            c->onSimulationStart(info);
    }
    compiled_.animationLoop->step(*this, dt());
    checkStatesFinite();
}

void Simulation::checkStatesFinite() {
    double* values = stateScratch_.data();
    const auto firstNonFinite = [values](int count) {
        return std::find_if_not(values, values + count, [](double x) { return std::isfinite(x); }) - values;
    };
    for (const auto& system : compiled_.systems)
        for (const MechanicalState* state : system->states) {
            state->writePositions(values);
            long bad = firstNonFinite(state->coordCount());
            const char* what = "position";
            int per = coordSize(state->kind());
            if (bad == state->coordCount()) {
                state->writeVelocities(values);
                bad = firstNonFinite(state->dofCount());
                what = "velocity";
                per = dofSize(state->kind());
                if (bad == state->dofCount())
                    continue;
            }
            throw SceneError(state->location(), state->path(),
                             "step " + std::to_string(statistics_.steps) + " at t = " + text::formatDouble(time_) +
                                 " s left a non-finite " + what + " (" + text::formatDouble(values[bad]) +
                                 ") at point " + std::to_string(bad / per) +
                                 ": the run is stopped; look for an overflowing parameter (a stiffness, a "
                                 "mass, a load) in the components acting on this state");
        }
}

void Simulation::finish() {
    if (!initialized_ || !started_ || finished_)
        return;
    finished_ = true;
    const StepInfo info = stepInfo(dt());
    for (Controller* c : compiled_.controllers)
        c->onSimulationEnd(info);
}

double Simulation::totalEnergy() const {
    double e = 0;
    Configuration q;
    DofVector v;
    for (const auto& system : compiled_.systems) {
        system->gather(q, v);
        e += system->potentialEnergy(q) + system->kineticEnergy(q, v);
    }
    return e;
}

void Simulation::refreshOutputs() {
    Configuration q;
    DofVector v;
    for (const auto& system : compiled_.systems) {
        system->gather(q, v);
        system->publishMapped(q, v);
        for (PublishListener* l : system->publishListeners)
            l->published(q);
    }
    if (compiled_.unsolved != nullptr) {
        compiled_.unsolved->gather(q, v);
        compiled_.unsolved->publishMapped(q, v);
    }
}

StepInfo Simulation::stepInfo(double dt) const {
    return StepInfo{time_, dt, statistics_.steps, outputDirectory_};
}

void Simulation::recordStep(const StepReport& r) {
    statistics_.newtonIterations += r.newtonIterations;
    statistics_.maxNewtonIterations = std::max(statistics_.maxNewtonIterations, r.newtonIterations);
    statistics_.linearSolves += r.linearSolves;
    statistics_.subSteps += r.subSteps;
    statistics_.loadIncrements += r.loadIncrements;
}

void Simulation::advanceClock(double dt) {
    // Counted, not summed: after 10 steps of 0.01 s the time is 0.1 s exactly as printed.
    ++statistics_.steps;
    time_ = static_cast<double>(statistics_.steps) * dt;
}

} // namespace flexgraph
