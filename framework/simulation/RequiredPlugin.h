#pragma once
/// RequiredPlugin (SOFA's tag): loads the plugins a scene names, while the
/// scene is read, so that the tags after it are known.

#include <string>
#include <string_view>
#include <vector>

#include "framework/core/Component.h"

namespace flexgraph {

/// True for names of SOFA's own modules ("Sofa.Component.Mass", "SofaBaseMechanics", ...).
bool isSofaModuleName(std::string_view name);

class RequiredPlugin final : public Component {
public:
    Data<std::vector<std::string>> d_pluginName{
        this,
        "pluginName",
        {},
        "plugins to load, by name (a library path, relative to the scene, only with --allow-scene-plugins); "
        "when empty, the component's name"};

    /// The plugin names asked for: pluginName, else the name.
    std::vector<std::string> requestedNames() const;
    /// Loads each plugin (see PluginLoader.h for the search order); a plugin
    /// that cannot be loaded is an error naming every file tried.
    void parsed(Diagnostics& diagnostics) override;

private:
    /// A note for a plugin not found, when the scene's folder holds it but is not trusted.
    std::string untrustedHint(const std::string& plugin) const;
    /// The folder of the scene file this component was read from.
    std::string sceneFolder() const;
};

} // namespace flexgraph
