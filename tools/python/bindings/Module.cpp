/// flexgraph's Python module (_flexgraph, re-exported by the flexgraph
/// package): scenes loaded or built from Python, their fields as numbers and
/// numpy arrays, and their simulations stepped. docs/python.md shows how.

#include "components/BuiltinComponents.h"
#include "framework/io/SceneLoader.h"

#include "FieldValues.h"

namespace flexgraph::python {

namespace {

NodeHandle load(const std::string& path) {
    Diagnostics notices;
    auto root = loadScene(path, notices);
    emitNotices(notices);
    auto scene = std::make_shared<Scene>(std::move(root));
    return {scene, &scene->root()};
}

NodeHandle loads(const std::string& xml, const std::string& name) {
    Diagnostics notices;
    auto root = loadSceneFromText(xml, name, notices);
    emitNotices(notices);
    auto scene = std::make_shared<Scene>(std::move(root));
    return {scene, &scene->root()};
}

} // namespace

} // namespace flexgraph::python

PYBIND11_MODULE(_flexgraph, m) {
    namespace fp = flexgraph::python;
    m.doc() = "flexgraph: SOFA-style scene-graph simulation of deformable objects";
    // Links the component library explicitly, so that its components register (BuiltinComponents.h).
    m.attr("_component_variants") = flexgraph::builtinComponentCount();
    fp::bindErrors(m);
    fp::bindGraph(m);
    fp::bindSimulation(m);
    fp::bindPlanning(m);
    m.def("load", &fp::load, pybind11::arg("path"), "Loads a scene file; returns its root node");
    m.def("loads", &fp::loads, pybind11::arg("xml"), pybind11::arg("name") = "<string>",
          "Loads a scene from XML text; `name` names it in messages and anchors relative paths");
}
