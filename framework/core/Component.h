#pragma once
/// A component: one object in a node of the scene graph (SOFA's BaseObject).
///
/// Life cycle: the factory creates it, the loader sets its fields, `init`
/// resolves what it needs from the graph and validates, then `compileInto`
/// declares its roles (state, force field, mass, ...) to the flat mechanical
/// system. Components never walk the graph after init.

#include <string>

#include "framework/core/Base.h"
#include "framework/core/Link.h"

namespace flexgraph {

class Node;
class SystemBuilder;
struct ComponentInfo;

/// What a component may ask of the framework during init.
class InitContext {
public:
    virtual ~InitContext() = default;
    /// Initialises `other` now if it is not yet (components may be declared in any order).
    virtual void require(class Component& other) = 0;
    /// Records a notice or warning for the scene author.
    virtual Diagnostics& diagnostics() = 0;
};

class Component : public Base {
public:
    Component() = default;

    Node* node() const { return node_; }
    std::string path() const override;

    /// The XML tag and template that created this component ("UniformMass", "Vec3d").
    const std::string& tag() const { return tag_; }
    const std::string& templateName() const { return templateName_; }

    /// Called by the loader once the attributes are set, before later tags are
    /// read (RequiredPlugin loads its plugins here). Report problems to `diagnostics`.
    virtual void parsed(Diagnostics& diagnostics) { (void)diagnostics; }
    /// Resolves links and context lookups, checks the fields. Throw ComponentError on bad input.
    virtual void init(InitContext& ctx) { (void)ctx; }
    /// Declares the component's roles to the system being compiled.
    virtual void compileInto(SystemBuilder& builder) { (void)builder; }
    /// Called when code writes `field` after init (the Python module: between
    /// steps, or from a controller at a step's start or end). Returns true
    /// once the component evaluates with the new value; false (the default)
    /// when it reads that field at init only: the write is then refused, so
    /// that no change is silently without effect. Throw ComponentError for a
    /// value the running component cannot take.
    virtual bool applyFieldChange(const BaseData& field) {
        (void)field;
        return false;
    }

    /// A file path from the scene, resolved along the data search path
    /// (DataSearchPath.h: beside the scene file that declared this component,
    /// then FLEXGRAPH_DATA_PATH, then share/ and examples/ of its folder and
    /// ancestors). Throws ComponentError listing the folders tried when no
    /// candidate exists.
    std::string resolveFile(const FilePath& file) const;

    Data<bool> d_printLog{this, "printLog", false, "print this component's progress messages"};
    Data<std::vector<std::string>> d_tags{this, "tags", {}, "labels of the subsets the object belongs to"};

private:
    friend class Node;
    friend class ObjectFactory;
    Node* node_ = nullptr;
    std::string tag_;
    std::string templateName_;
};

} // namespace flexgraph
