/// RequiredPlugin: names the plugins a scene needs. SOFA's own module names
/// (Sofa.Component.Mass, ...) are satisfied by flexgraph's built-in
/// components; any other name must be a flexgraph plugin.

#include "framework/simulation/RequiredPlugin.h"

#include "framework/core/ObjectFactory.h"

namespace flexgraph {

bool isSofaModuleName(std::string_view name) {
    return name == "Sofa" || name.rfind("Sofa.", 0) == 0 || name == "SofaComponentAll" ||
           name.rfind("SofaBase", 0) == 0 || name.rfind("SofaGeneral", 0) == 0 || name.rfind("SofaCommon", 0) == 0 ||
           name == "SofaOpenglVisual" || name == "SofaSparseSolver" || name == "SofaImplicitOdeSolver" ||
           name == "SofaBoundaryCondition" || name == "SofaSimpleFem" || name == "SofaDeformable" ||
           name == "SofaMiscForceField" || name == "SofaEngine" || name == "SofaLoader" || name == "SofaExporter" ||
           name == "SofaTopologyMapping" || name == "SofaMeshCollision" || name == "SofaRigid" || name == "SofaMiscFem";
}

std::vector<std::string> RequiredPlugin::requestedNames() const {
    if (d_pluginName.isSet())
        return d_pluginName.value();
    return {name()};
}

void RequiredPlugin::parsed(Diagnostics& diagnostics) {
    for (const std::string& plugin : requestedNames()) {
        if (isSofaModuleName(plugin)) {
            diagnostics.notice(location(), path(),
                               "'" + plugin + "' is a SOFA module; flexgraph's built-in components stand in for it");
            continue;
        }
        diagnostics.error(location(), path(),
                          "plugin '" + plugin +
                              "' not found: it is neither a SOFA module name nor a "
                              "flexgraph plugin available to this build");
    }
}

namespace {
const bool registered = registerComponent<RequiredPlugin>(
    {.tag = "RequiredPlugin",
     .description = "Declares a plugin the scene needs; SOFA module names are satisfied by built-ins"});
} // namespace

} // namespace flexgraph
