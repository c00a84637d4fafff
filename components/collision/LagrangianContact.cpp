#include "components/collision/LagrangianContact.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <stdexcept>

#include "components/collision/PrimitiveDistance.h"
#include "framework/core/Error.h"
#include "framework/mechanics/MechanicalState.h"

namespace flexgraph {

using namespace collision;

LagrangianContact::LagrangianContact(const Component& pipeline, std::vector<const CollisionModel*> models,
                                     const ContactDistances& distances, double mu, const ModelPairFilter& filter)
    : owner_(pipeline)
    , models_(std::move(models))
    , distances_(distances)
    , mu_(mu) {
    const double margin = 0.5 * std::max(distances_.alarm, distances_.contact);
    for (std::size_t m = 0; m < models_.size(); ++m) {
        std::size_t first = 0;
        while (&models_[first]->state() != &models_[m]->state())
            ++first;
        stateId_.push_back(static_cast<std::int64_t>(first));
        geometry_.models.push_back(std::make_unique<ModelGeometry>(margin));
        trianglesAt_.emplace_back(models_[m]->pointCount());
        deepPoint_.emplace_back(models_[m]->pointCount(), 0);
        const auto& triangles = models_[m]->triangles();
        for (std::size_t t = 0; t < triangles.size(); ++t)
            for (Index p : triangles[t])
                trianglesAt_.back()[p].push_back(static_cast<int>(t));
    }
    // SOFA's rule: one state's models meet only under selfCollision;
    // others unless they share a group; two static models never.
    for (int a = 0; a < static_cast<int>(models_.size()); ++a)
        for (int b = a; b < static_cast<int>(models_.size()); ++b) {
            const CollisionModel& ma = *models_[static_cast<std::size_t>(a)];
            const CollisionModel& mb = *models_[static_cast<std::size_t>(b)];
            if (ma.isStatic() && mb.isStatic())
                continue;
            const bool oneState = &ma.state() == &mb.state();
            if (oneState ? !(ma.selfCollision() && mb.selfCollision()) : ma.sharesGroupWith(mb))
                continue;
            if (a == b && !ma.selfCollision())
                continue;
            if (filter && !filter(ma, mb))
                continue;
            pairs_.push_back({a, b});
        }
}

LagrangianContact::~LagrangianContact() = default;

void LagrangianContact::readPositions() {
    for (std::size_t m = 0; m < models_.size(); ++m) {
        const CollisionModel& model = *models_[m];
        ModelGeometry& g = *geometry_.models[m];
        const std::size_t n = model.pointCount();
        g.x.resize(n);
        g.dof.assign(n, -1);
        if (model.isStatic()) {
            std::copy(model.staticPositions().begin(), model.staticPositions().end(), g.x.begin());
            continue;
        }
        const MechanicalState& s = model.state();
        coords_.resize(static_cast<std::size_t>(s.coordCount()));
        s.writePositions(coords_.data());
        const int stride = coordSize(s.kind());
        for (std::size_t i = 0; i < n; ++i)
            g.x[i] = Vec3(coords_[stride * i], coords_[stride * i + 1], coords_[stride * i + 2]);
    }
}

void LagrangianContact::beginConstraintStep() {
    readPositions();
    const double alarm = distances_.discrete ? 0.0 : std::max(distances_.alarm, distances_.contact);
    for (std::size_t m = 0; m < models_.size(); ++m)
        buildBoxes(*models_[m], *geometry_.models[m], 0.5 * alarm, nullptr);
    contacts_.clear();
    for (const ModelPair& mp : pairs_) {
        const auto ia = static_cast<std::size_t>(mp.a), ib = static_cast<std::size_t>(mp.b);
        const Side a{models_[ia], geometry_.models[ia].get(), nullptr, mp.a};
        const Side b{models_[ib], geometry_.models[ib].get(), nullptr, mp.b};
        if (!a.geometry->bounds.overlaps(b.geometry->bounds))
            continue;
        const bool oneBody = &a.model->state() == &b.model->state();
        if (a.model->kind() == CollisionModel::Kind::Tetrahedron ||
            b.model->kind() == CollisionModel::Kind::Tetrahedron) {
            if (a.model->kind() == CollisionModel::Kind::Point)
                addTetrahedronContacts(a, b, oneBody);
            else if (b.model->kind() == CollisionModel::Kind::Point)
                addTetrahedronContacts(b, a, oneBody);
            continue;
        }
        const bool deep = distances_.rayTrace && !oneBody && a.model->rayTraced() && b.model->rayTraced();
        if (deep) {
            addDeepContacts(a, b);
            addDeepContacts(b, a);
        }
        addProximityContacts(a, b, mp.a == mp.b, oneBody, deep, alarm);
        if (deep)
            for (std::size_t m : {ia, ib})
                std::fill(deepPoint_[m].begin(), deepPoint_[m].end(), 0);
    }
    removeDuplicates();
}

void LagrangianContact::addProximityContacts(const Side& a, const Side& b, bool self, bool oneBody, bool deep,
                                             double alarm) {
    const auto isDeep = [&](const PairVertices<4>& pv, int n) {
        for (int k = 0; k < n; ++k)
            if (deepPoint_[static_cast<std::size_t>(pv.model[static_cast<std::size_t>(k)])]
                          [pv.index[static_cast<std::size_t>(k)]] != 0)
                return true;
        return false;
    };
    PairVertices<4> v;
    int count = 0;
    try {
        forEachCandidate(a, b, self, geometry_.pairs, [&](PairKind kind, const Side& s, int i, const Side& o, int j) {
            if (!candidateVertices(kind, s, i, o, j, oneBody, v, count))
                return;
            if (deep && isDeep(v, count))
                return; // the ray trace's contact holds it
            if (kind == PairKind::PointTriangle && leftToNeighbour(v, j, o.index))
                return;
            if (kind == PairKind::EdgeEdge && a.model->hasTriangles() && b.model->hasTriangles() && endsAtVertex(v))
                return;
            addContact(kind, v, count, alarm);
        });
    } catch (const std::length_error& e) {
        throw SceneError(owner_.location(), owner_.path(),
                         "between " + a.model->path() + " and " + b.model->path() + ": " + e.what() +
                             "; lower the intersection's distances");
    }
}

bool LagrangianContact::endsAtVertex(const PairVertices<4>& v) {
    const Eigen::Vector2d st = closestOnSegments(v.x(0), v.x(1), v.x(2), v.x(3));
    return st[0] == 0 || st[0] == 1 || st[1] == 0 || st[1] == 1;
}

namespace {

/// Two unit tangents across the unit normal n.
void tangentsOf(const Vec3& n, Vec3& t1, Vec3& t2) {
    const Vec3 helper = std::abs(n.x()) < 0.9 ? Vec3::UnitX() : Vec3::UnitY();
    t1 = n.cross(helper).normalized();
    t2 = n.cross(t1);
}

} // namespace

void LagrangianContact::addTetrahedronContacts(const Side& points, const Side& volume, bool oneBody) {
    const CollisionModel& pm = *points.model;
    const CollisionModel& tm = *volume.model;
    if (!pm.hasNormals())
        return; // SOFA: a point without a normal meets no tetrahedron
    pointNormals(pm, points.geometry->x, normals_);
    geometry_.pairs.clear();
    points.geometry->points.overlaps(volume.geometry->tetrahedra, geometry_.pairs);
    TetrahedronHit hit;
    for (const auto& [i, j] : geometry_.pairs) {
        const Index p = pm.points()[static_cast<std::size_t>(i)];
        const Tetrahedron& t = tm.tetrahedra()[static_cast<std::size_t>(j)];
        if (normals_[p].isZero(0))
            continue; // an interior point
        if (oneBody && (t[0] == p || t[1] == p || t[2] == p || t[3] == p))
            continue;
        const auto& x = volume.geometry->x;
        if (!pointInTetrahedron(points.geometry->x[p], normals_[p], x[t[0]], x[t[1]], x[t[2]], x[t[3]], hit))
            continue;
        Contact contact;
        contact.kind = Kind::PointTetrahedron;
        contact.count = 5;
        contact.model = {points.index, volume.index, volume.index, volume.index, volume.index};
        contact.point = {p, t[0], t[1], t[2], t[3]};
        contact.c << 1, -hit.weights[0], -hit.weights[1], -hit.weights[2], -hit.weights[3];
        contact.n = -normals_[p];
        tangentsOf(contact.n, contact.t1, contact.t2);
        contact.r0 = points.geometry->x[p] - hit.contact;
        contact.target = pm.proximity() + tm.proximity(); // SOFA's d0, the intersection's distance being 0
        contacts_.push_back(contact);
    }
}

void LagrangianContact::addDeepContacts(const Side& a, const Side& b) {
    pointNormals(*a.model, a.geometry->x, normals_);
    deep_.clear();
    findDeepPenetrations(*a.model, *a.geometry, normals_, *b.model, *b.geometry, rayBuffer_, deep_);
    for (const DeepPointTriangle& d : deep_) {
        const Triangle& t = b.model->triangles()[static_cast<std::size_t>(d.triangle)];
        Contact contact;
        contact.kind = Kind::DeepPointTriangle;
        contact.count = 4;
        contact.model = {a.index, b.index, b.index, b.index, 0};
        contact.point = {d.point, t[0], t[1], t[2], 0};
        contact.c << 1, -d.weights[0], -d.weights[1], -d.weights[2], 0;
        contact.n = -d.normal; // P - Q = depth n_P: the violation is -depth
        tangentsOf(contact.n, contact.t1, contact.t2);
        contact.r0 = d.depth * d.normal;
        contact.target = a.model->proximity() + b.model->proximity() + distances_.contact;
        contacts_.push_back(contact);
        deepPoint_[static_cast<std::size_t>(a.index)][d.point] = 1;
    }
}

void LagrangianContact::addContact(PairKind kind, const PairVertices<4>& v, int count, double alarm) {
    const Eigen::Vector4d c4 = closestCoefficients(kind, v);
    Eigen::Matrix<double, 5, 1> c = Eigen::Matrix<double, 5, 1>::Zero();
    c.head<4>() = c4;
    Vec3 r = Vec3::Zero();
    for (int k = 0; k < count; ++k)
        r += c[k] * v.x(k);
    const double distance = r.norm();
    if (!(distance > 0) || distance - v.thickness >= alarm)
        return;
    Contact contact;
    contact.kind = static_cast<Kind>(static_cast<int>(kind)); // the same order
    contact.count = count;
    for (int k = 0; k < count; ++k) {
        const auto at = static_cast<std::size_t>(k);
        contact.model[at] = v.model[at];
        contact.point[at] = v.index[at];
    }
    contact.c = c;
    contact.n = r / distance;
    tangentsOf(contact.n, contact.t1, contact.t2); // any orthonormal pair across n
    contact.r0 = r;
    contact.target = v.thickness + (distances_.discrete ? 0.0 : distances_.contact);
    contacts_.push_back(contact);
}

LagrangianContact::Key LagrangianContact::keyOf(const Contact& c) const {
    Key k{};
    k[0] = static_cast<std::int64_t>(c.kind);
    for (int v = 0; v < c.count; ++v) {
        const auto at = static_cast<std::size_t>(v);
        k[1 + 2 * at] = stateId_[static_cast<std::size_t>(c.model[at])];
        k[2 + 2 * at] = static_cast<std::int64_t>(c.point[at]);
    }
    return k;
}

void LagrangianContact::removeDuplicates() {
    // A state's Triangle, Line and Point models find the same pairs: keep
    // one of each. Sorted by key, so the order is the same run after run.
    std::stable_sort(contacts_.begin(), contacts_.end(),
                     [&](const Contact& a, const Contact& b) { return keyOf(a) < keyOf(b); });
    contacts_.erase(std::unique(contacts_.begin(), contacts_.end(),
                                [&](const Contact& a, const Contact& b) { return keyOf(a) == keyOf(b); }),
                    contacts_.end());
}

bool LagrangianContact::leftToNeighbour(const PairVertices<4>& v, int triangle, int model) const {
    const Vec3 p = v.x(0);
    const TriangleClosest own = closestOnTriangle(p, v.x(1), v.x(2), v.x(3));
    // The vertices of the nearest feature (an edge or a vertex on the boundary).
    std::array<Index, 3> feature{};
    int featureSize = 0;
    for (int k = 0; k < 3; ++k)
        if (own.weights[k] > 0)
            feature[static_cast<std::size_t>(featureSize++)] = v.index[static_cast<std::size_t>(k + 1)];
    if (featureSize == 3)
        return false; // nearest inside the face
    const double distance = (p - own.point).norm();
    const CollisionModel& m = *models_[static_cast<std::size_t>(model)];
    const ModelGeometry& g = *geometry_.models[static_cast<std::size_t>(model)];
    for (int other : trianglesAt_[static_cast<std::size_t>(model)][feature[0]]) {
        if (other == triangle)
            continue;
        const Triangle& t = m.triangles()[static_cast<std::size_t>(other)];
        const auto holds = [&](Index x) {
            return t[0] == x || t[1] == x || t[2] == x;
        };
        if (featureSize == 2 && !holds(feature[1]))
            continue;
        const double d = (p - closestOnTriangle(p, g.x[t[0]], g.x[t[1]], g.x[t[2]]).point).norm();
        // Nearer, or as near and first: the neighbour's pair holds the point.
        if (d < distance * (1 - 1e-12) || (d <= distance * (1 + 1e-12) && other < triangle))
            return true;
    }
    return false;
}

void LagrangianContact::startFrom(ConstraintProblem& problem) const {
    // Both lists are sorted by key: one merge pass.
    auto kept = kept_.begin();
    for (std::size_t c = 0; c < contacts_.size() && kept != kept_.end(); ++c) {
        const Key key = keyOf(contacts_[c]);
        while (kept != kept_.end() && kept->first < key)
            ++kept;
        if (kept == kept_.end() || kept->first != key)
            continue;
        for (int r = 0; r < rowsPerContact_; ++r)
            problem.lambda()[firstRow_ + rowsPerContact_ * static_cast<int>(c) + r] = kept->second[r];
    }
}

void LagrangianContact::keepMultipliers(const ConstraintProblem& problem) {
    kept_.clear();
    for (std::size_t c = 0; c < contacts_.size() && firstRow_ < problem.rowCount(); ++c) {
        Eigen::Vector3d lambda = Eigen::Vector3d::Zero();
        for (int r = 0; r < rowsPerContact_; ++r)
            lambda[r] = problem.lambda()[firstRow_ + rowsPerContact_ * static_cast<int>(c) + r];
        kept_.emplace_back(keyOf(contacts_[c]), lambda);
    }
}

Vec3 LagrangianContact::pairVector(const Contact& contact) const {
    Vec3 r = Vec3::Zero();
    for (int k = 0; k < contact.count; ++k)
        r += contact.c[k] * geometry_.models[static_cast<std::size_t>(contact.model[static_cast<std::size_t>(k)])]
                                ->x[contact.point[static_cast<std::size_t>(k)]];
    return r;
}

void LagrangianContact::buildConstraints(ConstraintProblem& problem) {
    if (contacts_.empty())
        return;
    readPositions(); // the free motion's
    const bool friction = mu_ > 0;
    firstRow_ = problem.rowCount();
    rowsPerContact_ = friction ? 3 : 1;
    for (const Contact& contact : contacts_) {
        const int row = problem.addBlock(friction ? ConstraintLaw::FrictionContact : ConstraintLaw::Unilateral,
                                         friction ? 3 : 1, mu_, owner_);
        const Vec3 r = pairVector(contact);
        const std::array<Vec3, 3> directions{contact.n, contact.t1, contact.t2};
        for (int d = 0; d < (friction ? 3 : 1); ++d)
            for (int k = 0; k < contact.count; ++k) {
                const CollisionModel& model =
                    *models_[static_cast<std::size_t>(contact.model[static_cast<std::size_t>(k)])];
                if (!model.isStatic())
                    problem.addPointEntry(row + d, model.state(), contact.point[static_cast<std::size_t>(k)],
                                          contact.c[k] * directions[static_cast<std::size_t>(d)]);
            }
        problem.setViolation(row, contact.n.dot(r) - contact.target);
        if (friction) {
            problem.setViolation(row + 1, contact.t1.dot(r - contact.r0));
            problem.setViolation(row + 2, contact.t2.dot(r - contact.r0));
        }
    }
}

} // namespace flexgraph
