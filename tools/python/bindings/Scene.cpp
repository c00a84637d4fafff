#include "Scene.h"

#include <frameobject.h>

namespace flexgraph::python {

Simulation& Scene::makeSimulation() {
    if (simulation_ != nullptr)
        throwUsage("this scene already has a Simulation; a graph is simulated once (load it again for another run)");
    simulation_ = std::make_unique<Simulation>(std::move(root_));
    return *simulation_;
}

void Scene::requireEditable(bool structure) const {
    if (stepping_ && std::this_thread::get_id() != steppingThread_)
        throwUsage("the scene is being stepped in another thread; its fields are read-only until the step ends");
    if (structure && stepping_)
        throwUsage("nodes and objects cannot be added while the scene is stepped");
    if (structure && simulation_ != nullptr && simulation_->initialized())
        throwUsage("the simulation is initialised: nodes and objects are added before Simulation.init()");
}

SourceLocation callerLocation() {
    PyFrameObject* frame = PyEval_GetFrame();
    if (frame == nullptr)
        return {"<python>", 0};
    PyCodeObject* code = PyFrame_GetCode(frame);
    const std::string file = py::str(reinterpret_cast<PyObject*>(code->co_filename)).cast<std::string>();
    const int line = PyFrame_GetLineNumber(frame);
    Py_DECREF(code);
    return {file, line};
}

} // namespace flexgraph::python
