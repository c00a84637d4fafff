#pragma once
/// A collision model: the primitives of one state that take part in
/// contact, SOFA's TriangleCollisionModel (and TriangleOctreeCollisionModel),
/// LineCollisionModel, PointCollisionModel, SphereCollisionModel and
/// TetrahedronCollisionModel.
///
/// A model finds its state (Vec3d, independent or mapped: a collision
/// surface is usually mapped from a volume) and, for triangles and lines,
/// its topology in its node or an ancestor, or through `mstate` and
/// `topology`; and the CollisionPipeline in its node or an ancestor, which it
/// joins (under a CompositeCollisionPipeline: the SubCollisionPipeline that
/// lists it). Its primitives:
///   Triangle  the topology's triangles (quads split in two; a tetrahedral
///             topology gives its boundary surface), their edges and vertices
///   Line      the topology's edges and their vertices
///   Point     every point of the state
///   Sphere    every point of the state, each a sphere of radius `radius`
///             (or `listRadius`, one per point)
///   Tetrahedron  the topology's tetrahedra: volumes that points (with
///             normals) penetrate, under DiscreteIntersection only
///             (DeepContacts.h)
/// Contact acts between the primitives of two models, or of one model with
/// itself (`selfCollision`), as SurfaceContact.h describes.
///
/// Some models have point normals (DeepContacts.h, pointNormals): a Point
/// model with `computeNormals` (from its topology's surface faces, SOFA's
/// rule) and a TriangleOctreeCollisionModel (from its triangles).
///
/// A model with `moving` or `simulated` false is static: an obstacle whose
/// positions are read once, at init, and which contact does not push.

#include <functional>
#include <string>
#include <vector>

#include "framework/core/Data.h"
#include "framework/core/Link.h"
#include "framework/mechanics/MechanicalState.h"
#include "framework/topology/Topology.h"

namespace flexgraph {

class CollisionPipelineBase;

class CollisionModel : public Component {
public:
    enum class Kind { Triangle, Line, Point, Sphere, Tetrahedron };
    explicit CollisionModel(Kind kind)
        : kind_(kind) {
        addAlias(d_proximity, "contactDistance"); // SOFA's newer name of the same distance
    }

    Link<MechanicalState> l_state{this, "mstate",
                                  "the state whose points the primitives use; default: the one in this node or "
                                  "an ancestor",
                                  "MechanicalState"};
    Link<Topology> l_topology{this, "topology",
                              "the triangles or edges (Triangle and Line models); default: the topology in this "
                              "node or an ancestor",
                              "Topology"};
    Data<bool> d_active{this, "active", true, "whether the model takes part in contact"};
    Data<bool> d_moving{this, "moving", true, "false: a static obstacle (positions read once, at init)"};
    Data<bool> d_simulated{this, "simulated", true,
                           "false: contact does not act on the state (a static obstacle, as moving=false)"};
    Data<bool> d_selfCollision{this, "selfCollision", false,
                               "contact between this model's own primitives (those sharing no vertex)"};
    Data<double> d_contactStiffness{this, "contactStiffness", 10.0,
                                    "SOFA's contact stiffness: a pair's penalty stiffness is k1 k2 / (contact "
                                    "distance + thickness) (N/m, see docs/contact.md)",
                                    rules::positive<double>()};
    Data<double> d_proximity{this, "proximity", 0.0,
                             "thickness added around every primitive (m): contact keeps the primitives this "
                             "much further apart (alias contactDistance, SOFA's newer name: its 'distance to the "
                             "actual surface', added to the intersection's)",
                             rules::nonNegative<double>()};
    Data<std::vector<Index>> d_group{this, "group", {}, "models sharing a group number do not collide with each other"};

    void init(InitContext& ctx) override;
    void compileInto(SystemBuilder& builder) override;

    Kind kind() const { return kind_; }
    const MechanicalState& state() const { return *state_; }
    bool isStatic() const { return static_; }
    bool hasTriangles() const { return kind_ == Kind::Triangle; }
    bool hasEdges() const { return kind_ == Kind::Triangle || kind_ == Kind::Line; }
    /// A model of points (or spheres) alone.
    bool pointsOnly() const { return kind_ == Kind::Point || kind_ == Kind::Sphere; }

    /// The state's number of points, read at init (evaluation reads no Data).
    std::size_t pointCount() const { return pointCount_; }
    /// The primitives, as point indices of the state.
    const std::vector<Index>& points() const { return points_; }
    const std::vector<Edge>& edges() const { return edges_; }
    const std::vector<Triangle>& triangles() const { return triangles_; }
    const std::vector<Tetrahedron>& tetrahedra() const { return tetrahedra_; }
    /// Per point, the first triangle holding it (-1 for none).
    const std::vector<int>& firstTriangles() const { return firstTriangles_; }
    /// The faces whose normals give the point normals; none: no normals.
    const std::vector<Triangle>& normalTriangles() const { return normalTriangles_; }
    const std::vector<Quad>& normalQuads() const { return normalQuads_; }
    bool hasNormals() const { return !normalTriangles_.empty() || !normalQuads_.empty(); }
    /// A TriangleOctreeCollisionModel: RayTraceNarrowPhase traces its vertices.
    bool rayTraced() const { return rayTraced_; }
    /// The sphere radius at a point (m); 0 but for spheres.
    double radius(Index point) const { return radii_.empty() ? 0.0 : radii_[point]; }
    double largestRadius() const;
    double smallestRadius() const;
    /// The static model's positions (m), read at init; empty for a moving model.
    const std::vector<Vec3>& staticPositions() const { return staticPositions_; }

    double contactStiffness() const { return stiffness_; }
    double proximity() const { return proximity_; }
    bool selfCollision() const { return selfCollision_; }
    /// Whether the two models share a group (then they do not collide).
    bool sharesGroupWith(const CollisionModel& other) const;
    /// The node of the ODE solver animating the state (its node or the
    /// nearest ancestor with one), nullptr for none: models of one solver
    /// share a contact force field.
    const Node* solverNode() const { return solverNode_; }

protected:
    /// Sphere radii, one per point; the Sphere model sets them.
    void setRadii(std::vector<double> radii) { radii_ = std::move(radii); }
    /// After the primitives are read: model-specific checks and data.
    virtual void initShape(InitContext& ctx) { (void)ctx; }
    /// Point normals from the faces of `topology`: its tetrahedra's boundary
    /// (SOFA sums every tetrahedron's outward faces, whose inner ones cancel),
    /// else its triangles and quads.
    void setNormalFaces(const Topology& topology);
    /// Point normals from the model's own triangles, which the ray trace follows.
    void setRayTraced();
    /// The topology of l_topology, or in the model's context (init only).
    const Topology& topology(InitContext& ctx);

private:
    /// The pipeline this model joins: the sub-pipeline of the composite in
    /// its context that lists it, or the CollisionPipeline in its context.
    void findPipeline(InitContext& ctx);
    void readPrimitives(InitContext& ctx);
    void readTriangles(const Topology& topology);

    Kind kind_;
    const MechanicalState* state_ = nullptr;
    CollisionPipelineBase* pipeline_ = nullptr;
    const Node* solverNode_ = nullptr;
    bool static_ = false;
    std::size_t pointCount_ = 0;
    std::vector<Index> points_;
    std::vector<Edge> edges_;
    std::vector<Triangle> triangles_;
    std::vector<Tetrahedron> tetrahedra_;
    std::vector<int> firstTriangles_;
    std::vector<Triangle> normalTriangles_;
    std::vector<Quad> normalQuads_;
    bool rayTraced_ = false;
    std::vector<double> radii_;
    std::vector<Vec3> staticPositions_;
    double stiffness_ = 0, proximity_ = 0;
    bool selfCollision_ = false;
};

/// Which pairs of models a contact force field or constraint takes (the
/// pipeline's response per pair); none: every pair SOFA's rule allows.
using ModelPairFilter = std::function<bool(const CollisionModel&, const CollisionModel&)>;

} // namespace flexgraph
