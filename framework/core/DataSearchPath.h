#pragma once
/// Where a relative file named in a scene (a mesh, a trajectory, an include,
/// an XML macro of examples/Objects/) is looked for. SOFA finds such files
/// beside the scene, then in its data repository (share/, examples/); most of
/// SOFA's example scenes rely on that. flexgraph's rule, in this order:
///
///   1. the folder of the scene file that names the file;
///   2. each folder of the environment variable FLEXGRAPH_DATA_PATH
///      (colon-separated, in the order written; empty entries are skipped);
///   3. for the scene file's folder, then each of its ancestors up to the
///      filesystem root: its share/ subfolder, then its examples/ subfolder,
///      when they exist.
///
/// The first candidate that exists wins (a reader then refuses anything but a
/// regular file: docs/architecture.md, "Trust model"). Absolute names are used
/// as written. The order depends only on the scene's path and the
/// environment, so a scene resolves the same files run after run.

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace flexgraph::datapath {

/// The environment variable listing extra data folders.
inline constexpr const char* environmentVariable = "FLEXGRAPH_DATA_PATH";

/// The folders searched for a relative name written in `sceneFile`, in order
/// (rules 1-3 above; only existing folders of rule 3 are listed).
std::vector<std::string> searchFolders(const std::string& sceneFile);

/// The file `name` resolves to, or nothing when no candidate exists.
std::optional<std::string> find(std::string_view name, const std::string& sceneFile);

/// `name` resolved; throws ComponentError "cannot find 'NAME': no such file in
/// FOLDER, ... (the data search path: docs/scene-format.md)" when no candidate exists.
std::string resolve(std::string_view name, const std::string& sceneFile);

/// The message of `resolve` for a name not found.
std::string notFoundMessage(std::string_view name, const std::string& sceneFile);

} // namespace flexgraph::datapath
