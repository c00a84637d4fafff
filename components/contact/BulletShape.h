#pragma once
/// Point queries against Bullet collision shapes, in double precision
/// (libbullet's float64 build: BT_USE_DOUBLE_PRECISION, from pkg-config
/// bullet-float64; Bullet's headers stay out of this header so that users
/// need not match its precision flag).
///
/// BulletConvexShape: a box, a cylinder or a convex hull with zero collision
/// margin (Bullet's default margin would round edges and corners). The signed
/// distance of a point comes from btGjkEpaSolver2::SignedDistance: GJK
/// between the shape and a zero-radius sphere at the point, then EPA when the
/// point is inside. Bullet gives no curvature: SurfacePoint::curvature is zero.
///
/// BulletTriangleMesh: a btBvhTriangleMeshShape (a bounding-volume tree over
/// the triangles). A query visits the triangles whose boxes overlap the
/// point's query box (processAllTriangles) and keeps the closest point; the
/// sign is that of the closest triangle's normal (right-hand rule on its
/// vertex order), so a closed mesh wants outward-wound triangles.

#include <memory>
#include <vector>

#include "components/contact/Obstacle.h"

namespace flexgraph {

/// The faces of the convex hull of `points` (Bullet's btConvexHullComputer),
/// as outward-wound triangles (each face fanned from its first vertex).
void convexHullSurface(const std::vector<Vec3>& points, std::vector<Vec3>& vertices, std::vector<Triangle>& triangles);

class BulletConvexShape {
public:
    BulletConvexShape();
    ~BulletConvexShape();
    BulletConvexShape(const BulletConvexShape&) = delete;
    BulletConvexShape& operator=(const BulletConvexShape&) = delete;

    /// A box of half extents h (m), centred at the origin, axis-aligned.
    void makeBox(const Vec3& halfExtents);
    /// A cylinder along z, centred at the origin (m).
    void makeCylinderZ(double radius, double halfHeight);
    /// The convex hull of points (m).
    void makeHull(const std::vector<Vec3>& points);

    /// Signed distance from p, or false when p is outside the shape's
    /// bounding box grown by `range`.
    bool closest(const Vec3& p, double range, SurfacePoint& out) const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

class BulletTriangleMesh {
public:
    BulletTriangleMesh();
    ~BulletTriangleMesh();
    BulletTriangleMesh(const BulletTriangleMesh&) = delete;
    BulletTriangleMesh& operator=(const BulletTriangleMesh&) = delete;

    void build(const std::vector<Vec3>& vertices, const std::vector<Triangle>& triangles);

    /// The closest point among the triangles within `range` of p (a box
    /// query); false when there is none. |distance| < range when true.
    bool closest(const Vec3& p, double range, SurfacePoint& out) const;

private:
    struct Impl;
    std::unique_ptr<Impl> impl_;
};

} // namespace flexgraph
