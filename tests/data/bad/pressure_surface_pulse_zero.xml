<!-- expect: pulseMode with pressure 0 -->
<Node name="root" gravity="0 0 0">
  <EulerImplicitSolver/>
  <SparseLDLSolver/>
  <MechanicalObject name="dofs" position="0 0 0  1 0 0  0 1 0  0 0 1"/>
  <UniformMass vertexMass="1"/>
  <MeshTopology name="surface" triangles="1 2 3  0 3 2  0 1 3  0 2 1"/>
  <SurfacePressureForceField name="pressure" pulseMode="true" pressureLowerBound="-5"/>
</Node>
