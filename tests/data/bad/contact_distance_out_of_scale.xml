<!-- expect: /root/pipeline: between /root/a/TriangleCollisionModel and /root/b/TriangleCollisionModel: more than 16777216 candidate pairs in one query -->
<!-- fails-at: run -->
<!-- A contact distance of 100 m on 10 cm sheets: every primitive's box holds
     every other's, and the pair lists would grow as the product of the
     meshes' sizes; the query stops at its bound instead of taking the memory. -->
<Node name="root" dt="0.01" gravity="0 0 0">
  <CollisionPipeline name="pipeline"/> <BruteForceBroadPhase/> <BVHNarrowPhase/>
  <CollisionResponse response="PenalityContactForceField"/>
  <MinProximityIntersection alarmDistance="200" contactDistance="100"/>
  <EulerImplicitSolver/> <SparseLDLSolver/>
  <Node name="a">
    <RegularGridTopology name="grid" n="61 61 1" min="0 0 0" max="0.1 0.1 0"/>
    <MechanicalObject position="@grid.position"/>
    <UniformMass vertexMass="0.001"/>
    <TriangleCollisionModel topology="@grid"/>
  </Node>
  <Node name="b">
    <RegularGridTopology name="grid" n="61 61 1" min="0 0 0.05" max="0.1 0.1 0.05"/>
    <MechanicalObject position="@grid.position"/>
    <UniformMass vertexMass="0.001"/>
    <TriangleCollisionModel topology="@grid"/>
  </Node>
</Node>
