#pragma once
/// Writes a whole file or nothing: the content goes to a temporary file in the
/// same folder, which is renamed over the target only once complete. A reader
/// never sees a half-written file, and a failed run leaves no partial output.

#include <string>
#include <string_view>

namespace flexgraph {

/// When a file's content reaches the disk.
enum class Durability {
    Now,     ///< fsync before the rename: the file survives a crash once the call returns
    AtCommit ///< no fsync: for the many files a run stages (frames), which its
             ///< OutputTransaction makes durable with one syncfs before they are moved in
};

/// Throws std::runtime_error naming the file when it cannot be written.
void writeFileAtomically(const std::string& path, std::string_view content, Durability durability = Durability::Now);

/// Flushes the file system holding `folder` to disk (syncfs); throws std::runtime_error on failure.
void syncFileSystem(const std::string& folder);

/// Creates `dir` (and parents) if needed and checks that files can be written
/// there; throws std::runtime_error with the reason otherwise.
void ensureWritableDirectory(const std::string& dir);

} // namespace flexgraph
