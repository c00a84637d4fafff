#include "framework/core/SofaComponents.h"

#include <algorithm>
#include <array>

namespace flexgraph::sofa {

namespace {

#define SOFA_COMPONENT(name) #name,
#define SOFA_MACRO(name)
constexpr std::array components = {
#include "framework/core/SofaComponentNames.inc"
};
#undef SOFA_COMPONENT
#undef SOFA_MACRO

#define SOFA_COMPONENT(name)
#define SOFA_MACRO(name) #name,
constexpr std::array macros = {
#include "framework/core/SofaComponentNames.inc"
};
#undef SOFA_COMPONENT
#undef SOFA_MACRO

template <class List>
bool listed(const List& list, std::string_view name) {
    return std::find(list.begin(), list.end(), name) != list.end();
}

} // namespace

bool isComponent(std::string_view tag) {
    return listed(components, tag);
}

bool isMacro(std::string_view tag) {
    return listed(macros, tag);
}

std::optional<LegacyTransformField> legacyTransformField(std::string_view a) {
    if (a.size() == 2 && (a[0] == 'd' || a[0] == 'r') && a[1] >= 'x' && a[1] <= 'z') {
        if (a[0] == 'd')
            return LegacyTransformField{"translation", a[1] == 'x'   ? "the translation's x part (m)"
                                                       : a[1] == 'y' ? "the translation's y part (m)"
                                                                     : "the translation's z part (m)"};
        return LegacyTransformField{"rotation", a[1] == 'x'   ? "the rotation's x angle (degrees)"
                                                : a[1] == 'y' ? "the rotation's y angle (degrees)"
                                                              : "the rotation's z angle (degrees)"};
    }
    if (a == "scale")
        return LegacyTransformField{"scale3d", "a uniform scale3d"};
    return std::nullopt;
}

} // namespace flexgraph::sofa
