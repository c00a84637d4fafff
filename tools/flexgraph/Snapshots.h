#pragma once
/// The snapshot side of `flexgraph run` (--snapshots, --every, --at-times,
/// --video), kept out of RunCommand.cpp.

#include <memory>

#include "Commands.h"

namespace flexgraph {
class Simulation;
class SnapshotRecorder;
} // namespace flexgraph

namespace flexgraph::cli {

/// Checks what can be checked before the scene is loaded: the folder is
/// writable, --every and --at-times are consistent, ffmpeg exists for --video.
/// Throws std::runtime_error.
void checkSnapshotOptions(const SnapshotOptions& options);

/// The recorder for an initialised simulation (nullptr without --snapshots);
/// throws SceneError or std::runtime_error before any step is run.
std::unique_ptr<SnapshotRecorder> makeRecorder(const Simulation& sim, const SnapshotOptions& options);

/// After the run: warns about times never reached, makes the video, prints a line.
/// `shownFolder` is the folder named in the message: the frames' final place,
/// while `options.directory` is where they are staged.
void finishSnapshots(const SnapshotRecorder& recorder, const SnapshotOptions& options, const std::string& shownFolder,
                     bool quiet);

} // namespace flexgraph::cli
