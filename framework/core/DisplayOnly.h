#pragma once
/// SOFA scenes carry attributes and tags that only affect SOFA's GUI. flexgraph
/// accepts them, with a notice, so that such scenes load unchanged; it never
/// accepts an unknown name silently.

#include <string_view>

namespace flexgraph::display {

/// showObject, drawSize, showColor, ... on any component.
bool isDisplayAttribute(std::string_view attribute);
/// VisualStyle, DefaultVisualManagerLoop, LightManager, ...
bool isDisplayTag(std::string_view tag);
/// Attributes of SOFA's data model with no meaning in a flexgraph run
/// (bbox, componentState, listening, threadSafeVisitor, ...).
bool isInertSofaAttribute(std::string_view attribute);

} // namespace flexgraph::display
