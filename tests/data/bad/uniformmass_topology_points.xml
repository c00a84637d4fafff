<!-- expect: the topology '/root/edges' has 3 points, the state /root/dofs 2 -->
<!-- SOFA's UniformMass topology link: the topology must describe the state's points. -->
<Node name="root" gravity="0 0 -9.81">
  <EulerImplicitSolver/>
  <SparseLDLSolver/>
  <MechanicalObject name="dofs" position="0 0 0  1 0 0"/>
  <EdgeSetTopologyContainer name="edges" edges="0 1  1 2"/>
  <UniformMass totalMass="1" topology="@edges"/>
</Node>
