#include "framework/io/IncludeOverrides.h"

#include <algorithm>

#include <tinyxml2.h>

#include "framework/core/DisplayOnly.h"
#include "framework/core/Text.h"

namespace flexgraph {

std::vector<IncludeOverride> IncludeOverrides::read(const tinyxml2::XMLElement& include,
                                                    std::initializer_list<std::string_view> consumed) {
    std::vector<IncludeOverride> out;
    for (const tinyxml2::XMLAttribute* a = include.FirstAttribute(); a != nullptr; a = a->Next()) {
        const std::string_view name = a->Name();
        if (std::find(consumed.begin(), consumed.end(), name) != consumed.end())
            continue;
        IncludeOverride o;
        if (const std::size_t sep = name.find("__"); sep != std::string_view::npos) {
            o.target = std::string(name.substr(0, sep));
            o.attribute = std::string(name.substr(sep + 2));
        } else {
            o.attribute = std::string(name);
        }
        o.value = a->Value();
        out.push_back(std::move(o));
    }
    return out;
}

void IncludeOverrides::push(std::vector<IncludeOverride> overrides, SourceLocation site, std::string what) {
    levels_.push_back({std::move(overrides), std::move(site), std::move(what)});
}

void IncludeOverrides::pop(Diagnostics& diagnostics, const std::string& path) {
    Level level = std::move(levels_.back());
    levels_.pop_back();
    for (const IncludeOverride& o : level.overrides) {
        if (o.used)
            continue;
        const std::string written = (o.target.empty() ? "" : o.target + "__") + o.attribute;
        const std::string whom = o.target.empty() ? "no component" : "no component named " + text::quoted(o.target);
        if (display::isDisplayAttribute(o.attribute)) {
            diagnostics.notice(level.site, path,
                               "the override " + text::quoted(written) + " of " + level.what + " replaces nothing (" +
                                   whom + " of the included file writes it) and is display-only; ignored");
            continue;
        }
        diagnostics.error(level.site, path,
                          "the override " + text::quoted(written) + " of " + level.what + " replaces nothing: " + whom +
                              " of the included file writes " + text::quoted(o.attribute) +
                              " (as in SOFA, an override replaces an attribute a component of the included file "
                              "writes; it adds none)");
    }
}

std::optional<std::string> IncludeOverrides::valueFor(std::string_view componentName, std::string_view attribute) {
    std::optional<std::string> value;
    for (auto level = levels_.rbegin(); level != levels_.rend(); ++level) // inner first: the outer one wins
        for (IncludeOverride& o : level->overrides)
            if (o.attribute == attribute && (o.target.empty() || o.target == componentName)) {
                o.used = true;
                value = o.value;
            }
    return value;
}

} // namespace flexgraph
