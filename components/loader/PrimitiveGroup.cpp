#include "components/loader/PrimitiveGroup.h"

#include <limits>

#include "framework/core/Text.h"

namespace flexgraph {

void ValueTraits<std::vector<PrimitiveGroup>>::print(const std::vector<PrimitiveGroup>& groups, std::string& out) {
    for (std::size_t i = 0; i < groups.size(); ++i) {
        const PrimitiveGroup& g = groups[i];
        if (i)
            out += ' ';
        out += g.groupName + ' ' + g.materialName + ' ' + std::to_string(g.materialId) + ' ' + std::to_string(g.first) +
               ' ' + std::to_string(g.count);
    }
}

std::vector<PrimitiveGroup> ValueTraits<std::vector<PrimitiveGroup>>::parse(std::string_view s) {
    const auto words = text::tokens(s);
    if (words.size() % 5 != 0)
        throw ParseError("expected 5 words per group (group material materialId first count), got " +
                         std::to_string(words.size()) + " words");
    std::vector<PrimitiveGroup> groups;
    constexpr std::int64_t most = std::numeric_limits<std::int32_t>::max();
    for (std::size_t k = 0; k < words.size(); k += 5) {
        PrimitiveGroup g{std::string(words[k]), std::string(words[k + 1])};
        g.materialId = static_cast<int>(detail::parseIntegerToken(words[k + 2], -1, most));
        g.first = static_cast<std::size_t>(detail::parseIntegerToken(words[k + 3], 0, most));
        g.count = static_cast<std::size_t>(detail::parseIntegerToken(words[k + 4], 0, most));
        groups.push_back(std::move(g));
    }
    return groups;
}

} // namespace flexgraph
