#include "components/contact/BulletShape.h"

#include "components/collision/PrimitiveDistance.h"

#ifndef BT_USE_DOUBLE_PRECISION
#error "flexgraph needs Bullet in double precision: build with pkg-config bullet-float64"
#endif

#include <BulletCollision/CollisionShapes/btBoxShape.h>
#include <BulletCollision/CollisionShapes/btBvhTriangleMeshShape.h>
#include <BulletCollision/CollisionShapes/btConvexHullShape.h>
#include <BulletCollision/CollisionShapes/btCylinderShape.h>
#include <BulletCollision/CollisionShapes/btTriangleMesh.h>
#include <BulletCollision/NarrowPhaseCollision/btGjkEpa2.h>
#include <LinearMath/btConvexHullComputer.h>
#include <cmath>
#include <limits>

namespace flexgraph {

static_assert(sizeof(btScalar) == sizeof(double), "Bullet must be the double-precision build");

namespace {

btVector3 toBullet(const Vec3& v) {
    return {v.x(), v.y(), v.z()};
}
Vec3 fromBullet(const btVector3& v) {
    return {v.x(), v.y(), v.z()};
}

} // namespace

// ---------------------------------------------------------------- convex

struct BulletConvexShape::Impl {
    std::unique_ptr<btConvexShape> shape;
    btTransform identity = btTransform::getIdentity();
    Vec3 aabbMin = Vec3::Zero(), aabbMax = Vec3::Zero();

    void adopt(btConvexShape* s) {
        shape.reset(s);
        // Zero margin: the exact shape (Bullet's box and cylinder keep their
        // outer dimensions when the margin changes; a hull's margin is added outside).
        shape->setMargin(0);
        btVector3 lo, hi;
        shape->getAabb(identity, lo, hi);
        aabbMin = fromBullet(lo);
        aabbMax = fromBullet(hi);
    }
};

BulletConvexShape::BulletConvexShape()
    : impl_(std::make_unique<Impl>()) {
}
BulletConvexShape::~BulletConvexShape() = default;

void convexHullSurface(const std::vector<Vec3>& points, std::vector<Vec3>& vertices, std::vector<Triangle>& triangles) {
    vertices.clear();
    triangles.clear();
    if (points.empty())
        return;
    btConvexHullComputer hull;
    hull.compute(points.front().data(), static_cast<int>(sizeof(Vec3)), static_cast<int>(points.size()), 0, 0);
    Vec3 centroid = Vec3::Zero();
    for (int i = 0; i < hull.vertices.size(); ++i) {
        const btVector3& v = hull.vertices[i];
        vertices.emplace_back(v.x(), v.y(), v.z());
        centroid += vertices.back();
    }
    centroid /= std::max<double>(1, static_cast<double>(vertices.size()));
    for (int f = 0; f < hull.faces.size(); ++f) {
        const btConvexHullComputer::Edge* first = &hull.edges[hull.faces[f]];
        const auto a = static_cast<Index>(first->getSourceVertex());
        for (const btConvexHullComputer::Edge* e = first->getNextEdgeOfFace(); e->getNextEdgeOfFace() != first;
             e = e->getNextEdgeOfFace()) {
            Triangle t{a, static_cast<Index>(e->getSourceVertex()), static_cast<Index>(e->getTargetVertex())};
            const Vec3 n = (vertices[t[1]] - vertices[a]).cross(vertices[t[2]] - vertices[a]);
            if (n.dot(vertices[a] - centroid) < 0)
                std::swap(t[1], t[2]); // outward
            triangles.push_back(t);
        }
    }
}

void BulletConvexShape::makeBox(const Vec3& halfExtents) {
    impl_->adopt(new btBoxShape(toBullet(halfExtents)));
}

void BulletConvexShape::makeCylinderZ(double radius, double halfHeight) {
    impl_->adopt(new btCylinderShapeZ(btVector3(radius, radius, halfHeight)));
}

void BulletConvexShape::makeHull(const std::vector<Vec3>& points) {
    auto* hull = new btConvexHullShape();
    for (const Vec3& p : points)
        hull->addPoint(toBullet(p), false);
    hull->recalcLocalAabb();
    impl_->adopt(hull);
}

bool BulletConvexShape::closest(const Vec3& p, double range, SurfacePoint& out) const {
    if ((p.array() < impl_->aabbMin.array() - range).any() || (p.array() > impl_->aabbMax.array() + range).any())
        return false;
    btGjkEpaSolver2::sResults r;
    // GJK (then EPA inside) between the shape and a zero-radius sphere at p.
    const btScalar d = btGjkEpaSolver2::SignedDistance(toBullet(p), 0.0, impl_->shape.get(), impl_->identity, r);
    if (!(d < SIMD_INFINITY))
        return false; // GJK and EPA both failed: Bullet reports no answer
    out.distance = d;
    out.witness = fromBullet(r.witnesses[0]);
    // Separated: r.normal points from the shape to p; inside: from p to the
    // surface, which is outward too. Recompute from the witness when it is defined.
    Vec3 n = fromBullet(r.normal);
    const Vec3 delta = p - out.witness;
    if (delta.norm() > 1e-12 * (1.0 + p.norm()))
        n = d >= 0 ? Vec3(delta.normalized()) : Vec3(-delta.normalized());
    out.normal = n.normalized();
    out.curvature.setZero();
    return true;
}

// ---------------------------------------------------------------- mesh

namespace {

/// Keeps the closest point over the triangles Bullet's tree reports.
class ClosestTriangle final : public btTriangleCallback {
public:
    explicit ClosestTriangle(const Vec3& p)
        : p_(p) {}

    void processTriangle(btVector3* t, int, int) override {
        const Vec3 a = fromBullet(t[0]), b = fromBullet(t[1]), c = fromBullet(t[2]);
        const collision::TriangleClosest closest = collision::closestOnTriangle(p_, a, b, c);
        const Vec3 q = closest.point;
        const bool interior = closest.region == collision::TriangleClosest::Region::Face;
        const Vec3 face = (b - a).cross(c - a);
        if (face.squaredNorm() == 0)
            return; // degenerate triangle: no side
        const double d = (p_ - q).norm();
        const Vec3 unitFace = face.normalized();
        // Ties (p closest to a shared edge or vertex): the face p is most in front of (or behind) decides.
        const double facing = d > 0 ? std::abs((p_ - q).dot(unitFace)) / d : 1.0;
        if (d < best_ - 1e-14 || (d <= best_ + 1e-14 && facing > bestFacing_)) {
            best_ = std::min(best_, d);
            bestFacing_ = facing;
            point_ = q;
            face_ = unitFace;
            interior_ = interior;
        }
    }

    bool found() const { return best_ < std::numeric_limits<double>::infinity(); }
    double best_ = std::numeric_limits<double>::infinity();
    double bestFacing_ = -1;
    Vec3 point_ = Vec3::Zero(), face_ = Vec3::UnitZ();
    bool interior_ = false; ///< the closest point is inside a face: the normal is the face's

private:
    Vec3 p_;
};

} // namespace

struct BulletTriangleMesh::Impl {
    std::unique_ptr<btTriangleMesh> mesh;
    std::unique_ptr<btBvhTriangleMeshShape> shape;
};

BulletTriangleMesh::BulletTriangleMesh()
    : impl_(std::make_unique<Impl>()) {
}
BulletTriangleMesh::~BulletTriangleMesh() = default;

void BulletTriangleMesh::build(const std::vector<Vec3>& vertices, const std::vector<Triangle>& triangles) {
    impl_->shape.reset();
    impl_->mesh = std::make_unique<btTriangleMesh>(true, false);
    for (const Triangle& t : triangles)
        impl_->mesh->addTriangle(toBullet(vertices[t[0]]), toBullet(vertices[t[1]]), toBullet(vertices[t[2]]));
    impl_->shape = std::make_unique<btBvhTriangleMeshShape>(impl_->mesh.get(), true, true);
}

bool BulletTriangleMesh::closest(const Vec3& p, double range, SurfacePoint& out) const {
    ClosestTriangle visitor(p);
    const btVector3 lo = toBullet(p - Vec3::Constant(range)), hi = toBullet(p + Vec3::Constant(range));
    impl_->shape->processAllTriangles(&visitor, lo, hi);
    if (!visitor.found() || visitor.best_ >= range)
        return false;
    const Vec3 delta = p - visitor.point_;
    const double side = delta.dot(visitor.face_) >= 0 ? 1.0 : -1.0;
    out.distance = side * visitor.best_;
    out.witness = visitor.point_;
    // Over a face the normal is the face's (exact, also at distance 0); at
    // an edge or a vertex it is the direction from the closest point.
    out.normal = visitor.interior_ || visitor.best_ == 0 ? visitor.face_ : Vec3(side * delta / visitor.best_);
    out.curvature.setZero();
    return true;
}

} // namespace flexgraph
