#include "components/visual/VisualColor.h"

#include <array>
#include <utility>
#include <vector>

#include "framework/core/Text.h"

namespace flexgraph {

namespace {

constexpr float css211 = 211.0f / 255.0f, css169 = 169.0f / 255.0f;

constexpr std::array<std::pair<const char*, RenderColor>, 18> named = {{
    // SOFA's RGBAColor names, with its values.
    {"white", {1, 1, 1}},
    {"black", {0, 0, 0}},
    {"red", {1, 0, 0}},
    {"green", {0, 1, 0}},
    {"blue", {0, 0, 1}},
    {"cyan", {0, 1, 1}},
    {"magenta", {1, 0, 1}},
    {"yellow", {1, 1, 0}},
    {"gray", {0.5f, 0.5f, 0.5f}},
    // flexgraph's additions.
    {"grey", {0.5f, 0.5f, 0.5f}},
    {"lightgray", {css211, css211, css211}},
    {"lightgrey", {css211, css211, css211}},
    {"darkgray", {css169, css169, css169}},
    {"darkgrey", {css169, css169, css169}},
    {"orange", {0.95f, 0.45f, 0.05f}},
    {"brown", {0.45f, 0.25f, 0.1f}},
    {"steel", {0.55f, 0.58f, 0.62f}},
    {"rubber", {0.08f, 0.08f, 0.09f}},
}};

int hexDigit(char c) {
    if (c >= '0' && c <= '9')
        return c - '0';
    if (c >= 'a' && c <= 'f')
        return c - 'a' + 10;
    if (c >= 'A' && c <= 'F')
        return c - 'A' + 10;
    return -1;
}

/// "#rgb", "#rgba", "#rrggbb" or "#rrggbbaa", as SOFA reads them.
std::optional<ParsedColor> parseHex(std::string_view s) {
    const std::size_t digits = s.size() - 1;
    if (digits != 3 && digits != 4 && digits != 6 && digits != 8)
        return std::nullopt;
    std::vector<float> channels;
    const std::size_t width = digits <= 4 ? 1 : 2;
    for (std::size_t i = 1; i < s.size(); i += width) {
        int value = 0;
        for (std::size_t k = 0; k < width; ++k) {
            const int d = hexDigit(s[i + k]);
            if (d < 0)
                return std::nullopt;
            value = 16 * value + d;
        }
        channels.push_back(width == 1 ? static_cast<float>(17 * value) / 255.0f : static_cast<float>(value) / 255.0f);
    }
    return ParsedColor{{channels[0], channels[1], channels[2]}, channels.size() == 4 ? channels[3] : 1.0f};
}

std::optional<ParsedColor> parseNumbers(std::string_view s) {
    std::vector<float> values;
    for (std::string_view word : text::tokens(s)) {
        const std::optional<double> v = text::parseDouble(word);
        if (!v || !(*v >= 0 && *v <= 1))
            return std::nullopt;
        values.push_back(static_cast<float>(*v));
    }
    if (values.size() != 3 && values.size() != 4)
        return std::nullopt;
    return ParsedColor{{values[0], values[1], values[2]}, values.size() == 4 ? values[3] : 1.0f};
}

} // namespace

std::optional<ParsedColor> parseColorWithAlpha(const std::string& textIn) {
    const std::string_view s = text::trim(textIn);
    for (const auto& [name, color] : named)
        if (s == name)
            return ParsedColor{color, 1.0f};
    if (!s.empty() && s.front() == '#')
        return parseHex(s);
    return parseNumbers(s);
}

std::optional<RenderColor> parseColor(const std::string& text) {
    if (const std::optional<ParsedColor> c = parseColorWithAlpha(text))
        return c->rgb;
    return std::nullopt;
}

Rule<std::string> colorRule() {
    return {"a colour", [](const std::string& s) {
                if (parseColor(s))
                    return std::string();
                std::vector<std::string> names;
                for (const auto& entry : named)
                    names.emplace_back(entry.first);
                return "must be a colour name (white, gray, lightgray, red, ...), 'r g b [a]' with components in "
                       "[0, 1], or '#rrggbb', not " +
                       text::quoted(s) + text::suggestion(s, names);
            }};
}

RenderColor colorOf(const Data<std::string>& field) {
    return parseColor(field.value()).value_or(RenderColor{});
}

} // namespace flexgraph
