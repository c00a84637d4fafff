/// The collision models: see CollisionModel.h.

#include "components/collision/CollisionModel.h"

#include <algorithm>

#include "components/collision/CollisionPipeline.h"
#include "components/collision/CompositeCollisionPipeline.h"
#include "framework/core/Node.h"
#include "framework/core/ObjectFactory.h"
#include "framework/mechanics/IndexCheck.h"
#include "framework/mechanics/SystemBuilder.h"
#include "framework/solvers/OdeSolver.h"
#include "framework/topology/BoundarySurface.h"

namespace flexgraph {

namespace {

/// The unique edges of a triangle list, each (low, high), sorted.
std::vector<Edge> edgesOf(const std::vector<Triangle>& triangles) {
    std::vector<Edge> edges;
    edges.reserve(3 * triangles.size());
    for (const Triangle& t : triangles)
        for (int k = 0; k < 3; ++k) {
            const Index a = t[k], b = t[(k + 1) % 3];
            edges.push_back({std::min(a, b), std::max(a, b)});
        }
    std::sort(edges.begin(), edges.end());
    edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
    return edges;
}

/// The distinct vertices of a list of elements, increasing.
template <class Elements>
std::vector<Index> verticesOf(const Elements& elements) {
    std::vector<Index> vertices;
    for (const auto& e : elements)
        vertices.insert(vertices.end(), e.begin(), e.end());
    std::sort(vertices.begin(), vertices.end());
    vertices.erase(std::unique(vertices.begin(), vertices.end()), vertices.end());
    return vertices;
}

/// SOFA's rule: the nearest ODE solver in the state's node or an ancestor.
const Node* nearestSolverNode(const Node* node) {
    for (; node != nullptr; node = node->parent())
        for (const auto& c : node->components())
            if (dynamic_cast<const OdeSolver*>(c.get()) != nullptr)
                return node;
    return nullptr;
}

} // namespace

void CollisionModel::init(InitContext& ctx) {
    MechanicalState& state = resolveDependency(ctx, *this, l_state, "mechanical state");
    if (state.kind() != StateKind::Vec3)
        throw ComponentError("a collision model needs a Vec3d state; " + state.path() + " is " + state.templateName() +
                             " (map its surface to a Vec3d state)");
    state_ = &state;
    pointCount_ = static_cast<std::size_t>(state.size());
    stiffness_ = d_contactStiffness.value();
    proximity_ = d_proximity.value();
    selfCollision_ = d_selfCollision.value();
    static_ = !d_moving.value() || !d_simulated.value();
    normalTriangles_.clear();
    normalQuads_.clear();
    rayTraced_ = false;
    readPrimitives(ctx);
    initShape(ctx);
    staticPositions_.clear();
    if (static_)
        staticPositions_ = state.centers();
    solverNode_ = nearestSolverNode(state.node());

    pipeline_ = nullptr;
    if (d_active.value())
        findPipeline(ctx);
    if (pipeline_ == nullptr)
        return;
    ctx.require(*pipeline_);
    pipeline_->join(*this);
    if (kind_ == Kind::Tetrahedron)
        ctx.diagnostics().notice(
            location(), path(),
            pipeline_->distances().discrete
                ? "tetrahedra meet only PointCollisionModels with computeNormals (SOFA's "
                  "TetrahedronDiscreteIntersection): a point with a normal inside a tetrahedron is pushed out along "
                  "its normal; other models, and points without normals, give no contact with them"
                : "the proximity intersections (MinProximityIntersection, NewProximityIntersection, "
                  "LocalMinDistance) have no intersector for tetrahedra, as in SOFA: this model takes part in no "
                  "contact (DiscreteIntersection has one, with PointCollisionModels)");
}

const Topology& CollisionModel::topology(InitContext& ctx) {
    return resolveDependency(ctx, *this, l_topology, "topology");
}

void CollisionModel::setNormalFaces(const Topology& topology) {
    normalTriangles_.clear();
    normalQuads_.clear();
    if (!topology.tetrahedra().empty()) {
        normalTriangles_ = extractBoundarySurface(topology.tetrahedra()).triangles;
    } else {
        normalTriangles_ = topology.triangles();
        normalQuads_ = topology.quads();
    }
    if (normalTriangles_.empty() && normalQuads_.empty())
        throw ComponentError("computeNormals: the topology " + topology.path() +
                             " has no tetrahedra, triangles or quads to take the points' normals from");
    requireElementsIn(normalTriangles_, "triangle", topology.path(), *state_);
    requireElementsIn(normalQuads_, "quad", topology.path(), *state_);
}

void CollisionModel::setRayTraced() {
    rayTraced_ = true;
    normalTriangles_ = triangles_;
}

void CollisionModel::findPipeline(InitContext& ctx) {
    auto* composite = findInContext<CompositeCollisionPipeline>(*node(), "composite collision pipeline");
    auto* plain = findInContext<CollisionPipeline>(*node(), "collision pipeline");
    if (composite != nullptr && plain != nullptr)
        throw ComponentError("two collision pipelines hold this model, " + plain->path() + " and " + composite->path() +
                             "; a scene has one");
    if (composite != nullptr) {
        ctx.require(*composite);
        pipeline_ = composite->pipelineOf(*this);
        if (pipeline_ == nullptr)
            ctx.diagnostics().notice(location(), path(),
                                     "no SubCollisionPipeline of " + composite->path() +
                                         " lists this model: it takes part in no contact");
        return;
    }
    pipeline_ = plain;
    if (pipeline_ == nullptr)
        ctx.diagnostics().notice(location(), path(),
                                 "no CollisionPipeline in this node or its ancestors: the model takes part "
                                 "in no contact");
}

void CollisionModel::compileInto(SystemBuilder& builder) {
    if (pipeline_ != nullptr)
        pipeline_->compileModel(*this, builder);
}

void CollisionModel::readPrimitives(InitContext& ctx) {
    points_.clear();
    edges_.clear();
    triangles_.clear();
    tetrahedra_.clear();
    firstTriangles_.clear();
    if (kind_ == Kind::Point || kind_ == Kind::Sphere) {
        points_.resize(static_cast<std::size_t>(state_->size()));
        for (std::size_t i = 0; i < points_.size(); ++i)
            points_[i] = static_cast<Index>(i);
        return;
    }
    const Topology& topology = resolveDependency(ctx, *this, l_topology, "topology");
    if (kind_ == Kind::Tetrahedron) {
        tetrahedra_ = topology.tetrahedra();
        if (tetrahedra_.empty())
            throw ComponentError("the topology " + topology.path() + " has no tetrahedra");
        requireElementsIn(tetrahedra_, "tetrahedron", topology.path(), *state_);
        points_ = verticesOf(tetrahedra_);
        return;
    }
    if (kind_ == Kind::Triangle) {
        readTriangles(topology);
        requireElementsIn(triangles_, "triangle", topology.path(), *state_);
        edges_ = edgesOf(triangles_);
        points_ = verticesOf(triangles_);
        firstTriangles_.assign(pointCount_, -1);
        for (std::size_t t = triangles_.size(); t-- > 0;)
            for (Index p : triangles_[t])
                firstTriangles_[p] = static_cast<int>(t);
        return;
    }
    edges_ = topology.edges();
    if (edges_.empty() &&
        (!topology.triangles().empty() || !topology.quads().empty() || !topology.tetrahedra().empty())) {
        readTriangles(topology); // the surface's edges
        edges_ = edgesOf(triangles_);
        triangles_.clear();
    }
    if (edges_.empty())
        throw ComponentError("the topology " + topology.path() + " has no edges (nor faces to take them from)");
    requireElementsIn(edges_, "edge", topology.path(), *state_);
    points_ = verticesOf(edges_);
}

void CollisionModel::readTriangles(const Topology& topology) {
    triangles_ = topology.triangles();
    for (const Quad& q : topology.quads()) {
        triangles_.push_back({q[0], q[1], q[2]});
        triangles_.push_back({q[0], q[2], q[3]});
    }
    // A volume mesh's surface is its boundary: its inner faces never touch.
    if (triangles_.empty() && !topology.tetrahedra().empty())
        triangles_ = extractBoundarySurface(topology.tetrahedra()).triangles;
    if (triangles_.empty())
        throw ComponentError("the topology " + topology.path() + " has no triangles, quads or tetrahedra");
}

double CollisionModel::largestRadius() const {
    return radii_.empty() ? 0.0 : *std::max_element(radii_.begin(), radii_.end());
}

double CollisionModel::smallestRadius() const {
    return radii_.empty() ? 0.0 : *std::min_element(radii_.begin(), radii_.end());
}

bool CollisionModel::sharesGroupWith(const CollisionModel& other) const {
    for (Index g : d_group.value())
        if (std::find(other.d_group.value().begin(), other.d_group.value().end(), g) != other.d_group.value().end())
            return true;
    return false;
}

namespace {

class TriangleCollisionModel final : public CollisionModel {
public:
    TriangleCollisionModel()
        : CollisionModel(Kind::Triangle) {}
};

/// SOFA's TriangleCollisionModel with an octree that accelerates ray casts.
/// flexgraph's btDbvt trees do that for every model, so it is the triangle
/// model, and RayTraceNarrowPhase traces its vertices (DeepContacts.h).
class TriangleOctreeCollisionModel final : public CollisionModel {
public:
    TriangleOctreeCollisionModel()
        : CollisionModel(Kind::Triangle) {}

    Data<bool> d_drawOctree{this, "drawOctree", false, "SOFA: draw the octree (display only; flexgraph draws none)"};

protected:
    void initShape(InitContext&) override { setRayTraced(); }
};

/// The tetrahedra of a topology, as volumes (DeepContacts.h).
class TetrahedronCollisionModel final : public CollisionModel {
public:
    TetrahedronCollisionModel()
        : CollisionModel(Kind::Tetrahedron) {}
};

class LineCollisionModel final : public CollisionModel {
public:
    LineCollisionModel()
        : CollisionModel(Kind::Line) {}
};

class PointCollisionModel final : public CollisionModel {
public:
    PointCollisionModel()
        : CollisionModel(Kind::Point) {}

    Data<bool> d_computeNormals{this, "computeNormals", false,
                                "give the points normals, from the faces of the topology (the boundary of its "
                                "tetrahedra, else its triangles and quads): TetrahedronCollisionModel meets only "
                                "points with normals"};

protected:
    void initShape(InitContext& ctx) override {
        if (d_computeNormals.value())
            setNormalFaces(topology(ctx));
    }
};

/// Spheres at the state's points: point-point contact with the radii as thickness.
class SphereCollisionModel final : public CollisionModel {
public:
    SphereCollisionModel()
        : CollisionModel(Kind::Sphere) {}

    Data<double> d_radius{this, "radius", 1.0, "radius of every sphere (m)", rules::positive<double>()};
    Data<std::vector<double>> d_listRadius{this,
                                           "listRadius",
                                           {},
                                           "one radius per point (m); overrides radius when given",
                                           rules::allNonNegative<double>()};

protected:
    void initShape(InitContext&) override {
        const std::vector<double>& list = d_listRadius.value();
        const std::size_t n = points().size();
        if (list.empty()) {
            setRadii(std::vector<double>(n, d_radius.value()));
            return;
        }
        if (list.size() != n)
            throw ComponentError("listRadius has " + std::to_string(list.size()) + " radii for " + std::to_string(n) +
                                 " points of " + state().path());
        setRadii(list);
    }
};

const bool registeredTriangle =
    registerComponent<TriangleCollisionModel>({.tag = "TriangleCollisionModel",
                                               .description = "Contact on a surface's triangles, edges and vertices",
                                               .templateName = "Vec3d",
                                               .aliases = {"TriangleModel", "TriangleCollision", "Triangle"},
                                               .templateFromContext = false});
const bool registeredLine =
    registerComponent<LineCollisionModel>({.tag = "LineCollisionModel",
                                           .description = "Contact on a topology's edges and their vertices",
                                           .templateName = "Vec3d",
                                           .aliases = {"LineModel", "LineCollision", "Line"},
                                           .templateFromContext = false});
const bool registeredPoint =
    registerComponent<PointCollisionModel>({.tag = "PointCollisionModel",
                                            .description = "Contact on a state's points",
                                            .templateName = "Vec3d",
                                            .aliases = {"PointModel", "PointCollision", "Point"},
                                            .templateFromContext = false});
const bool registeredOctree = registerComponent<TriangleOctreeCollisionModel>(
    {.tag = "TriangleOctreeCollisionModel",
     .description = "Contact on a surface's triangles; RayTraceNarrowPhase traces its vertices",
     .templateName = "Vec3d",
     .aliases = {"TriangleOctreeModel"},
     .templateFromContext = false});
const bool registeredTetrahedron = registerComponent<TetrahedronCollisionModel>(
    {.tag = "TetrahedronCollisionModel",
     .description = "Contact of points penetrating a topology's tetrahedra (DiscreteIntersection)",
     .templateName = "Vec3d",
     .aliases = {"TetrahedronModel"},
     .templateFromContext = false});
const bool registeredSphere =
    registerComponent<SphereCollisionModel>({.tag = "SphereCollisionModel",
                                             .description = "Contact on spheres centred at a state's points",
                                             .templateName = "Vec3d",
                                             .aliases = {"SphereModel", "Sphere"},
                                             .templateFromContext = false});

} // namespace
} // namespace flexgraph
