/// The scene graph in Python, in SofaPython3's shapes:
///     root = flexgraph.Node("root", dt=0.01, gravity=[0, 0, -9.81])
///     ring = root.addChild("ring")
///     dofs = ring.addObject("MechanicalObject", name="dofs", position=array)
///     root["ring.dofs"].position, root.ring.dofs.findData("position").value
/// Nodes and objects are built with a scene file's rules (SceneLoader.h:
/// addNodeFromAttributes, addComponentFromAttributes), so a misspelled tag
/// or field, or a bad value, raises what `flexgraph check` would report,
/// located at the caller's Python line.

#include <pybind11/stl.h>

#include "framework/core/ObjectFactory.h"
#include "framework/core/Text.h"
#include "framework/io/SceneLoader.h"

#include "FieldValues.h"

namespace flexgraph::python {

namespace {

/// A field handle: SofaPython3's Data.
struct FieldHandle {
    ScenePtr scene;
    BaseData* field;
};

Attributes attributesOf(const py::kwargs& kwargs, const Base* context) {
    Attributes out;
    for (const auto& [key, value] : kwargs) {
        const std::string name = key.cast<std::string>();
        const BaseData* field = context != nullptr ? context->findField(name) : nullptr;
        if (field != nullptr)
            out.emplace_back(name, valueText(value, targetOf(*field)));
        else if (py::isinstance<py::str>(value))
            out.emplace_back(name, value.cast<std::string>());
        else
            out.emplace_back(name, py::str(value).cast<std::string>()); // the loader then names the unknown field
    }
    return out;
}

/// The value text of each keyword for a component about to be created
/// (`path`): formatted by their Python type, the loader then checks them.
Attributes attributesForNew(const py::kwargs& kwargs, const std::string& path) {
    Attributes out;
    for (const auto& [key, value] : kwargs) {
        const std::string name = key.cast<std::string>();
        out.emplace_back(name, valueText(value, FieldTarget{path, name, ""}));
    }
    return out;
}

BaseData& requireField(Base& object, const std::string& name) {
    BaseData* field = object.findField(name);
    if (field == nullptr)
        throw SceneError(callerLocation(), object.path(),
                         "no field " + text::quoted(name) + text::suggestion(name, object.fieldNames()));
    return *field;
}

py::dict describe(const BaseData& f) {
    py::dict d;
    d["name"] = f.name();
    d["type"] = f.typeName();
    d["help"] = f.help();
    d["default"] = f.defaultText();
    d["rule"] = f.ruleText();
    d["output"] = f.kind() == BaseData::Kind::Output;
    d["link"] = f.asLink() != nullptr;
    return d;
}

py::list fieldDescriptions(const Base& object) {
    py::list out;
    for (const BaseData* f : object.fields())
        out.append(describe(*f));
    return out;
}

/// "ring.dofs" or "ring/dofs": a child node or object, from `node`.
py::object lookUp(const NodeHandle& start, const std::string& path) {
    Node* node = start.node;
    const char separator = path.find('/') != std::string::npos ? '/' : '.';
    std::vector<std::string> parts;
    for (std::size_t begin = 0;;) {
        const std::size_t end = path.find(separator, begin);
        parts.push_back(path.substr(begin, end - begin));
        if (end == std::string::npos)
            break;
        begin = end + 1;
    }
    for (std::size_t i = 0; i < parts.size(); ++i) {
        const std::string& part = parts[i];
        if (Node* child = node->child(part)) {
            node = child;
            continue;
        }
        if (Component* c = node->component(part); c != nullptr && i + 1 == parts.size())
            return py::cast(ObjectHandle{start.scene, c});
        throw py::key_error(start.node->path() + " has no node or object at " + text::quoted(path));
    }
    return py::cast(NodeHandle{start.scene, node});
}

py::object nodeAttribute(const NodeHandle& h, const std::string& name) {
    if (BaseData* f = h.node->findField(name))
        return fieldValue(*f, h.scene);
    if (Node* child = h.node->child(name))
        return py::cast(NodeHandle{h.scene, child});
    if (Component* c = h.node->component(name))
        return py::cast(ObjectHandle{h.scene, c});
    throw py::attribute_error(h.node->path() + " has no field, child or object " + text::quoted(name));
}

NodeHandle newRoot(const std::string& name, const py::kwargs& kwargs) {
    auto scene = std::make_shared<Scene>(std::make_unique<Node>(name));
    Node& root = scene->root();
    root.setLocation(callerLocation());
    Diagnostics notices;
    for (const auto& [field, text] : attributesOf(kwargs, &root))
        setFieldFromText(root, field, text, callerLocation(), notices);
    emitNotices(notices);
    return {scene, &root};
}

NodeHandle addChild(const NodeHandle& h, const std::string& name, const py::kwargs& kwargs) {
    h.scene->requireEditable(true);
    Attributes attributes{{"name", name}};
    const Node probe("probe"); // a node's fields, to format the values
    for (auto& a : attributesOf(kwargs, &probe))
        attributes.push_back(std::move(a));
    Diagnostics notices;
    Node& child = addNodeFromAttributes(*h.node, attributes, callerLocation(), notices);
    emitNotices(notices);
    return {h.scene, &child};
}

py::object addObject(const NodeHandle& h, const std::string& tag, const py::kwargs& kwargs) {
    h.scene->requireEditable(true);
    Diagnostics notices;
    const std::string path =
        h.node->path() + "/" + (kwargs.contains("name") ? py::str(kwargs["name"]).cast<std::string>() : tag);
    Component* c = addComponentFromAttributes(*h.node, tag, attributesForNew(kwargs, path), callerLocation(), notices);
    emitNotices(notices);
    return c == nullptr ? py::none() : py::cast(ObjectHandle{h.scene, c});
}

void bindNode(py::module_& m) {
    py::class_<NodeHandle>(m, "Node", "A node of a scene graph (SofaPython3's Sofa.Core.Node)")
        .def(py::init(&newRoot), py::arg("name") = "root",
             "A new scene's root node; keywords set its fields (dt, gravity, ...)")
        .def_property_readonly("name", [](const NodeHandle& h) { return h.node->name(); })
        .def("getPathName", [](const NodeHandle& h) { return h.node->path(); })
        .def("addChild", &addChild, py::arg("name"), "Adds a child node; keywords set its fields")
        .def("addObject", &addObject, py::arg("type"),
             "Adds a component by its XML tag; keywords are its attributes, as in a scene file")
        .def("addObject", &addController, py::arg("controller"), "Adds a flexgraph.Controller")
        .def("getChild",
             [](const NodeHandle& h, const std::string& n) -> py::object {
                 Node* c = h.node->child(n);
                 return c != nullptr ? py::cast(NodeHandle{h.scene, c}) : py::none();
             })
        .def("getObject",
             [](const NodeHandle& h, const std::string& n) -> py::object {
                 Component* c = h.node->component(n);
                 return c != nullptr ? py::cast(ObjectHandle{h.scene, c}) : py::none();
             })
        .def_property_readonly("children",
                               [](const NodeHandle& h) {
                                   std::vector<NodeHandle> out;
                                   for (const auto& c : h.node->children())
                                       out.push_back({h.scene, c.get()});
                                   return out;
                               })
        .def_property_readonly("objects",
                               [](const NodeHandle& h) {
                                   std::vector<ObjectHandle> out;
                                   for (const auto& c : h.node->components())
                                       out.push_back({h.scene, c.get()});
                                   return out;
                               })
        .def("__getitem__", &lookUp)
        .def("__getattr__", &nodeAttribute)
        .def("__setattr__", [](const NodeHandle& h, const std::string& name,
                               const py::object& value) { setFieldValue(requireField(*h.node, name), value, h.scene); })
        .def("findData",
             [](const NodeHandle& h, const std::string& name) {
                 return FieldHandle{h.scene, &requireField(*h.node, name)};
             })
        .def("getDataFields", [](const NodeHandle& h) { return fieldDescriptions(*h.node); })
        .def("__eq__", [](const NodeHandle& a, const NodeHandle& b) { return a.node == b.node; })
        .def("__hash__", [](const NodeHandle& h) { return std::hash<const void*>{}(h.node); })
        .def("__repr__", [](const NodeHandle& h) { return "<flexgraph.Node " + h.node->path() + ">"; });
}

void bindObject(py::module_& m) {
    py::class_<ObjectHandle>(m, "Object", "A component of a scene graph (SofaPython3's Sofa.Core.Object)")
        .def_property_readonly("name", [](const ObjectHandle& h) { return h.component->name(); })
        .def("getPathName", [](const ObjectHandle& h) { return h.component->path(); })
        .def("getClassName", [](const ObjectHandle& h) { return h.component->tag(); })
        .def("getTemplateName", [](const ObjectHandle& h) { return h.component->templateName(); })
        .def("__getattr__",
             [](const ObjectHandle& h, const std::string& name) {
                 BaseData* f = h.component->findField(name);
                 if (f == nullptr)
                     throw py::attribute_error(h.component->path() + " has no field " + text::quoted(name) +
                                               text::suggestion(name, h.component->fieldNames()));
                 return fieldValue(*f, h.scene);
             })
        .def("__setattr__",
             [](const ObjectHandle& h, const std::string& name, const py::object& value) {
                 setFieldValue(requireField(*h.component, name), value, h.scene);
             })
        .def("findData",
             [](const ObjectHandle& h, const std::string& name) {
                 return FieldHandle{h.scene, &requireField(*h.component, name)};
             })
        .def("getDataFields", [](const ObjectHandle& h) { return fieldDescriptions(*h.component); })
        .def("__eq__", [](const ObjectHandle& a, const ObjectHandle& b) { return a.component == b.component; })
        .def("__hash__", [](const ObjectHandle& h) { return std::hash<const void*>{}(h.component); })
        .def("__repr__", [](const ObjectHandle& h) {
            return "<flexgraph.Object " + h.component->tag() + " " + h.component->path() + ">";
        });
}

void bindField(py::module_& m) {
    py::class_<FieldHandle>(m, "Data", "A field of a node or object (SofaPython3's Sofa.Core.Data)")
        .def_property_readonly("name", [](const FieldHandle& h) { return h.field->name(); })
        .def_property(
            "value", [](const FieldHandle& h) { return fieldValue(*h.field, h.scene); },
            [](const FieldHandle& h, const py::object& v) { setFieldValue(*h.field, v, h.scene); })
        .def_property_readonly("help", [](const FieldHandle& h) { return h.field->help(); })
        .def_property_readonly("typeName", [](const FieldHandle& h) { return h.field->typeName(); })
        .def("getValueString", [](const FieldHandle& h) { return h.field->text(); })
        .def("getLinkPath", [](const FieldHandle& h) { return h.field->linkText(); })
        .def("isSet", [](const FieldHandle& h) { return h.field->isSet(); })
        .def("describe", [](const FieldHandle& h) { return describe(*h.field); })
        .def("__repr__", [](const FieldHandle& h) {
            return "<flexgraph.Data " + h.field->owner()->path() + "." + h.field->name() + ">";
        });
}

/// Every registered component: its tag, template, description and fields.
py::list components() {
    py::list out;
    const ObjectFactory& factory = ObjectFactory::instance();
    for (std::size_t i = 0; i < factory.entryCount(); ++i) {
        const ObjectFactory::Entry& entry = factory.entry(i);
        const auto component = factory.create(entry);
        py::dict d;
        d["name"] = entry.info.tag;
        d["template"] = entry.info.templateName;
        d["description"] = entry.info.description;
        d["aliases"] = entry.info.aliases;
        d["origin"] = entry.info.origin;
        d["fields"] = fieldDescriptions(*component);
        out.append(d);
    }
    return out;
}

} // namespace

void bindGraph(py::module_& m) {
    bindNode(m);
    bindObject(m);
    bindField(m);
    m.def("components", &components, "Every component flexgraph knows, with its fields (as `flexgraph doc`)");
}

} // namespace flexgraph::python
