<!-- expect: volumeConservationMode needs a closed surface -->
<Node name="root" gravity="0 0 0">
  <EulerImplicitSolver/>
  <SparseLDLSolver/>
  <MechanicalObject name="dofs" position="0 0 0  1 0 0  0 1 0  0 0 1"/>
  <UniformMass vertexMass="1"/>
  <MeshTopology name="surface" triangles="1 2 3  0 3 2"/>
  <SurfacePressureForceField name="pressure" pressure="100" coneApex="0 0 0" volumeConservationMode="true"/>
</Node>
