#pragma once
/// Parsing one scene file's XML text with tinyxml2, with errors in the scene
/// author's words: the line of a bad closing tag and the element it should
/// close (XmlTagScan.h), a NUL byte, a second top-level element.

#include <string>
#include <string_view>

#include <tinyxml2.h>

#include "framework/core/Error.h"

namespace flexgraph::xml {

/// Parses `xml` into `doc`, which must then hold at most one top-level
/// element. Reports problems to `diagnostics` under `file`; false on error.
bool parseScene(tinyxml2::XMLDocument& doc, std::string_view xml, const std::string& file, Diagnostics& diagnostics);

} // namespace flexgraph::xml
