#include "components/loader/Base64.h"

#include <array>

namespace flexgraph {

namespace {

constexpr std::array<signed char, 256> alphabet() {
    std::array<signed char, 256> value{};
    value.fill(-1);
    const char* chars = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
    for (int i = 0; i < 64; ++i)
        value[static_cast<unsigned char>(chars[i])] = static_cast<signed char>(i);
    return value;
}

constexpr std::array<signed char, 256> valueOf = alphabet();

bool isSpace(char c) {
    return c == ' ' || c == '\n' || c == '\r' || c == '\t';
}

} // namespace

std::optional<std::size_t> decodeBase64(std::string_view text, std::size_t& position, std::size_t bytes,
                                        std::string& out) {
    while (out.size() < bytes) {
        int group[4];
        std::size_t at[4];
        int count = 0, padding = 0;
        while (count < 4 && position < text.size()) {
            const char c = text[position];
            if (isSpace(c)) {
                ++position;
                continue;
            }
            at[count] = position++;
            if (c == '=') {
                if (count < 2)
                    return at[count]; // "=" can only end a group of 2 or 3 characters
                ++padding;
                group[count++] = 0;
                continue;
            }
            if (padding > 0 || valueOf[static_cast<unsigned char>(c)] < 0)
                return at[count];
            group[count++] = valueOf[static_cast<unsigned char>(c)];
        }
        if (count == 0)
            return std::nullopt; // the end of the text
        if (count < 4)
            return at[count - 1]; // a group cut short
        const unsigned triple =
            unsigned(group[0]) << 18 | unsigned(group[1]) << 12 | unsigned(group[2]) << 6 | unsigned(group[3]);
        out += static_cast<char>(triple >> 16);
        if (padding < 2)
            out += static_cast<char>(triple >> 8 & 0xff);
        if (padding < 1)
            out += static_cast<char>(triple & 0xff);
    }
    return std::nullopt;
}

} // namespace flexgraph
