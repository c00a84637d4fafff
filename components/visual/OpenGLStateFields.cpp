#include "components/visual/OpenGLStateFields.h"

namespace flexgraph {

OpenGLStateFields::OpenGLStateFields(Base* owner)
    : d_alphaBlend{owner, "alphaBlend", false, "SOFA's OpenGL blending switch; no effect (surfaces are opaque)"}
    , d_blendEquation{owner, "blendEquation", "GL_FUNC_ADD", "SOFA's OpenGL blend equation; no effect",
                      rules::oneOf({"GL_FUNC_ADD", "GL_FUNC_SUBTRACT", "GL_MIN", "GL_MAX"})}
    , d_sfactor{owner, "sfactor", "GL_SRC_ALPHA", "SOFA's OpenGL source blend factor; no effect",
                rules::oneOf({"GL_ZERO", "GL_ONE", "GL_SRC_ALPHA", "GL_ONE_MINUS_SRC_ALPHA"})}
    , d_dfactor{owner, "dfactor", "GL_ONE_MINUS_SRC_ALPHA", "SOFA's OpenGL destination blend factor; no effect",
                rules::oneOf({"GL_ZERO", "GL_ONE", "GL_SRC_ALPHA", "GL_ONE_MINUS_SRC_ALPHA"})}
    , d_primitiveType{owner, "primitiveType", "DEFAULT",
                      "SOFA's primitives sent to its shaders; no effect (triangles are drawn)",
                      rules::oneOf({"DEFAULT", "LINES_ADJACENCY", "PATCHES", "POINTS"})}
    , d_handleDynamicTopology{owner, "handleDynamicTopology", true,
                              "SOFA's topological-change handling; no effect (topologies are static)"}
    , d_computeTangents{owner, "computeTangents", false, "SOFA's tangents for normal mapping; no effect"}
    , d_putOnlyTexCoords{owner, "putOnlyTexCoords", false,
                         "SOFA's texture coordinates without a texture (for its shaders); no effect"} {
}

void OpenGLStateFields::report(InitContext& ctx, const Component& owner) const {
    const BaseData* fields[] = {&d_alphaBlend,    &d_blendEquation,         &d_sfactor,         &d_dfactor,
                                &d_primitiveType, &d_handleDynamicTopology, &d_computeTangents, &d_putOnlyTexCoords};
    for (const BaseData* f : fields)
        if (f->isSet())
            ctx.diagnostics().notice(owner.location(), owner.path(),
                                     "'" + f->name() +
                                         "' sets SOFA's OpenGL state, which flexgraph's renderer "
                                         "does not have; ignored");
}

} // namespace flexgraph
