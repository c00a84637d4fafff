/// ObstacleContactForceField: see ObstacleContactForceField.h for the model.

#include "components/contact/ObstacleContactForceField.h"

#include <algorithm>
#include <array>

#include "components/contact/ContactFriction.h"
#include "framework/core/MultiLink.h"
#include "framework/core/Node.h"
#include "framework/mechanics/IndexCheck.h"
#include "framework/mechanics/MechanicalState.h"
#include "framework/mechanics/StateComponent.h"
#include "framework/mechanics/StepDependent.h"
#include "framework/mechanics/SystemBuilder.h"
#include "framework/topology/BoundarySurface.h"
#include "framework/topology/Topology.h"

namespace flexgraph {

namespace {

/// A contact point: sum_k w_k x_(v_k) over `count` vertices: a node alone
/// (w = 1), a point of an edge (1 - t, t) or of a triangle (barycentric).
struct Sample {
    std::array<Index, 3> v{};
    std::array<double, 3> w{};
    int count = 1;

    bool sameVertices(const Sample& o) const { return count == o.count && v == o.v; }
};

/// The sample counts of a triangle's barycentric lattice.
Rule<unsigned> latticeCount() {
    return {"0, 1, 3, 6 or 10", [](const unsigned& n) {
                return n == 0 || n == 1 || n == 3 || n == 6 || n == 10 ? std::string()
                                                                       : std::string("must be 0, 1, 3, 6 or 10");
            }};
}

/// The penalty's energy, force and stiffness at one point, summed over the obstacles.
struct PointTerm {
    double energy = 0;
    Vec3 force = Vec3::Zero();
    Mat3 stiffness = Mat3::Zero();
};

template <class Types>
class ObstacleContactForceField final : public ObstacleContact, public StepDependent {
public:
    Link<MechanicalState> l_state{this, "mstate", "the object's state; default: the one in this node or an ancestor",
                                  "MechanicalState"};
    Link<Topology> l_topology{this, "topology",
                              "edges to sample (with samplesPerEdge > 0); default: the topology in this node "
                              "or an ancestor",
                              "Topology"};
    MultiLink<Obstacle> l_obstacles{this, "obstacles", "the obstacles: obstacles=\"@/cylinder @/table\"", "Obstacle"};
    Data<double> d_contactRadius{this, "contactRadius", 0.0,
                                 "radius r_c of the sphere around each contact point (m), e.g. the O-ring's "
                                 "cross-section radius",
                                 rules::positive<double>()};
    Data<double> d_stiffness{this, "stiffness", 0.0, "penalty stiffness k (N/m): E = k/2 (r_c - distance)^2",
                             rules::positive<double>()};
    Data<unsigned> d_samplesPerEdge{this, "samplesPerEdge", 0,
                                    "extra contact points on each topology edge, evenly spaced (0: the state's "
                                    "points only)",
                                    rules::inRange<unsigned>(0, 64)};
    Data<unsigned> d_samplesPerTriangle{this, "samplesPerTriangle", 0,
                                        "contact points inside each surface triangle (the boundary of a "
                                        "tetrahedral topology): 1 (the centroid), 3, 6 or 10, on a barycentric "
                                        "lattice; 0: none",
                                        latticeCount()};
    Data<std::string> d_shapePath{this, "shapePath", "auto",
                                  "distance queries: analytic (the obstacle's closed form), bullet (GJK/EPA or "
                                  "the mesh tree), or auto (analytic when the obstacle has one)",
                                  rules::oneOf({"auto", "analytic", "bullet"})};
    Data<double> d_friction{this, "friction", 0.0,
                            "Coulomb friction coefficient mu (dynamics only; lagged normal force, see "
                            "docs/contact.md)",
                            rules::nonNegative<double>()};
    Data<double> d_frictionVelocityEps{this, "frictionVelocityEps", 1e-3,
                                       "sliding speed (m/s) below which friction is smoothed into a stiff "
                                       "spring: the displacement threshold is this times the step",
                                       rules::positive<double>()};

    void init(InitContext& ctx) override {
        state_ = &resolveState<Types>(ctx, *this, l_state);
        radius_ = d_contactRadius.value();
        stiffness_ = d_stiffness.value();
        if (!d_contactRadius.isSet() || !d_stiffness.isSet())
            throw ComponentError("set contactRadius (m) and stiffness (N/m)");
        resolveObstacles(ctx);
        buildSamples(ctx);
        mu_ = d_friction.value();
        anchors_.assign(samples_.size() * obstacles_.size(), FrictionAnchor{});
    }

    void compileInto(SystemBuilder& builder) override {
        ObstacleContact::compileInto(builder);
        builder.addStepDependent(*this); // friction anchors and the contact report
    }

    /// Freezes each contact's start point, normal and normal force (k g) at
    /// q0, and reports the contacts there (the previous step's end).
    void beginStep(const Configuration& q0, double h) override {
        eps_ = d_frictionVelocityEps.value() * h;
        const StateLayout& l = state_->layout();
        SurfacePoint sp;
        ContactReport report;
        for (std::size_t s = 0; s < samples_.size(); ++s) {
            const Vec3 x = position(q0, l, samples_[s]);
            for (std::size_t o = 0; o < obstacles_.size(); ++o) {
                FrictionAnchor& a = anchors_[s * obstacles_.size() + o];
                a.active = obstacles_[o]->closest(x, radius_, paths_[o], sp, false) && sp.distance < radius_;
                if (!a.active)
                    continue;
                ++report.activeContacts;
                report.maxPenetration = std::max(report.maxPenetration, radius_ - sp.distance);
                a.normalForce = stiffness_ * (radius_ - sp.distance);
                a.start = x;
                a.projector = Mat3::Identity() - sp.normal * sp.normal.transpose();
            }
        }
        publishReport(report);
    }

    double energy(const Configuration& q) const override {
        const StateLayout& l = state_->layout();
        double e = 0;
        PointTerm term;
        for (std::size_t s = 0; s < samples_.size(); ++s) {
            penalty(position(q, l, samples_[s]), s, false, term);
            e += term.energy;
        }
        return e;
    }

    void addForce(const Configuration& q, DofVector& f) const override {
        const StateLayout& l = state_->layout();
        PointTerm term;
        for (std::size_t k = 0; k < samples_.size(); ++k) {
            const Sample& s = samples_[k];
            penalty(position(q, l, s), k, false, term);
            spread(l, s, term.force, f);
        }
    }

    /// One distance query per point and obstacle for both.
    double energyAndForce(const Configuration& q, DofVector& f) const override {
        const StateLayout& l = state_->layout();
        PointTerm term;
        double e = 0;
        for (std::size_t k = 0; k < samples_.size(); ++k) {
            const Sample& s = samples_[k];
            penalty(position(q, l, s), k, false, term);
            e += term.energy;
            spread(l, s, term.force, f);
        }
        return e;
    }

    void addStiffness(const Configuration& q, MatrixAccumulator& K, double scale) const override {
        stiffnessPass(q, nullptr, K, scale);
    }

    /// One distance query per point and obstacle for both.
    void addForceAndStiffness(const Configuration& q, DofVector& f, MatrixAccumulator& K, double scale) const override {
        stiffnessPass(q, &f, K, scale);
    }

    std::vector<const MechanicalState*> states() const override { return {state_}; }

    ContactReport measure(const Configuration& q) const override { return measureAt(q, state_->layout()); }

    ContactReport current() const override {
        // The state alone, at offset 0, from its published positions.
        Configuration q;
        q.q.resize(static_cast<std::size_t>(state_->coordCount()));
        state_->writePositions(q.q.data());
        return measureAt(q, StateLayout{0, 0, state_->size()});
    }

private:
    /// The stiffness, and the force if f is given.
    void stiffnessPass(const Configuration& q, DofVector* f, MatrixAccumulator& K, double scale) const {
        const StateLayout& l = state_->layout();
        PointTerm term;
        // Every sample writes its blocks, zero or not, so that the matrix
        // pattern does not change as contacts open and close. The samples of
        // one edge or triangle are consecutive: their blocks are summed and
        // written once per primitive.
        std::array<Mat3, 9> blocks;
        blocks.fill(Mat3::Zero());
        for (std::size_t k = 0; k < samples_.size(); ++k) {
            const Sample& s = samples_[k];
            penalty(position(q, l, s), k, true, term);
            if (f != nullptr)
                spread(l, s, term.force, *f);
            for (int a = 0; a < s.count; ++a)
                for (int b = 0; b < s.count; ++b)
                    blocks[static_cast<std::size_t>(3 * a + b)] += s.w[a] * s.w[b] * term.stiffness;
            if (k + 1 < samples_.size() && samples_[k + 1].sameVertices(s))
                continue;
            // Diagonal blocks first, then each pair of vertices both ways.
            for (int a = 0; a < s.count; ++a)
                K.addBlock(dof(l, s, a), dof(l, s, a), scale * blocks[static_cast<std::size_t>(4 * a)]);
            for (int a = 0; a < s.count; ++a)
                for (int b = a + 1; b < s.count; ++b) {
                    K.addBlock(dof(l, s, a), dof(l, s, b), scale * blocks[static_cast<std::size_t>(3 * a + b)]);
                    K.addBlock(dof(l, s, b), dof(l, s, a), scale * blocks[static_cast<std::size_t>(3 * b + a)]);
                }
            blocks.fill(Mat3::Zero());
        }
    }

    int dof(const StateLayout& l, const Sample& s, int k) const {
        return dofIndex<Types>(l, s.v[static_cast<std::size_t>(k)]);
    }

    /// f at the sample's vertices, with its weights.
    void spread(const StateLayout& l, const Sample& s, const Vec3& force, DofVector& f) const {
        for (int k = 0; k < s.count; ++k)
            f.segment<3>(dof(l, s, k)) += s.w[static_cast<std::size_t>(k)] * force;
    }

    void resolveObstacles(InitContext& ctx) {
        if (l_obstacles.targets().empty())
            throw ComponentError("no obstacles: set obstacles=\"@/cylinder ...\"");
        obstacles_.clear();
        paths_.clear();
        const std::string& choice = d_shapePath.value();
        for (Obstacle* o : l_obstacles.targets()) {
            ctx.require(*o);
            if (choice == "analytic" && !o->hasAnalytic())
                throw ComponentError("shapePath=\"analytic\" but " + o->path() + " (" + o->tag() +
                                     ") has no analytic distance; use auto or bullet");
            obstacles_.push_back(o);
            paths_.push_back(choice == "bullet" || !o->hasAnalytic() ? ShapePath::Bullet : ShapePath::Analytic);
        }
    }

    void buildSamples(InitContext& ctx) {
        samples_.clear();
        for (int i = 0; i < state_->size(); ++i)
            samples_.push_back({{static_cast<Index>(i)}, {1.0}, 1});
        const unsigned perEdge = d_samplesPerEdge.value(), perTriangle = d_samplesPerTriangle.value();
        if (perEdge == 0 && perTriangle == 0)
            return;
        const Topology& topology = resolveDependency(ctx, *this, l_topology, "topology");
        if (perEdge > 0) {
            if (topology.edges().empty())
                throw ComponentError("samplesPerEdge > 0 but the topology " + topology.path() + " has no edges");
            for (const Edge& e : topology.edges()) {
                for (Index i : e)
                    if (!indexBelow(i, pointCountOf(*state_)))
                        throw ComponentError("edge point " + std::to_string(i) + " of " + topology.path() +
                                             " is out of range: " + state_->path() + " has " +
                                             std::to_string(state_->size()) + " points");
                for (unsigned s = 1; s <= perEdge; ++s) {
                    const double t = static_cast<double>(s) / (perEdge + 1);
                    samples_.push_back({{e[0], e[1]}, {1.0 - t, t}, 2});
                }
            }
        }
        if (perTriangle > 0)
            sampleTriangles(topology, perTriangle);
    }

    /// The interior points (i, j, k) / n, i + j + k = n, all >= 1, of each
    /// surface triangle's barycentric lattice: n = 3 gives its centroid,
    /// 4 three points, 5 six, 6 ten.
    void sampleTriangles(const Topology& topology, unsigned perTriangle) {
        // A volume mesh's surface is its boundary: inner faces never touch.
        const std::vector<Triangle> triangles = topology.tetrahedra().empty()
                                                    ? topology.triangles()
                                                    : extractBoundarySurface(topology.tetrahedra()).triangles;
        if (triangles.empty())
            throw ComponentError("samplesPerTriangle > 0 but the topology " + topology.path() +
                                 " has no triangles or tetrahedra");
        requireElementsIn(triangles, "triangle", topology.path(), *state_);
        const int n = perTriangle == 1 ? 3 : perTriangle == 3 ? 4 : perTriangle == 6 ? 5 : 6;
        for (const Triangle& t : triangles)
            for (int i = 1; i < n; ++i)
                for (int j = 1; i + j < n; ++j) {
                    const int k = n - i - j;
                    samples_.push_back(
                        {{t[0], t[1], t[2]},
                         {static_cast<double>(i) / n, static_cast<double>(j) / n, static_cast<double>(k) / n},
                         3});
                }
    }

    ContactReport measureAt(const Configuration& q, const StateLayout& l) const {
        ContactReport r;
        SurfacePoint sp;
        for (const Sample& s : samples_) {
            const Vec3 x = position(q, l, s);
            for (std::size_t o = 0; o < obstacles_.size(); ++o)
                if (obstacles_[o]->closest(x, radius_, paths_[o], sp, false) && sp.distance < radius_) {
                    ++r.activeContacts;
                    r.maxPenetration = std::max(r.maxPenetration, radius_ - sp.distance);
                }
        }
        return r;
    }

    Vec3 position(const Configuration& q, const StateLayout& l, const Sample& s) const {
        Vec3 x = s.w[0] * Types::center(q.get<Types>(l, s.v[0]));
        for (int k = 1; k < s.count; ++k)
            x += s.w[static_cast<std::size_t>(k)] * Types::center(q.get<Types>(l, s.v[static_cast<std::size_t>(k)]));
        return x;
    }

    /// Penalty and (after beginStep) friction at point x of sample `sample`.
    void penalty(const Vec3& x, std::size_t sample, bool withStiffness, PointTerm& term) const {
        term.energy = 0;
        term.force.setZero();
        if (withStiffness)
            term.stiffness.setZero();
        SurfacePoint sp;
        for (std::size_t o = 0; o < obstacles_.size(); ++o) {
            if (!obstacles_[o]->closest(x, radius_, paths_[o], sp, withStiffness))
                continue;
            const double g = radius_ - sp.distance;
            if (g <= 0)
                continue;
            term.energy += 0.5 * stiffness_ * g * g;
            term.force += stiffness_ * g * sp.normal;
            if (withStiffness)
                term.stiffness += stiffness_ * (sp.normal * sp.normal.transpose() - g * sp.curvature);
        }
        if (mu_ == 0 || eps_ == 0)
            return;
        for (std::size_t o = 0; o < obstacles_.size(); ++o) {
            const FrictionAnchor& a = anchors_[sample * obstacles_.size() + o];
            if (a.active)
                term.energy += addFriction(a, x, mu_, eps_, term.force, withStiffness ? &term.stiffness : nullptr);
        }
    }

    const MechanicalState* state_ = nullptr;
    double radius_ = 0, stiffness_ = 0;
    std::vector<const Obstacle*> obstacles_;
    std::vector<ShapePath> paths_;
    std::vector<Sample> samples_;
    double mu_ = 0, eps_ = 0;             ///< eps_ = 0 until the first dynamic step: no friction in statics
    std::vector<FrictionAnchor> anchors_; ///< per (sample, obstacle), set by beginStep
};

const bool registered = registerForStateTypes<ObstacleContactForceField>(
    {.tag = "ObstacleContactForceField",
     .description = "Penalty contact of a state's points (and edge samples) with rigid obstacles",
     .aliases = {"PenaltyContact"}});

} // namespace
} // namespace flexgraph
