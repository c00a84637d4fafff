#include "framework/io/SceneLoader.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include <tinyxml2.h>

#include "framework/core/DisplayOnly.h"
#include "framework/core/NameRule.h"
#include "framework/core/ObjectFactory.h"
#include "framework/core/Text.h"
#include "framework/io/XmlTagScan.h"
#include "framework/mechanics/MechanicalState.h"

namespace flexgraph {

namespace {

namespace fs = std::filesystem;

constexpr int maxIncludeDepth = 32;
// Index ranges ("0-999") in one scene may stand for at most this many indices in all.
constexpr std::size_t maxExpandedIndices = 50'000'000;
constexpr std::uintmax_t maxSceneBytes = 256u << 20;
// Budgets on the whole scene, includes expanded: include fan-out (files that
// include the next one twice) would otherwise grow it exponentially. Real
// scenes hold a few hundred elements; meshes come from mesh files.
constexpr std::size_t maxSceneElements = 250'000;       // nodes, components and includes
constexpr std::size_t maxIncludesExpanded = 10'000;     // <include> elements read
constexpr std::uintmax_t maxIncludedBytes = 256u << 20; // XML read in all files

class Loader {
public:
    explicit Loader(Diagnostics& d)
        : diagnostics_(d) {}

    std::unique_ptr<Node> loadFile(const std::string& file) {
        std::string text;
        if (!readFile(file, {}, text))
            return nullptr;
        return loadText(text, file);
    }

    std::unique_ptr<Node> loadText(std::string_view xml, const std::string& file) {
        includeStack_.push_back({canonical(file), {}});
        tinyxml2::XMLDocument doc;
        if (!parse(doc, xml, file))
            return nullptr;
        const tinyxml2::XMLElement* rootElement = doc.RootElement();
        if (rootElement == nullptr) {
            diagnostics_.error({file, 1}, "", "the scene holds no element: its root element must be <Node>");
            return nullptr;
        }
        if (std::string_view(rootElement->Name()) != "Node") {
            diagnostics_.error({file, rootElement->GetLineNum()}, "",
                               "the root element of a scene must be <Node>, not <" +
                                   text::abbreviated(rootElement->Name()) + ">");
            return nullptr;
        }
        auto root = std::make_unique<Node>("root");
        root->setLocation({file, rootElement->GetLineNum()});
        setAttributes(*root, *rootElement, file, {"name"});
        if (const char* n = rootElement->Attribute("name")) {
            if (const auto problem = nameProblem(n)) {
                diagnostics_.error(root->location(), "", "the name '" + printableName(n) + "' " + *problem);
                return nullptr;
            }
            root->setName(n);
        }
        readChildren(*root, *rootElement, file);
        return root;
    }

private:
    static std::string canonical(const std::string& file) {
        std::error_code ec;
        const fs::path p = fs::weakly_canonical(fs::path(file), ec);
        return ec ? file : p.string();
    }

    bool readFile(const std::string& file, const SourceLocation& from, std::string& text) {
        std::error_code ec;
        if (!fs::is_regular_file(file, ec)) {
            diagnostics_.error(from.known() ? from : SourceLocation{file, 0}, "",
                               "cannot open scene file '" + file +
                                   "': " + (fs::exists(file, ec) ? "not a regular file" : "no such file"));
            return false;
        }
        if (fs::file_size(file, ec) > maxSceneBytes) {
            diagnostics_.error({file, 0}, "", "scene file is larger than 256 MiB");
            return false;
        }
        std::ifstream in(file, std::ios::binary);
        std::ostringstream buffer;
        buffer << in.rdbuf();
        if (!in.good() && !in.eof()) {
            diagnostics_.error(from.known() ? from : SourceLocation{file, 0}, "", "cannot read '" + file + "'");
            return false;
        }
        text = buffer.str();
        return true;
    }

    /// Parses `xml` into `doc`, which must hold exactly one top-level element.
    bool parse(tinyxml2::XMLDocument& doc, std::string_view xml, const std::string& file) {
        if (const std::size_t nul = xml.find('\0'); nul != std::string_view::npos) {
            // tinyxml2 would silently stop reading there.
            const int line = 1 + static_cast<int>(std::count(xml.begin(), xml.begin() + nul, '\n'));
            diagnostics_.error({file, line}, "", "malformed XML: the file contains a NUL byte");
            return false;
        }
        if (xml.empty()) // a document without elements, reported by the caller like a comment-only one
            return true;
        if (doc.Parse(xml.data(), xml.size()) != tinyxml2::XML_SUCCESS) {
            if (doc.ErrorID() == tinyxml2::XML_ERROR_MISMATCHED_ELEMENT)
                if (const auto bad = xml::findMismatchedClose(xml)) {
                    reportMismatchedClose(*bad, file);
                    return false;
                }
            diagnostics_.error({file, std::max(1, doc.ErrorLineNum())}, "", "malformed XML: " + describeError(doc));
            return false;
        }
        // tinyxml2 ignores a closing tag after the root element ("</Node>" once too often).
        if (const auto stray = xml::findMismatchedClose(xml); stray && stray->open.empty()) {
            reportMismatchedClose(*stray, file);
            return false;
        }
        const tinyxml2::XMLElement* root = doc.RootElement();
        if (root != nullptr && root->NextSiblingElement() != nullptr) {
            const tinyxml2::XMLElement* second = root->NextSiblingElement();
            diagnostics_.error({file, second->GetLineNum()}, "",
                               "malformed XML: a second top-level element <" + text::abbreviated(second->Name()) +
                                   ">; a scene file has one root <Node>");
            return false;
        }
        return true;
    }

    /// At the bad closing tag, naming the element it should close (tinyxml2
    /// reports the line where that element opened).
    void reportMismatchedClose(const xml::MismatchedClose& bad, const std::string& file) {
        const std::string closing = "</" + text::abbreviated(bad.closing) + ">";
        if (bad.open.empty()) {
            diagnostics_.error({file, bad.line}, "", "malformed XML: closing tag " + closing + " with no element open");
            return;
        }
        diagnostics_.error({file, bad.line}, "",
                           "malformed XML: closing tag " + closing + " does not match <" + text::abbreviated(bad.open) +
                               ">, opened on line " + std::to_string(bad.openLine) + "; close it with </" +
                               text::abbreviated(bad.open) + ">");
    }

    /// tinyxml2's error in the scene author's words, e.g. "bad attribute in <MechanicalObject>".
    static std::string describeError(const tinyxml2::XMLDocument& doc) {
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

    void readChildren(Node& node, const tinyxml2::XMLElement& element, const std::string& file) {
        for (const tinyxml2::XMLElement* child = element.FirstChildElement(); child != nullptr && !overBudget_;
             child = child->NextSiblingElement()) {
            if (++elementsRead_ > maxSceneElements) {
                reportOverBudget({file, child->GetLineNum()}, node,
                                 "the scene expands to more than " + std::to_string(maxSceneElements) +
                                     " elements (nodes, components, includes)");
                return;
            }
            const std::string_view tag = child->Name();
            if (tag == "Node")
                readNode(node, *child, file);
            else if (tag == "include")
                readInclude(node, *child, file);
            else
                readComponent(node, *child, file);
        }
    }

    void readNode(Node& parent, const tinyxml2::XMLElement& element, const std::string& file) {
        const char* name = element.Attribute("name");
        auto node = std::make_unique<Node>(name ? name : "");
        node->setLocation({file, element.GetLineNum()});
        if (node->name().empty()) {
            diagnostics_.error(node->location(), parent.path() + "/?", "a <Node> needs a name");
            return;
        }
        setAttributes(*node, element, file, {"name"});
        if (node->d_endTime.isSet())
            diagnostics_.error(node->location(), parent.path() + "/" + node->name(),
                               "endTime is the length of the whole run: set it on the root node only");
        try {
            Node& added = parent.addChild(std::move(node));
            readChildren(added, element, file);
        } catch (const ComponentError& e) {
            diagnostics_.error({file, element.GetLineNum()}, parent.path(), e.what());
        }
    }

    void readInclude(Node& node, const tinyxml2::XMLElement& element, const std::string& file) {
        const SourceLocation here{file, element.GetLineNum()};
        const char* href = element.Attribute("href");
        if (href == nullptr || *href == '\0') {
            diagnostics_.error(here, node.path(), "<include> needs an href attribute");
            return;
        }
        for (const tinyxml2::XMLAttribute* a = element.FirstAttribute(); a; a = a->Next())
            if (std::string_view(a->Name()) != "href")
                diagnostics_.error(here, node.path(), "unknown attribute " + text::quoted(a->Name()) + " of <include>");
        const fs::path target = fs::path(href).is_absolute() ? fs::path(href) : fs::path(file).parent_path() / href;
        const std::string targetFile = target.lexically_normal().string();
        const std::string key = canonical(targetFile);
        for (const IncludeLevel& open : includeStack_)
            if (open.file == key) {
                diagnostics_.error(here, node.path(), "cyclic include of " + text::quoted(href));
                return;
            }
        if (includeStack_.size() >= maxIncludeDepth) {
            diagnostics_.error(here, node.path(), "includes nested more than 32 deep");
            return;
        }
        if (++includesExpanded_ > maxIncludesExpanded) {
            reportOverBudget(here, node,
                             "the scene expands more than " + std::to_string(maxIncludesExpanded) +
                                 " <include> elements");
            return;
        }
        std::string text;
        if (!readFile(targetFile, here, text))
            return;
        if ((bytesIncluded_ += text.size()) > maxIncludedBytes) {
            reportOverBudget(here, node, "the scene's files, includes expanded, hold more than 256 MiB of XML");
            return;
        }
        tinyxml2::XMLDocument doc;
        if (!parse(doc, text, targetFile))
            return;
        const tinyxml2::XMLElement* root = doc.RootElement();
        if (root == nullptr || std::string_view(root->Name()) != "Node") {
            diagnostics_.error({targetFile, root ? root->GetLineNum() : 1}, node.path(),
                               "an included file's root element must be <Node>");
            return;
        }
        for (const tinyxml2::XMLAttribute* a = root->FirstAttribute(); a; a = a->Next())
            if (std::string_view(a->Name()) != "name")
                diagnostics_.error({targetFile, root->GetLineNum()}, node.path(),
                                   "the root <Node> of an included file takes no attributes but 'name' "
                                   "(its children are inserted into " +
                                       node.path() + ")");
        includeStack_.push_back({key, here});
        readChildren(node, *root, targetFile);
        includeStack_.pop_back();
    }

    /// Reports a scene budget exceeded, once, with the chain of includes that
    /// led here (fan-out is the usual cause), and stops reading.
    void reportOverBudget(const SourceLocation& where, const Node& node, const std::string& what) {
        std::string chain;
        for (const IncludeLevel& level : includeStack_)
            if (level.site.known())
                chain += (chain.empty() ? "" : " > ") + level.site.file + ":" + std::to_string(level.site.line);
        diagnostics_.error(where, node.path(),
                           what + ": the loader's bound on one scene, against include fan-out" +
                               (chain.empty() ? "" : " (reached through the includes at " + chain + ")"));
        overBudget_ = true;
    }

    /// The variant to create: the template written, else the one matching
    /// the nearest state in context (as SOFA deduces it), else the first.
    const ObjectFactory::Entry* chooseVariant(const std::string& tag, const char* templ, const Node& node,
                                              const SourceLocation& where, const std::string& path) {
        const auto variants = ObjectFactory::instance().variants(tag);
        if (variants.empty()) {
            diagnostics_.error(where, path,
                               "unknown component <" + text::abbreviated(tag) + ">" +
                                   text::suggestion(tag, ObjectFactory::instance().tagsAndAliases()));
            return nullptr;
        }
        if (templ != nullptr) {
            for (const auto* v : variants)
                if (v->acceptsTemplate(templ))
                    return v;
            std::string known;
            for (const auto* v : variants)
                known += (known.empty() ? "" : ", ") + (v->info.templateName.empty() ? "(none)" : v->info.templateName);
            diagnostics_.error(where, path,
                               "template " + text::quoted(templ) + " is not available for <" + tag +
                                   ">; available: " + known);
            return nullptr;
        }
        if (variants.size() > 1 && variants.front()->info.templateFromContext)
            if (const MechanicalState* state = nearestState(node))
                for (const auto* v : variants)
                    if (v->acceptsTemplate(state->templateName()))
                        return v;
        return variants.front();
    }

    static const MechanicalState* nearestState(const Node& node) {
        for (const Node* n = &node; n != nullptr; n = n->parent())
            for (const auto& c : n->components())
                if (const auto* s = dynamic_cast<const MechanicalState*>(c.get()))
                    return s;
        return nullptr;
    }

    void readComponent(Node& node, const tinyxml2::XMLElement& element, const std::string& file) {
        std::string tag = element.Name();
        const SourceLocation where{file, element.GetLineNum()};
        const char* nameAttr = element.Attribute("name");
        const std::string path = node.path() + "/" + (nameAttr ? printableName(nameAttr) : text::abbreviated(tag));
        if (tag == "Object") {
            // SOFA's old syntax: <Object type="MechanicalObject" .../>.
            const char* type = element.Attribute("type");
            if (type == nullptr) {
                diagnostics_.error(where, path, "<Object> needs a type attribute");
                return;
            }
            tag = type;
        }
        if (!holdsOnlyAttributes(element, file, path))
            return;
        if (display::isDisplayTag(tag)) {
            diagnostics_.notice(where, path, "<" + tag + "> is display-only in SOFA; ignored");
            return;
        }
        const ObjectFactory::Entry* entry = chooseVariant(tag, element.Attribute("template"), node, where, path);
        if (entry == nullptr)
            return;
        std::unique_ptr<Component> component = ObjectFactory::instance().create(*entry);
        component->setLocation(where);
        if (nameAttr != nullptr)
            component->setName(nameAttr);
        Component* added = nullptr;
        try {
            added = &node.addComponent(std::move(component));
        } catch (const ComponentError& e) {
            diagnostics_.error(where, path, e.what());
            return;
        }
        const int errorsBefore = diagnostics_.errorCount();
        setAttributes(*added, element, file, {"name", "template", "type"});
        if (diagnostics_.errorCount() == errorsBefore)
            added->parsed(diagnostics_);
    }

    /// A component is written with attributes only. Anything inside its element
    /// is an error: it is usually a missing '/>' that swallowed the tags after it.
    bool holdsOnlyAttributes(const tinyxml2::XMLElement& element, const std::string& file, const std::string& path) {
        const std::string tag = text::abbreviated(element.Name());
        for (const tinyxml2::XMLNode* n = element.FirstChild(); n != nullptr; n = n->NextSibling()) {
            if (const tinyxml2::XMLElement* inner = n->ToElement()) {
                diagnostics_.error({file, inner->GetLineNum()}, path,
                                   "<" + text::abbreviated(inner->Name()) + "> is inside <" + tag +
                                       ">, which cannot hold elements (end <" + tag + "> with '/>')");
                return false;
            }
            if (n->ToText() != nullptr && !text::trim(n->Value()).empty()) {
                diagnostics_.error({file, n->GetLineNum()}, path,
                                   "<" + tag + "> holds text; values are written as attributes");
                return false;
            }
        }
        return true;
    }

    void setAttributes(Base& object, const tinyxml2::XMLElement& element, const std::string& file,
                       std::initializer_list<std::string_view> consumed) {
        const SourceLocation where{file, element.GetLineNum()};
        for (const tinyxml2::XMLAttribute* a = element.FirstAttribute(); a != nullptr; a = a->Next()) {
            const std::string_view name = a->Name();
            if (std::find(consumed.begin(), consumed.end(), name) != consumed.end())
                continue;
            BaseData* field = object.findField(name);
            if (field == nullptr) {
                reportUnknownAttribute(object, element, where, name);
                continue;
            }
            if (field->kind() == BaseData::Kind::Output) {
                diagnostics_.error(where, object.path(),
                                   "'" + std::string(name) + "' is an output of " + element.Name() +
                                       " and cannot be set");
                continue;
            }
            setField(object, *field, a->Value(), where);
        }
    }

    void reportUnknownAttribute(Base& object, const tinyxml2::XMLElement& element, const SourceLocation& where,
                                std::string_view name) {
        if (display::isDisplayAttribute(name)) {
            diagnostics_.notice(where, object.path(),
                                "'" + std::string(name) + "' is a display-only attribute; ignored");
            return;
        }
        if (display::isInertSofaAttribute(name)) {
            diagnostics_.notice(where, object.path(),
                                "'" + std::string(name) + "' has no effect in flexgraph; ignored");
            return;
        }
        diagnostics_.error(where, object.path(),
                           "unknown attribute " + text::quoted(name) + " of <" + text::abbreviated(element.Name()) +
                               ">" + text::suggestion(name, object.fieldNames()));
    }

    void setField(Base& object, BaseData& field, std::string_view value, const SourceLocation& where) {
        const std::string_view trimmed = text::trim(value);
        try {
            if (field.asLink() == nullptr && !trimmed.empty() && trimmed.front() == '@')
                field.setLinkText(std::string(trimmed));
            else
                field.parse(value);
        } catch (const ParseError& e) {
            diagnostics_.error(where, object.path(),
                               "bad value for '" + field.name() + "' (" + field.typeName() + "): " + e.what());
        }
    }

    /// A file being read: its canonical path and the <include> that opened it
    /// (unknown for the scene file itself).
    struct IncludeLevel {
        std::string file;
        SourceLocation site;
    };

    Diagnostics& diagnostics_;
    std::vector<IncludeLevel> includeStack_;
    std::size_t elementsRead_ = 0;
    std::size_t includesExpanded_ = 0;
    std::uintmax_t bytesIncluded_ = 0;
    bool overBudget_ = false; ///< a budget was exceeded: stop reading (one error, not thousands)
};

} // namespace

std::unique_ptr<Node> loadScene(const std::string& file, Diagnostics& notices) {
    Diagnostics diagnostics;
    const IndexRangeBudget budget(maxExpandedIndices);
    std::unique_ptr<Node> root = Loader(diagnostics).loadFile(file);
    for (const Diagnostic& d : diagnostics.all())
        if (d.severity != Severity::Error)
            notices.add(d);
    diagnostics.throwIfErrors();
    return root;
}

std::unique_ptr<Node> loadSceneFromText(std::string_view xml, const std::string& fileName, Diagnostics& notices) {
    Diagnostics diagnostics;
    const IndexRangeBudget budget(maxExpandedIndices);
    std::unique_ptr<Node> root = Loader(diagnostics).loadText(xml, fileName);
    for (const Diagnostic& d : diagnostics.all())
        if (d.severity != Severity::Error)
            notices.add(d);
    diagnostics.throwIfErrors();
    return root;
}

} // namespace flexgraph
