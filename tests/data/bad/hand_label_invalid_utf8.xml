<!-- expect: is not valid UTF-8: it heads the force log's columns -->
<Node name="root" gravity="0 0 0">
  <HandForceLogger name="forces"/>
  <StaticSolver/> <SparseLDLSolver/>
  <MechanicalObject name="dofs" position="0 0 0  1 0 0"/>
  <UniformMass vertexMass="1"/>
  <SpringForceField stiffness="100" indices1="0" indices2="1"/>
  <Trajectory name="path" times="0 1" positions="0 0 0  0 0 0.1"/>
  <HandController name="hand" label="lÿeft" trajectory="@path" index="0" stiffness="1e5"/>
</Node>
