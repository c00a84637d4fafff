#pragma once
/// SurfaceContact: the contact potential between the collision models
/// (CollisionModel.h) that one ODE solver animates, and between them and the
/// static models, as one force field of that solver's system. A
/// CollisionPipeline builds one per solver; it is not in the scene graph.
///
/// Primitive pairs, for models A and B (and A with itself under
/// selfCollision, skipping pairs that share a vertex):
///   point-triangle  A's vertices against B's triangles, and B's against A's
///   edge-edge       when both have edges
///   point-edge      a model of points alone against a model of lines alone
///   point-point     two models of points (or spheres) alone
/// Each pair within the contact distance d_c of each other adds the
/// log-penalty phi(d) of its gap d = distance - thickness (ContactPotential.h),
/// the thickness being the sum of the two primitives' sphere radii and
/// proximities, with SOFA's pair stiffness k = k_A k_B / (d_c + thickness)
/// from the models' contactStiffness. The energy is infinite when a pair
/// touches (d <= 0), so a configuration of finite energy is intersection
/// free; the force and the exact Hessian (PrimitiveDistance.h) enter the
/// same Newton solve as the elastic forces.
///
/// The pairs are found at every evaluation: each model's primitive boxes,
/// grown by d_c / 2 and their thickness, go in btDbvt trees (BoxTree.h);
/// models whose overall boxes are apart are skipped first (the broad
/// phase). As a StepLimiter it bounds every Newton step and start guess
/// with additive CCD (AdditiveCCD.h) on the pairs whose swept boxes
/// overlap, so that no step carries a primitive through another, however
/// long the step: the iterates of a solve stay intersection free.
///
/// Friction (setFriction, mu > 0; dynamics only) is IPC's lagged friction,
/// as on obstacles (ContactFriction.h): at each step start every pair in
/// contact freezes its closest points' coefficients c (r = sum c_i x_i, the
/// vector between them), r0, its normal n0 = r0 / |r0| and its normal force
/// lambda = -phi'(d0); during the step the energy gains mu lambda f0(|u|),
/// u = (I - n0 n0^T)(r - r0), so that sliding pairs feel mu lambda against
/// their relative tangential motion and slower ones a stiff spring.
///
/// Points in tetrahedra (TetrahedronCollisionModel against points with
/// normals, under DiscreteIntersection) are SOFA's penalty contacts, lagged
/// as friction is: at each dynamic step start every point with a normal
/// inside a tetrahedron of the other model freezes its contact
/// (DeepContacts.h): the weights w of X = P - l n on the tetrahedron, the
/// normal -n and its SOFA stiffness k = k_A k_B / d0 (k_A k_B when the
/// models' proximities d0 are 0). During the step it adds
///     E = k/2 max(0, p)^2,   p = d0 + n . (P - sum w_i x_i)
/// (p = d0 + l at the step start), linear in x: its gradient and Hessian
/// k c c^T (x) n n^T, c = (1, -w), are exact. These contacts have no
/// barrier and no CCD; the step's solve is smooth because the contact set,
/// the weights and the normal stay as the step start found them (SOFA's
/// depth, to the tetrahedron's own boundary, jumps as a point crosses an
/// inner face, so it is frozen, not followed). Only dynamic steps anchor
/// them: the pipeline refuses them under other solvers.
///
/// Under RayTraceNarrowPhase every dynamic step start also looks for the
/// vertices P of one triangle-octree model deep inside another (DeepContacts.h)
/// and gives each the same lagged penalty: the weights w of the ray's exit
/// point Q on the hit triangle and the normal -n (n P's vertex normal, the
/// ray P - t n) are frozen, and during the step
///     E = k/2 max(0, p)^2,   p = d0 + n . (P - sum w_i x_i)
/// with d0 = d_c + the proximities, k = k_A k_B / d0 (p = d0 + t at the step
/// start), which pushes P back out along the ray to d0 beyond the surface.
/// For the step such a vertex has no barrier pair with that model (a pair
/// any of whose vertices is deep is dropped: its unsigned distance would push
/// P deeper) and no CCD bound against it (which would freeze P inside); so
/// do the vertices inside the other surface by ray parity that SOFA's ray
/// trace skips (markPointsInside), without a penalty. The
/// barrier's no-crossing guarantee holds for the pairs that start apart; a
/// vertex that starts inside is pushed out, SOFA's way, with no guarantee.
///
/// Evaluation is const and reads no Data field; its trees and buffers live
/// in a per-thread workspace, reused, so that a solve allocates nothing once
/// the pair lists have reached their size.

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "components/collision/CollisionModel.h"
#include "components/collision/ContactPairs.h"
#include "components/contact/ContactFriction.h"
#include "framework/mechanics/ForceField.h"
#include "framework/mechanics/StepDependent.h"
#include "framework/mechanics/StepLimiter.h"

namespace flexgraph {

/// What contact looks like at one configuration.
struct SurfaceContactReport {
    unsigned activePairs = 0;    ///< primitive pairs closer than d_c
    unsigned proximityPairs = 0; ///< primitive pairs closer than the alarm distance
    double smallestGap = 0;      ///< smallest gap d (m) among the active pairs; 0 without any
};

class SurfaceContact final : public ForceField, public StepLimiter, public StepDependent {
public:
    /// `moving`: the models of one solver; `fixed`: the static ones;
    /// `filter`: the model pairs it takes, of those SOFA's rule allows. Throws
    /// ComponentError when two primitives that contact would push apart
    /// touch already, or when a self-contact pair is within d_c at rest.
    /// How a pair's Hessian enters the Newton matrix.
    enum class Hessian {
        Exact,    ///< d2E/dx2: indefinite sideways around convex features
        Projected ///< each pair's 3N x 3N block with its negative eigenvalues clamped to 0 (IPC's choice)
    };

    SurfaceContact(const Component& owner, std::vector<const CollisionModel*> moving,
                   std::vector<const CollisionModel*> fixed, const ContactDistances& distances,
                   Hessian hessian = Hessian::Exact, const ModelPairFilter& filter = {});
    ~SurfaceContact() override;

    double energy(const Configuration& q) const override;
    void addForce(const Configuration& q, DofVector& f) const override;
    void addStiffness(const Configuration& q, MatrixAccumulator& K, double scale) const override;
    double energyAndForce(const Configuration& q, DofVector& f) const override;
    void addForceAndStiffness(const Configuration& q, DofVector& f, MatrixAccumulator& K, double scale) const override;
    double energyForceAndStiffness(const Configuration& q, DofVector& f, MatrixAccumulator& K,
                                   double scale) const override;
    std::string explainInvalid(const Configuration& q) const override;
    std::vector<const MechanicalState*> states() const override { return states_; }
    std::string path() const override { return path_; }

    std::vector<const MechanicalState*> limitedStates() const override { return states_; }
    double safeFraction(const Configuration& x0, const Configuration& x1) const override;

    /// Coulomb friction coefficient mu and the sliding speed (m/s) below
    /// which it is smoothed into a stiff spring.
    void setFriction(double mu, double velocityEps) {
        mu_ = mu;
        velocityEps_ = velocityEps;
    }
    /// Freezes the friction anchors of the pairs in contact at q0.
    void beginStep(const Configuration& q0, double h) override;
    std::vector<const MechanicalState*> stepStates() const override { return states_; }

    /// Contact at configuration q (extended with the models' mapped states).
    SurfaceContactReport measure(const Configuration& q) const;
    /// Contact at the models' current (published) positions.
    SurfaceContactReport current() const;

    struct Workspace;
    /// What one pass over the pairs computes.
    struct Pass {
        DofVector* force = nullptr;
        MatrixAccumulator* stiffness = nullptr;
        double scale = 1;
        bool projectHessian = false;
        SurfaceContactReport* report = nullptr;
        std::string* touching = nullptr; ///< the first touching pair, described
    };

    /// A pair in contact at the step start, as friction sees it.
    struct FrictionPair {
        int count = 0;
        std::array<Index, 5> index{};
        std::array<int, 5> model{}; ///< into models_
        Eigen::Matrix<double, 5, 1> weights = Eigen::Matrix<double, 5, 1>::Zero();
        FrictionAnchor anchor;
    };

private:
    struct ModelPair {
        int a = 0, b = 0;     ///< indices into models_; a == b for self-contact
        bool oneBody = false; ///< the models share a state: pairs sharing a vertex are skipped
    };
    /// Every model's positions at q and its primitive boxes grown by
    /// `reach` (swept to the positions of `end`, for the CCD).
    void prepare(collision::Geometry& g, const Configuration& q, double reach, const collision::Geometry* end) const;
    /// Calls visit(pair, a, b) for every model pair whose overall boxes
    /// overlap (the broad phase), until it returns false.
    template <class Visit>
    void forEachNearModelPair(collision::Geometry& g, const collision::Geometry* end, Visit&& visit) const;
    double run(const Configuration& q, const Pass& pass) const;
    /// The friction potential at the pass's positions, with its force and stiffness.
    double addFrictionTerms(const Workspace& ws, const Pass& pass) const;
    /// A point in a tetrahedron, or a ray-traced deep vertex on a triangle,
    /// frozen at the step start (see above): r = sum c_k x_k = P - X.
    struct PenaltyPair {
        int count = 5;                ///< 5 (tetrahedron) or 4 (triangle)
        std::array<Index, 5> index{}; ///< the point, then the tetrahedron's or triangle's vertices
        std::array<int, 5> model{};   ///< into models_
        Eigen::Matrix<double, 5, 1> c = Eigen::Matrix<double, 5, 1>::Zero();
        Vec3 normal = Vec3::Zero(); ///< -n
        double offset = 0;          ///< d0 (m)
        double stiffness = 0;       ///< k (N/m)
    };
    /// Adds a penalty pair, and its friction anchor at r0 = r at the step start's geometry g.
    void addPenaltyPair(const PenaltyPair& pp, const collision::Geometry& g);
    /// Freezes the points in tetrahedra at the geometry g of the step start.
    void anchorTetrahedronPairs(collision::Geometry& g);
    /// Freezes RayTraceNarrowPhase's deep vertices at the geometry g of the
    /// step start, and marks them (deep_) for the step.
    void anchorDeepPairs(collision::Geometry& g);
    /// Whether the pair's primitive pair has a vertex marked deep.
    bool involvesDeep(const ModelPair& mp, const collision::PairVertices<4>& v, int count) const;
    /// Their penalty at the pass's positions, with its force and stiffness.
    double addPenaltyTerms(const Workspace& ws, const Pass& pass) const;
    std::vector<PenaltyPair> penaltyPairs_;
    bool hasTetrahedra_ = false;
    /// Per model pair (as pairs_), for its two models: the vertices deep in
    /// the other at the step start; empty when there is none.
    std::vector<std::array<std::vector<char>, 2>> deep_;
    Workspace& workspace() const;

    std::string path_;
    std::vector<const CollisionModel*> models_; ///< moving first, then static
    std::size_t movingCount_ = 0;
    std::vector<const MechanicalState*> states_; ///< of the moving models, each once
    ContactDistances distances_;
    Hessian hessian_ = Hessian::Exact;
    /// Under DiscreteIntersection, that every pair of a and b has a thickness.
    static void requireThickness(const CollisionModel& a, const CollisionModel& b);
    std::vector<ModelPair> pairs_;
    std::uint64_t id_ = 0; ///< tells the workspaces of different instances apart
    double mu_ = 0, velocityEps_ = 1e-3;
    double eps_ = 0; ///< velocityEps h; 0 until the first dynamic step: no friction in statics
    std::vector<FrictionPair> friction_;
};

} // namespace flexgraph
