#include <cstdio>
#include <filesystem>

#include "components/planner/Planner.h"
#include "components/trajectory/TrajectoryFile.h"
#include "framework/core/Messages.h"
#include "framework/io/AtomicFile.h"
#include "framework/io/OutputTransaction.h"
#include "framework/io/SceneLoader.h"
#include "framework/simulation/Simulation.h"

#include "Commands.h"

namespace flexgraph::cli {

namespace {

/// The planner in the scene's root node: one place to look, stated in the help.
Planner& rootPlanner(Simulation& sim, const std::string& scene) {
    Planner* found = nullptr;
    for (const auto& c : sim.root().components())
        if (auto* p = dynamic_cast<Planner*>(c.get())) {
            if (found != nullptr)
                throw std::runtime_error(scene + ": the root node has two planners, " + found->path() + " and " +
                                         p->path() + "; keep one");
            found = p;
        }
    if (found == nullptr)
        throw std::runtime_error(scene + ": no planner in the root node (e.g. <ChompPlanner hands=\"...\"/>)");
    return *found;
}

namespace fs = std::filesystem;

std::string defaultReportPath(const std::string& output) {
    fs::path p(output);
    return (p.parent_path() / (p.stem().string() + ".report.json")).string();
}

/// Where the report of a plan that did not converge goes: beside the report,
/// so that a previous good plan and its report stay together.
std::string failedReportPath(const std::string& report) {
    fs::path p(report);
    return (p.parent_path() / (p.stem().string() + ".failed" + p.extension().string())).string();
}

/// Everything about the files, before any planning time is spent: the
/// trajectory's type, writable folders, and no output that is the scene or
/// the other output. Nothing is removed.
void checkPlanFiles(const PlanOptions& options, const std::string& report) {
    const std::string failed = failedReportPath(report);
    const auto key = [](const std::string& f) {
        return fs::weakly_canonical(fs::absolute(f));
    };
    if (key(options.output) == key(options.scene) || key(report) == key(options.scene) ||
        key(failed) == key(options.scene))
        throw std::runtime_error("the plan's outputs (" + options.output + ", " + report +
                                 ") must not be the scene file " + options.scene);
    if (key(options.output) == key(report))
        throw std::runtime_error("--output and --report name the same file, " + report);
    checkTrajectoryFileName(options.output);
    for (const std::string& file : {options.output, report, failed}) {
        const fs::path parent = fs::path(file).parent_path();
        ensureWritableDirectory(parent.empty() ? "." : parent.string());
        std::error_code ec;
        if (fs::is_directory(file, ec))
            throw std::runtime_error("'" + file + "' is a folder; the plan writes a file there");
        removeStaleTemporaries(parent, {fs::path(file).filename().string()});
    }
}

/// Writes the results: a converged plan's trajectory and report (and removes
/// an earlier failure's report); or only the failure's report.
void writePlan(const PlanOptions& options, const std::string& report, const PlanResult& result) {
    const std::string failed = failedReportPath(report);
    if (!result.converged) {
        writeFileAtomically(failed, result.report.dump(2) + "\n");
        return;
    }
    writeTrajectoryFile(options.output, result.trajectory);
    writeFileAtomically(report, result.report.dump(2) + "\n");
    std::error_code ec;
    if (fs::is_regular_file(fs::symlink_status(failed, ec)))
        fs::remove(failed, ec);
}

} // namespace

int plan(const PlanOptions& options) {
    if (options.quiet)
        messages::setMinimumSeverity(Severity::Warning);
    try {
        const std::string report = options.report.empty() ? defaultReportPath(options.output) : options.report;
        checkPlanFiles(options, report);
        Diagnostics notices;
        auto root = loadScene(options.scene, notices);
        for (const Diagnostic& d : notices.all())
            messages::emit(d);
        Simulation sim(std::move(root));
        sim.init();
        Planner& planner = rootPlanner(sim, options.scene);
        PlanResult result = planner.plan(const_cast<CompiledScene&>(sim.compiled()));
        result.report["scene"] = options.scene;
        result.report["converged"] = result.converged;
        if (!result.converged)
            result.report["failure"] = result.failure;
        writePlan(options, report, result);
        if (!result.converged) {
            std::fprintf(stderr,
                         "%s: the plan did not converge: %s\nwrote %s (no trajectory written; %s and %s, if "
                         "any, are from an earlier plan)\n",
                         planner.path().c_str(), result.failure.c_str(), failedReportPath(report).c_str(),
                         options.output.c_str(), report.c_str());
            return 1;
        }
        if (!options.quiet)
            std::fprintf(stderr, "%s: converged in %d iterations, %.3g s; cost %.6g -> %.6g\nwrote %s and %s\n",
                         planner.path().c_str(), result.report["iterations"].get<int>(),
                         result.report["seconds"].get<double>(), result.report["initial"]["cost"].get<double>(),
                         result.report["final"]["cost"].get<double>(), options.output.c_str(), report.c_str());
        return 0;
    } catch (const SceneError& e) {
        for (const Diagnostic& d : e.diagnostics())
            std::fprintf(stderr, "%s\n", d.format().c_str());
    } catch (const std::exception& e) {
        std::fprintf(stderr, "flexgraph: error: %s\n", e.what());
    }
    return 1;
}

} // namespace flexgraph::cli
