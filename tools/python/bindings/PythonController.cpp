/// Python controllers, SofaPython3's Sofa.Core.Controller:
///     class Push(flexgraph.Controller):
///         def onAnimateBeginEvent(self, event):
///             self.force.force = [0, 0, -event["time"]]
///     node.addObject(Push(name="push"))
/// Each step calls onAnimateBeginEvent before the free motion and
/// onAnimateEndEvent after it, with a dict: type, time (s, at the call), dt
/// (s) and step (steps completed). A callback may read states and set
/// fields; what it raises ends the step and reaches the caller of step().
/// Such a component exists only from Python: a scene file cannot name one
/// (a scene may not run code it brought along).

#include "framework/mechanics/Controller.h"

#include "FieldValues.h"

namespace flexgraph::python {

namespace {

class PythonController final : public Controller {
public:
    explicit PythonController(py::object target)
        : target_(std::move(target)) {}

    ~PythonController() override {
        py::gil_scoped_acquire gil; // the last reference may go while C++ unwinds a scene
        target_ = py::object();
    }

    void onBeginStep(const StepInfo& info) override { call("onAnimateBeginEvent", "AnimateBeginEvent", info); }
    void onEndStep(const StepInfo& info) override { call("onAnimateEndEvent", "AnimateEndEvent", info); }

private:
    void call(const char* method, const char* type, const StepInfo& info) {
        py::gil_scoped_acquire gil;
        py::dict event;
        event["type"] = type;
        event["time"] = info.time;
        event["dt"] = info.dt;
        event["step"] = info.step;
        target_.attr(method)(event);
    }

    py::object target_;
};

} // namespace

py::object addController(const NodeHandle& h, const py::object& controller) {
    const py::object base = py::module_::import("flexgraph").attr("Controller");
    if (!py::isinstance(controller, base))
        throwUsage("addObject takes a component's tag (a string) or a flexgraph.Controller, not a " +
                   py::str(py::type::of(controller).attr("__name__")).cast<std::string>());
    h.scene->requireEditable(true);
    auto component = std::make_unique<PythonController>(controller);
    component->setName(py::str(controller.attr("name")).cast<std::string>());
    component->setLocation(callerLocation());
    Component* added = nullptr;
    try {
        added = &h.node->addComponent(std::move(component));
    } catch (const ComponentError& e) {
        throw SceneError(callerLocation(), h.node->path(), e.what());
    }
    return py::cast(ObjectHandle{h.scene, added});
}

} // namespace flexgraph::python
