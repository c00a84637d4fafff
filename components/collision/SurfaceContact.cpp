/// SurfaceContact: see SurfaceContact.h for the model.

#include "components/collision/SurfaceContact.h"

#include <algorithm>
#include <atomic>
#include <unordered_map>

#include <Eigen/Eigenvalues>

#include "components/collision/AdditiveCCD.h"
#include "components/collision/BoxTree.h"
#include "components/collision/ContactPotential.h"
#include "framework/core/Text.h"

namespace flexgraph {

using namespace collision;

namespace {

/// One model's positions, degrees of freedom and primitive trees.
struct ModelGeometry {
    std::vector<Vec3> x;  ///< by state point index (m)
    std::vector<int> dof; ///< the first DOF of each point; -1 on a static model
    std::vector<Box> pointBoxes, edgeBoxes, triangleBoxes;
    BoxTree points, edges, triangles;
    Box bounds;
    explicit ModelGeometry(double margin)
        : points(margin)
        , edges(margin)
        , triangles(margin) {}
};

/// The geometry of one pass, and of the CCD's swept boxes.
struct Geometry {
    std::vector<std::unique_ptr<ModelGeometry>> models;
    std::vector<IndexPair> pairs;
};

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

std::atomic<std::uint64_t> nextId{1};

} // namespace

struct SurfaceContact::Workspace {
    Geometry pass;  ///< an evaluation's
    Geometry swept; ///< the CCD's: start positions, swept boxes
    Geometry end;   ///< the CCD's end positions
};

SurfaceContact::SurfaceContact(const Component& owner, std::vector<const CollisionModel*> moving,
                               std::vector<const CollisionModel*> fixed, const ContactDistances& distances,
                               Hessian hessian)
    : path_(owner.path())
    , movingCount_(moving.size())
    , distances_(distances)
    , hessian_(hessian)
    , id_(nextId++) {
    setLocation(owner.location());
    models_ = std::move(moving);
    models_.insert(models_.end(), fixed.begin(), fixed.end());
    for (std::size_t i = 0; i < movingCount_; ++i)
        if (std::find(states_.begin(), states_.end(), &models_[i]->state()) == states_.end())
            states_.push_back(&models_[i]->state());
    // Every moving model against itself, the later moving ones and the
    // static ones, unless they share a group. Models of one state are one
    // body (SOFA: of one context): they meet only under selfCollision.
    for (std::size_t a = 0; a < movingCount_; ++a)
        for (std::size_t b = a; b < models_.size(); ++b) {
            const CollisionModel& ma = *models_[a];
            const CollisionModel& mb = *models_[b];
            const bool oneBody = &ma.state() == &mb.state();
            if (oneBody ? !(ma.selfCollision() && mb.selfCollision()) : ma.sharesGroupWith(mb))
                continue;
            if (distances_.discrete)
                requireThickness(ma, mb);
            pairs_.push_back({static_cast<int>(a), static_cast<int>(b), oneBody});
        }
}

void SurfaceContact::requireThickness(const CollisionModel& a, const CollisionModel& b) {
    const auto thick = [](const CollisionModel& m) {
        return m.proximity() > 0 || (m.kind() == CollisionModel::Kind::Sphere && m.smallestRadius() > 0);
    };
    // Every pair of the two models has the thickness of a sphere or a proximity.
    const bool sphere = a.kind() == CollisionModel::Kind::Sphere || b.kind() == CollisionModel::Kind::Sphere;
    if (a.proximity() + b.proximity() > 0 || (sphere && (thick(a) || thick(b))))
        return;
    throw ComponentError("DiscreteIntersection: " + a.path() + " and " + b.path() +
                         " have no thickness to overlap (no sphere radius, no proximity); use "
                         "MinProximityIntersection, or give a model a proximity");
}

SurfaceContact::~SurfaceContact() = default;

SurfaceContact::Workspace& SurfaceContact::workspace() const {
    thread_local std::unordered_map<std::uint64_t, std::unique_ptr<Workspace>> spaces;
    std::unique_ptr<Workspace>& ws = spaces[id_];
    if (ws == nullptr) {
        ws = std::make_unique<Workspace>();
        // Leaves are re-inserted once they move beyond a contact distance.
        for (std::size_t m = 0; m < models_.size(); ++m) {
            ws->pass.models.push_back(std::make_unique<ModelGeometry>(distances_.contact));
            ws->swept.models.push_back(std::make_unique<ModelGeometry>(distances_.contact));
        }
    }
    return *ws;
}

namespace {

/// A model's positions from q (or its static copy) and its DOF indices.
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

/// Each primitive's box grown by `reach` plus its own thickness, and the
/// trees of them. With `end`, a box holds the primitive at both ends of a
/// straight motion (the CCD's swept boxes).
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
    // The model's overall box, for the broad phase.
    g.bounds = g.pointBoxes.empty() ? Box{} : g.pointBoxes.front();
    for (const Box& b : g.pointBoxes)
        g.bounds.merge(b);
    g.points.assign(g.pointBoxes);
    g.edges.assign(g.edgeBoxes);
    g.triangles.assign(g.triangleBoxes);
}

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
        return !m.hasEdges();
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
/// (primitives sharing a vertex).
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

/// The coefficients c of the vector r = sum c_i x_i between a pair's
/// closest points (PrimitiveDistance.h).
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

} // namespace

namespace {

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

/// A candidate's contact band (m), pair stiffness (N/m) and gap (m): SOFA's
/// stiffness k_A k_B / (d_c + thickness); under DiscreteIntersection (d_c =
/// 0) the band is the thickness and the barrier is at zero distance (then
/// v.thickness is set to 0).
struct PairBand {
    double band = 0, stiffness = 0, gap = 0;
};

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
/// stiffness when the pass asks, at the DOFs of its moving vertices.
template <int N>
void addContact(PairKind kind, const PairVertices<4>& v, const LogPenalty& phi, const SurfaceContact::Pass& pass,
                double& energy) {
    const bool hessian = pass.stiffness != nullptr;
    SquaredDistance<N> distance;
    if constexpr (N == 4) {
        if (kind == PairKind::PointTriangle)
            pointTriangleSquaredDistance(v.x(0), v.x(1), v.x(2), v.x(3), distance, hessian);
        else
            edgeEdgeSquaredDistance(v.x(0), v.x(1), v.x(2), v.x(3), distance, hessian);
    } else if constexpr (N == 3) {
        pointEdgeSquaredDistance(v.x(0), v.x(1), v.x(2), distance, hessian);
    } else {
        pointPointSquaredDistance(v.x(0), v.x(1), distance, hessian);
    }
    PairTerm<N> term;
    if (!pairPotential(phi, distance, v.thickness, hessian, term))
        return;
    energy += term.energy;
    if (pass.force != nullptr)
        for (int a = 0; a < N; ++a)
            if (v.dof(a) >= 0)
                pass.force->segment<3>(v.dof(a)) -= term.gradient.template segment<3>(3 * a);
    if (!hessian)
        return;
    if (pass.projectHessian) {
        // The nearest positive semi-definite block: Newton's matrix stays
        // positive where the exact one bends sideways around a vertex.
        const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 3 * N, 3 * N>> eigen(term.hessian);
        term.hessian =
            eigen.eigenvectors() * eigen.eigenvalues().cwiseMax(0.0).asDiagonal() * eigen.eigenvectors().transpose();
    }
    for (int a = 0; a < N; ++a)
        for (int b = 0; b < N; ++b)
            if (v.dof(a) >= 0 && v.dof(b) >= 0)
                pass.stiffness->addBlock(v.dof(a), v.dof(b),
                                         pass.scale * term.hessian.template block<3, 3>(3 * a, 3 * b));
}

std::string describe(PairKind kind, const Side& s, const Side& o, const PairVertices<4>& v, int count, double gap) {
    std::string points;
    for (int k = 0; k < count; ++k)
        points += (k == 0 ? "" : " ") + std::to_string(v.index[static_cast<std::size_t>(k)]);
    return std::string(kindName(kind)) + " pair of " + s.model->path() + " and " + o.model->path() + " (points " +
           points + ") touch: gap " + text::formatDouble(gap) + " m";
}

} // namespace

double SurfaceContact::run(const Configuration& q, const Pass& pass) const {
    Workspace& ws = workspace();
    Geometry& g = ws.pass;
    // Boxes reach the contact band; a report counts proximities to the alarm distance.
    const double reach = 0.5 * (pass.report != nullptr ? std::max(distances_.alarm, distances_.contact)
                                                       : distances_.contact);
    for (std::size_t m = 0; m < models_.size(); ++m) {
        gatherPositions(*models_[m], q, *g.models[m]);
        buildBoxes(*models_[m], *g.models[m], reach, nullptr);
    }
    double energy = 0;
    bool touching = false;
    PairVertices<4> v;
    int count = 0;
    for (const ModelPair& mp : pairs_) {
        const auto ia = static_cast<std::size_t>(mp.a), ib = static_cast<std::size_t>(mp.b);
        const Side a{models_[ia], g.models[ia].get(), nullptr, mp.a};
        const Side b{models_[ib], g.models[ib].get(), nullptr, mp.b};
        if (!a.geometry->bounds.overlaps(b.geometry->bounds))
            continue; // the broad phase: the models are apart
        const double stiffnessProduct = a.model->contactStiffness() * b.model->contactStiffness();
        forEachCandidate(a, b, mp.a == mp.b, g.pairs, [&](PairKind kind, const Side& s, int i, const Side& o, int j) {
            if (touching || !candidateVertices(kind, s, i, o, j, mp.oneBody, v, count))
                return;
            const PairBand pb = bandOf(kind, v, stiffnessProduct, distances_);
            const double gap = pb.gap;
            if (!(gap > 0)) {
                touching = true;
                if (pass.touching != nullptr)
                    *pass.touching = describe(kind, s, o, v, count, gap);
                return;
            }
            if (pass.report != nullptr && gap < distances_.alarm)
                ++pass.report->proximityPairs;
            if (gap >= pb.band)
                return;
            if (pass.report != nullptr) {
                SurfaceContactReport& r = *pass.report;
                r.smallestGap = r.activePairs++ == 0 ? gap : std::min(r.smallestGap, gap);
            }
            const LogPenalty pair(pb.stiffness, pb.band);
            if (count == 4)
                addContact<4>(kind, v, pair, pass, energy);
            else if (count == 3)
                addContact<3>(kind, v, pair, pass, energy);
            else
                addContact<2>(kind, v, pair, pass, energy);
        });
        if (touching)
            return invalidEnergy;
    }
    if (eps_ > 0 && !friction_.empty())
        energy += addFrictionTerms(ws, pass);
    return energy;
}

double SurfaceContact::addFrictionTerms(const Workspace& ws, const Pass& pass) const {
    double energy = 0;
    for (const FrictionPair& fp : friction_) {
        Vec3 r = Vec3::Zero();
        for (int k = 0; k < fp.count; ++k)
            r += fp.weights[k] * ws.pass.models[static_cast<std::size_t>(fp.model[k])]->x[fp.index[k]];
        Vec3 force = Vec3::Zero();
        Mat3 stiffness = Mat3::Zero();
        energy += addFriction(fp.anchor, r, mu_, eps_, force, pass.stiffness != nullptr ? &stiffness : nullptr);
        // dr/dx_k = c_k I: the force and stiffness spread with the weights.
        for (int k = 0; k < fp.count; ++k) {
            const int dk = ws.pass.models[static_cast<std::size_t>(fp.model[k])]->dof[fp.index[k]];
            if (dk < 0)
                continue;
            if (pass.force != nullptr)
                pass.force->segment<3>(dk) += fp.weights[k] * force;
            if (pass.stiffness == nullptr)
                continue;
            for (int l = 0; l < fp.count; ++l) {
                const int dl = ws.pass.models[static_cast<std::size_t>(fp.model[l])]->dof[fp.index[l]];
                if (dl >= 0)
                    pass.stiffness->addBlock(dk, dl, pass.scale * fp.weights[k] * fp.weights[l] * stiffness);
            }
        }
    }
    return energy;
}

void SurfaceContact::beginStep(const Configuration& q0, double h) {
    eps_ = velocityEps_ * h;
    friction_.clear(); // keeps its capacity: no allocation once grown
    if (mu_ == 0)
        return;
    Workspace& ws = workspace();
    Geometry& g = ws.pass;
    const double reach = 0.5 * distances_.contact;
    for (std::size_t m = 0; m < models_.size(); ++m) {
        gatherPositions(*models_[m], q0, *g.models[m]);
        buildBoxes(*models_[m], *g.models[m], reach, nullptr);
    }
    PairVertices<4> v;
    int count = 0;
    for (const ModelPair& mp : pairs_) {
        const auto ia = static_cast<std::size_t>(mp.a), ib = static_cast<std::size_t>(mp.b);
        const Side a{models_[ia], g.models[ia].get(), nullptr, mp.a};
        const Side b{models_[ib], g.models[ib].get(), nullptr, mp.b};
        if (!a.geometry->bounds.overlaps(b.geometry->bounds))
            continue;
        const double stiffnessProduct = a.model->contactStiffness() * b.model->contactStiffness();
        forEachCandidate(a, b, mp.a == mp.b, g.pairs, [&](PairKind kind, const Side& s, int i, const Side& o, int j) {
            if (!candidateVertices(kind, s, i, o, j, mp.oneBody, v, count))
                return;
            const PairBand pb = bandOf(kind, v, stiffnessProduct, distances_);
            if (!(pb.gap > 0) || pb.gap >= pb.band)
                return;
            FrictionPair fp;
            fp.count = count;
            fp.weights = closestCoefficients(kind, v);
            Vec3 r0 = Vec3::Zero();
            for (int k = 0; k < count; ++k) {
                fp.index[static_cast<std::size_t>(k)] = v.index[static_cast<std::size_t>(k)];
                fp.model[static_cast<std::size_t>(k)] = v.model[static_cast<std::size_t>(k)];
                r0 += fp.weights[k] * v.x(k);
            }
            const Vec3 n0 = r0.normalized(); // |r0| is the distance, > 0 in contact
            fp.anchor.active = true;
            fp.anchor.normalForce = -LogPenalty(pb.stiffness, pb.band).derivative(pb.gap);
            fp.anchor.start = r0;
            fp.anchor.projector = Mat3::Identity() - n0 * n0.transpose();
            friction_.push_back(fp);
        });
    }
}

double SurfaceContact::energy(const Configuration& q) const {
    return run(q, {});
}

void SurfaceContact::addForce(const Configuration& q, DofVector& f) const {
    run(q, {.force = &f});
}

void SurfaceContact::addStiffness(const Configuration& q, MatrixAccumulator& K, double scale) const {
    run(q, {.stiffness = &K, .scale = scale, .projectHessian = hessian_ == Hessian::Projected});
}

double SurfaceContact::energyAndForce(const Configuration& q, DofVector& f) const {
    return run(q, {.force = &f});
}

void SurfaceContact::addForceAndStiffness(const Configuration& q, DofVector& f, MatrixAccumulator& K,
                                          double scale) const {
    run(q, {.force = &f, .stiffness = &K, .scale = scale, .projectHessian = hessian_ == Hessian::Projected});
}

double SurfaceContact::energyForceAndStiffness(const Configuration& q, DofVector& f, MatrixAccumulator& K,
                                               double scale) const {
    return run(q, {.force = &f, .stiffness = &K, .scale = scale, .projectHessian = hessian_ == Hessian::Projected});
}

std::string SurfaceContact::explainInvalid(const Configuration& q) const {
    std::string why;
    run(q, {.touching = &why});
    return why;
}

SurfaceContactReport SurfaceContact::measure(const Configuration& q) const {
    SurfaceContactReport report;
    run(q, {.report = &report});
    return report;
}

SurfaceContactReport SurfaceContact::current() const {
    // Each state's published positions at its offset in the (extended) vectors.
    Configuration q;
    for (const MechanicalState* s : states_) {
        const auto end = static_cast<std::size_t>(s->layout().coordOffset + s->coordCount());
        if (q.q.size() < end)
            q.q.resize(end, 0.0);
        s->writePositions(q.q.data() + s->layout().coordOffset);
    }
    return measure(q);
}

double SurfaceContact::safeFraction(const Configuration& x0, const Configuration& x1) const {
    Workspace& ws = workspace();
    Geometry& start = ws.swept;
    Geometry& end = ws.end;
    if (end.models.size() != models_.size())
        for (std::size_t m = end.models.size(); m < models_.size(); ++m)
            end.models.push_back(std::make_unique<ModelGeometry>(0.0));
    for (std::size_t m = 0; m < models_.size(); ++m) {
        gatherPositions(*models_[m], x0, *start.models[m]);
        gatherPositions(*models_[m], x1, *end.models[m]);
        buildBoxes(*models_[m], *start.models[m], 0, end.models[m].get());
    }
    double t = 1;
    PairVertices<4> v;
    int count = 0;
    for (const ModelPair& mp : pairs_) {
        const auto ia = static_cast<std::size_t>(mp.a), ib = static_cast<std::size_t>(mp.b);
        const Side a{models_[ia], start.models[ia].get(), end.models[ia].get(), mp.a};
        const Side b{models_[ib], start.models[ib].get(), end.models[ib].get(), mp.b};
        if (!a.geometry->bounds.overlaps(b.geometry->bounds))
            continue;
        forEachCandidate(
            a, b, mp.a == mp.b, start.pairs, [&](PairKind kind, const Side& s, int i, const Side& o, int j) {
                if (t == 0 || !candidateVertices(kind, s, i, o, j, mp.oneBody, v, count))
                    return;
                if (distances_.discrete)
                    v.thickness = 0; // the barrier is at zero distance
                std::array<Vec3, 4> x{}, dx{};
                for (int k = 0; k < count; ++k) {
                    x[static_cast<std::size_t>(k)] = v.x(k);
                    dx[static_cast<std::size_t>(k)] = v.dx(k);
                }
                switch (kind) {
                case PairKind::PointTriangle:
                    t = std::min(t, pointTriangleImpact(x, dx, v.thickness, t));
                    break;
                case PairKind::EdgeEdge:
                    t = std::min(t, edgeEdgeImpact(x, dx, v.thickness, t));
                    break;
                case PairKind::PointEdge:
                    t = std::min(t, pointEdgeImpact({x[0], x[1], x[2]}, {dx[0], dx[1], dx[2]}, v.thickness, t));
                    break;
                case PairKind::PointPoint:
                    t = std::min(t, pointPointImpact({x[0], x[1]}, {dx[0], dx[1]}, v.thickness, t));
                    break;
                }
            });
    }
    return t;
}

} // namespace flexgraph
