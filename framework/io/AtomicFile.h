#pragma once
/// Writes a whole file or nothing: the content goes to a temporary file in the
/// same folder, which is renamed over the target only once complete. A reader
/// never sees a half-written file, and a failed run leaves no partial output.

#include <string>
#include <string_view>

namespace flexgraph {

/// Throws std::runtime_error naming the file when it cannot be written.
void writeFileAtomically(const std::string& path, std::string_view content);

/// Creates `dir` (and parents) if needed and checks that files can be written
/// there; throws std::runtime_error with the reason otherwise.
void ensureWritableDirectory(const std::string& dir);

} // namespace flexgraph
