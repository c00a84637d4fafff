#pragma once
/// Reading and writing trajectory files: the keyframes of one or more hands,
/// as JSON (.json) or CSV (.csv). The format is defined in
/// docs/trajectory-format.md; the Trajectory component reads it and the
/// planner writes it. Numbers are written with the shortest text that reads
/// back to the same double, so write-then-read gives the same keyframes bit for bit.

#include <string>
#include <vector>

#include "components/trajectory/Keyframes.h"
#include "framework/core/Error.h"

namespace flexgraph {

/// A problem in a trajectory file. The message names the file and the place:
/// "path.csv:7: ..." (CSV, and JSON syntax errors: "path.json:3:12: ...") or
/// "path.json: /hands/0/times/2: ..." (a JSON pointer).
class TrajectoryFileError : public ComponentError {
public:
    using ComponentError::ComponentError;
};

/// Reads a .json or .csv trajectory file; every hand's keyframes are checked
/// (keyframeProblem) and hand names are unique. Throws TrajectoryFileError.
std::vector<Keyframes> readTrajectoryFile(const std::string& path);

/// Parses file content; `name` is the file name used in messages.
std::vector<Keyframes> parseTrajectoryJson(const std::string& content, const std::string& name);
std::vector<Keyframes> parseTrajectoryCsv(const std::string& content, const std::string& name);

/// The file content for these hands. CSV holds hands of one template only.
/// Throws std::invalid_argument for keyframes that could not be read back
/// (bad keyframes, empty or repeated names, names with ',' or '"', mixed templates in CSV).
std::string formatTrajectoryJson(const std::vector<Keyframes>& hands);
std::string formatTrajectoryCsv(const std::vector<Keyframes>& hands);

/// Throws std::invalid_argument unless `path` ends in .json or .csv.
void checkTrajectoryFileName(const std::string& path);

/// Writes the hands atomically to a .json or .csv file, by extension.
/// Throws std::invalid_argument (bad content) or std::runtime_error (I/O).
void writeTrajectoryFile(const std::string& path, const std::vector<Keyframes>& hands);

} // namespace flexgraph
