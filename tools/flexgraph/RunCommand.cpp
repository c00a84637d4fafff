#include <chrono>
#include <cstdio>
#include <filesystem>
#include <unistd.h>

#include "components/trajectory/TrajectoryFile.h"
#include "framework/core/Messages.h"
#include "framework/io/AtomicFile.h"
#include "framework/io/RunSummary.h"
#include "framework/io/SceneLoader.h"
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

int run(const RunOptions& options) {
    if (options.quiet)
        messages::setMinimumSeverity(Severity::Warning);
    try {
        // The output folder is checked first: no simulation time is spent on a run that cannot be saved.
        ensureWritableDirectory(options.output);
        checkSnapshotOptions(options.snapshots);
        const std::string summaryPath = (std::filesystem::path(options.output) / "summary.json").string();
        std::filesystem::remove(summaryPath); // a failed run must not leave an old summary behind

        const std::vector<Keyframes> plan =
            options.trajectory.empty() ? std::vector<Keyframes>{} : readTrajectoryFile(options.trajectory);

        const auto start = std::chrono::steady_clock::now();
        std::unique_ptr<Simulation> sim = loadAndInit(options.scene, options.output);
        if (!plan.empty())
            replaceHandTrajectories(*sim, options.trajectory, plan);
        const std::unique_ptr<SnapshotRecorder> snapshots = makeRecorder(*sim, options.snapshots);
        if (snapshots)
            snapshots->update(); // the initial state, frame 0
        const long steps = stepsToRun(*sim, options.steps);
        Progress progress(steps);
        for (long k = 1; k <= steps; ++k) {
            sim->step();
            if (snapshots)
                snapshots->update(); // each frame is written at once: a later failure keeps it
            progress.update(k, sim->time());
        }
        sim->finish();
        progress.done();
        if (snapshots)
            finishSnapshots(*snapshots, options.snapshots, options.quiet);
        const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        writeFileAtomically(summaryPath, runSummaryJson(*sim, {options.scene, wall}));
        if (!options.quiet) {
            const RunStatistics& s = sim->statistics();
            std::fprintf(stderr,
                         "%ld steps, t = %g s in %.3g s wall; Newton iterations %ld (at most %d per step); "
                         "energy %.6g J\nwrote %s\n",
                         s.steps, sim->time(), wall, s.newtonIterations, s.maxNewtonIterations, sim->totalEnergy(),
                         summaryPath.c_str());
        }
        return 0;
    } catch (const SceneError& e) {
        printErrors(e);
    } catch (const std::exception& e) {
        std::fprintf(stderr, "flexgraph: error: %s\n", e.what());
    }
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
