#pragma once
/// The rule every node and component name follows. Names become parts of
/// link paths ("@../ring/state"), of summary.json keys and, for cameras,
/// exporters and loggers, of file and folder names; SOFA's names are
/// identifiers in practice. So a name is valid UTF-8, holds no '/', no "..",
/// no control character, and is at most maxNameBytes long.

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace flexgraph {

/// Longest name in bytes: the longest file name most file systems allow.
inline constexpr std::size_t maxNameBytes = 255;

/// What is wrong with `name` ("holds a '/'", ...), or nothing when it is valid.
/// The empty name is valid here (an unnamed component is named after its tag).
std::optional<std::string> nameProblem(std::string_view name);

/// `name` fit for a message: control characters and invalid UTF-8 bytes as
/// \xNN, cut after 64 bytes (text::abbreviated).
std::string printableName(std::string_view name);

/// The byte offset of the first invalid UTF-8 sequence in `s`, or nothing.
std::optional<std::size_t> firstInvalidUtf8(std::string_view s);

} // namespace flexgraph
