#include "framework/io/SceneLoader.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <optional>
#include <sstream>
#include <vector>

#include <tinyxml2.h>

#include "framework/core/DataSearchPath.h"
#include "framework/core/DisplayOnly.h"
#include "framework/core/NameRule.h"
#include "framework/core/ObjectFactory.h"
#include "framework/core/SofaComponents.h"
#include "framework/core/Text.h"
#include "framework/io/IncludeOverrides.h"
#include "framework/io/SceneXml.h"
#include "framework/io/VariantChoice.h"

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
        if (!xml::parseScene(doc, xml, file, diagnostics_))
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
        if (const char* n = rootElement->Attribute("name"); n != nullptr && *n != '\0') {
            if (const auto problem = nameProblem(n)) {
                diagnostics_.error(root->location(), "", "the name '" + printableName(n) + "' " + *problem);
                return nullptr;
            }
            root->setName(n);
        }
        setNodeAttributes(*root, *rootElement, file);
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
                readNode(node, *child, file, nullptr);
            else if (tag == "include")
                readInclude(node, *child, file);
            else
                readComponent(node, *child, file);
        }
    }

    /// SOFA's name for a node written without one ("unnamed", the default of
    /// its name field), numbered when a sibling already has it.
    static std::string defaultNodeName(const Node& parent) {
        std::string candidate = "unnamed";
        for (int k = 2; parent.child(candidate) != nullptr || parent.component(candidate) != nullptr; ++k)
            candidate = "unnamed" + std::to_string(k);
        return candidate;
    }

    /// Reads a <Node> element (or an included file's root) into a new child
    /// of `parent`, named `nameOverride` when given (an include's name).
    void readNode(Node& parent, const tinyxml2::XMLElement& element, const std::string& file,
                  const char* nameOverride) {
        const SourceLocation here{file, element.GetLineNum()};
        const char* written = nameOverride != nullptr ? nameOverride : element.Attribute("name");
        std::string name = written != nullptr ? written : "";
        if (name.empty()) {
            name = defaultNodeName(parent);
            diagnostics_.notice(here, parent.path() + "/" + name,
                                "a <Node> without a name is named '" + name + "', as SOFA names it");
        }
        auto node = std::make_unique<Node>(name);
        node->setLocation(here);
        Node* added = nullptr;
        try {
            added = &parent.addChild(std::move(node));
        } catch (const ComponentError& e) {
            diagnostics_.error(here, parent.path(), e.what());
            return;
        }
        // Attributes are set once the node is in the tree, so that messages name its whole path.
        setNodeAttributes(*added, element, file);
        if (added->d_endTime.isSet())
            diagnostics_.error(here, added->path(),
                               "endTime is the length of the whole run: set it on the root node only");
        readChildren(*added, element, file);
    }

    void setNodeAttributes(Node& node, const tinyxml2::XMLElement& element, const std::string& file) {
        setAttributes(node, element, file, {"name"}, nullptr);
        const SourceLocation here{file, element.GetLineNum()};
        if (!node.d_tags.value().empty())
            diagnostics_.notice(here, node.path(),
                                "'tags' on a <Node> select it for SOFA's tag-filtered visitors; flexgraph has "
                                "none; ignored");
        if (node.d_depend.isSet())
            diagnostics_.notice(here, node.path(),
                                "'depend' (SOFA's initialisation-order hint) is not needed: flexgraph initialises "
                                "each component's dependencies first; ignored");
        if (node.d_multiThreadSimulation.value())
            diagnostics_.notice(here, node.path(),
                                "'multiThreadSimulation' (SOFA's threaded scheduler) is ignored; "
                                "DefaultAnimationLoop's parallelODESolving runs independent systems in parallel");
    }

    void readInclude(Node& node, const tinyxml2::XMLElement& element, const std::string& file) {
        const SourceLocation here{file, element.GetLineNum()};
        const char* href = element.Attribute("href");
        if (href == nullptr || *href == '\0') {
            diagnostics_.error(here, node.path(), "<include> needs an href attribute");
            return;
        }
        const auto target = datapath::find(href, file);
        if (!target) {
            diagnostics_.error(here, node.path(),
                               "cannot open included file: " + datapath::notFoundMessage(href, file));
            return;
        }
        includeFile(node, {*target, href}, here, element.Attribute("name"),
                    IncludeOverrides::read(element, {"href", "name"}), "<include href=" + text::quoted(href) + ">");
    }

    /// Reads `targetFile` into `node`, as SOFA does: a root named "Group" (or
    /// "_Group_") has its children inserted into `node`; any other root becomes
    /// a child node, named `name` when the include gives one. `overrides`
    /// apply to the components read meanwhile (IncludeOverrides.h).
    struct IncludedFile {
        std::string path;    ///< where it was found
        std::string written; ///< as the scene names it (href, or the macro's file)
    };

    void includeFile(Node& node, const IncludedFile& included, const SourceLocation& here, const char* name,
                     std::vector<IncludeOverride> overrides, const std::string& what) {
        const std::string& targetFile = included.path;
        const std::string key = canonical(targetFile);
        for (const IncludeLevel& open : includeStack_)
            if (open.file == key) {
                diagnostics_.error(here, node.path(), "cyclic include of " + text::quoted(included.written));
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
        if (!xml::parseScene(doc, text, targetFile, diagnostics_))
            return;
        const tinyxml2::XMLElement* root = doc.RootElement();
        if (root == nullptr || std::string_view(root->Name()) != "Node") {
            diagnostics_.error({targetFile, root ? root->GetLineNum() : 1}, node.path(),
                               "an included file's root element must be <Node>");
            return;
        }
        includeStack_.push_back({key, here});
        overrides_.push(std::move(overrides), here, what);
        insertIncludedRoot(node, *root, targetFile, name);
        overrides_.pop(diagnostics_, node.path());
        includeStack_.pop_back();
    }

    void insertIncludedRoot(Node& node, const tinyxml2::XMLElement& root, const std::string& file, const char* name) {
        const char* rootName = name != nullptr ? name : root.Attribute("name");
        const std::string_view kind = rootName != nullptr ? rootName : "";
        if (kind == "_Merge_") {
            diagnostics_.error({file, root.GetLineNum()}, node.path(),
                               "SOFA's '_Merge_' include (merging a tree into this node) is not supported: name the "
                               "included root 'Group' to insert its children here, or anything else to add it as "
                               "a child node");
            return;
        }
        if (kind != "Group" && kind != "_Group_") {
            readNode(node, root, file, name);
            return;
        }
        for (const tinyxml2::XMLAttribute* a = root.FirstAttribute(); a; a = a->Next())
            if (std::string_view(a->Name()) != "name")
                diagnostics_.error({file, root.GetLineNum()}, node.path(),
                                   "the root <Node name=\"" + std::string(kind) +
                                       "\"> of an included file takes no attributes but 'name' (its children are "
                                       "inserted into " +
                                       node.path() + ")");
        readChildren(node, root, file);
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

public:
    // Editing from code (addNodeFromAttributes and the others below).
    void addNode(Node& parent, const tinyxml2::XMLElement& element, const std::string& file) {
        readNode(parent, element, file, nullptr);
    }
    void addComponent(Node& node, const tinyxml2::XMLElement& element, const std::string& file) {
        readComponent(node, element, file);
    }
    /// One field from code: the attribute rules, for a node or component of `tag`.
    void assignField(Base& object, std::string_view tag, std::string_view name, std::string_view value,
                     const SourceLocation& where) {
        BaseData* field = object.findField(name);
        if (field == nullptr) {
            reportUnknownAttribute(object, tag, where, name);
            return;
        }
        if (field->kind() == BaseData::Kind::Output) {
            diagnostics_.error(where, object.path(),
                               "'" + std::string(name) + "' is an output of " + std::string(tag) +
                                   " and cannot be set");
            return;
        }
        setField(object, *field, value, where);
    }

private:
    /// The value a component element gives `attribute`: an include's override, else as written.
    std::optional<std::string> componentAttribute(const tinyxml2::XMLElement& element, std::string_view attribute) {
        const char* written = element.Attribute(std::string(attribute).c_str());
        if (written == nullptr)
            return std::nullopt;
        const char* name = element.Attribute("name");
        if (auto value = overrides_.valueFor(name != nullptr ? name : "", attribute))
            return value;
        return std::string(written);
    }

    void readComponent(Node& node, const tinyxml2::XMLElement& element, const std::string& file) {
        std::string tag = element.Name();
        const SourceLocation where{file, element.GetLineNum()};
        const char* nameAttr = element.Attribute("name");
        const std::string path = node.path() + "/" + (nameAttr ? printableName(nameAttr) : text::abbreviated(tag));
        // An include's override counts as used when an element of the included
        // file writes its attribute (SOFA's rule), even if that element is refused
        // below: one error for an unknown tag, not a second one for its override.
        for (const tinyxml2::XMLAttribute* a = element.FirstAttribute(); a != nullptr; a = a->Next())
            overrides_.valueFor(nameAttr != nullptr ? nameAttr : "", a->Name());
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
        if (ObjectFactory::instance().variants(tag).empty()) {
            // SOFA's XML macros: an unknown tag names a fragment Objects/<tag>.xml, included with the tag's attributes.
            if (const auto macro = datapath::find("Objects/" + tag + ".xml", file)) {
                includeFile(node, {*macro, *macro}, where, nameAttr, IncludeOverrides::read(element, {"name", "type"}),
                            "<" + text::abbreviated(tag) + "> (SOFA's XML macro " + *macro + ")");
                return;
            }
            reportUnknownComponent(tag, where, path, diagnostics_);
            return;
        }
        createComponent(node, element, file, tag, path);
    }

    /// Creates the component of a known tag and sets its fields.
    void createComponent(Node& node, const tinyxml2::XMLElement& element, const std::string& file,
                         const std::string& tag, const std::string& path) {
        const SourceLocation where{file, element.GetLineNum()};
        const char* nameAttr = element.Attribute("name");
        const auto templ = componentAttribute(element, "template");
        const ObjectFactory::Entry* entry =
            chooseVariant(tag, templ ? templ->c_str() : nullptr, node, where, path, diagnostics_);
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
        setAttributes(*added, element, file, {"name", "template", "type"}, nameAttr != nullptr ? nameAttr : "");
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

    /// Sets the fields written on `element`. `componentName` is the component's
    /// name for include overrides (nullptr: a node, which overrides do not reach).
    void setAttributes(Base& object, const tinyxml2::XMLElement& element, const std::string& file,
                       std::initializer_list<std::string_view> consumed, const char* componentName) {
        const SourceLocation where{file, element.GetLineNum()};
        for (const tinyxml2::XMLAttribute* a = element.FirstAttribute(); a != nullptr; a = a->Next()) {
            const std::string_view name = a->Name();
            if (std::find(consumed.begin(), consumed.end(), name) != consumed.end())
                continue;
            std::string value = a->Value();
            if (componentName != nullptr)
                if (auto overridden = overrides_.valueFor(componentName, name))
                    value = std::move(*overridden);
            BaseData* field = object.findField(name);
            if (field == nullptr) {
                reportUnknownAttribute(object, element.Name(), where, name);
                continue;
            }
            if (field->kind() == BaseData::Kind::Output) {
                diagnostics_.error(where, object.path(),
                                   "'" + std::string(name) + "' is an output of " + element.Name() +
                                       " and cannot be set");
                continue;
            }
            setField(object, *field, value, where);
        }
    }

    void reportUnknownAttribute(Base& object, std::string_view tag, const SourceLocation& where,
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
        std::string hint = text::suggestion(name, object.fieldNames());
        if (const auto legacy = sofa::legacyTransformField(name); legacy && object.findField(legacy->field))
            hint =
                "; SOFA's old name for " + std::string(legacy->what) + ": write '" + std::string(legacy->field) + "'";
        diagnostics_.error(where, object.path(),
                           "unknown attribute " + text::quoted(name) + " of <" + text::abbreviated(tag) + ">" + hint);
    }

    void setField(Base& object, BaseData& field, std::string_view value, const SourceLocation& where) {
        const std::string_view trimmed = text::trim(value);
        if (const BaseLink* link = field.asLink(); link && link->role() == BaseLink::Role::Source && trimmed == "@") {
            diagnostics_.notice(where, object.path(),
                                "'" + field.name() +
                                    "=\"@\"' names no object (in SOFA's fragments, a placeholder that an <include> "
                                    "override replaces); ignored, as SOFA does");
            return;
        }
        try {
            parsenotes::take(); // start afresh: the notes below are this value's
            if (field.asLink() == nullptr && !trimmed.empty() && trimmed.front() == '@')
                field.setLinkText(std::string(trimmed));
            else
                field.parse(value);
            for (const std::string& note : parsenotes::take())
                diagnostics_.notice(where, object.path(), "'" + field.name() + "': " + note);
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
    IncludeOverrides overrides_;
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

namespace {

/// `<tag attributes/>` as an element whose line is `where`'s: it is parsed
/// from text after where.line - 1 newlines, so that the loader's messages
/// give the caller's line.
const tinyxml2::XMLElement& elementAt(tinyxml2::XMLDocument& doc, const std::string& tag, const Attributes& attributes,
                                      const SourceLocation& where) {
    tinyxml2::XMLDocument built;
    tinyxml2::XMLElement* element = built.NewElement(tag.c_str());
    for (const auto& [name, value] : attributes)
        element->SetAttribute(name.c_str(), value.c_str());
    built.InsertEndChild(element);
    tinyxml2::XMLPrinter printer(nullptr, true);
    built.Print(&printer);
    const std::string text = std::string(static_cast<std::size_t>(std::max(where.line - 1, 0)), '\n') + printer.CStr();
    if (doc.Parse(text.c_str(), text.size()) != tinyxml2::XML_SUCCESS || doc.RootElement() == nullptr)
        throw SceneError(where, "", "<" + text::abbreviated(tag) + "> is not a valid XML element name");
    return *doc.RootElement();
}

/// Keeps the notices, and throws the errors after `undo` (which takes back
/// what the loader added).
template <class Undo>
void finishEdit(Diagnostics& diagnostics, Diagnostics& notices, Undo&& undo) {
    for (const Diagnostic& d : diagnostics.all())
        if (d.severity != Severity::Error)
            notices.add(d);
    if (diagnostics.errorCount() > 0) {
        undo();
        diagnostics.throwIfErrors();
    }
}

} // namespace

Node& addNodeFromAttributes(Node& parent, const Attributes& attributes, const SourceLocation& where,
                            Diagnostics& notices) {
    Diagnostics diagnostics;
    tinyxml2::XMLDocument doc;
    const std::size_t before = parent.children().size();
    Loader(diagnostics).addNode(parent, elementAt(doc, "Node", attributes, where), where.file);
    const auto added = [&] {
        return parent.children().size() > before ? parent.children().back().get() : nullptr;
    };
    finishEdit(diagnostics, notices, [&] {
        if (Node* n = added())
            parent.removeChild(*n);
    });
    return *added();
}

Component* addComponentFromAttributes(Node& node, const std::string& tag, const Attributes& attributes,
                                      const SourceLocation& where, Diagnostics& notices) {
    Diagnostics diagnostics;
    if (tag == "Node" || tag == "include") {
        diagnostics.error(where, node.path(), "<" + tag + "> is not a component; add a child node instead");
        diagnostics.throwIfErrors();
    }
    tinyxml2::XMLDocument doc;
    const std::size_t before = node.components().size(), childrenBefore = node.children().size();
    Loader(diagnostics).addComponent(node, elementAt(doc, tag, attributes, where), where.file);
    // SOFA's XML macros (an unknown tag naming Objects/<tag>.xml) may add several things: take all back on error.
    const auto undo = [&] {
        while (node.components().size() > before)
            node.removeComponent(*node.components().back());
        while (node.children().size() > childrenBefore)
            node.removeChild(*node.children().back());
    };
    finishEdit(diagnostics, notices, undo);
    return node.components().size() > before ? node.components().back().get() : nullptr;
}

void setFieldFromText(Base& object, std::string_view field, std::string_view value, const SourceLocation& where,
                      Diagnostics& notices) {
    Diagnostics diagnostics;
    const auto* component = dynamic_cast<const Component*>(&object);
    const std::string tag = component != nullptr ? component->tag() : std::string("Node");
    Loader(diagnostics).assignField(object, tag, field, value, where);
    finishEdit(diagnostics, notices, [] {}); // a value that does not parse leaves the field as it was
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
