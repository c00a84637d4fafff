/// Candidate pairs of SurfaceContact: see ContactPairs.h.

#include "components/collision/ContactPairs.h"

#include <algorithm>
#include <cmath>

#include "components/collision/PrimitiveDistance.h"
#include "framework/core/Text.h"

namespace flexgraph::collision {

namespace {

Box boxOf(std::initializer_list<Vec3> points, double grow) {
    Box b{*points.begin(), *points.begin()};
    for (const Vec3& p : points) {
        b.lo = b.lo.cwiseMin(p);
        b.hi = b.hi.cwiseMax(p);
    }
    b.grow(grow);
    return b;
}

bool sharesVertex(const Edge& e, const Edge& f) {
    return e[0] == f[0] || e[0] == f[1] || e[1] == f[0] || e[1] == f[1];
}

bool hasVertex(const Triangle& t, Index p) {
    return t[0] == p || t[1] == p || t[2] == p;
}

} // namespace

void gatherPositions(const CollisionModel& model, const Configuration& q, ModelGeometry& g) {
    const MechanicalState& s = model.state();
    const std::size_t n = model.pointCount();
    g.x.resize(n);
    g.dof.resize(n);
    if (model.isStatic()) {
        std::copy(model.staticPositions().begin(), model.staticPositions().end(), g.x.begin());
        std::fill(g.dof.begin(), g.dof.end(), -1);
        return;
    }
    const StateLayout& l = s.layout();
    for (std::size_t i = 0; i < n; ++i) {
        g.x[i] = q.point(l, static_cast<Index>(i));
        g.dof[i] = dofIndex<Vec3Types>(l, static_cast<Index>(i));
    }
}

void buildBoxes(const CollisionModel& model, ModelGeometry& g, double reach, const ModelGeometry* end) {
    const double grow = reach + model.proximity();
    const auto sweep = [&](Box b, std::initializer_list<Index> vertices) {
        if (end != nullptr)
            for (Index v : vertices)
                b.merge(Box{end->x[v], end->x[v]});
        return b;
    };
    g.pointBoxes.clear();
    for (Index p : model.points()) {
        Box b = sweep(boxOf({g.x[p]}, 0), {p});
        b.grow(grow + model.radius(p));
        g.pointBoxes.push_back(b);
    }
    g.edgeBoxes.clear();
    for (const Edge& e : model.edges()) {
        Box b = sweep(boxOf({g.x[e[0]], g.x[e[1]]}, 0), {e[0], e[1]});
        b.grow(grow);
        g.edgeBoxes.push_back(b);
    }
    g.triangleBoxes.clear();
    for (const Triangle& t : model.triangles()) {
        Box b = sweep(boxOf({g.x[t[0]], g.x[t[1]], g.x[t[2]]}, 0), {t[0], t[1], t[2]});
        b.grow(grow);
        g.triangleBoxes.push_back(b);
    }
    g.tetrahedronBoxes.clear();
    for (const Tetrahedron& t : model.tetrahedra()) {
        Box b = sweep(boxOf({g.x[t[0]], g.x[t[1]], g.x[t[2]], g.x[t[3]]}, 0), {t[0], t[1], t[2], t[3]});
        b.grow(grow);
        g.tetrahedronBoxes.push_back(b);
    }
    // The model's overall box, for the broad phase.
    g.bounds = g.pointBoxes.empty() ? Box{} : g.pointBoxes.front();
    for (const Box& b : g.pointBoxes)
        g.bounds.merge(b);
    g.points.assign(g.pointBoxes);
    g.edges.assign(g.edgeBoxes);
    g.triangles.assign(g.triangleBoxes);
    g.tetrahedra.assign(g.tetrahedronBoxes);
}

bool candidateVertices(PairKind kind, const Side& s, int i, const Side& o, int j, bool self, PairVertices<4>& out,
                       int& count) {
    const CollisionModel& ms = *s.model;
    const CollisionModel& mo = *o.model;
    out.thickness = ms.proximity() + mo.proximity();
    const auto set = [&](int v, const Side& side, Index index) {
        out.index[static_cast<std::size_t>(v)] = index;
        out.side[static_cast<std::size_t>(v)] = side.geometry;
        out.end[static_cast<std::size_t>(v)] = side.end;
        out.model[static_cast<std::size_t>(v)] = side.index;
    };
    switch (kind) {
    case PairKind::PointTriangle: {
        const Index p = ms.points()[static_cast<std::size_t>(i)];
        const Triangle& t = mo.triangles()[static_cast<std::size_t>(j)];
        if (self && hasVertex(t, p))
            return false;
        set(0, s, p), set(1, o, t[0]), set(2, o, t[1]), set(3, o, t[2]);
        out.thickness += ms.radius(p);
        count = 4;
        return true;
    }
    case PairKind::EdgeEdge: {
        const Edge& e = ms.edges()[static_cast<std::size_t>(i)];
        const Edge& f = mo.edges()[static_cast<std::size_t>(j)];
        if (self && sharesVertex(e, f))
            return false;
        set(0, s, e[0]), set(1, s, e[1]), set(2, o, f[0]), set(3, o, f[1]);
        count = 4;
        return true;
    }
    case PairKind::PointEdge: {
        const Index p = ms.points()[static_cast<std::size_t>(i)];
        const Edge& e = mo.edges()[static_cast<std::size_t>(j)];
        if (self && (e[0] == p || e[1] == p))
            return false;
        set(0, s, p), set(1, o, e[0]), set(2, o, e[1]);
        out.thickness += ms.radius(p);
        count = 3;
        return true;
    }
    case PairKind::PointPoint: {
        const Index p = ms.points()[static_cast<std::size_t>(i)];
        const Index q = mo.points()[static_cast<std::size_t>(j)];
        set(0, s, p), set(1, o, q);
        out.thickness += ms.radius(p) + mo.radius(q);
        count = 2;
        return true;
    }
    }
    return false;
}

Eigen::Vector4d closestCoefficients(PairKind kind, const PairVertices<4>& v) {
    switch (kind) {
    case PairKind::PointTriangle: {
        const Vec3 w = closestOnTriangle(v.x(0), v.x(1), v.x(2), v.x(3)).weights;
        return {1, -w[0], -w[1], -w[2]};
    }
    case PairKind::EdgeEdge: {
        const Eigen::Vector2d st = closestOnSegments(v.x(0), v.x(1), v.x(2), v.x(3));
        return {1 - st[0], st[0], -(1 - st[1]), -st[1]};
    }
    case PairKind::PointEdge: {
        const Vec3 ab = v.x(2) - v.x(1);
        const double length2 = ab.squaredNorm();
        const double t = length2 > 0 ? std::clamp((v.x(0) - v.x(1)).dot(ab) / length2, 0.0, 1.0) : 0.0;
        return {1, -(1 - t), -t, 0};
    }
    case PairKind::PointPoint:
        return {1, -1, 0, 0};
    }
    return Eigen::Vector4d::Zero();
}

const char* kindName(PairKind kind) {
    switch (kind) {
    case PairKind::PointTriangle:
        return "point-triangle";
    case PairKind::EdgeEdge:
        return "edge-edge";
    case PairKind::PointEdge:
        return "point-edge";
    case PairKind::PointPoint:
        return "point-point";
    }
    return "";
}

double squaredDistanceOf(PairKind kind, const PairVertices<4>& v) {
    switch (kind) {
    case PairKind::PointTriangle:
        return pointTriangleSquaredDistance(v.x(0), v.x(1), v.x(2), v.x(3));
    case PairKind::EdgeEdge:
        return edgeEdgeSquaredDistance(v.x(0), v.x(1), v.x(2), v.x(3));
    case PairKind::PointEdge:
        return pointEdgeSquaredDistance(v.x(0), v.x(1), v.x(2));
    case PairKind::PointPoint:
        return (v.x(0) - v.x(1)).squaredNorm();
    }
    return 0;
}

PairBand bandOf(PairKind kind, PairVertices<4>& v, double stiffnessProduct, const ContactDistances& distances) {
    PairBand b;
    b.stiffness = stiffnessProduct / (distances.contact + v.thickness);
    b.band = distances.contact;
    if (distances.discrete) {
        b.band = v.thickness;
        v.thickness = 0;
    }
    b.gap = std::sqrt(squaredDistanceOf(kind, v)) - v.thickness;
    return b;
}

/// Adds a pair in contact (0 < gap < d_c): its energy, and its force and

std::string describeTouching(PairKind kind, const Side& s, const Side& o, const PairVertices<4>& v, int count,
                             double gap) {
    std::string points;
    for (int k = 0; k < count; ++k)
        points += (k == 0 ? "" : " ") + std::to_string(v.index[static_cast<std::size_t>(k)]);
    return std::string(kindName(kind)) + " pair of " + s.model->path() + " and " + o.model->path() + " (points " +
           points + ") touch: gap " + text::formatDouble(gap) + " m";
}

} // namespace flexgraph::collision
