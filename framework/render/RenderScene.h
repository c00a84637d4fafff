#pragma once
/// What the off-screen renderer draws: triangle meshes in world coordinates
/// (m) with per-vertex normals and colours, plus the ground plane's
/// orientation. Visual components fill it; the renderer knows nothing of
/// mechanics. Points and lines are drawn as small spheres and thin cylinders
/// (a core-profile pipeline has no wide lines), so every primitive is shaded
/// alike.

#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Geometry>

#include "framework/math/Types.h"

namespace flexgraph {

/// Linear RGB in [0, 1].
struct RenderColor {
    float r = 0.8f, g = 0.8f, b = 0.8f;
};

struct SurfaceMesh {
    std::vector<Eigen::Vector3f> positions; ///< m
    std::vector<Eigen::Vector3f> normals;   ///< unit, per vertex
    std::vector<RenderColor> colors;
    std::vector<std::uint32_t> indices; ///< three per triangle, counter-clockwise seen from outside
    /// false: drawn in its vertex colours without shading (a colour map read exactly off the frame).
    bool lit = true;

    std::uint32_t addVertex(const Vec3& p, const Vec3& n, RenderColor c);
    void addTriangle(std::uint32_t a, std::uint32_t b, std::uint32_t c);
    /// Sets every vertex normal to the area-weighted mean of its triangles' normals.
    void computeNormals();
    std::size_t triangleCount() const { return indices.size() / 3; }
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
