#include "components/visual/ColorList.h"

#include <algorithm>
#include <cmath>

#include "components/visual/VisualColor.h"
#include "framework/core/Text.h"

namespace flexgraph {

std::optional<ColorList> ColorList::parse(const std::string& text, std::string& why) {
    const std::vector<std::string_view> words = text::tokens(text);
    ColorList list;
    if (words.size() == 1) {
        if (auto map = ColorMap::named(words[0])) {
            list.named_ = std::move(map);
            return list;
        }
    }
    for (std::string_view w : words) {
        const std::optional<RenderColor> c = parseColor(std::string(w));
        if (!c) {
            why = "colour " + text::quoted(w) + " is not a colour name or '#rrggbb'";
            return std::nullopt;
        }
        list.colors_.push_back(*c);
    }
    if (list.colors_.size() < 2) {
        std::string names;
        for (const std::string& n : ColorMap::names())
            names += (names.empty() ? "" : ", ") + n;
        why = "must be a list of two or more colours ('#277DA1 #F94144') or a map name (" + names + "), not " +
              text::quoted(text);
        return std::nullopt;
    }
    return list;
}

RenderColor ColorList::at(double t) const {
    t = std::clamp(t, 0.0, 1.0);
    if (named_)
        return named_->at(t);
    const double x = t * static_cast<double>(colors_.size() - 1);
    const std::size_t i = std::min(static_cast<std::size_t>(std::floor(x)), colors_.size() - 2);
    const float w = static_cast<float>(x - static_cast<double>(i));
    const RenderColor& a = colors_[i];
    const RenderColor& b = colors_[i + 1];
    return {a.r + w * (b.r - a.r), a.g + w * (b.g - a.g), a.b + w * (b.b - a.b)};
}

Rule<std::string> colorListRule() {
    return {"a list of two or more colours, or a map name", [](const std::string& s) {
                std::string why;
                return ColorList::parse(s, why) ? std::string() : why;
            }};
}

} // namespace flexgraph
