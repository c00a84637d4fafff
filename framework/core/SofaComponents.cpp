#include "framework/core/SofaComponents.h"

#include <algorithm>
#include <iterator>
#include <string_view>

namespace flexgraph::sofa {

namespace {

#define SOFA_COMPONENT(name) #name,
#define SOFA_MACRO(name)
// Plain arrays: clang refuses std::array's deduction guide past 256 elements.
constexpr std::string_view components[] = {
#include "framework/core/SofaComponentNames.inc"
};
#undef SOFA_COMPONENT
#undef SOFA_MACRO

#define SOFA_COMPONENT(name)
#define SOFA_MACRO(name) #name,
constexpr std::string_view macros[] = {
#include "framework/core/SofaComponentNames.inc"
};
#undef SOFA_COMPONENT
#undef SOFA_MACRO

template <std::size_t N>
bool listed(const std::string_view (&list)[N], std::string_view name) {
    return std::find(std::begin(list), std::end(list), name) != std::end(list);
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
