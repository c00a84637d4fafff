#pragma once
/// A node of the scene graph: a named container of components and child nodes
/// that carries context data (time step, gravity) inherited down the tree.

#include <memory>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "framework/core/Base.h"
#include "framework/core/Component.h"
#include "framework/math/Types.h"

namespace flexgraph {

class Node final : public Base {
public:
    explicit Node(std::string name);

    Node* parent() const { return parent_; }
    Node& root();
    const Node& root() const;
    const std::vector<std::unique_ptr<Node>>& children() const { return children_; }
    const std::vector<std::unique_ptr<Component>>& components() const { return components_; }

    /// Adds a child; names must be unique within a node (throws ComponentError).
    /// Names are fixed once added: the node looks its children up by name in a hash table.
    Node& addChild(std::unique_ptr<Node> child);
    /// Adds a component; an unnamed one is named after its tag.
    Component& addComponent(std::unique_ptr<Component> component);

    /// Takes a child or a component out of this node (code that edits a
    /// graph before init: the Python module); nullptr if it is not here.
    std::unique_ptr<Node> removeChild(const Node& child);
    std::unique_ptr<Component> removeComponent(const Component& component);
    Node* child(std::string_view name) const;
    Component* component(std::string_view name) const;

    std::string path() const override;

    /// Context data: the value set on this node or the nearest ancestor that
    /// sets it, else the root default (dt = 0.01 s, gravity = (0, -9.81, 0) m/s^2).
    double dt() const;
    Vec3 gravity() const;
    /// False when this node or an ancestor has activated="false".
    bool isActive() const;

    /// The shortest time step accepted (s). Much shorter steps are mistakes:
    /// the inertia term M / dt^2 of an implicit step then dwarfs any stiffness
    /// below double precision, and 1 / dt^2 overflows below 1.5e-154 s.
    static constexpr double minTimeStep = 1e-12;
    Data<double> d_dt{this, "dt", 0.01, "time step (s), inherited by child nodes",
                      rules::atLeast<double>(minTimeStep, "the inertia M / dt^2 of a shorter step dwarfs any "
                                                          "stiffness below double precision")};
    Data<Vec3> d_gravity{this, "gravity", Vec3(0, -9.81, 0), "gravity acceleration (m/s^2), inherited by child nodes"};
    /// The run's length, on the root node: `flexgraph run` without --steps runs
    /// endTime / dt steps (framework/simulation/RunLength.h).
    Data<double> d_endTime{this, "endTime", 0.0,
                           "on the root node: simulated time of a run (s); flexgraph run without --steps runs "
                           "endTime / dt steps, which must be a whole number",
                           rules::positive<double>()};
    Data<bool> d_animate{this, "animate", false, "SOFA's start-animating flag; runs are driven by 'flexgraph run'"};
    Data<bool> d_activated{this, "activated", true,
                           "when false, this node and its subtree take no part in the simulation"};
    // SOFA's node attributes that change nothing in a flexgraph run; the loader
    // gives a notice when one would have meant something in SOFA.
    Data<double> d_time{this, "time", 0.0,
                        "SOFA's simulation time at the start (s); flexgraph runs start at t = 0, so only 0 is "
                        "accepted",
                        Rule<double>{"= 0", [](const double& t) {
                                         return t == 0 ? std::string()
                                                       : std::string("must be 0: flexgraph runs start at t = 0");
                                     }}};
    Data<std::vector<std::string>> d_tags{this,
                                          "tags",
                                          {},
                                          "SOFA's labels selecting the node for tag-filtered visitors; flexgraph "
                                          "has none: ignored, with a notice"};
    Data<std::vector<std::string>> d_depend{this,
                                            "depend",
                                            {},
                                            "SOFA's initialisation-order hint (components to initialise first); "
                                            "flexgraph initialises each component's dependencies first: ignored, "
                                            "with a notice"};
    Data<bool> d_multiThreadSimulation{this, "multiThreadSimulation", false,
                                       "SOFA's threaded scheduler; ignored, with a notice when true "
                                       "(DefaultAnimationLoop's parallelODESolving runs independent systems in "
                                       "parallel)"};

private:
    /// Lets the name tables be searched with a string_view, without a copy.
    struct NameHash {
        using is_transparent = void;
        std::size_t operator()(std::string_view s) const { return std::hash<std::string_view>{}(s); }
    };
    template <class T>
    using NameTable = std::unordered_map<std::string, T*, NameHash, std::equal_to<>>;

    void checkNameFree(const std::string& name) const;

    Node* parent_ = nullptr;
    std::vector<std::unique_ptr<Node>> children_;
    std::vector<std::unique_ptr<Component>> components_;
    // Name lookups in O(1), so that loading n siblings costs O(n), not O(n^2).
    NameTable<Node> childByName_;
    NameTable<Component> componentByName_;
    std::unordered_map<std::string, int> componentsPerTag_; ///< for naming unnamed components
};

/// Context lookup, as SOFA does it: the components of type T in `start`, else
/// in its parent, and so on up to the root. Returns nullptr when there is none;
/// throws ComponentError when the nearest node holding one holds several,
/// because the choice would then be arbitrary.
template <class T>
T* findInContext(const Node& start, std::string_view what) {
    for (const Node* n = &start; n != nullptr; n = n->parent()) {
        T* found = nullptr;
        std::string names;
        int count = 0;
        for (const auto& c : n->components()) {
            if (auto* t = dynamic_cast<T*>(c.get())) {
                if (count++ == 0)
                    found = t;
                names += (names.empty() ? "" : ", ") + c->name();
            }
        }
        if (count > 1)
            throw ComponentError("node " + n->path() + " has more than one " + std::string(what) + " (" + names +
                                 "); choose one with a link");
        if (found != nullptr)
            return found;
    }
    return nullptr;
}

/// Resolves a component's dependency: the object named by `link` if the scene
/// wrote one, else the context lookup above. Initialises it first. Throws
/// ComponentError naming what is missing.
template <class T>
T& resolveDependency(InitContext& ctx, const Component& self, const Link<T>& link, std::string_view what) {
    T* target = link.get();
    if (target == nullptr)
        target = findInContext<T>(*self.node(), what);
    if (target == nullptr)
        throw ComponentError("no " + std::string(what) + " found in node " + self.node()->path() +
                             " or its ancestors; add one or set '" + link.name() + "'");
    if (auto* component = dynamic_cast<Component*>(target); component != nullptr && component != &self)
        ctx.require(*component);
    return *target;
}

} // namespace flexgraph
