/// RequiredPlugin: names the plugins a scene needs. SOFA's own module names
/// (Sofa.Component.Mass, ...) are satisfied by flexgraph's built-in
/// components; any other name is a flexgraph plugin, loaded by PluginLoader
/// from FLEXGRAPH_PLUGIN_PATH or the install's plugin folder, and from the
/// scene's folder or by path only with --allow-scene-plugins (docs/plugins.md,
/// "Trust model").

#include "framework/simulation/RequiredPlugin.h"

#include <filesystem>

#include "framework/core/ObjectFactory.h"
#include "framework/plugin/PluginLoader.h"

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
        if (isPluginPath(plugin) && !scenePluginsAllowed()) {
            diagnostics.error(location(), path(),
                              "'" + plugin +
                                  "' is a library path: a scene names plugins by name only, found on "
                                  "FLEXGRAPH_PLUGIN_PATH or in the install's plugin folder (run with "
                                  "--allow-scene-plugins to trust this scene's libraries)");
            continue;
        }
        try {
            const LoadedPlugin& p = loadPlugin(plugin, scenePluginsAllowed() ? sceneFolder() : std::string());
            diagnostics.notice(location(), path(),
                               "plugin '" + p.name + "' " + p.version + " loaded: native code from " + p.path);
        } catch (const PluginError& e) {
            diagnostics.error(location(), path(), std::string(e.what()) + untrustedHint(plugin));
        }
    }
}

std::string RequiredPlugin::untrustedHint(const std::string& plugin) const {
    if (scenePluginsAllowed())
        return {};
    std::error_code ec;
    for (const std::string& file : {"lib" + plugin + ".so", plugin + ".so"})
        if (const std::filesystem::path p = std::filesystem::path(sceneFolder()) / file; std::filesystem::exists(p, ec))
            return "\n  (" + p.string() +
                   " is beside the scene but not searched: a scene's own libraries load only with "
                   "--allow-scene-plugins)";
    return {};
}

std::string RequiredPlugin::sceneFolder() const {
    const std::filesystem::path folder = std::filesystem::path(location().file).parent_path();
    return folder.empty() ? "." : folder.string();
}

namespace {
const bool registered = registerComponent<RequiredPlugin>(
    {.tag = "RequiredPlugin",
     .description = "Loads the plugins a scene needs (SOFA module names are satisfied by built-ins)"});
} // namespace

} // namespace flexgraph
