#pragma once
/// A light scan of raw XML for its element tags, to say where a closing tag
/// went wrong: tinyxml2 reports a mismatched closing tag at the line of the
/// element it closes, not at the bad closing tag. The scan skips comments,
/// CDATA sections, processing instructions and declarations, and reads quoted
/// attribute values whole (they may hold '>'). The loader runs it on a
/// document tinyxml2 refused for a mismatched tag, and on every document for
/// the one case tinyxml2 lets through: a closing tag after the root element.

#include <optional>
#include <string>
#include <string_view>

namespace flexgraph::xml {

/// A closing tag that does not close the element open at that point.
struct MismatchedClose {
    int line = 0;        ///< line of the bad closing tag
    std::string closing; ///< the name it was written with
    std::string open;    ///< the element it should close ("" when none is open)
    int openLine = 0;    ///< where that element opened
};

/// The first mismatched closing tag of `xml`, or nothing when every closing
/// tag closes the open element (the document is then wrong in another way).
std::optional<MismatchedClose> findMismatchedClose(std::string_view xml);

} // namespace flexgraph::xml
