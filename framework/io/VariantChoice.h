#pragma once
/// Which factory variant a scene tag creates: the template written (SOFA's
/// spellings: Vec3, Vec3d, Rigid3, "Vec3,Vec3" for two-sided components),
/// else the one matching the nearest state in context, as SOFA deduces it,
/// else the first. A state template written on a component flexgraph does
/// not template (SOFA templates its geometry algorithms, visual models, ...
/// on the state type) is accepted with a notice. Templates of state kinds
/// flexgraph does not have (Vec1d, Vec2d, Rigid2d, ...) get an error saying
/// so; an unknown tag gets the closest known name, or, when it is one of
/// SOFA's components, says that flexgraph does not provide it.

#include <string>

#include "framework/core/Error.h"
#include "framework/core/Node.h"
#include "framework/core/ObjectFactory.h"

namespace flexgraph {

/// The variant of `tag` to create in `node`; nullptr after reporting why
/// not. `templ` is the template written, or nullptr (an empty one counts as
/// not written).
const ObjectFactory::Entry* chooseVariant(const std::string& tag, const char* templ, const Node& node,
                                          const SourceLocation& where, const std::string& path,
                                          Diagnostics& diagnostics);

/// Reports `tag` as unknown: a SOFA component flexgraph does not provide, or
/// the closest known tag.
void reportUnknownComponent(const std::string& tag, const SourceLocation& where, const std::string& path,
                            Diagnostics& diagnostics);

} // namespace flexgraph
