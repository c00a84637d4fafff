#include "framework/plugin/PluginLoader.h"

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <dlfcn.h>
#include <filesystem>
#include <map>

#include "framework/core/ObjectFactory.h"
#include "framework/plugin/Plugin.h"

namespace flexgraph {

namespace {

namespace fs = std::filesystem;

using EntryPoint = const PluginDeclaration* (*)();

struct Registry {
    std::vector<LoadedPlugin> loaded;
    std::map<std::string, std::string> failures; ///< canonical path -> message
    std::map<std::string, std::size_t> requests; ///< a name asked for -> its plugin in `loaded`
};

Registry& registry() {
    static Registry r;
    return r;
}

bool scenePluginsAllowedFlag = false;

bool isPath(const std::string& request) {
    return request.find('/') != std::string::npos ||
           (request.size() > 3 && request.compare(request.size() - 3, 3, ".so") == 0);
}

/// "1.2.3" -> {1, 2}; false when it does not start with two numbers.
bool majorMinor(const char* text, int& major, int& minor) {
    return text != nullptr && std::sscanf(text, "%d.%d", &major, &minor) == 2;
}

/// A plugin built against flexgraph A runs in flexgraph B when the major
/// versions agree and A is not newer than B; below 1.0 the minor must agree too.
bool compatibleFramework(const char* built, std::string& why) {
    int bMajor = 0, bMinor = 0, rMajor = 0, rMinor = 0;
    majorMinor(FLEXGRAPH_VERSION, rMajor, rMinor);
    if (!majorMinor(built, bMajor, bMinor)) {
        why = "declares no framework version it was built against";
        return false;
    }
    const bool ok = bMajor == rMajor && bMinor <= rMinor && (rMajor != 0 || bMinor == rMinor);
    if (!ok)
        why = std::string("was built against flexgraph ") + built + ", which this flexgraph " + FLEXGRAPH_VERSION +
              " cannot run (the major version must match, and below 1.0 the minor too): rebuild it";
    return ok;
}

std::string searchedList(const std::vector<std::string>& candidates) {
    std::string out;
    for (const std::string& c : candidates)
        out += "\n    " + c;
    return out;
}

/// The candidate files for a request, in search order.
std::vector<std::string> candidates(const std::string& request, const std::string& baseFolder) {
    if (isPath(request)) {
        const fs::path p(request);
        return {(p.is_absolute() || baseFolder.empty() ? p : fs::path(baseFolder) / p).lexically_normal().string()};
    }
    std::vector<std::string> out;
    for (const std::string& folder : pluginSearchFolders(baseFolder))
        for (const std::string& file : {"lib" + request + ".so", request + ".so"})
            out.push_back((fs::path(folder) / file).lexically_normal().string());
    return out;
}

/// What is wrong with a declaration ("" if nothing): ABI, framework version, name.
std::string checkDeclaration(const PluginDeclaration* d) {
    if (d == nullptr)
        return "its entry point returned no declaration";
    if (d->abiVersion != pluginAbiVersion)
        return "was built for plugin ABI " + std::to_string(d->abiVersion) + ", this flexgraph " + FLEXGRAPH_VERSION +
               " has ABI " + std::to_string(pluginAbiVersion) + ": rebuild it against this flexgraph";
    if (std::string why; !compatibleFramework(d->frameworkVersion, why))
        return why;
    if (d->name == nullptr || *d->name == '\0' || d->version == nullptr || *d->version == '\0')
        return "declares no name or no version";
    for (const LoadedPlugin& p : registry().loaded)
        if (p.name == d->name)
            return std::string("is named '") + d->name + "', like the plugin already loaded from " + p.path;
    return {};
}

/// The registrations refused since `errors` (a tag that exists), as one message; "" if none.
std::string refusedRegistrations(std::size_t errors) {
    const std::vector<std::string>& all = ObjectFactory::instance().registrationErrors();
    if (all.size() <= errors)
        return {};
    std::string message = "registers components that exist already:";
    for (std::size_t i = errors; i < all.size(); ++i)
        message += "\n    " + all[i];
    return message;
}

/// Runs the plugin's initialize (registrations made there carry its name too); "" on success.
std::string initialise(const PluginDeclaration& d, std::size_t errors) {
    ObjectFactory& factory = ObjectFactory::instance();
    factory.setCurrentOrigin(d.name);
    std::string why;
    try {
        if (d.initialize != nullptr)
            d.initialize();
    } catch (const std::exception& e) {
        why = std::string("failed to initialise: ") + e.what();
    } catch (...) {
        why = "failed to initialise (it threw something that is not a std::exception)";
    }
    factory.setCurrentOrigin("flexgraph");
    return why.empty() ? refusedRegistrations(errors) : why;
}

/// Opens `path` and checks it; on any failure the factory is restored, the
/// library closed, and the message (without the "plugin ..." prefix) returned.
std::string open(const std::string& path, LoadedPlugin& out) {
    ObjectFactory& factory = ObjectFactory::instance();
    const std::size_t entries = factory.entryCount();
    const std::size_t errors = factory.registrationErrors().size();
    // The library's static registrations run inside dlopen: stamp them with its file until its name is known.
    factory.setCurrentOrigin("plugin " + path);
    void* handle = ::dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
    factory.setCurrentOrigin("flexgraph");
    if (handle == nullptr) {
        const char* e = ::dlerror();
        return std::string("cannot be opened: ") + (e ? e : "unknown dlopen error");
    }
    auto fail = [&](std::string message) {
        factory.rollback(entries, errors);
        ::dlclose(handle);
        return message;
    };
    auto entry = reinterpret_cast<EntryPoint>(::dlsym(handle, pluginEntryPointName));
    if (entry == nullptr)
        return fail(std::string("has no entry point '") + pluginEntryPointName +
                    "': write FLEXGRAPH_PLUGIN(.name = ..., .version = ...) in one of its .cpp files");
    const PluginDeclaration* d = entry();
    if (std::string why = checkDeclaration(d); !why.empty())
        return fail(why);
    if (std::string why = refusedRegistrations(errors); !why.empty())
        return fail(why);
    factory.relabel(entries, d->name);
    if (std::string why = initialise(*d, errors); !why.empty())
        return fail(why);
    out = {d->name, d->version, d->description ? d->description : "", path, entries, factory.entryCount()};
    return {};
}

} // namespace

void setScenePluginsAllowed(bool allowed) {
    scenePluginsAllowedFlag = allowed;
}

bool scenePluginsAllowed() {
    return scenePluginsAllowedFlag;
}

bool isPluginPath(const std::string& request) {
    return isPath(request);
}

std::vector<std::string> pluginSearchFolders(const std::string& baseFolder) {
    std::vector<std::string> out;
    if (!baseFolder.empty())
        out.push_back(baseFolder);
    if (const char* env = std::getenv("FLEXGRAPH_PLUGIN_PATH")) {
        const std::string list = env;
        for (std::size_t start = 0; start <= list.size();) {
            const std::size_t end = std::min(list.find(':', start), list.size());
            if (end > start)
                out.push_back(list.substr(start, end - start));
            start = end + 1;
        }
    }
    out.push_back(installedPluginFolder());
    return out;
}

std::string installedPluginFolder() {
    Dl_info info{};
    if (::dladdr(reinterpret_cast<void*>(&installedPluginFolder), &info) == 0 || info.dli_fname == nullptr)
        return "flexgraph/plugins";
    return (fs::absolute(info.dli_fname).parent_path() / "flexgraph" / "plugins").lexically_normal().string();
}

const std::vector<LoadedPlugin>& loadedPlugins() {
    return registry().loaded;
}

const LoadedPlugin& loadPlugin(const std::string& request, const std::string& baseFolder) {
    Registry& r = registry();
    if (!isPath(request)) {
        for (const LoadedPlugin& p : r.loaded)
            if (p.name == request)
                return p;
        if (auto known = r.requests.find(request); known != r.requests.end())
            return r.loaded[known->second];
    }
    const std::vector<std::string> files = candidates(request, baseFolder);
    std::error_code ec;
    for (const std::string& file : files) {
        if (!fs::is_regular_file(file, ec))
            continue;
        const std::string path = fs::canonical(file, ec).string();
        for (const LoadedPlugin& p : r.loaded)
            if (p.path == path) {
                if (!isPath(request))
                    r.requests.emplace(request, static_cast<std::size_t>(&p - r.loaded.data()));
                return p;
            }
        if (auto f = r.failures.find(path); f != r.failures.end())
            throw PluginError(f->second);
        LoadedPlugin plugin;
        const std::string why = open(path, plugin);
        if (!why.empty()) {
            const std::string message = "plugin '" + request + "' " + (request == path ? "" : "(" + path + ") ") + why;
            r.failures.emplace(path, message);
            throw PluginError(message);
        }
        r.loaded.push_back(std::move(plugin));
        if (!isPath(request))
            r.requests.emplace(request, r.loaded.size() - 1);
        return r.loaded.back();
    }
    throw PluginError("plugin '" + request + "' not found; searched:" + searchedList(files) +
                      (isPath(request) ? "" : "\n  (set FLEXGRAPH_PLUGIN_PATH, or give the library's path)"));
}

} // namespace flexgraph
