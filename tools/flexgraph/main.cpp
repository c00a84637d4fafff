/// flexgraph: run, check and document scenes.
///
///   flexgraph run SCENE [--steps N] [--output DIR] [--trajectory plan.json] [--snapshots DIR [--every N | --at-times
///   T,...] [--video F]] flexgraph render SCENE [--state summary.json] [--output DIR] flexgraph plan SCENE [--output
///   plan.json] [--report FILE] flexgraph check SCENE flexgraph doc [TAG] run, check and doc take --plugin PATH
///   (repeatable) to load plugins first flexgraph --version

#include <algorithm>
#include <cstdio>
#include <string>
#include <thread>
#include <vector>

#include <CLI/CLI.hpp>

#include "components/BuiltinComponents.h"
#include "framework/core/ObjectFactory.h"
#include "framework/core/WorkerPool.h"
#include "framework/plugin/PluginLoader.h"

#include "Commands.h"

namespace {

/// Loads the --plugin libraries (paths relative to the working folder); false after printing the error.
bool loadPlugins(const std::vector<std::string>& plugins) {
    try {
        for (const std::string& p : plugins)
            flexgraph::loadPlugin(p, ".");
        return true;
    } catch (const flexgraph::PluginError& e) {
        std::fprintf(stderr, "flexgraph: error: %s\n", e.what());
        return false;
    }
}

/// Sizes the element-evaluation pool (WorkerPool.h); false after printing the error.
bool startWorkerThreads(unsigned threads) {
    try {
        flexgraph::WorkerPool::shared().setThreadCount(threads);
        return true;
    } catch (const flexgraph::ComponentError& e) {
        std::fprintf(stderr, "flexgraph: error: %s\n", e.what());
        return false;
    }
}

} // namespace

int main(int argc, char** argv) {
    using namespace flexgraph;
    if (builtinComponentCount() == 0 || !ObjectFactory::instance().registrationErrors().empty()) {
        for (const std::string& e : ObjectFactory::instance().registrationErrors())
            std::fprintf(stderr, "flexgraph: %s\n", e.c_str());
        return 1;
    }

    CLI::App app{"flexgraph: scene-graph simulation of deformable objects"};
    app.set_version_flag("--version", std::string("flexgraph ") + FLEXGRAPH_VERSION);
    app.require_subcommand(1);

    cli::RunOptions runOptions;
    CLI::App* runCommand = app.add_subcommand("run", "run a scene headless and write DIR/summary.json");
    runCommand->add_option("scene", runOptions.scene, "scene file (.xml or .scn)")->required();
    runCommand
        ->add_option("--steps", runOptions.steps,
                     "number of animation steps (default: the root node's endTime / dt, else 1)")
        ->check(CLI::PositiveNumber);
    runCommand->add_option("--output", runOptions.output, "output folder (default ./output)");
    runCommand->add_flag("--quiet", runOptions.quiet, "print errors only");
    runCommand->add_option("--trajectory", runOptions.trajectory,
                           "the hands follow this planned trajectory file (flexgraph plan's output) instead of "
                           "the scene's keyframes");
    runCommand->add_option("--snapshots", runOptions.snapshots.directory,
                           "write snapshot frames DIR/frame_NNNNNN.png (N: the step; one folder per camera)");
    runCommand->add_option("--every", runOptions.snapshots.every, "a snapshot every N steps (default 10)")
        ->check(CLI::PositiveNumber);
    runCommand->add_option("--at-times", runOptions.snapshots.times, "snapshots at these times (s), e.g. 0,1,2.5")
        ->delimiter(',');
    runCommand->add_option("--video", runOptions.snapshots.video, "also write the frames as a video (needs ffmpeg)");
    runCommand
        ->add_option("--supersample", runOptions.snapshots.supersample,
                     "supersampling factor on top of 4x MSAA (default 1)")
        ->check(CLI::Range(1, 4));

    cli::RenderOptions renderOptions;
    CLI::App* renderCommand = app.add_subcommand("render", "render one snapshot frame per camera of a scene");
    renderCommand->add_option("scene", renderOptions.scene, "scene file")->required();
    renderCommand->add_option("--state", renderOptions.state, "a run's summary.json: draw its final states");
    renderCommand->add_option("--output", renderOptions.output, "folder of the frames (default ./frames)");
    renderCommand
        ->add_option("--supersample", renderOptions.supersample, "supersampling factor on top of 4x MSAA (default 1)")
        ->check(CLI::Range(1, 4));
    renderCommand->add_flag("--quiet", renderOptions.quiet, "print errors only");

    cli::PlanOptions planOptions;
    CLI::App* planCommand =
        app.add_subcommand("plan", "run the planner in the scene's root node; write the trajectory and a report");
    planCommand->add_option("scene", planOptions.scene, "scene file")->required();
    planCommand->add_option("--output", planOptions.output, "trajectory file, .json or .csv (default plan.json)");
    planCommand->add_option("--report", planOptions.report, "JSON report (default: OUTPUT's name + .report.json)");
    planCommand->add_flag("--quiet", planOptions.quiet, "print errors only");

    std::string checkScene;
    bool checkQuiet = false;
    CLI::App* checkCommand = app.add_subcommand("check", "load and initialise a scene, report every problem");
    checkCommand->add_option("scene", checkScene, "scene file")->required();
    checkCommand->add_flag("--quiet", checkQuiet, "print errors only");

    std::string docTag;
    CLI::App* docCommand = app.add_subcommand("doc", "list the components, or one component's fields");
    docCommand->add_option("tag", docTag, "component tag");

    std::vector<std::string> plugins;
    bool allowScenePlugins = false;
    for (CLI::App* command : {runCommand, checkCommand, docCommand, renderCommand, planCommand}) {
        command->add_option("--plugin", plugins, "plugin library to load first (repeatable)")->allow_extra_args(false);
        command->add_flag("--allow-scene-plugins", allowScenePlugins,
                          "trust the scene: its RequiredPlugin may load native libraries from the scene's folder "
                          "or by path (docs/plugins.md, trust model)");
    }

    unsigned threads = std::max(1u, std::thread::hardware_concurrency());
    for (CLI::App* command : {runCommand, planCommand})
        command
            ->add_option("--threads", threads,
                         "threads that evaluate elements within a step (default: the machine's cores); the results "
                         "are the same, bit for bit, for any number")
            ->check(CLI::Range(1u, 256u));

    CLI11_PARSE(app, argc, argv);
    if (!startWorkerThreads(threads))
        return 1;
    setScenePluginsAllowed(allowScenePlugins);
    if (!loadPlugins(plugins))
        return 1;
    if (runCommand->parsed())
        return cli::run(runOptions);
    if (renderCommand->parsed())
        return cli::render(renderOptions);
    if (planCommand->parsed())
        return cli::plan(planOptions);
    if (checkCommand->parsed())
        return cli::check(checkScene, checkQuiet);
    if (docCommand->parsed())
        return cli::doc(docTag);
    return 2;
}
