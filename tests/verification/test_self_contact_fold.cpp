// Self-contact of a folded sheet (docs/contact.md, "Surface contact"): a
// soft 30 x 4 x 0.4 cm strip, clamped at one end, has its other end's bottom
// edge carried up, over and down onto the strip's first half, 4.5 mm deeper
// than the two layers' thicknesses allow. With selfCollision the strip's
// contact potential holds the layers apart at every step (no edge of its
// surface crosses any of its triangles) and the end rests inside the contact
// band on the lower layer; without it the same motion drives the end
// through the lower layer, which the check catches.

#include <algorithm>
#include <cstdio>

#include <gtest/gtest.h>

#include "components/collision/PrimitiveDistance.h"
#include "framework/mechanics/MechanicalState.h"
#include "framework/topology/BoundarySurface.h"
#include "framework/topology/Topology.h"

#include "support/TestScene.h"

namespace flexgraph {
namespace {

/// The fold's scene; the end's bottom edge is nodes 30, 61, 92 of the
/// 31 x 3 x 2 grid (node i + 31 (j + 3 k)).
std::string foldedStrip(bool selfCollision) {
    return R"(<Node name="root" dt="0.01" gravity="0 0 -9.81">
  <DefaultAnimationLoop/>
  <CollisionPipeline name="pipeline"/> <BruteForceBroadPhase/> <BVHNarrowPhase/>
  <MinProximityIntersection alarmDistance="0.002" contactDistance="0.001"/>
  <CollisionResponse response="PenalityContactForceField"/>
  <Node name="floor">
    <MechanicalObject position="-1 -1 -0.0008  1 -1 -0.0008  1 1 -0.0008  -1 1 -0.0008"/>
    <MeshTopology triangles="0 1 2  0 2 3"/>
    <TriangleCollisionModel moving="false" simulated="false" contactStiffness="100"/>
  </Node>
  <Node name="sheet">
    <EulerImplicitSolver rayleighMass="2"/> <SparseLDLSolver/>
    <NewtonRaphsonSolver maxNbIterationsNewton="200"/>
    <RegularGridTopology name="grid" n="31 3 2" min="0 0 0" max="0.3 0.04 0.004"/>
    <TetrahedronSetTopologyContainer name="tets"/>
    <Hexa2TetraTopologicalMapping input="@grid" output="@tets"/>
    <MechanicalObject name="dofs" position="@grid.position"/>
    <MeshMatrixMass massDensity="1000" topology="@tets"/>
    <TetrahedronHyperelasticityFEMForceField materialName="NeoHookean" ParameterSet="3e4 3e5" topology="@tets"/>
    <TriangleCollisionModel topology="@tets" contactStiffness="100" selfCollision=")" +
           std::string(selfCollision ? "true" : "false") + R"("/>
    <FixedProjectiveConstraint indices="0 31 62 93 124 155"/>
    <LinearMovementProjectiveConstraint indices="30 61 92" keyTimes="0 0.4 0.8 1.2 2"
        movements="0 0 0  -0.12 0 0.12  -0.26 0 0.05  -0.27 0 0.0065  -0.27 0 0.0065"/>
  </Node>
</Node>)";
}

/// Whether segment p q crosses triangle a b c (Moller-Trumbore, both ends included).
bool segmentCrossesTriangle(const Vec3& p, const Vec3& q, const Vec3& a, const Vec3& b, const Vec3& c) {
    const Vec3 d = q - p, e1 = b - a, e2 = c - a;
    const Vec3 h = d.cross(e2);
    const double det = e1.dot(h);
    if (std::abs(det) < 1e-18)
        return false; // parallel
    const Vec3 s = p - a;
    const double u = s.dot(h) / det;
    const Vec3 k = s.cross(e1);
    const double v = d.dot(k) / det, t = e2.dot(k) / det;
    return u >= 0 && v >= 0 && u + v <= 1 && t >= 0 && t <= 1;
}

/// An edge of the surface that crosses one of its triangles (not sharing a
/// vertex with it), described; "" when the surface does not intersect itself.
std::string selfIntersection(const std::vector<Vec3>& x, const std::vector<Triangle>& triangles) {
    std::vector<std::array<Index, 2>> edges;
    for (const Triangle& t : triangles)
        for (int k = 0; k < 3; ++k)
            edges.push_back({std::min(t[k], t[(k + 1) % 3]), std::max(t[k], t[(k + 1) % 3])});
    std::sort(edges.begin(), edges.end());
    edges.erase(std::unique(edges.begin(), edges.end()), edges.end());
    for (const auto& e : edges)
        for (const Triangle& t : triangles) {
            if (std::find(t.begin(), t.end(), e[0]) != t.end() || std::find(t.begin(), t.end(), e[1]) != t.end())
                continue;
            if (segmentCrossesTriangle(x[e[0]], x[e[1]], x[t[0]], x[t[1]], x[t[2]]))
                return "edge " + std::to_string(e[0]) + "-" + std::to_string(e[1]) + " crosses triangle " +
                       std::to_string(t[0]) + " " + std::to_string(t[1]) + " " + std::to_string(t[2]);
        }
    return {};
}

struct FoldRun {
    std::string firstIntersection; ///< "step N: ..." or ""
    double endGap = 0;             ///< the end's nearest node to the lower layer's top face (m)
};

FoldRun fold(bool selfCollision, int steps) {
    auto sim = test::makeSimulation(foldedStrip(selfCollision));
    const std::vector<Triangle> surface =
        extractBoundarySurface(test::componentAt<Topology>(*sim, "/root/sheet/tets").tetrahedra()).triangles;
    const auto& dofs = test::componentAt<MechanicalState>(*sim, "/root/sheet/dofs");
    FoldRun run;
    for (int s = 1; s <= steps && run.firstIntersection.empty(); ++s) {
        sim->step();
        const std::string crossing = selfIntersection(dofs.centers(), surface);
        if (!crossing.empty())
            run.firstIntersection = "step " + std::to_string(s) + ": " + crossing;
    }
    // The folded half's nodes that face down after the fold (its former top,
    // k = 1) against the lower layer's top face (the surface triangles of k = 1
    // nodes within the first third of the strip).
    const std::vector<Vec3> x = dofs.centers();
    const auto lowerTop = [](Index n) {
        return n / 93 == 1 && n % 31 <= 10;
    };
    run.endGap = 1;
    for (Index end = 93; end < 186; ++end) // nodes (i >= 20, j, 1): the folded half's lower face
        for (const Triangle& t : surface)
            if (end % 31 >= 20)
                if (lowerTop(t[0]) && lowerTop(t[1]) && lowerTop(t[2]))
                    run.endGap = std::min(
                        run.endGap,
                        (x[end] - collision::closestOnTriangle(x[end], x[t[0]], x[t[1]], x[t[2]]).point).norm());
    return run;
}

TEST(SelfContact, FoldedSheetDoesNotIntersectItself) {
    const FoldRun run = fold(true, 140);
    std::printf("with selfCollision: %s; the folded half rests %.6e m above the lower layer (d_c = 1e-3 m)\n",
                run.firstIntersection.empty() ? "no crossing in 140 steps" : run.firstIntersection.c_str(), run.endGap);
    EXPECT_TRUE(run.firstIntersection.empty()) << run.firstIntersection;
    EXPECT_GT(run.endGap, 0.0);
    EXPECT_LT(run.endGap, 0.001); // resting in the contact band
}

TEST(SelfContact, WithoutSelfCollisionTheFoldPassesThrough) {
    const FoldRun run = fold(false, 140);
    std::printf("without selfCollision: %s\n", run.firstIntersection.c_str());
    EXPECT_FALSE(run.firstIntersection.empty());
}

} // namespace
} // namespace flexgraph
