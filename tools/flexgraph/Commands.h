#pragma once
/// The subcommands of the flexgraph program. Each returns the exit code:
/// 0 on success, 1 when the scene or the run failed (the reason is printed).

#include <optional>
#include <string>
#include <vector>

namespace flexgraph::cli {

/// Snapshot frames of a run (flexgraph run --snapshots DIR ...; Snapshots.cpp).
struct SnapshotOptions {
    std::string directory;     ///< "" for none
    long every = 0;            ///< a frame every N steps (default 10 when no times are given)
    std::vector<double> times; ///< or at these times (s)
    std::string video;         ///< an .mp4 made from the frames by ffmpeg ("" for none)
    int supersample = 1;
};

struct RunOptions {
    std::string scene;
    std::string trajectory; ///< a planned trajectory file the hands follow instead of the scene's keyframes
    SnapshotOptions snapshots;
    std::optional<long> steps; ///< --steps; else the scene's endTime (framework/simulation/RunLength.h)
    std::string output = "output";
    bool quiet = false;
};

struct PlanOptions {
    std::string scene;
    std::string output = "plan.json";
    std::string report; ///< default: the output's name with .report.json
    bool quiet = false;
};

struct RenderOptions {
    std::string scene;
    std::string state;             ///< a summary.json whose "states" replace the initial ones ("" for none)
    std::string output = "frames"; ///< folder of the frames
    int supersample = 1;
    bool quiet = false;
};

int run(const RunOptions& options);
int render(const RenderOptions& options);
int plan(const PlanOptions& options);
int check(const std::string& scene, bool quiet);
int doc(const std::string& tag);

} // namespace flexgraph::cli
