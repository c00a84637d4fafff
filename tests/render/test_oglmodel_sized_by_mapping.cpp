// SOFA's OglModel with no vertices of its own under an IdentityMapping
// (output="@Visual"): it takes as many vertices as the mapping gives it, the
// faces of the topology in context, and follows the mapped state.

#include <gtest/gtest.h>

#include "framework/render/RenderScene.h"
#include "framework/render/VisualModel.h"

#include "support/TestScene.h"

namespace flexgraph {
namespace {

const char* const scene = R"(<Node name="root" gravity="0 0 -9.81" dt="0.01">
  <Node name="sheet">
    <EulerImplicitSolver rayleighMass="0.5"/> <SparseLDLSolver/>
    <MeshTopology name="mesh" position="0 0 0  1 0 0  1 1 0  0 1 0" triangles="0 1 2  0 2 3"/>
    <MechanicalObject name="DOFs"/>
    <UniformMass vertexMass="0.1"/>
    <FixedProjectiveConstraint indices="0 1"/>
    <MeshSpringForceField stiffness="500"/>
    <Node name="VisuA">
      <OglModel name="Visual" color="yellow"/>
      <IdentityMapping input="@../DOFs" output="@Visual"/>
    </Node>
  </Node>
</Node>)";

TEST(OglModelSizedByMapping, TakesTheMappingsVerticesAndTheContextsFaces) {
    auto sim = test::makeSimulation(scene);
    for (int n = 0; n < 10; ++n)
        sim->step();
    const auto& visual = test::componentAt<VisualModel>(*sim, "/root/sheet/VisuA/Visual");
    const auto& dofs = test::componentAt<MechanicalState>(*sim, "/root/sheet/DOFs");
    RenderScene drawn;
    visual.draw(drawn);
    ASSERT_EQ(drawn.meshes.size(), 1u);
    const SurfaceMesh& mesh = drawn.meshes.front();
    ASSERT_EQ(mesh.positions.size(), 4u) << "one vertex per point the mapping copies";
    EXPECT_EQ(mesh.triangleCount(), 2u) << "the topology's two triangles";
    const std::vector<Vec3> points = dofs.centers();
    EXPECT_LT(points[2].z(), -1e-3) << "the free corner fell";
    for (std::size_t i = 0; i < points.size(); ++i)
        EXPECT_LT((mesh.positions[i].cast<double>() - points[i]).norm(), 1e-6)
            << "vertex " << i << " follows its point";
}

} // namespace
} // namespace flexgraph
