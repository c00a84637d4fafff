#include "framework/io/SceneXml.h"

#include <algorithm>
#include <optional>

#include <tinyxml2.h>

#include "framework/core/Text.h"
#include "framework/io/XmlTagScan.h"

namespace flexgraph::xml {

namespace {

/// At the bad closing tag, naming the element it should close (tinyxml2
/// reports the line where that element opened).
void reportMismatchedClose(const MismatchedClose& bad, const std::string& file, Diagnostics& diagnostics) {
    const std::string closing = "</" + text::abbreviated(bad.closing) + ">";
    if (bad.open.empty()) {
        diagnostics.error({file, bad.line}, "", "malformed XML: closing tag " + closing + " with no element open");
        return;
    }
    diagnostics.error({file, bad.line}, "",
                      "malformed XML: closing tag " + closing + " does not match <" + text::abbreviated(bad.open) +
                          ">, opened on line " + std::to_string(bad.openLine) + "; close it with </" +
                          text::abbreviated(bad.open) + ">");
}

/// tinyxml2's error in the scene author's words, e.g. "bad attribute in <MechanicalObject>".
std::string describeError(const tinyxml2::XMLDocument& doc) {
    std::string what;
    switch (doc.ErrorID()) {
    case tinyxml2::XML_ERROR_PARSING_ATTRIBUTE:
        what = "bad attribute (write name=\"value\", with quotes)";
        break;
    case tinyxml2::XML_ERROR_PARSING_ELEMENT:
        what = "bad element tag";
        break;
    case tinyxml2::XML_ERROR_MISMATCHED_ELEMENT:
        what = "closing tag does not match the open element";
        break;
    case tinyxml2::XML_ERROR_PARSING_COMMENT:
        what = "unterminated comment";
        break;
    case tinyxml2::XML_ERROR_EMPTY_DOCUMENT:
        what = "the file is empty";
        break;
    case tinyxml2::XML_ELEMENT_DEPTH_EXCEEDED:
        what = "elements nested too deep";
        break;
    default:
        what = "not well-formed (stray text, or an element that is never closed)";
    }
    // tinyxml2's detail, if any, ends with "XMLElement name=TAG": say which element.
    const std::string detail = doc.ErrorStr() ? doc.ErrorStr() : "";
    if (const auto name = detail.rfind("name="); name != std::string::npos)
        what += " in <" + text::abbreviated(std::string_view(detail).substr(name + 5)) + ">";
    return what;
}

/// The value of SOFA's <Attribute type="NAME"><Data value="VALUE"/></Attribute>;
/// nothing after reporting a malformed one.
std::optional<std::string> attributeElementValue(const tinyxml2::XMLElement& attribute, const std::string& file,
                                                 Diagnostics& diagnostics) {
    const tinyxml2::XMLElement* data = attribute.FirstChildElement();
    const bool oneData = data != nullptr && std::string_view(data->Name()) == "Data" &&
                         data->NextSiblingElement() == nullptr && data->Attribute("value") != nullptr &&
                         data->FirstChildElement() == nullptr;
    if (!oneData) {
        diagnostics.error({file, attribute.GetLineNum()}, "",
                          "SOFA's <Attribute type=\"NAME\"> holds exactly one <Data value=\"VALUE\"/>");
        return std::nullopt;
    }
    return std::string(data->Attribute("value"));
}

/// Writes SOFA's <Attribute> elements (the old long form of an attribute) on
/// the element that holds them, so that the loader sees plain attributes.
bool foldAttributeElements(tinyxml2::XMLElement& element, const std::string& file, Diagnostics& diagnostics) {
    bool ok = true;
    for (tinyxml2::XMLElement* child = element.FirstChildElement(); child != nullptr;) {
        tinyxml2::XMLElement* next = child->NextSiblingElement();
        if (std::string_view(child->Name()) != "Attribute") {
            ok = foldAttributeElements(*child, file, diagnostics) && ok;
            child = next;
            continue;
        }
        const char* name = child->Attribute("type");
        if (name == nullptr || *name == '\0') {
            diagnostics.error({file, child->GetLineNum()}, "",
                              "SOFA's <Attribute> needs type=\"NAME\", the attribute it sets");
            ok = false;
        } else if (element.Attribute(name) != nullptr) {
            diagnostics.error({file, child->GetLineNum()}, "",
                              "attribute " + text::quoted(name) + " of <" + text::abbreviated(element.Name()) +
                                  "> is written twice: as an attribute and in an <Attribute> element");
            ok = false;
        } else if (const auto value = attributeElementValue(*child, file, diagnostics)) {
            element.SetAttribute(name, value->c_str());
        } else {
            ok = false;
        }
        element.DeleteChild(child);
        child = next;
    }
    return ok;
}

} // namespace

bool parseScene(tinyxml2::XMLDocument& doc, std::string_view xml, const std::string& file, Diagnostics& diagnostics) {
    if (const std::size_t nul = xml.find('\0'); nul != std::string_view::npos) {
        // tinyxml2 would silently stop reading there.
        const int line = 1 + static_cast<int>(std::count(xml.begin(), xml.begin() + nul, '\n'));
        diagnostics.error({file, line}, "", "malformed XML: the file contains a NUL byte");
        return false;
    }
    if (xml.empty()) // a document without elements, reported by the caller like a comment-only one
        return true;
    if (doc.Parse(xml.data(), xml.size()) != tinyxml2::XML_SUCCESS) {
        if (doc.ErrorID() == tinyxml2::XML_ERROR_MISMATCHED_ELEMENT)
            if (const auto bad = findMismatchedClose(xml)) {
                reportMismatchedClose(*bad, file, diagnostics);
                return false;
            }
        diagnostics.error({file, std::max(1, doc.ErrorLineNum())}, "", "malformed XML: " + describeError(doc));
        return false;
    }
    // tinyxml2 ignores a closing tag after the root element ("</Node>" once too often).
    if (const auto stray = findMismatchedClose(xml); stray && stray->open.empty()) {
        reportMismatchedClose(*stray, file, diagnostics);
        return false;
    }
    const tinyxml2::XMLElement* root = doc.RootElement();
    if (root != nullptr && root->NextSiblingElement() != nullptr) {
        const tinyxml2::XMLElement* second = root->NextSiblingElement();
        diagnostics.error({file, second->GetLineNum()}, "",
                          "malformed XML: a second top-level element <" + text::abbreviated(second->Name()) +
                              ">; a scene file has one root <Node>");
        return false;
    }
    return doc.RootElement() == nullptr || foldAttributeElements(*doc.RootElement(), file, diagnostics);
}

} // namespace flexgraph::xml
