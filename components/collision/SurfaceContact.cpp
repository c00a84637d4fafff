/// SurfaceContact: see SurfaceContact.h for the model.

#include "components/collision/SurfaceContact.h"

#include <algorithm>
#include <atomic>
#include <stdexcept>
#include <unordered_map>

#include <Eigen/Eigenvalues>

#include "components/collision/AdditiveCCD.h"
#include "components/collision/ContactPairs.h"
#include "components/collision/ContactPotential.h"
#include "components/collision/DeepContacts.h"
#include "components/collision/PrimitiveDistance.h"
#include "framework/core/Error.h"

namespace flexgraph {

using namespace collision;

namespace {

std::atomic<std::uint64_t> nextId{1};

} // namespace

struct SurfaceContact::Workspace {
    Geometry pass;  ///< an evaluation's
    Geometry swept; ///< the CCD's: start positions, swept boxes
    Geometry end;   ///< the CCD's end positions
};

SurfaceContact::SurfaceContact(const Component& owner, std::vector<const CollisionModel*> moving,
                               std::vector<const CollisionModel*> fixed, const ContactDistances& distances,
                               Hessian hessian, const ModelPairFilter& filter)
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
            if (filter && !filter(ma, mb))
                continue;
            const bool tetrahedra =
                ma.kind() == CollisionModel::Kind::Tetrahedron || mb.kind() == CollisionModel::Kind::Tetrahedron;
            hasTetrahedra_ = hasTetrahedra_ || tetrahedra;
            if (distances_.discrete && !tetrahedra)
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

} // namespace

void SurfaceContact::prepare(Geometry& g, const Configuration& q, double reach, const Geometry* end) const {
    for (std::size_t m = 0; m < models_.size(); ++m) {
        gatherPositions(*models_[m], q, *g.models[m]);
        buildBoxes(*models_[m], *g.models[m], reach, end != nullptr ? end->models[m].get() : nullptr);
    }
}

template <class Visit>
void SurfaceContact::forEachNearModelPair(Geometry& g, const Geometry* end, Visit&& visit) const {
    for (const ModelPair& mp : pairs_) {
        const auto ia = static_cast<std::size_t>(mp.a), ib = static_cast<std::size_t>(mp.b);
        const Side a{models_[ia], g.models[ia].get(), end != nullptr ? end->models[ia].get() : nullptr, mp.a};
        const Side b{models_[ib], g.models[ib].get(), end != nullptr ? end->models[ib].get() : nullptr, mp.b};
        if (!a.geometry->bounds.overlaps(b.geometry->bounds))
            continue; // the broad phase: the models are apart
        try {
            if (!visit(mp, a, b))
                return;
        } catch (const std::length_error& e) {
            throw SceneError(location(), path_,
                             "between " + a.model->path() + " and " + b.model->path() + ": " + e.what() +
                                 "; lower the intersection's distances");
        }
    }
}

double SurfaceContact::run(const Configuration& q, const Pass& pass) const {
    Workspace& ws = workspace();
    Geometry& g = ws.pass;
    // Boxes reach the contact band; a report counts proximities to the alarm distance.
    const double reach =
        0.5 * (pass.report != nullptr ? std::max(distances_.alarm, distances_.contact) : distances_.contact);
    prepare(g, q, reach, nullptr);
    double energy = 0;
    bool touching = false;
    PairVertices<4> v;
    int count = 0;
    forEachNearModelPair(g, nullptr, [&](const ModelPair& mp, const Side& a, const Side& b) {
        const double stiffnessProduct = a.model->contactStiffness() * b.model->contactStiffness();
        forEachCandidate(a, b, mp.a == mp.b, g.pairs, [&](PairKind kind, const Side& s, int i, const Side& o, int j) {
            if (touching || !candidateVertices(kind, s, i, o, j, mp.oneBody, v, count) || involvesDeep(mp, v, count))
                return;
            const PairBand pb = bandOf(kind, v, stiffnessProduct, distances_);
            const double gap = pb.gap;
            if (!(gap > 0)) {
                touching = true;
                if (pass.touching != nullptr)
                    *pass.touching = describeTouching(kind, s, o, v, count, gap);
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
        return !touching;
    });
    if (touching)
        return invalidEnergy;
    if (!penaltyPairs_.empty())
        energy += addPenaltyTerms(ws, pass);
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
    penaltyPairs_.clear();
    for (auto& sides : deep_)
        for (std::vector<char>& flags : sides)
            flags.clear();
    if (mu_ == 0 && !hasTetrahedra_ && !distances_.rayTrace)
        return;
    Workspace& ws = workspace();
    Geometry& g = ws.pass;
    const double reach = 0.5 * distances_.contact;
    prepare(g, q0, reach, nullptr);
    if (hasTetrahedra_)
        anchorTetrahedronPairs(g);
    if (distances_.rayTrace)
        anchorDeepPairs(g);
    if (mu_ == 0)
        return;
    PairVertices<4> v;
    int count = 0;
    forEachNearModelPair(g, nullptr, [&](const ModelPair& mp, const Side& a, const Side& b) {
        const double stiffnessProduct = a.model->contactStiffness() * b.model->contactStiffness();
        forEachCandidate(a, b, mp.a == mp.b, g.pairs, [&](PairKind kind, const Side& s, int i, const Side& o, int j) {
            if (!candidateVertices(kind, s, i, o, j, mp.oneBody, v, count) || involvesDeep(mp, v, count))
                return;
            const PairBand pb = bandOf(kind, v, stiffnessProduct, distances_);
            if (!(pb.gap > 0) || pb.gap >= pb.band)
                return;
            FrictionPair fp;
            fp.count = count;
            fp.weights.head<4>() = closestCoefficients(kind, v);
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
        return true;
    });
}

void SurfaceContact::anchorTetrahedronPairs(Geometry& g) {
    std::vector<Vec3> normals;
    TetrahedronHit hit;
    for (const ModelPair& mp : pairs_) {
        const auto ia = static_cast<std::size_t>(mp.a), ib = static_cast<std::size_t>(mp.b);
        const bool aTetrahedra = models_[ia]->kind() == CollisionModel::Kind::Tetrahedron;
        const bool bTetrahedra = models_[ib]->kind() == CollisionModel::Kind::Tetrahedron;
        if (aTetrahedra == bTetrahedra)
            continue; // the pipeline pairs tetrahedra with point models only
        const int pi = aTetrahedra ? mp.b : mp.a, ti = aTetrahedra ? mp.a : mp.b;
        const CollisionModel& pm = *models_[static_cast<std::size_t>(pi)];
        const CollisionModel& tm = *models_[static_cast<std::size_t>(ti)];
        ModelGeometry& gp = *g.models[static_cast<std::size_t>(pi)];
        ModelGeometry& gt = *g.models[static_cast<std::size_t>(ti)];
        if (!pm.hasNormals() || !gp.bounds.overlaps(gt.bounds))
            continue;
        pointNormals(pm, gp.x, normals);
        g.pairs.clear();
        gp.points.overlaps(gt.tetrahedra, g.pairs);
        const double offset = pm.proximity() + tm.proximity(); // SOFA's d0, the intersection's distance being 0
        const double product = pm.contactStiffness() * tm.contactStiffness();
        for (const auto& [i, j] : g.pairs) {
            const Index p = pm.points()[static_cast<std::size_t>(i)];
            const Tetrahedron& t = tm.tetrahedra()[static_cast<std::size_t>(j)];
            if (normals[p].isZero(0) || (mp.oneBody && std::find(t.begin(), t.end(), p) != t.end()))
                continue;
            if (!pointInTetrahedron(gp.x[p], normals[p], gt.x[t[0]], gt.x[t[1]], gt.x[t[2]], gt.x[t[3]], hit))
                continue;
            PenaltyPair tp;
            tp.index = {p, t[0], t[1], t[2], t[3]};
            tp.model = {pi, ti, ti, ti, ti};
            tp.c << 1, -hit.weights[0], -hit.weights[1], -hit.weights[2], -hit.weights[3];
            tp.normal = -normals[p];
            tp.offset = offset;
            tp.stiffness = offset > 0 ? product / offset : product;
            addPenaltyPair(tp, g);
        }
    }
}

void SurfaceContact::addPenaltyPair(const PenaltyPair& pp, const Geometry& g) {
    penaltyPairs_.push_back(pp);
    if (mu_ == 0)
        return;
    // r0 summed as addFrictionTerms sums r: at q0 the friction sees u = 0 exactly.
    Vec3 r0 = Vec3::Zero();
    for (int k = 0; k < pp.count; ++k)
        r0 += pp.c[k] * g.models[static_cast<std::size_t>(pp.model[static_cast<std::size_t>(k)])]->x[pp.index[k]];
    // Friction anchors on the same vector r = P - X, under the penalty's normal force k p0.
    FrictionPair fp;
    fp.count = pp.count;
    fp.index = pp.index;
    fp.model = pp.model;
    fp.weights = pp.c;
    fp.anchor.active = true;
    fp.anchor.normalForce = pp.stiffness * std::max(0.0, pp.offset - pp.normal.dot(r0));
    fp.anchor.start = r0;
    fp.anchor.projector = Mat3::Identity() - pp.normal * pp.normal.transpose();
    friction_.push_back(fp);
}

void SurfaceContact::anchorDeepPairs(Geometry& g) {
    std::vector<Vec3> normals;
    std::vector<int> buffer;
    std::vector<DeepPointTriangle> deep;
    deep_.resize(pairs_.size());
    forEachNearModelPair(g, nullptr, [&](const ModelPair& mp, const Side& a, const Side& b) {
        if (mp.oneBody || !a.model->rayTraced() || !b.model->rayTraced())
            return true;
        // SOFA's d0 and stiffness for a ray-traced contact: the intersection's contact distance counts.
        const double offset = distances_.contact + a.model->proximity() + b.model->proximity();
        const double product = a.model->contactStiffness() * b.model->contactStiffness();
        auto& flags = deep_[static_cast<std::size_t>(&mp - pairs_.data())];
        for (int side = 0; side < 2; ++side) {
            const Side& s = side == 0 ? a : b;
            const Side& o = side == 0 ? b : a;
            pointNormals(*s.model, s.geometry->x, normals);
            deep.clear();
            findDeepPenetrations(*s.model, *s.geometry, normals, *o.model, *o.geometry, buffer, deep);
            std::vector<char>& marks = flags[static_cast<std::size_t>(side)];
            if (deep.empty())
                continue; // no crossing found: the surfaces are apart, their barrier holds
            marks.assign(s.geometry->x.size(), 0);
            for (const DeepPointTriangle& d : deep) {
                const Triangle& t = o.model->triangles()[static_cast<std::size_t>(d.triangle)];
                PenaltyPair pp;
                pp.count = 4;
                pp.index = {d.point, t[0], t[1], t[2], 0};
                pp.model = {s.index, o.index, o.index, o.index, 0};
                pp.c << 1, -d.weights[0], -d.weights[1], -d.weights[2], 0;
                pp.normal = -d.normal; // P - Q = t n: p0 = d0 + t
                pp.offset = offset;
                pp.stiffness = offset > 0 ? product / offset : product;
                addPenaltyPair(pp, g); // r0 = t n, to rounding
                marks[d.point] = 1;
            }
            // The other vertices inside lose their barrier too, with no penalty (SOFA's ray trace skips them).
            markPointsInside(*s.model, *s.geometry, normals, *o.model, *o.geometry, buffer, marks);
        }
        return true;
    });
}

bool SurfaceContact::involvesDeep(const ModelPair& mp, const PairVertices<4>& v, int count) const {
    if (deep_.empty())
        return false;
    const auto& flags = deep_[static_cast<std::size_t>(&mp - pairs_.data())];
    if (flags[0].empty() && flags[1].empty())
        return false;
    for (int k = 0; k < count; ++k) {
        const std::vector<char>& f = flags[v.model[static_cast<std::size_t>(k)] == mp.a ? 0 : 1];
        if (!f.empty() && f[v.index[static_cast<std::size_t>(k)]] != 0)
            return true;
    }
    return false;
}

double SurfaceContact::addPenaltyTerms(const Workspace& ws, const Pass& pass) const {
    double energy = 0;
    const auto& models = ws.pass.models;
    for (const PenaltyPair& tp : penaltyPairs_) {
        Vec3 r = Vec3::Zero();
        for (int k = 0; k < tp.count; ++k)
            r += tp.c[k] * models[static_cast<std::size_t>(tp.model[static_cast<std::size_t>(k)])]->x[tp.index[k]];
        // Out of contact the blocks are still written (zero): the matrix keeps its pattern over the step.
        const double penetration = std::max(0.0, tp.offset - tp.normal.dot(r));
        const double active = penetration > 0 ? 1.0 : 0.0;
        energy += 0.5 * tp.stiffness * penetration * penetration;
        // dp/dx_k = -c_k normal: the force on x_k is k p c_k normal, the Hessian k c_k c_l normal normal^T.
        const Mat3 nn = active * tp.stiffness * tp.normal * tp.normal.transpose();
        for (int k = 0; k < tp.count; ++k) {
            const int dk = models[static_cast<std::size_t>(tp.model[static_cast<std::size_t>(k)])]->dof[tp.index[k]];
            if (dk < 0)
                continue;
            if (pass.force != nullptr)
                pass.force->segment<3>(dk) += tp.stiffness * penetration * tp.c[k] * tp.normal;
            if (pass.stiffness == nullptr)
                continue;
            for (int l = 0; l < tp.count; ++l) {
                const int dl =
                    models[static_cast<std::size_t>(tp.model[static_cast<std::size_t>(l)])]->dof[tp.index[l]];
                if (dl >= 0)
                    pass.stiffness->addBlock(dk, dl, pass.scale * tp.c[k] * tp.c[l] * nn);
            }
        }
    }
    return energy;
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
    for (std::size_t m = 0; m < models_.size(); ++m)
        gatherPositions(*models_[m], x1, *end.models[m]);
    prepare(start, x0, 0, &end);
    double t = 1;
    PairVertices<4> v;
    int count = 0;
    forEachNearModelPair(start, &end, [&](const ModelPair& mp, const Side& a, const Side& b) {
        forEachCandidate(
            a, b, mp.a == mp.b, start.pairs, [&](PairKind kind, const Side& s, int i, const Side& o, int j) {
                if (t == 0 || !candidateVertices(kind, s, i, o, j, mp.oneBody, v, count) || involvesDeep(mp, v, count))
                    return; // a deep vertex may cross back out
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
        return t > 0;
    });
    return t;
}

} // namespace flexgraph
