#pragma once
/// Contacts of penetrated primitives, SOFA's two detections that find a
/// point already inside a volume (internal to components/collision):
///
/// Point in tetrahedron (SOFA's TetrahedronDiscreteIntersection, under
/// DiscreteIntersection): a point P with a normal n (the normalised sum of
/// the unit normals of its surface's faces; an interior point has none and
/// is skipped), inside a tetrahedron (barycentric coordinates all >= 0),
/// gives the contact point X = P - l n, l >= 0 the distance from P along -n
/// to the tetrahedron's own boundary (its nearest face in that direction,
/// which may be an inner face of the mesh), normal -n, depth l. X's
/// barycentric weights on the tetrahedron carry the contact.
///
/// Ray trace (SOFA's RayTraceNarrowPhase on TriangleOctreeCollisionModels):
/// a vertex P of model A, inside B's bounding box, with A's vertex normal n
/// (the normalised sum of its triangles' unit normals), casts the ray
/// P - t n (t > 0). Its first hit on B, triangle T at t, is a contact when
/// B's surface faces A's there (n_T . n_P' <= 0, n_P' the normal of the
/// first triangle of A holding P) and A's own first hit along the ray, if
/// any at all (an open A is skipped), is not nearer than t and faces the
/// same way: P is then inside B's closed surface, and Q = P - t n on T is
/// where it left it. Normal n, depth t.

#include <vector>

#include "components/collision/ContactPairs.h"

namespace flexgraph::collision {

/// SOFA's normals of a model's points at positions x: the normalised sum of
/// the unit normals of the faces of model.normalFaces() at each point; zero
/// where the sum is below 1e-3 (an interior point, or a point of no face).
void pointNormals(const CollisionModel& model, const std::vector<Vec3>& x, std::vector<Vec3>& normals);

/// A point inside a tetrahedron: X = P - depth n.
struct TetrahedronHit {
    double depth = 0;
    Vec3 contact = Vec3::Zero();                       ///< X (m)
    Eigen::Vector4d weights = Eigen::Vector4d::Zero(); ///< X's barycentric weights on (a, b, c, d)
};

/// Whether P (normal n, unit) lies inside the tetrahedron (a, b, c, d), and
/// then its contact. A degenerate tetrahedron holds nothing.
bool pointInTetrahedron(const Vec3& p, const Vec3& n, const Vec3& a, const Vec3& b, const Vec3& c, const Vec3& d,
                        TetrahedronHit& out);

/// The parameter t > 0 and barycentric (u, v) of the hit of the ray
/// origin + t dir on triangle (a, b, c) (Moller-Trumbore; either face); false
/// when it misses. The hit point is (1 - u - v) a + u b + v c.
bool rayTriangle(const Vec3& origin, const Vec3& dir, const Vec3& a, const Vec3& b, const Vec3& c, double& t, double& u,
                 double& v);

/// A vertex of A inside B, found by the ray trace.
struct DeepPointTriangle {
    Index point = 0;             ///< A's
    int triangle = 0;            ///< B's
    Vec3 weights = Vec3::Zero(); ///< Q's on the triangle's vertices
    Vec3 normal = Vec3::Zero();  ///< A's normal at the vertex
    double depth = 0;            ///< t (m)
};

/// Appends the ray trace's contacts of A's vertices in B. Both geometries
/// hold positions and triangle trees (buildBoxes); normalsA are A's
/// pointNormals. `buffer` is scratch space.
void findDeepPenetrations(const CollisionModel& a, const ModelGeometry& ga, const std::vector<Vec3>& normalsA,
                          const CollisionModel& b, const ModelGeometry& gb, std::vector<int>& buffer,
                          std::vector<DeepPointTriangle>& out);

/// Marks (inside[p] = 1) the vertices p of A, inside B's bounding box, that
/// lie inside B's closed surface by the parity of the hits of the ray
/// P - t n on B (n A's normal at p; a fixed oblique direction where it has
/// none), hits at equal parameters counting once (a shared edge, coincident
/// shells): SOFA's ray trace skips some of them (its facing tests), yet
/// their barrier pairs with B would push them deeper. `inside` is sized by
/// A's positions; a ray grazing B's surface may misjudge one.
void markPointsInside(const CollisionModel& a, const ModelGeometry& ga, const std::vector<Vec3>& normalsA,
                      const CollisionModel& b, const ModelGeometry& gb, std::vector<int>& buffer,
                      std::vector<char>& inside);

} // namespace flexgraph::collision
