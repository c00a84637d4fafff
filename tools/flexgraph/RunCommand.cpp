#include <chrono>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <stdexcept>
#include <unistd.h>

#include "components/controller/TrajectoryReplay.h"
#include "components/trajectory/TrajectoryFile.h"
#include "framework/core/Messages.h"
#include "framework/io/AtomicFile.h"
#include "framework/io/OutputTransaction.h"
#include "framework/io/RunSummary.h"
#include "framework/io/SceneLoader.h"
#include "framework/plugin/PluginLoader.h"
#include "framework/render/SnapshotRecorder.h"
#include "framework/simulation/RunLength.h"
#include "framework/simulation/Simulation.h"

#include "Commands.h"
#include "Snapshots.h"

namespace flexgraph::cli {

namespace {

void printErrors(const SceneError& e) {
    for (const Diagnostic& d : e.diagnostics())
        std::fprintf(stderr, "%s\n", d.format().c_str());
}

/// A progress line on a terminal, redrawn in place; nothing when redirected.
class Progress {
public:
    explicit Progress(long total)
        : total_(total)
        , enabled_(::isatty(STDERR_FILENO) != 0) {}
    void update(long step, double time) {
        if (!enabled_ || (step % 10 != 0 && step != total_))
            return;
        std::fprintf(stderr, "\rstep %ld/%ld  t = %.4g s", step, total_, time);
        std::fflush(stderr);
    }
    void done() {
        if (enabled_)
            std::fprintf(stderr, "\n");
    }

private:
    long total_;
    bool enabled_;
};

/// What `check` tells of native code: every library loaded (by --plugin or the scene's RequiredPlugin).
void printNativeLibraries() {
    const std::vector<LoadedPlugin>& plugins = loadedPlugins();
    if (plugins.empty()) {
        std::printf("native libraries loaded: none\n");
        return;
    }
    std::printf("native libraries loaded: %zu\n", plugins.size());
    for (const LoadedPlugin& p : plugins)
        std::printf("  %s (plugin %s %s)\n", p.path.c_str(), p.name.c_str(), p.version.c_str());
}

/// Loads and initialises; `outputDirectory` is where exporters will write ("" for none).
std::unique_ptr<Simulation> loadAndInit(const std::string& scene, const std::string& outputDirectory) {
    Diagnostics notices;
    auto root = loadScene(scene, notices);
    for (const Diagnostic& d : notices.all())
        messages::emit(d);
    auto simulation = std::make_unique<Simulation>(std::move(root));
    simulation->setOutputDirectory(outputDirectory);
    simulation->init();
    return simulation;
}

/// --steps, else the scene's endTime / dt; a run of the default one step says so.
long stepsToRun(const Simulation& sim, std::optional<long> requested) {
    const RunLength length = runLength(sim.root(), requested);
    if (length.source == RunLength::Source::Default)
        messages::emit(
            {Severity::Warning, sim.root().location(), sim.root().path(), defaultRunLengthAdvice(sim.root())});
    return length.steps;
}

} // namespace

namespace {

/// The diagnostics of `e`, one per line, as printed.
std::string formatErrors(const SceneError& e) {
    std::string out;
    for (const Diagnostic& d : e.diagnostics())
        out += (out.empty() ? "" : "\n") + d.format();
    return out;
}

/// Runs the scene with its outputs in `outputFolder` and its frames in
/// `frames.directory`; `sim` is kept for the failure record. Returns the wall time (s).
double simulate(const RunOptions& options, const std::string& outputFolder, const SnapshotOptions& frames,
                std::unique_ptr<Simulation>& sim) {
    const std::vector<Keyframes> plan =
        options.trajectory.empty() ? std::vector<Keyframes>{} : readTrajectoryFile(options.trajectory);
    const auto start = std::chrono::steady_clock::now();
    sim = loadAndInit(options.scene, outputFolder);
    if (!plan.empty())
        replaceHandTrajectories(*sim, options.trajectory, plan);
    const std::unique_ptr<SnapshotRecorder> snapshots = makeRecorder(*sim, frames);
    if (snapshots)
        snapshots->update(); // the initial state, frame 0
    const long steps = stepsToRun(*sim, options.steps);
    Progress progress(steps);
    for (long k = 1; k <= steps; ++k) {
        sim->step();
        if (snapshots)
            snapshots->update();
        progress.update(k, sim->time());
    }
    sim->finish();
    progress.done();
    if (snapshots)
        finishSnapshots(*snapshots, frames, options.snapshots.directory, options.quiet);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    writeFileAtomically((std::filesystem::path(outputFolder) / "summary.json").string(),
                        runSummaryJson(*sim, {options.scene, wall}));
    return wall;
}

/// failed.json: what failed, and where the run was when it did.
nlohmann::ordered_json failureRecord(const RunOptions& options, const std::string& message, const Simulation* sim) {
    nlohmann::ordered_json f;
    f["scene"] = options.scene;
    f["message"] = message;
    f["step"] = sim != nullptr ? sim->statistics().steps : 0;
    f["time"] = sim != nullptr ? sim->time() : 0.0;
    return f;
}

void printStatistics(const Simulation& sim, double wall, const std::string& summaryPath) {
    const RunStatistics& s = sim.statistics();
    std::fprintf(stderr,
                 "%ld steps, t = %g s in %.3g s wall; Newton iterations %ld (at most %d per step); "
                 "energy %.6g J\nwrote %s\n",
                 s.steps, sim.time(), wall, s.newtonIterations, s.maxNewtonIterations, sim.totalEnergy(),
                 summaryPath.c_str());
}

/// The snapshot folder must not be the output folder: each is a transaction with its own manifest.
void checkSeparateFolders(const RunOptions& options) {
    namespace fs = std::filesystem;
    const auto same = [](const std::string& a, const std::string& b) {
        return fs::absolute(a).lexically_normal() / "" == fs::absolute(b).lexically_normal() / "";
    };
    if (!options.snapshots.directory.empty() && same(options.snapshots.directory, options.output))
        throw std::runtime_error("--snapshots must name a folder other than --output (e.g. " +
                                 (fs::path(options.output) / "frames").string() + ")");
}

} // namespace

int run(const RunOptions& options) {
    if (options.quiet)
        messages::setMinimumSeverity(Severity::Warning);
    std::unique_ptr<OutputTransaction> outputs, frames;
    std::unique_ptr<Simulation> sim;
    std::string message;
    try {
        // The folders are checked first: no simulation time is spent on a run that cannot be saved.
        checkSnapshotOptions(options.snapshots);
        checkSeparateFolders(options);
        outputs = std::make_unique<OutputTransaction>(options.output);
        SnapshotOptions staged = options.snapshots;
        if (!staged.directory.empty()) {
            frames = std::make_unique<OutputTransaction>(staged.directory);
            staged.directory = frames->staging().string();
        }
        const double wall = simulate(options, outputs->staging().string(), staged, sim);
        if (frames)
            frames->checkCommit(); // both can be saved, before either is
        outputs->checkCommit();
        if (frames)
            frames->commit();
        outputs->commit();
        if (!options.quiet)
            printStatistics(*sim, wall, (std::filesystem::path(options.output) / "summary.json").string());
        return 0;
    } catch (const SceneError& e) {
        message = formatErrors(e);
        std::fprintf(stderr, "%s\n", message.c_str());
    } catch (const std::exception& e) {
        message = e.what();
        std::fprintf(stderr, "flexgraph: error: %s\n", e.what());
    }
    // The previous run's outputs stay; this run's partial outputs go to failed-run/.
    const nlohmann::ordered_json failure = failureRecord(options, message, sim.get());
    for (OutputTransaction* t : {frames.get(), outputs.get()})
        if (t != nullptr)
            t->fail(failure);
    return 1;
}

int check(const std::string& scene, bool quiet) {
    if (quiet)
        messages::setMinimumSeverity(Severity::Warning);
    try {
        std::unique_ptr<Simulation> sim = loadAndInit(scene, "");
        int dofs = 0;
        for (const auto& s : sim->compiled().systems)
            dofs += s->dofCount();
        const RunLength length = runLength(sim->root(), std::nullopt); // an endTime that is no whole number of steps
        std::string lengthNote;
        if (length.source == RunLength::Source::EndTime)
            lengthNote =
                ", runs to endTime in " + std::to_string(length.steps) + (length.steps == 1 ? " step" : " steps");
        std::printf("%s: OK: %zu mechanical system(s), %d DOFs%s\n", scene.c_str(), sim->compiled().systems.size(),
                    dofs, lengthNote.c_str());
        printNativeLibraries();
        return 0;
    } catch (const SceneError& e) {
        printErrors(e);
        std::fprintf(stderr, "%s: %zu error(s)\n", scene.c_str(), e.diagnostics().size());
    } catch (const std::exception& e) {
        std::fprintf(stderr, "flexgraph: error: %s\n", e.what());
    }
    return 1;
}

} // namespace flexgraph::cli
