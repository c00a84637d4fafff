#include "framework/render/SnapshotRecorder.h"

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <set>
#include <stdexcept>

#include "framework/core/Error.h"
#include "framework/io/AtomicFile.h"
#include "framework/io/OutputPath.h"
#include "framework/render/Renderer.h"
#include "framework/render/VisualModel.h"
#include "framework/simulation/Simulation.h"

namespace flexgraph {

namespace {

namespace fs = std::filesystem;

constexpr int defaultWidth = 1280, defaultHeight = 720;

std::string frameName(long number) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%06ld.png", number);
    return name;
}

} // namespace

SnapshotRecorder::SnapshotRecorder(const Simulation& simulation, std::string directory, SnapshotSchedule schedule,
                                   int supersample)
    : sim_(simulation)
    , schedule_(std::move(schedule)) {
    const CompiledScene& scene = sim_.compiled();
    if (scene.visualModels.empty())
        throw std::runtime_error("snapshots: the scene has no visual model to draw (OglModel, BeamTubeModel, "
                                 "ObstacleModel, HandModel, ...)");
    if (schedule_.every < 0)
        throw std::runtime_error("snapshots: --every must be >= 0");
    for (std::size_t i = 0; i < schedule_.times.size(); ++i)
        if (!(schedule_.times[i] >= 0) || (i > 0 && !(schedule_.times[i] > schedule_.times[i - 1])))
            throw std::runtime_error("snapshots: the times must be >= 0 and increasing (time " + std::to_string(i + 1) +
                                     " is not)");
    std::set<std::string> names;
    for (const RenderCamera* camera : scene.cameras) {
        if (const std::string why = viewProblem(camera->view()); !why.empty())
            throw SceneError(camera->location(), camera->path(), why);
        if (!names.insert(camera->name()).second)
            throw SceneError(camera->location(), camera->path(),
                             "another camera is named '" + camera->name() + "': frames go to a folder per camera name");
        std::string folder = directory;
        if (scene.cameras.size() > 1) {
            try {
                folder = insideOutputFolder(directory, camera->name()).string();
            } catch (const ComponentError& e) {
                throw SceneError(camera->location(), camera->path(),
                                 std::string("its name is the folder of its frames: ") + e.what());
            }
        }
        targets_.push_back({folder, camera->path()});
    }
    if (targets_.empty())
        targets_.push_back({directory, ""});
    for (const Target& t : targets_)
        ensureWritableDirectory(t.folder);
    renderer_ = std::make_unique<Renderer>(supersample);
}

SnapshotRecorder::~SnapshotRecorder() = default;

RenderScene gatherRenderScene(const Simulation& sim) {
    RenderScene scene;
    const Vec3 g = sim.root().gravity();
    if (g.norm() > 0)
        scene.up = -g.normalized();
    else if (!sim.compiled().cameras.empty()) // no gravity: the first camera's up
        scene.up = sim.compiled().cameras.front()->view().up.normalized();
    for (const VisualModel* model : sim.compiled().visualModels) {
        try {
            model->draw(scene);
        } catch (const ComponentError& e) {
            throw SceneError(model->location(), model->path(), e.what());
        }
    }
    return scene;
}

CameraView snapshotView(const RenderScene& scene, const RenderCamera* camera) {
    return camera == nullptr ? framingView(scene.bounds(), scene.up, defaultWidth, defaultHeight) : camera->view();
}

void SnapshotRecorder::record(long number) {
    const auto start = std::chrono::steady_clock::now();
    const RenderScene scene = gatherScene();
    const CompiledScene& compiled = sim_.compiled();
    for (std::size_t k = 0; k < targets_.size(); ++k) {
        const CameraView view = snapshotView(scene, compiled.cameras.empty() ? nullptr : compiled.cameras[k]);
        const std::string file = (fs::path(targets_[k].folder) / frameName(number)).string();
        writePng(file, renderer_->render(scene, view), Durability::AtCommit); // synced at the run's commit
        written_.push_back(file);
    }
    lastRecorded_ = number;
    renderSeconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void SnapshotRecorder::update() {
    const long step = sim_.statistics().steps;
    if (step == lastRecorded_)
        return;
    bool due = schedule_.every > 0 && step % schedule_.every == 0;
    // A time is due at the first step within half a step of it (the nearest step).
    const double halfStep = 0.5 * sim_.dt();
    while (nextTime_ < schedule_.times.size() && sim_.time() + halfStep > schedule_.times[nextTime_]) {
        due = true;
        ++nextTime_;
    }
    if (due)
        record(step);
}

std::vector<double> SnapshotRecorder::missedTimes() const {
    return {schedule_.times.begin() + static_cast<std::ptrdiff_t>(nextTime_), schedule_.times.end()};
}

} // namespace flexgraph
