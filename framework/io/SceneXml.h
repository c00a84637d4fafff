#pragma once
/// Parsing one scene file's XML text with tinyxml2, with errors in the scene
/// author's words: the line of a bad closing tag and the element it should
/// close (XmlTagScan.h), a NUL byte, a second top-level element. SOFA's old
/// long form of an attribute, <Attribute type="NAME"><Data value="VALUE"/>
/// </Attribute> inside an element, is folded into that element's attributes.

#include <string>
#include <string_view>

#include "framework/core/Error.h"

// tinyxml2 stays a private dependency of the framework: declared, not included.
namespace tinyxml2 {
class XMLDocument;
} // namespace tinyxml2

namespace flexgraph::xml {

/// Parses `xml` into `doc`, which must then hold at most one top-level
/// element. Reports problems to `diagnostics` under `file`; false on error.
bool parseScene(tinyxml2::XMLDocument& doc, std::string_view xml, const std::string& file, Diagnostics& diagnostics);

} // namespace flexgraph::xml
