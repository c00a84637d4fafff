#pragma once
/// LagrangianContact: the FrictionContactConstraint response of a
/// CollisionPipeline, SOFA's contact of the Lagrangian route
/// (FreeMotionAnimationLoop, ConstraintProblem.h).
///
/// At each step start, at the current positions, the primitive pairs of the
/// pipeline's models (the same pairs as SurfaceContact's, found in btDbvt
/// trees) nearer than the alarm distance become contacts. Each freezes its
/// closest points' coefficients c (r = sum c_i x_i, the vector between
/// them), its normal n = r / |r| and two tangents t1, t2. After the free
/// motion a contact is one FrictionContact block (Unilateral when mu = 0):
///     normal   n . r_free - (d_c + thickness) >= 0   (Signorini)
///     tangents t . (r_free - r_0)                   (Coulomb, mu)
/// the tangent rows being the free motion's relative sliding, as in SOFA's
/// UnilateralLagrangianConstraint. Each primitive pair counts once (a
/// state's Triangle, Line and Point models find the same ones), and
/// edge-edge pairs nearest at an edge's end are left to the point-triangle
/// pairs when both models have triangles. A point nearest to a triangle's edge or
/// vertex is left to the neighbouring triangle sharing that feature when
/// the neighbour is nearer (SOFA's LocalMinDistance filters such pairs by
/// cones): on a flat surface a point beside one triangle and above the
/// next must be held along the next one's normal, not pushed sideways. Its rows carry c_i n (c_i t) on the
/// vertices of the moving models; static models do not move.
///
/// Penetrated pairs (DeepContacts.h) are contacts of five or four vertices
/// with a negative violation at detection:
///   point in tetrahedron  (DiscreteIntersection) c = (1, -w_0..-w_3) on
///                         the point and the tetrahedron's vertices, w the
///                         weights of X = P - l n, normal -n: violation -l
///                         less the models' proximities;
///   ray trace             (RayTraceNarrowPhase) c = (1, -w) on the vertex
///                         and the triangle it left, normal -n_P: violation
///                         -depth - (d_c + thickness). The proximity pairs of a
///                         vertex deep in the other model are dropped: they
///                         would hold it on the wrong side.

#include <array>
#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

#include "components/collision/CollisionModel.h"
#include "components/collision/ContactPairs.h"
#include "components/collision/DeepContacts.h"
#include "framework/lagrangian/LagrangianConstraint.h"

namespace flexgraph {

class LagrangianContact final : public LagrangianConstraint {
public:
    /// `models`: every model of the pipeline; `mu`: Coulomb's coefficient;
    /// `filter`: the model pairs it takes, of those SOFA's rule allows.
    LagrangianContact(const Component& pipeline, std::vector<const CollisionModel*> models,
                      const ContactDistances& distances, double mu, const ModelPairFilter& filter = {});
    ~LagrangianContact() override;

    void beginConstraintStep() override;
    void buildConstraints(ConstraintProblem& problem) override;
    /// A contact found again (the same primitive pair) starts from its last multipliers.
    void startFrom(ConstraintProblem& problem) const override;
    void keepMultipliers(const ConstraintProblem& problem) override;
    const Component& owner() const override { return owner_; }

    /// Contacts found at the last step start.
    std::size_t contactCount() const { return contacts_.size(); }

private:
    /// The pair kinds, and the two penetrated ones.
    enum class Kind { PointTriangle, EdgeEdge, PointEdge, PointPoint, PointTetrahedron, DeepPointTriangle };
    struct Contact {
        Kind kind = Kind::PointTriangle;
        int count = 0;              ///< vertices (2 to 5)
        std::array<int, 5> model{}; ///< into models_
        std::array<Index, 5> point{};
        Eigen::Matrix<double, 5, 1> c = Eigen::Matrix<double, 5, 1>::Zero();
        Vec3 n, t1, t2, r0;
        double target = 0; ///< d_c + thickness (m)
    };
    /// Whether a point-triangle candidate is left to a neighbouring triangle
    /// of the same model (see above): v = (point, triangle's vertices).
    bool leftToNeighbour(const collision::PairVertices<4>& v, int triangle, int model) const;
    /// An edge-edge pair nearest at an edge's end: a vertex case, which the
    /// point-triangle pairs hold when both models have triangles.
    static bool endsAtVertex(const collision::PairVertices<4>& v);
    /// The contact of a candidate pair nearer than the alarm distance.
    void addContact(collision::PairKind kind, const collision::PairVertices<4>& v, int count, double alarm);
    /// One contact per pair of primitives: a state's Triangle, Line and
    /// Point models find the same ones (sorted, so the order is the same run after run).
    void removeDuplicates();
    /// The pairs of a and b nearer than the alarm distance; with `deep`,
    /// not those holding a vertex the ray trace found inside the other model.
    void addProximityContacts(const collision::Side& a, const collision::Side& b, bool self, bool oneBody, bool deep,
                              double alarm);
    /// A point with a normal inside a tetrahedron of the other model.
    void addTetrahedronContacts(const collision::Side& points, const collision::Side& volume, bool oneBody);
    /// The ray trace's contacts of a's vertices in b (DeepContacts.h).
    void addDeepContacts(const collision::Side& a, const collision::Side& b);
    using Key = std::array<std::int64_t, 11>;
    /// The pair's kind and its vertices' (state, point): the same across steps and runs.
    Key keyOf(const Contact& c) const;
    /// Every moving model's positions from its state (static ones keep theirs).
    void readPositions();
    Vec3 pairVector(const Contact& contact) const;

    const Component& owner_;
    std::vector<const CollisionModel*> models_;
    struct ModelPair {
        int a = 0, b = 0;
    };
    std::vector<ModelPair> pairs_;
    ContactDistances distances_;
    double mu_ = 0;
    collision::Geometry geometry_;
    std::vector<double> coords_;
    std::vector<Contact> contacts_;
    std::vector<Vec3> normals_;                              ///< scratch: one model's point normals
    std::vector<int> rayBuffer_;                             ///< scratch: ray candidates
    std::vector<collision::DeepPointTriangle> deep_;         ///< scratch: one model pair's
    std::vector<std::vector<char>> deepPoint_;               ///< per model: its points deep in the pair's other model
    std::vector<std::vector<std::vector<int>>> trianglesAt_; ///< per model, per point: its triangles
    std::vector<std::int64_t> stateId_;                      ///< per model, the first model of its state
    int firstRow_ = 0, rowsPerContact_ = 1;                  ///< this step's rows in the problem
    std::vector<std::pair<Key, Eigen::Vector3d>> kept_;      ///< the last step's multipliers, by key (sorted)
};

} // namespace flexgraph
