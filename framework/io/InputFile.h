#pragma once
/// The files a scene names for reading (meshes, trajectories) are regular
/// files, checked before they are opened: a FIFO would block the reader
/// forever and a device such as /dev/zero would feed it without end.

#include <cstdint>
#include <string>
#include <string_view>

namespace flexgraph {

/// The size in bytes of `file`, a regular file (or a link to one). Otherwise
/// throws std::runtime_error "FILE: cannot open the WHAT (REASON)", REASON being
/// "no such file", "a folder" or "not a regular file: a FIFO, socket or device".
std::uintmax_t requireRegularFile(const std::string& file, std::string_view what);

} // namespace flexgraph
