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
#include <utility>
#include <vector>

#include "framework/core/Error.h"
#include "framework/core/Node.h"

namespace flexgraph {

/// Loads `file`. Notices (display-only attributes ignored, ...) go to `notices`.
std::unique_ptr<Node> loadScene(const std::string& file, Diagnostics& notices);

/// Loads a scene from text; `fileName` names it in messages and anchors
/// relative paths (includes, meshes).
std::unique_ptr<Node> loadSceneFromText(std::string_view xml, const std::string& fileName, Diagnostics& notices);

/// Editing a graph from code (the Python module), with a scene file's rules:
/// template variants, unknown names with the closest known one, values,
/// '@' links. `where` names the caller's file and line in messages. Each
/// throws SceneError listing every problem, and then leaves the graph as it
/// was; notices go to `notices`.
using Attributes = std::vector<std::pair<std::string, std::string>>;

/// Adds the child <Node attributes/> to `parent`.
Node& addNodeFromAttributes(Node& parent, const Attributes& attributes, const SourceLocation& where,
                            Diagnostics& notices);
/// Adds the component <tag attributes/> to `node`: nullptr for a
/// display-only SOFA tag, which adds nothing (a notice says so).
Component* addComponentFromAttributes(Node& node, const std::string& tag, const Attributes& attributes,
                                      const SourceLocation& where, Diagnostics& notices);
/// Sets one field of a node or component from text, as an attribute does.
void setFieldFromText(Base& object, std::string_view field, std::string_view value, const SourceLocation& where,
                      Diagnostics& notices);

} // namespace flexgraph
