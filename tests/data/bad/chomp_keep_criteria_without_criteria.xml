<!-- expect: keepCriteria="true" needs criteria -->
<Node name="root" dt="0.01">
  <ChompPlanner name="planner" hands="@/hand" linearSolver="@/linear" keepCriteria="true"/>
  <StaticSolver/>
  <SparseLDLSolver name="linear"/>
  <MechanicalObject position="0 0 0  0.1 0 0"/>
  <UniformMass name="mass" vertexMass="0.01"/>
  <Trajectory name="path" times="0 1" positions="0 0 0  0 0 0.1"/>
  <HandController name="hand" label="hand" trajectory="@path" index="0" stiffness="1e5"/>
</Node>
