<!-- expect: quadIndices index 1 is out of range: /root/surface has 1 quads -->
<Node name="root" gravity="0 0 0">
  <EulerImplicitSolver/>
  <SparseLDLSolver/>
  <MechanicalObject name="dofs" position="0 0 0  1 0 0  0 1 0  0 0 1"/>
  <UniformMass vertexMass="1"/>
  <MeshTopology name="surface" quads="0 1 2 3"/>
  <SurfacePressureForceField name="pressure" pressure="100" quadIndices="1" coneApex="0 0 0"/>
</Node>
