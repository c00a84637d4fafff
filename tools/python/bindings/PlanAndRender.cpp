/// Planning, replay and rendering from Python, as `flexgraph plan`,
/// `flexgraph run --trajectory` and `flexgraph run --snapshots` do them:
///     result = flexgraph.plan(flexgraph.load("scenes/paper/oring_tetra_plan.xml"))
///     sim = flexgraph.Simulation(flexgraph.load("scenes/paper/oring_tetra_replay.xml"))
///     sim.init(); sim.replay(result["trajectory"]); sim.step(200)
///     image = sim.render()          # H x W x 3 uint8, the first camera's view
/// A trajectory is a list of hands, each a dict: hand (name), template
/// ("Vec3d" or "Rigid3d"), times (n,) in s, poses (n, 7): x y z qx qy qz qw.

#include <cstring>
#include <memory>
#include <optional>
#include <pybind11/numpy.h>

#include <nlohmann/json.hpp>

#include "components/controller/TrajectoryReplay.h"
#include "components/planner/Planner.h"
#include "components/trajectory/TrajectoryFile.h"
#include "framework/render/Renderer.h"
#include "framework/render/SnapshotRecorder.h"
#include "framework/render/VisualModel.h"

#include "FieldValues.h"

namespace flexgraph::python {

namespace {

py::object fromJson(const nlohmann::json& j) {
    return py::module_::import("json").attr("loads")(j.dump());
}

py::list trajectoryToPython(const std::vector<Keyframes>& hands) {
    py::list out;
    for (const Keyframes& k : hands) {
        py::array_t<double> times(static_cast<py::ssize_t>(k.times.size()));
        py::array_t<double> poses({static_cast<py::ssize_t>(k.poses.size()), py::ssize_t{7}});
        for (std::size_t i = 0; i < k.times.size(); ++i)
            times.mutable_at(static_cast<py::ssize_t>(i)) = k.times[i];
        for (std::size_t i = 0; i < k.poses.size(); ++i) {
            const Rigid3& p = k.poses[i];
            const double values[7] = {p.center.x(),      p.center.y(),      p.center.z(),     p.orientation.x(),
                                      p.orientation.y(), p.orientation.z(), p.orientation.w()};
            for (int c = 0; c < 7; ++c)
                poses.mutable_at(static_cast<py::ssize_t>(i), c) = values[c];
        }
        py::dict hand;
        hand["hand"] = k.hand;
        hand["template"] = kindName(k.kind);
        hand["times"] = times;
        hand["poses"] = poses;
        out.append(hand);
    }
    return out;
}

Keyframes handFromPython(const py::handle& item) {
    const py::dict hand = py::reinterpret_borrow<py::dict>(item);
    Keyframes k;
    k.hand = hand["hand"].cast<std::string>();
    const std::string kind = hand.contains("template") ? hand["template"].cast<std::string>() : "Rigid3d";
    if (kind != "Vec3d" && kind != "Rigid3d")
        throwUsage("hand '" + k.hand + "': template must be Vec3d or Rigid3d, not " + kind);
    k.kind = kind == "Vec3d" ? StateKind::Vec3 : StateKind::Rigid3;
    const auto times = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(hand["times"]);
    const auto poses = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(hand["poses"]);
    if (!times || times.ndim() != 1 || !poses || poses.ndim() != 2 || poses.shape(1) != 7 ||
        poses.shape(0) != times.shape(0))
        throwUsage("hand '" + k.hand + "': times must be (n,) and poses (n, 7) numbers (x y z qx qy qz qw)");
    for (py::ssize_t i = 0; i < times.shape(0); ++i) {
        k.times.push_back(times.at(i));
        Rigid3 p;
        p.center = Vec3(poses.at(i, 0), poses.at(i, 1), poses.at(i, 2));
        p.orientation = Quat(poses.at(i, 6), poses.at(i, 3), poses.at(i, 4), poses.at(i, 5));
        k.poses.push_back(p);
    }
    if (const std::string why = keyframeProblem(k); !why.empty())
        throwUsage("hand '" + k.hand + "': " + why);
    return k;
}

std::vector<Keyframes> trajectoryFromPython(const py::object& trajectory, std::string& source) {
    if (py::isinstance<py::str>(trajectory)) {
        source = trajectory.cast<std::string>();
        return readTrajectoryFile(source);
    }
    source = "<python trajectory>";
    std::vector<Keyframes> hands;
    for (const py::handle item : trajectory)
        hands.push_back(handFromPython(item));
    return hands;
}

/// The scene's planner: the one in its root node, as `flexgraph plan` finds it.
Planner& rootPlanner(Simulation& sim) {
    Planner* found = nullptr;
    for (const auto& c : sim.root().components())
        if (auto* p = dynamic_cast<Planner*>(c.get())) {
            if (found != nullptr)
                throw SceneError(p->location(), p->path(), "the root node has two planners; keep one");
            found = p;
        }
    if (found == nullptr)
        throw SceneError(sim.root().location(), sim.root().path(),
                         "no planner in the root node (e.g. <ChompPlanner hands=\"...\"/>)");
    return *found;
}

py::dict plan(const NodeHandle& root) {
    if (root.node != &root.scene->root())
        throwUsage("plan() takes a scene's root node, not " + root.node->path());
    Simulation& sim = root.scene->makeSimulation();
    sim.init();
    Planner& planner = rootPlanner(sim);
    PlanResult result;
    {
        py::gil_scoped_release release;
        result = planner.plan(const_cast<CompiledScene&>(sim.compiled()));
    }
    py::dict out;
    out["converged"] = result.converged;
    out["failure"] = result.failure;
    out["trajectory"] = trajectoryToPython(result.trajectory);
    out["report"] = fromJson(result.report);
    return out;
}

void saveTrajectory(const py::object& trajectory, const std::string& path) {
    std::string source;
    const std::vector<Keyframes> hands = trajectoryFromPython(trajectory, source);
    checkTrajectoryFileName(path);
    writeTrajectoryFile(path, hands);
}

} // namespace

void replay(Simulation& sim, const py::object& trajectory) {
    if (!sim.initialized())
        throwUsage("call init() before replay()");
    if (sim.statistics().steps > 0)
        throwUsage("replay() replaces the hands' trajectories before the first step");
    std::string source;
    const std::vector<Keyframes> hands = trajectoryFromPython(trajectory, source);
    try {
        replaceHandTrajectories(sim, source, hands);
    } catch (const std::runtime_error& e) {
        throw ComponentError(e.what());
    }
}

py::object render(const Simulation& sim, Renderer& renderer, const std::optional<std::string>& camera) {
    if (!sim.initialized())
        throwUsage("call init() before render()");
    const CompiledScene& compiled = sim.compiled();
    if (compiled.visualModels.empty())
        throwUsage("the scene has no visual model to draw (OglModel, BeamTubeModel, ObstacleModel, HandModel, ...)");
    const RenderCamera* chosen = compiled.cameras.empty() ? nullptr : compiled.cameras.front();
    if (camera) {
        chosen = nullptr;
        for (const RenderCamera* c : compiled.cameras)
            if (c->name() == *camera || c->path() == *camera)
                chosen = c;
        if (chosen == nullptr)
            throwUsage("no camera '" + *camera + "' in the scene");
    }
    const RenderScene scene = gatherRenderScene(sim);
    Image image;
    {
        py::gil_scoped_release release;
        image = renderer.render(scene, snapshotView(scene, chosen));
    }
    py::array_t<std::uint8_t> out({image.height, image.width, 3});
    std::memcpy(out.mutable_data(), image.rgb.data(), image.rgb.size());
    return out;
}

void bindPlanning(py::module_& m) {
    m.def("plan", &plan, py::arg("root"),
          "Initialises the scene and runs the planner in its root node, as `flexgraph plan`: returns a dict "
          "with converged, failure, trajectory (a list of hands: hand, template, times (n,), poses (n, 7)) and "
          "report");
    m.def("save_trajectory", &saveTrajectory, py::arg("trajectory"), py::arg("path"),
          "Writes a trajectory (as plan() returns) to a .json or .csv trajectory file");
}

} // namespace flexgraph::python
