#pragma once
/// The candidate primitive pairs of SurfaceContact (SurfaceContact.h): each
/// collision model's positions and primitive boxes in btDbvt trees, the
/// pairs of primitives whose boxes overlap, and what a pair needs to be
/// evaluated (its vertices, thickness, contact band, closest-point weights).
/// Internal to components/collision.

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "components/collision/BoxTree.h"
#include "components/collision/CollisionModel.h"
#include "framework/mechanics/Configuration.h"

namespace flexgraph {

/// The detection settings of a pipeline's intersection method (and narrow phase).
struct ContactDistances {
    double alarm = 0;   ///< SOFA's alarmDistance (m): pairs nearer than this are reported as proximities
    double contact = 0; ///< d_c (m): pairs nearer than this push apart
    /// SOFA's DiscreteIntersection: contact is overlap of the primitives'
    /// thicknesses (sphere radii, proximities). A pair's d_c is then its
    /// thickness and its gap the bare distance: the spheres push apart as
    /// soon as they overlap, and the barrier is at coincident centres.
    bool discrete = false;
    /// RayTraceNarrowPhase: the vertices of TriangleOctreeCollisionModels
    /// deep inside another one are contacts too (DeepContacts.h).
    bool rayTrace = false;
};

namespace collision {

/// One model's positions, degrees of freedom and primitive trees.
struct ModelGeometry {
    std::vector<Vec3> x;  ///< by state point index (m)
    std::vector<int> dof; ///< the first DOF of each point; -1 on a static model
    std::vector<Box> pointBoxes, edgeBoxes, triangleBoxes, tetrahedronBoxes;
    BoxTree points, edges, triangles, tetrahedra;
    Box bounds;
    explicit ModelGeometry(double margin)
        : points(margin)
        , edges(margin)
        , triangles(margin)
        , tetrahedra(margin) {}
};

/// The geometry of one pass, and of the CCD's swept boxes.
struct Geometry {
    std::vector<std::unique_ptr<ModelGeometry>> models;
    std::vector<IndexPair> pairs;
};

/// A model's positions from q (or its static copy) and its DOF indices.
void gatherPositions(const CollisionModel& model, const Configuration& q, ModelGeometry& g);
/// Each primitive's box grown by `reach` plus its own thickness, and the
/// trees of them. With `end`, a box holds the primitive at both ends of a
/// straight motion (the CCD's swept boxes).
void buildBoxes(const CollisionModel& model, ModelGeometry& g, double reach, const ModelGeometry* end);

enum class PairKind { PointTriangle, EdgeEdge, PointEdge, PointPoint };

/// One model of a pair and its geometry.
struct Side {
    const CollisionModel* model = nullptr;
    ModelGeometry* geometry = nullptr;
    const ModelGeometry* end = nullptr; ///< the CCD's end positions
    int index = 0;                      ///< the model's, in SurfaceContact::models_
};

/// Calls visit(kind, s, i, o, j) for every candidate pair of primitive i of
/// side s and primitive j of side o whose boxes overlap; for point-triangle
/// and point-edge pairs s holds the point. `self`: a and b are one model.
template <class Visit>
void forEachCandidate(Side a, Side b, bool self, std::vector<IndexPair>& buffer, Visit&& visit) {
    const auto visitOverlaps = [&](PairKind kind, Side s, BoxTree& ts, Side o, BoxTree& to) {
        buffer.clear();
        if (&ts == &to)
            ts.selfOverlaps(buffer);
        else
            ts.overlaps(to, buffer);
        for (const auto& [i, j] : buffer)
            visit(kind, s, i, o, j);
    };
    const auto pointsOnly = [](const CollisionModel& m) {
        return m.pointsOnly();
    };
    const auto linesOnly = [](const CollisionModel& m) {
        return m.kind() == CollisionModel::Kind::Line;
    };
    ModelGeometry& ga = *a.geometry;
    ModelGeometry& gb = *b.geometry;
    if (b.model->hasTriangles())
        visitOverlaps(PairKind::PointTriangle, a, ga.points, b, gb.triangles);
    if (!self && a.model->hasTriangles())
        visitOverlaps(PairKind::PointTriangle, b, gb.points, a, ga.triangles);
    if (a.model->hasEdges() && b.model->hasEdges())
        visitOverlaps(PairKind::EdgeEdge, a, ga.edges, b, gb.edges);
    if (pointsOnly(*a.model) && linesOnly(*b.model))
        visitOverlaps(PairKind::PointEdge, a, ga.points, b, gb.edges);
    if (!self && pointsOnly(*b.model) && linesOnly(*a.model))
        visitOverlaps(PairKind::PointEdge, b, gb.points, a, ga.edges);
    if (pointsOnly(*a.model) && pointsOnly(*b.model))
        visitOverlaps(PairKind::PointPoint, a, ga.points, b, gb.points);
}

/// The vertices of one candidate pair: stacked positions, DOFs, thickness.
template <int N>
struct PairVertices {
    std::array<Index, N> index{};
    std::array<const ModelGeometry*, N> side{};
    std::array<const ModelGeometry*, N> end{}; ///< the CCD's
    std::array<int, N> model{};                ///< each vertex's model
    double thickness = 0;

    Vec3 x(int v) const { return side[v]->x[index[v]]; }
    int dof(int v) const { return side[v]->dof[index[v]]; }
    /// The motion of vertex v to the CCD's end positions.
    Vec3 dx(int v) const { return end[v]->x[index[v]] - x(v); }
};

/// The vertices of a candidate, or false when self-contact excludes it
/// (primitives sharing a vertex); `count` is set to their number.
bool candidateVertices(PairKind kind, const Side& s, int i, const Side& o, int j, bool self, PairVertices<4>& out,
                       int& count);
/// The coefficients c of the vector r = sum c_i x_i between a pair's
/// closest points (PrimitiveDistance.h).
Eigen::Vector4d closestCoefficients(PairKind kind, const PairVertices<4>& v);
const char* kindName(PairKind kind);
/// The pair's squared distance D.
double squaredDistanceOf(PairKind kind, const PairVertices<4>& v);

/// A candidate's contact band (m), pair stiffness (N/m) and gap (m): SOFA's
/// stiffness k_A k_B / (d_c + thickness); under DiscreteIntersection (d_c =
/// 0) the band is the thickness and the barrier is at zero distance (then
/// v.thickness is set to 0).
struct PairBand {
    double band = 0, stiffness = 0, gap = 0;
};

PairBand bandOf(PairKind kind, PairVertices<4>& v, double stiffnessProduct, const ContactDistances& distances);

/// "point-triangle pair of A and B (points ...) touch: gap ... m".
std::string describeTouching(PairKind kind, const Side& s, const Side& o, const PairVertices<4>& v, int count,
                             double gap);

} // namespace collision
} // namespace flexgraph
