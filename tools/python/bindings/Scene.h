#pragma once
/// The Python module's ownership model. A Scene owns one scene graph: its
/// root node until a Simulation takes it, then the Simulation. Every Python
/// handle (node, object, field, array view) holds a shared_ptr to its Scene,
/// so a graph lives as long as anything in Python still refers to it, and no
/// handle can outlive what it points to.

#include <memory>
#include <optional>
#include <pybind11/pybind11.h>
#include <string>
#include <thread>
#include <vector>

#include "framework/core/Node.h"
#include "framework/simulation/Simulation.h"

namespace flexgraph {
class Renderer;
}

namespace flexgraph::python {

namespace py = pybind11;

class Scene {
public:
    explicit Scene(std::unique_ptr<Node> root)
        : root_(std::move(root)) {}

    Node& root() { return simulation_ != nullptr ? simulation_->root() : *root_; }
    /// Moves the graph into its Simulation; once only.
    Simulation& makeSimulation();
    Simulation* simulation() { return simulation_.get(); }
    bool initialized() const { return simulation_ != nullptr && simulation_->initialized(); }

    /// While a step runs (the GIL released), fields are read-only but for
    /// the stepping thread itself: its Python controllers may set them.
    void setStepping(bool s) {
        stepping_ = s;
        steppingThread_ = std::this_thread::get_id();
    }
    /// Raises flexgraph.UsageError when the graph is being stepped, or
    /// (`structure`) when it is compiled and nodes or objects may no longer
    /// be added.
    void requireEditable(bool structure) const;

private:
    std::unique_ptr<Node> root_;
    std::unique_ptr<Simulation> simulation_;
    bool stepping_ = false;
    std::thread::id steppingThread_;
};

using ScenePtr = std::shared_ptr<Scene>;

/// A node or component of a scene, as Python sees it.
struct NodeHandle {
    ScenePtr scene;
    Node* node;
};
struct ObjectHandle {
    ScenePtr scene;
    Component* component;
};

/// A step's SceneError, raised as flexgraph.SolverError.
struct SolverFailure {
    SceneError error;
};
/// A Python value that a field cannot take, raised as flexgraph.FieldError.
struct FieldFailure {
    SceneError error;
};

/// The caller's Python file and line, for messages about what it built.
SourceLocation callerLocation();

/// Registers the exception types (flexgraph.Error, SceneError, SolverError,
/// UsageError) and the translation of C++ errors into them.
void bindErrors(py::module_& m);
/// Raises flexgraph.UsageError.
[[noreturn]] void throwUsage(const std::string& message);

/// node.addObject(controller): a flexgraph.Controller's callbacks in the node.
py::object addController(const NodeHandle& node, const py::object& controller);

/// Simulation.replay: the hands follow `trajectory` (as plan() returns, or a trajectory file's path).
void replay(Simulation& simulation, const py::object& trajectory);
/// Simulation.render: the current state through `camera` (default: the first; none: a framing view).
py::object render(const Simulation& simulation, Renderer& renderer, const std::optional<std::string>& camera);

void bindGraph(py::module_& m);
void bindPlanning(py::module_& m);
void bindSimulation(py::module_& m);

} // namespace flexgraph::python
