#pragma once
/// Reads a scene file (SOFA's XML: nested <Node>s holding component tags,
/// plus <include href="..."/>) into a scene graph.
///
/// All problems are collected, each with its file, line and component path,
/// then thrown together as one SceneError: a malformed file, an unknown tag
/// or attribute (with the closest known name), a bad value, a missing or
/// cyclic include. Nothing is half-built on error.

#include <memory>
#include <string>
#include <string_view>

#include "framework/core/Error.h"
#include "framework/core/Node.h"

namespace flexgraph {

/// Loads `file`. Notices (display-only attributes ignored, ...) go to `notices`.
std::unique_ptr<Node> loadScene(const std::string& file, Diagnostics& notices);

/// Loads a scene from text; `fileName` names it in messages and anchors
/// relative paths (includes, meshes).
std::unique_ptr<Node> loadSceneFromText(std::string_view xml, const std::string& fileName, Diagnostics& notices);

} // namespace flexgraph
