#include "framework/core/DataSearchPath.h"

#include <cstdlib>
#include <filesystem>

#include "framework/core/Error.h"
#include "framework/core/Text.h"

namespace flexgraph::datapath {

namespace {

namespace fs = std::filesystem;

bool isFolder(const fs::path& p) {
    std::error_code ec;
    return fs::is_directory(p, ec);
}

std::vector<std::string> environmentFolders() {
    std::vector<std::string> folders;
    const char* value = std::getenv(environmentVariable);
    if (value == nullptr)
        return folders;
    std::string_view rest(value);
    while (!rest.empty()) {
        const std::size_t colon = rest.find(':');
        const std::string_view entry = rest.substr(0, colon);
        if (!entry.empty())
            folders.emplace_back(fs::path(entry).lexically_normal().string());
        if (colon == std::string_view::npos)
            break;
        rest.remove_prefix(colon + 1);
    }
    return folders;
}

/// The scene file's folder, made absolute so that its ancestors are known
/// (the current folder when the name has none).
fs::path sceneFolder(const std::string& sceneFile) {
    std::error_code ec;
    fs::path folder = fs::path(sceneFile).parent_path();
    const fs::path absolute = fs::absolute(folder.empty() ? fs::path(".") : folder, ec);
    return ec ? folder : absolute.lexically_normal();
}

} // namespace

std::vector<std::string> searchFolders(const std::string& sceneFile) {
    std::vector<std::string> folders;
    const fs::path beside = fs::path(sceneFile).parent_path();
    folders.push_back(beside.empty() ? std::string(".") : beside.lexically_normal().string());
    for (std::string& f : environmentFolders())
        folders.push_back(std::move(f));
    fs::path folder = sceneFolder(sceneFile);
    for (;;) {
        for (const char* sub : {"share", "examples"})
            if (isFolder(folder / sub))
                folders.push_back((folder / sub).string());
        if (!folder.has_relative_path())
            break; // the filesystem root
        folder = folder.parent_path();
    }
    return folders;
}

std::optional<std::string> find(std::string_view name, const std::string& sceneFile) {
    const fs::path p(name);
    if (p.is_absolute())
        return p.lexically_normal().string();
    for (const std::string& folder : searchFolders(sceneFile)) {
        const fs::path candidate = (fs::path(folder) / p).lexically_normal();
        std::error_code ec;
        if (fs::exists(fs::symlink_status(candidate, ec)))
            return candidate.string();
    }
    return std::nullopt;
}

std::string notFoundMessage(std::string_view name, const std::string& sceneFile) {
    std::string tried;
    for (const std::string& folder : searchFolders(sceneFile))
        tried += (tried.empty() ? "" : ", ") + folder;
    return "cannot find " + text::quoted(name) + ": no such file in " + tried +
           " (the data search path: beside the scene, $" + environmentVariable +
           ", then share/ and examples/ of the scene's folder and its ancestors; docs/scene-format.md)";
}

std::string resolve(std::string_view name, const std::string& sceneFile) {
    if (auto found = find(name, sceneFile))
        return *found;
    throw ComponentError(notFoundMessage(name, sceneFile));
}

} // namespace flexgraph::datapath
