#pragma once
/// SOFA's material string (sofa::type::Material), as OglModel's `material`
/// takes it:
///
///     "Default Diffuse 1 1 0 0 1 Ambient 1 0.2 0 0 1 Specular 0 1 0 0 1 Emissive 0 1 0 0 1 Shininess 0 45"
///
/// A name, then up to five entries in any order (each once): `Diffuse`,
/// `Ambient`, `Specular`, `Emissive` (also lower case), each a use flag (0/1)
/// and r g b a in [0, 1]; `Shininess`, a use flag and an exponent >= 0. Entries
/// not written keep SOFA's defaults (ambient 0.2 used, diffuse 0.75 used,
/// specular white unused, emissive black unused, shininess 45 unused). The
/// phrases SOFA's old printer appended ("No texture linked to the material",
/// "No bump texture linked to the material") are accepted; any other word is
/// an error.
///
/// How the renderer draws it (SOFA's OglModel, fixed-function OpenGL): an
/// unused colour is black; the shininess is 45 when unused, capped at 128, and
/// a shininess of 0 turns the specular highlight off. A `color` also written
/// replaces the four colours (ambient 0.2 c, diffuse, specular and emissive c)
/// and keeps the flags, as SOFA's OglModel::setColor does.

#include <optional>
#include <string>

#include "components/visual/VisualColor.h"
#include "framework/core/Data.h"
#include "framework/render/RenderScene.h"

namespace flexgraph {

struct SofaMaterial {
    struct Channel {
        bool use = false;
        ParsedColor color;
    };
    std::string name = "Default";
    Channel diffuse{true, {{0.75f, 0.75f, 0.75f}, 1.0f}};
    Channel ambient{true, {{0.2f, 0.2f, 0.2f}, 1.0f}};
    Channel specular{false, {{1, 1, 1}, 1.0f}};
    Channel emissive{false, {{0, 0, 0}, 0.0f}};
    bool useShininess = false;
    float shininess = 45;

    /// SOFA's Material::setColor: ambient 0.2 c, diffuse, specular, emissive c; flags kept.
    void setColor(const ParsedColor& c);
    /// The colour drawn as the surface's own (diffuse; black when unused).
    RenderColor diffuseColor() const;
    /// The rest of the shading, as the renderer takes it.
    SurfaceMaterial shading() const;
    /// True when a used colour has alpha < 1 (SOFA would draw it transparent).
    bool translucent() const;
};

/// Parses SOFA's material text; throws ParseError saying what is wrong.
SofaMaterial parseMaterial(const std::string& text);

/// A Data rule: the text is a material parseMaterial accepts (or empty: none).
Rule<std::string> materialRule();

} // namespace flexgraph
