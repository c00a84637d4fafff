#pragma once
/// SOFA's attribute overrides on <include href="..." attr="value"/> (and on
/// XML macros such as <TorusRigid scale="0.05"/>, which are includes): every
/// component of the included file that writes `attr` takes `value` instead;
/// `Name__attr="value"` does so only for the components named `Name`. As in
/// SOFA, an override replaces an attribute the included file writes (its
/// files leave placeholders such as src="@" for that); it adds none, and it
/// does not apply to <Node> attributes. With nested includes the outer
/// override wins. An override that replaces nothing is reported when its
/// include has been read: an error, or a notice for a display-only attribute.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "framework/core/Error.h"

// tinyxml2 stays a private dependency of the framework: declared, not included.
namespace tinyxml2 {
class XMLElement;
} // namespace tinyxml2

namespace flexgraph {

struct IncludeOverride {
    std::string target;    ///< component name from `Name__attr`; empty: every component
    std::string attribute; ///< the attribute replaced
    std::string value;
    bool used = false;
};

class IncludeOverrides {
public:
    /// The overrides written on an include element: every attribute except
    /// those in `consumed` (href, name, type).
    static std::vector<IncludeOverride> read(const tinyxml2::XMLElement& include,
                                             std::initializer_list<std::string_view> consumed);

    /// Opens the overrides of one include while its file is read.
    void push(std::vector<IncludeOverride> overrides, SourceLocation site, std::string what);
    /// Closes the innermost include, reporting each override that replaced
    /// nothing at the include's site, under `path`.
    void pop(Diagnostics& diagnostics, const std::string& path);

    /// The value a component named `componentName` takes for an attribute it
    /// writes: the outermost matching override, else nothing.
    std::optional<std::string> valueFor(std::string_view componentName, std::string_view attribute);

private:
    struct Level {
        std::vector<IncludeOverride> overrides;
        SourceLocation site;
        std::string what; ///< "<include href=\"...\">" or "<TorusRigid> (examples/Objects/TorusRigid.xml)"
    };
    std::vector<Level> levels_;
};

} // namespace flexgraph
