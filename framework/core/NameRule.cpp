#include "framework/core/NameRule.h"

#include <cstdint>

#include "framework/core/Text.h"

namespace flexgraph {

namespace {

/// The length of the UTF-8 sequence starting at s[i], or 0 when it is invalid
/// (bad lead byte, truncated, overlong, a surrogate or above U+10FFFF).
std::size_t utf8SequenceLength(std::string_view s, std::size_t i) {
    const auto byte = [&](std::size_t k) {
        return static_cast<unsigned char>(s[k]);
    };
    const unsigned char lead = byte(i);
    if (lead < 0x80)
        return 1;
    std::size_t length = 0;
    std::uint32_t code = 0;
    if (lead >= 0xC2 && lead <= 0xDF) {
        length = 2;
        code = lead & 0x1Fu;
    } else if (lead >= 0xE0 && lead <= 0xEF) {
        length = 3;
        code = lead & 0x0Fu;
    } else if (lead >= 0xF0 && lead <= 0xF4) {
        length = 4;
        code = lead & 0x07u;
    } else {
        return 0; // a continuation byte, an overlong 2-byte lead (C0, C1) or F5-FF
    }
    if (i + length > s.size())
        return 0;
    for (std::size_t k = 1; k < length; ++k) {
        if ((byte(i + k) & 0xC0u) != 0x80u)
            return 0;
        code = (code << 6) | (byte(i + k) & 0x3Fu);
    }
    const std::uint32_t smallest[] = {0, 0, 0x80, 0x800, 0x10000};
    if (code < smallest[length] || code > 0x10FFFF || (code >= 0xD800 && code <= 0xDFFF))
        return 0;
    return length;
}

std::string hexByte(unsigned char c) {
    const char* digits = "0123456789ABCDEF";
    return std::string("0x") + digits[c >> 4] + digits[c & 0xF];
}

} // namespace

std::optional<std::size_t> firstInvalidUtf8(std::string_view s) {
    for (std::size_t i = 0; i < s.size();) {
        const std::size_t length = utf8SequenceLength(s, i);
        if (length == 0)
            return i;
        i += length;
    }
    return std::nullopt;
}

std::string printableName(std::string_view name) {
    std::string out;
    std::size_t i = 0;
    while (i < name.size() && out.size() < text::maxEchoedLength) {
        const std::size_t length = utf8SequenceLength(name, i);
        const auto c = static_cast<unsigned char>(name[i]);
        if (length == 0 || c < 0x20 || c == 0x7F) {
            out += "\\x" + hexByte(c).substr(2);
            ++i;
        } else {
            out.append(name.substr(i, length));
            i += length;
        }
    }
    if (i < name.size())
        out += "...(" + std::to_string(name.size()) + " bytes)";
    return out;
}

std::optional<std::string> nameProblem(std::string_view name) {
    if (const auto bad = firstInvalidUtf8(name))
        return "is not valid UTF-8 (byte " + hexByte(static_cast<unsigned char>(name[*bad])) + " at offset " +
               std::to_string(*bad) + ")";
    if (name.size() > maxNameBytes)
        return "is " + std::to_string(name.size()) + " bytes long; names are at most " + std::to_string(maxNameBytes) +
               " bytes";
    for (const char c : name)
        if (static_cast<unsigned char>(c) < 0x20 || c == 0x7F)
            return "holds the control character " + hexByte(static_cast<unsigned char>(c));
    if (name.find('/') != std::string_view::npos)
        return "holds a '/' (names are path segments: '/' separates them)";
    if (name.find("..") != std::string_view::npos)
        return "holds \"..\" (it would read as the parent in a path)";
    return std::nullopt;
}

} // namespace flexgraph
