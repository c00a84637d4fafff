#pragma once
/// Strict base64 (RFC 4648, standard alphabet) for VTK's binary XML arrays.
/// White space between characters is skipped. '=' padding may close any
/// 4-character group, not only the last one: VTK encodes an array's header
/// and its data separately and writes them one after the other.

#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace flexgraph {

/// Decodes from text[position] until `out` holds at least `bytes` bytes or the text ends. Advances
/// `position` past what it decoded. Returns the offset (in text) of the first bad character, if any.
std::optional<std::size_t> decodeBase64(std::string_view text, std::size_t& position, std::size_t bytes,
                                        std::string& out);

} // namespace flexgraph
