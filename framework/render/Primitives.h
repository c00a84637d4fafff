#pragma once
/// Tessellated shapes for visual components, appended to a SurfaceMesh with
/// outward normals: spheres, capped cylinders, boxes and tubes swept along a
/// centre line with a given cross-section orientation per node.

#include <vector>

#include "framework/render/RenderScene.h"

namespace flexgraph {

/// A UV sphere of radius r (m) at c.
void appendSphere(SurfaceMesh& mesh, const Vec3& c, double r, RenderColor color, int segments = 16);

/// A cylinder of radius r (m) from a to b, with flat caps when `caps`.
void appendCylinder(SurfaceMesh& mesh, const Vec3& a, const Vec3& b, double r, RenderColor color, int segments = 48,
                    bool caps = true);

/// A box with half extents h (m) along the columns of `rotation`, centred at c.
void appendBox(SurfaceMesh& mesh, const Vec3& c, const Mat3& rotation, const Vec3& h, RenderColor color);

/// A tube of radius r (m) through `centres`. `sectionAxes[i]` is a unit
/// vector across the tube at node i (the material's cross-section axis): the
/// section's vertex k sits at angle 2 pi k / segments from it, so a twist of
/// the frames twists the mesh. Vertices within `stripeWidth` rad of that axis
/// get `stripe` (shows the twist); `closed` joins the last node to the first.
struct TubeStyle {
    double radius = 1e-3;
    int segments = 16;
    bool closed = false;
    RenderColor color;
    std::vector<RenderColor> nodeColors; ///< one per centre (a colour map); empty: color
    RenderColor stripe;
    double stripeWidth = 0; ///< rad; 0: no stripe
};
void appendTube(SurfaceMesh& mesh, const std::vector<Vec3>& centres, const std::vector<Vec3>& sectionAxes,
                const TubeStyle& style);

} // namespace flexgraph
