#pragma once
/// Finds, opens and checks plugin libraries (Plugin.h), for RequiredPlugin and
/// `flexgraph run|check|doc --plugin PATH`.
///
/// A request is a path (it holds a '/' or ends in ".so") or a plugin name.
/// A relative path is taken from the base folder. A name N is looked for as
/// libN.so, then N.so, in this order of folders:
///   1. the base folder, when one is given (RequiredPlugin gives the scene's
///      folder only when scene plugins are allowed, see below),
///   2. each folder of FLEXGRAPH_PLUGIN_PATH (':'-separated),
///   3. the install's plugin folder, <libdir>/flexgraph/plugins next to
///      libflexgraph_framework.so.
/// Opening a library runs its code. A scene is untrusted input (docs/plugins.md,
/// "Trust model"): by default a scene loads native code only from folders the
/// user chose, FLEXGRAPH_PLUGIN_PATH and the install, never from the scene's own
/// folder, and may not name a library path. `--allow-scene-plugins`
/// (setScenePluginsAllowed) trusts the scene's folder as well.
/// A plugin stays loaded for the life of the process; asking again for a loaded
/// plugin (by name or path) gives the same one. A failed load leaves the object
/// factory as it was, and asking again gives the same error.

#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

namespace flexgraph {

/// A load that failed; the message names the plugin, the file and the reason.
class PluginError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

struct LoadedPlugin {
    std::string name;
    std::string version;
    std::string description;
    std::string path; ///< the canonical path of the library
    /// The object-factory entries it registered: indices [firstEntry, endEntry).
    std::size_t firstEntry = 0;
    std::size_t endEntry = 0;
};

/// Whether RequiredPlugin may load libraries from the scene's folder or by path
/// (the command line's --allow-scene-plugins); false unless set.
void setScenePluginsAllowed(bool allowed);
bool scenePluginsAllowed();

/// Loads the plugin `request` (a name or a path); throws PluginError.
const LoadedPlugin& loadPlugin(const std::string& request, const std::string& baseFolder);

/// True when `request` is a library path rather than a plugin name.
bool isPluginPath(const std::string& request);

/// The folders a name is searched in, in order (see above); an empty base folder is left out.
std::vector<std::string> pluginSearchFolders(const std::string& baseFolder);

/// <libdir>/flexgraph/plugins of the running libflexgraph_framework.so.
std::string installedPluginFolder();

/// The plugins loaded so far, in load order.
const std::vector<LoadedPlugin>& loadedPlugins();

} // namespace flexgraph
