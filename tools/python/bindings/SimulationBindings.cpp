/// flexgraph.Simulation: a scene's run, as the command line's `run` does it.
///     sim = flexgraph.Simulation(root)
///     sim.init(); sim.step(10); sim.time; sim.summary()
/// A step releases the GIL: Python threads can run independent simulations
/// in parallel (each scene is touched by one thread at a time: a second
/// thread's call on a scene being stepped raises UsageError).

#include <chrono>
#include <optional>
#include <pybind11/stl.h>

#include <nlohmann/json.hpp>

#include "framework/core/Messages.h"
#include "framework/io/RunSummary.h"
#include "framework/render/Renderer.h"

#include "FieldValues.h"

namespace flexgraph::python {

namespace {

class PySimulation {
public:
    PySimulation(const NodeHandle& root, const std::optional<std::string>& output)
        : scene_(root.scene) {
        if (root.node != &scene_->root())
            throwUsage("a Simulation runs a whole scene: give it the root node, not " + root.node->path());
        simulation_ = &scene_->makeSimulation();
        if (output)
            simulation_->setOutputDirectory(*output);
    }

    void init() {
        scene_->requireEditable(false);
        if (simulation_->initialized())
            throwUsage("the simulation is already initialised");
        simulation_->init();
        for (const Diagnostic& d : simulation_->notices())
            messages::emit(d);
    }

    void step(long n) {
        if (!simulation_->initialized())
            throwUsage("call init() before step()");
        if (n < 0)
            throwUsage("step(n) needs n >= 0");
        scene_->requireEditable(false);
        scene_->setStepping(true);
        const auto start = std::chrono::steady_clock::now();
        try {
            py::gil_scoped_release release;
            for (long i = 0; i < n; ++i)
                simulation_->step();
        } catch (const SceneError& e) {
            scene_->setStepping(false);
            throw SolverFailure{e};
        } catch (...) {
            scene_->setStepping(false);
            throw;
        }
        scene_->setStepping(false);
        wallSeconds_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    }

    /// summary.json's contents, as a dict.
    py::object summary() const {
        if (!simulation_->initialized())
            throwUsage("call init() before summary()");
        const std::string json =
            runSummaryJson(*simulation_, {.scene = scene_->root().location().file, .wallSeconds = wallSeconds_});
        return py::module_::import("json").attr("loads")(json);
    }

    void replayTrajectory(const py::object& trajectory) { replay(*simulation_, trajectory); }

    py::object renderFrame(const std::optional<std::string>& camera, int supersample) {
        if (renderer_ == nullptr || rendererSupersample_ != supersample) {
            renderer_ = std::make_unique<Renderer>(supersample);
            rendererSupersample_ = supersample;
        }
        return render(*simulation_, *renderer_, camera);
    }

    NodeHandle root() const { return {scene_, &scene_->root()}; }
    double time() const { return simulation_->time(); }
    double dt() const { return simulation_->dt(); }
    long steps() const { return simulation_->statistics().steps; }
    bool initialized() const { return simulation_->initialized(); }

private:
    ScenePtr scene_;
    Simulation* simulation_;
    double wallSeconds_ = 0;
    std::unique_ptr<Renderer> renderer_; ///< its off-screen context, made at the first render
    int rendererSupersample_ = 0;
};

} // namespace

void bindSimulation(py::module_& m) {
    py::class_<PySimulation>(m, "Simulation", "A scene's run: init(), then step(n)")
        .def(py::init<const NodeHandle&, const std::optional<std::string>&>(), py::arg("root"),
             py::arg("output") = py::none(),
             "`output`: the folder where exporters write (VTKExporter, ...); None writes no files")
        .def("init", &PySimulation::init, "Resolves links, initialises every component and compiles the graph")
        .def("step", &PySimulation::step, py::arg("n") = 1, "Advances n time steps (the GIL is released)")
        .def("summary", &PySimulation::summary, "The run's summary.json, as a dict")
        .def("replay", &PySimulation::replayTrajectory, py::arg("trajectory"),
             "Before the first step: the hands follow a planned trajectory (plan()'s, or a file's path)")
        .def("render", &PySimulation::renderFrame, py::arg("camera") = py::none(), py::arg("supersample") = 1,
             "The current state as an H x W x 3 uint8 array, through a camera of the scene (default: its first; "
             "without one, a 1280 x 720 view framing the scene)")
        .def_property_readonly("root", &PySimulation::root)
        .def_property_readonly("time", &PySimulation::time, "simulated time (s)")
        .def_property_readonly("dt", &PySimulation::dt, "time step (s)")
        .def_property_readonly("steps", &PySimulation::steps, "steps run so far")
        .def_property_readonly("initialized", &PySimulation::initialized);
}

} // namespace flexgraph::python
