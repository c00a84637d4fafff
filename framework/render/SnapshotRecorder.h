#pragma once
/// Snapshot frames of a running simulation: renders every camera of the
/// compiled scene (or, when it has none, one framing view of 1280 x 720 px)
/// at chosen steps, and writes `DIR/frame_NNNNNN.png` (N = the step count),
/// or `DIR/<camera name>/frame_NNNNNN.png` with several cameras. Each frame
/// is written atomically, so a run that fails later keeps every finished
/// frame intact. The scene's up direction (for the ground) is -gravity
/// (without gravity: the first camera's up, else +y).
///
/// Everything that can be wrong (no visual model, a camera's view, the
/// folder, the times) is checked in the constructor, before any step.

#include <memory>
#include <string>
#include <vector>

#include "framework/render/Camera.h"
#include "framework/render/RenderScene.h"

namespace flexgraph {

class Simulation;
class Renderer;
class RenderCamera;

/// The geometry of the simulation's visual models at its current state, as
/// a snapshot draws it (up = -gravity; without gravity the first camera's
/// up, else +y). Throws SceneError naming a model that cannot draw.
RenderScene gatherRenderScene(const Simulation& simulation);
/// The view of a snapshot by `camera`, or (nullptr) the framing view of
/// 1280 x 720 px that frames the whole scene.
CameraView snapshotView(const RenderScene& scene, const RenderCamera* camera);

struct SnapshotSchedule {
    long every = 0;            ///< a frame every N steps, from step 0 (0: see times)
    std::vector<double> times; ///< or a frame at the step nearest to each time (s), increasing
};

class SnapshotRecorder {
public:
    /// Throws SceneError (scene problems) or std::runtime_error (folder, schedule).
    SnapshotRecorder(const Simulation& simulation, std::string directory, SnapshotSchedule schedule,
                     int supersample = 1);
    ~SnapshotRecorder();

    /// Frames due at the simulation's current step (call at the start and after each step).
    void update();
    /// Renders every camera now as frame `number`.
    void record(long number);

    /// The times of the schedule that the run never reached.
    std::vector<double> missedTimes() const;
    const std::vector<std::string>& written() const { return written_; }
    double renderSeconds() const { return renderSeconds_; }
    /// The geometry at the current state, as drawn (for tests).
    RenderScene gatherScene() const { return gatherRenderScene(sim_); }

private:
    struct Target {
        std::string folder;
        std::string cameraPath; ///< "" for the framing view
    };

    const Simulation& sim_;
    SnapshotSchedule schedule_;
    std::size_t nextTime_ = 0;
    long lastRecorded_ = -1;
    std::vector<Target> targets_;
    std::unique_ptr<Renderer> renderer_;
    std::vector<std::string> written_;
    double renderSeconds_ = 0;
};

} // namespace flexgraph
