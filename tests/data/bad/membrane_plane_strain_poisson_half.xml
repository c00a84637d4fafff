<!-- expect: poissonRatio must be in (-1, 0.5) for plane strain, not 0.5 -->
<Node name="root">
  <StaticSolver/>
  <SparseLDLSolver/>
  <MeshTopology name="mesh" position="0 0 0  1 0 0  0 1 0" triangles="0 1 2"/>
  <MechanicalObject name="dofs" position="@mesh.position"/>
  <TriangleFEMForceField name="fem" youngModulus="5000" poissonRatio="0.5" planeStrain="true"/>
</Node>
