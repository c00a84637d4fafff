#include "Snapshots.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <stdexcept>

#include "framework/io/AtomicFile.h"
#include "framework/render/SnapshotRecorder.h"
#include "framework/simulation/Simulation.h"

namespace flexgraph::cli {

namespace {

namespace fs = std::filesystem;

/// The ffmpeg program on PATH, or "".
std::string findFfmpeg() {
    const char* path = std::getenv("PATH");
    std::string dirs = path != nullptr ? path : "";
    for (std::size_t start = 0; start <= dirs.size();) {
        const std::size_t end = std::min(dirs.find(':', start), dirs.size());
        const fs::path candidate = fs::path(dirs.substr(start, end - start)) / "ffmpeg";
        std::error_code ec;
        if (end > start && fs::is_regular_file(candidate, ec))
            return candidate.string();
        start = end + 1;
    }
    return {};
}

std::string quoted(const std::string& s) {
    std::string out = "'";
    for (char c : s)
        out += c == '\'' ? std::string("'\\''") : std::string(1, c);
    return out + "'";
}

/// Every camera folder's frames become one video; several cameras: one video each, named after the camera.
void writeVideo(const SnapshotRecorder& recorder, const SnapshotOptions& options, double fps) {
    const std::string ffmpeg = findFfmpeg();
    std::vector<std::string> folders;
    for (const std::string& f : recorder.written())
        if (const std::string d = fs::path(f).parent_path().string();
            std::find(folders.begin(), folders.end(), d) == folders.end())
            folders.push_back(d);
    for (const std::string& folder : folders) {
        fs::path video = options.video;
        if (folders.size() > 1)
            video.replace_filename(video.stem().string() + "_" + fs::path(folder).filename().string() +
                                   video.extension().string());
        const fs::path temporary = video.parent_path() / ("." + video.filename().string() + ".partial.mp4");
        const std::string command = quoted(ffmpeg) + " -loglevel error -y -framerate " + std::to_string(fps) +
                                    " -pattern_type glob -i " + quoted(folder + "/frame_*.png") +
                                    " -c:v libx264 -pix_fmt yuv420p -vf 'pad=ceil(iw/2)*2:ceil(ih/2)*2' " +
                                    quoted(temporary.string());
        if (std::system(command.c_str()) != 0)
            throw std::runtime_error("ffmpeg failed to write " + video.string() + " (command: " + command + ")");
        fs::rename(temporary, video); // atomic, as every other output
    }
}

} // namespace

void checkSnapshotOptions(const SnapshotOptions& options) {
    if (options.directory.empty()) {
        if (!options.video.empty() || options.every != 0 || !options.times.empty())
            throw std::runtime_error("--every, --at-times and --video need --snapshots DIR");
        return;
    }
    if (options.every != 0 && !options.times.empty())
        throw std::runtime_error("give either --every or --at-times, not both");
    ensureWritableDirectory(options.directory);
    if (!options.video.empty()) {
        if (findFfmpeg().empty())
            throw std::runtime_error("--video needs ffmpeg, which is not on PATH (Debian: apt-get install ffmpeg)");
        ensureWritableDirectory(fs::absolute(options.video).parent_path().string());
    }
}

std::unique_ptr<SnapshotRecorder> makeRecorder(const Simulation& sim, const SnapshotOptions& options) {
    if (options.directory.empty())
        return nullptr;
    SnapshotSchedule schedule{options.every, options.times};
    if (schedule.every == 0 && schedule.times.empty())
        schedule.every = 10;
    return std::make_unique<SnapshotRecorder>(sim, options.directory, schedule, options.supersample);
}

void finishSnapshots(const SnapshotRecorder& recorder, const SnapshotOptions& options, const std::string& shownFolder,
                     bool quiet) {
    for (double t : recorder.missedTimes())
        std::fprintf(stderr, "flexgraph: warning: no snapshot at t = %g s: the run ended before it\n", t);
    if (!options.video.empty() && !recorder.written().empty())
        writeVideo(recorder, options, 25.0);
    if (!quiet)
        std::fprintf(stderr, "wrote %zu snapshot frame(s) to %s (%.2f s rendering)\n", recorder.written().size(),
                     shownFolder.c_str(), recorder.renderSeconds());
}

} // namespace flexgraph::cli
