#pragma once
/// SOFA OglModel attributes that set OpenGL state flexgraph's renderer does not
/// have (blending, primitive types, dynamic topology, tangents): accepted so
/// that SOFA's scenes load, and each one the scene writes is reported with a
/// notice at init saying it has no effect, as display-only attributes are.

#include "framework/core/Component.h"
#include "framework/core/Data.h"

namespace flexgraph {

class OpenGLStateFields {
public:
    explicit OpenGLStateFields(Base* owner);

    Data<bool> d_alphaBlend;
    Data<std::string> d_blendEquation, d_sfactor, d_dfactor, d_primitiveType;
    Data<bool> d_handleDynamicTopology, d_computeTangents, d_putOnlyTexCoords;

    /// One notice per field written.
    void report(InitContext& ctx, const Component& owner) const;
};

} // namespace flexgraph
