#pragma once
/// What flexgraph knows of SOFA's own vocabulary, for messages: whether an
/// unknown tag is one of SOFA's components or XML macros (the list is data,
/// SofaComponentNames.inc). A scene tag that SOFA knows but flexgraph does
/// not provide is reported as such, not as a misspelling.

#include <optional>
#include <string_view>

namespace flexgraph::sofa {

/// One of SOFA's component class names (MeshOBJLoader, TetrahedronFEMForceField, ...).
bool isComponent(std::string_view tag);
/// One of SOFA's XML macros: a fragment examples/Objects/<tag>.xml of SOFA's
/// data folder that SOFA includes for the tag (BoxConstraint, TorusRigid, ...).
bool isMacro(std::string_view tag);

/// SOFA's old names of the placement fields, which SOFA still parses:
/// dx dy dz (translation), rx ry rz (rotation), scale (scale3d).
struct LegacyTransformField {
    std::string_view field; ///< the field's name now: translation, rotation or scale3d
    std::string_view what;  ///< e.g. "the rotation's x angle (degrees)"
};
std::optional<LegacyTransformField> legacyTransformField(std::string_view attribute);

} // namespace flexgraph::sofa
