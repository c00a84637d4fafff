#pragma once
/// The Python module's ownership model. A Scene owns one scene graph: its
/// root node until a Simulation takes it, then the Simulation. Every Python
/// handle (node, object, field, array view) holds a shared_ptr to its Scene,
/// so a graph lives as long as anything in Python still refers to it, and no
/// handle can outlive what it points to.

#include <memory>
#include <mutex>
#include <pybind11/pybind11.h>
#include <string>
#include <vector>

#include "framework/core/Node.h"
#include "framework/simulation/Simulation.h"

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

    /// True while a step runs (the GIL released): fields are then read-only.
    bool stepping() const { return stepping_; }
    void setStepping(bool s) { stepping_ = s; }
    /// Raises flexgraph.UsageError when the graph is being stepped, or
    /// (`structure`) when it is compiled and nodes or objects may no longer
    /// be added.
    void requireEditable(bool structure) const;

    /// Keeps a field's old storage alive when an assignment replaces it, so
    /// that numpy views taken earlier stay readable (they show the old values).
    template <class T>
    void retire(T&& old) {
        retired_.push_back(std::make_shared<std::decay_t<T>>(std::forward<T>(old)));
    }

private:
    std::unique_ptr<Node> root_;
    std::unique_ptr<Simulation> simulation_;
    std::vector<std::shared_ptr<void>> retired_;
    bool stepping_ = false;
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

void bindFields(py::module_& m);
void bindGraph(py::module_& m);
void bindSimulation(py::module_& m);

} // namespace flexgraph::python
