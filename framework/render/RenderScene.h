#pragma once
/// What the off-screen renderer draws: triangle meshes in world coordinates
/// (m) with per-vertex normals and colours, plus the ground plane's
/// orientation. Visual components fill it; the renderer knows nothing of
/// mechanics. Points and lines are drawn as small spheres and thin cylinders
/// (a core-profile pipeline has no wide lines), so every primitive is shaded
/// alike.

#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "framework/math/Types.h"

namespace flexgraph {

/// Linear RGB in [0, 1].
struct RenderColor {
    float r = 0.8f, g = 0.8f, b = 0.8f;
};

struct Image;

/// A surface's own shading (SOFA's material, drawn as OpenGL's fixed pipeline
/// did): the ambient light (1.4, so that SOFA's usual ambient 0.2 c gives the
/// default shading's 0.28 c) times `ambient`, plus `emissive`, plus for each
/// light its diffuse term times the vertex colour and its Blinn-Phong
/// highlight (exponent `shininess`) times `specular`. Linear RGB.
struct SurfaceMaterial {
    RenderColor ambient{0.2f, 0.2f, 0.2f};
    RenderColor specular{0, 0, 0};
    RenderColor emissive{0, 0, 0};
    float shininess = 45; ///< in [1, 128]
};

struct SurfaceMesh {
    std::vector<Eigen::Vector3f> positions; ///< m
    std::vector<Eigen::Vector3f> normals;   ///< unit, per vertex
    std::vector<RenderColor> colors;
    std::vector<std::uint32_t> indices; ///< three per triangle, counter-clockwise seen from outside
    /// false: drawn in its vertex colours without shading (a colour map read exactly off the frame).
    bool lit = true;
    /// Empty: the renderer's default shading (Renderer.h).
    std::optional<SurfaceMaterial> material;
    /// An 8-bit RGB image (sRGB bytes, rows from the top) sampled at `texcoords`
    /// (one per vertex; u to the right, v up, SOFA's and OpenGL's convention),
    /// multiplying the vertex colour; null: none. Shared, so a renderer uploads
    /// it once.
    std::shared_ptr<const Image> texture;
    std::vector<Eigen::Vector2f> texcoords;

    std::uint32_t addVertex(const Vec3& p, const Vec3& n, RenderColor c);
    void addTriangle(std::uint32_t a, std::uint32_t b, std::uint32_t c);
    /// Sets every vertex normal to the area-weighted mean of its triangles' normals.
    void computeNormals();
    std::size_t triangleCount() const { return indices.size() / 3; }
    /// Drawn by the styled pipeline (a material or a texture) rather than the default one.
    bool styled() const { return material.has_value() || texture != nullptr; }
};

/// A colour bar drawn over the frame (framework/render/ColorBar.h): the map's
/// gradient from `min` (bottom) to `max` (top) with tick labels, under a
/// caption "title (unit)".
struct ColorBar {
    std::string map = "viridis"; ///< a ColorMap name
    double min = 0, max = 1;     ///< the scalar range (max > min)
    std::string title;           ///< UTF-8
    std::string unit;            ///< UTF-8, e.g. "J/m³"
};

struct RenderScene {
    std::vector<SurfaceMesh> meshes;
    /// The world's up direction (unit): the ground plane is perpendicular to it, below everything.
    Vec3 up = Vec3::UnitY();
    bool ground = true;
    RenderColor background{1.0f, 1.0f, 1.0f};
    std::vector<ColorBar> colorBars; ///< drawn at the frame's right edge, the first rightmost

    SurfaceMesh& addMesh() { return meshes.emplace_back(); }
    /// A point drawn as a sphere of `radius` (m).
    void addPoint(const Vec3& center, double radius, RenderColor color);
    /// A segment drawn as a capped cylinder of `radius` (m).
    void addLine(const Vec3& a, const Vec3& b, double radius, RenderColor color);
    /// The box around every vertex (empty when there is none).
    Eigen::AlignedBox3d bounds() const;
};

} // namespace flexgraph
