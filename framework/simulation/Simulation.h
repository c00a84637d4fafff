#pragma once
/// A loaded scene and its compiled form, and the clock that advances it.
///
///     Simulation sim(loadScene("scene.xml"));
///     sim.init();            // links, component init, compile; throws SceneError
///     for (...) sim.step();  // throws SceneError when a solver fails

#include <memory>
#include <string>
#include <vector>

#include "framework/core/Error.h"
#include "framework/core/Node.h"
#include "framework/mechanics/Controller.h"
#include "framework/mechanics/SystemBuilder.h"
#include "framework/solvers/OdeSolver.h"

namespace flexgraph {

class AnimationLoop;

/// Totals over the steps run so far.
struct RunStatistics {
    long steps = 0;
    long newtonIterations = 0;
    int maxNewtonIterations = 0; ///< in one step of one system
    long linearSolves = 0;
    long subSteps = 0;
    long loadIncrements = 0;
};

class Simulation {
public:
    explicit Simulation(std::unique_ptr<Node> root);
    ~Simulation();

    Node& root() { return *root_; }
    const Node& root() const { return *root_; }

    /// Resolves links, initialises every component and compiles the graph.
    /// Collects all problems, then throws one SceneError listing them.
    void init();
    bool initialized() const { return initialized_; }

    /// One animation step of the root's dt. The first step first tells the
    /// controllers that the run starts (exporters write their initial files).
    void step();
    /// Tells the controllers that the run ended (exporters write their last files).
    void finish();

    double time() const { return time_; }
    double dt() const { return root_->dt(); }
    const RunStatistics& statistics() const { return statistics_; }
    const CompiledScene& compiled() const { return compiled_; }
    const std::vector<Diagnostic>& notices() const { return diagnostics_.all(); }

    /// Folder where controllers (exporters) write; "" writes nothing.
    void setOutputDirectory(std::string dir) { outputDirectory_ = std::move(dir); }
    const std::string& outputDirectory() const { return outputDirectory_; }

    /// Potential plus kinetic energy of every system, at the current state.
    double totalEnergy() const;
    /// Tells every PublishListener (a FEM force field's element outputs) the
    /// states' current positions: init does, and code that sets states
    /// directly (`flexgraph render --state`) must, so outputs match the state.
    void refreshOutputs();

    // For animation loops.
    StepInfo stepInfo(double dt) const;
    void recordStep(const StepReport& report);
    void advanceClock(double dt);

private:
    class Initializer;

    /// Throws SceneError naming the state when a position or velocity is not
    /// finite: a run must not go on, or report results, from such a state.
    void checkStatesFinite();

    std::unique_ptr<Node> root_;
    CompiledScene compiled_;
    std::unique_ptr<AnimationLoop> defaultLoop_;
    Diagnostics diagnostics_;
    RunStatistics statistics_;
    double time_ = 0;
    bool initialized_ = false;
    bool started_ = false;
    bool finished_ = false;
    std::string outputDirectory_;
    std::vector<double> stateScratch_; ///< sized at init: checking the states allocates nothing in a step
};

} // namespace flexgraph
