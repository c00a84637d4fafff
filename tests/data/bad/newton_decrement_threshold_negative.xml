<!-- expect: bad value for 'newtonDecrementThreshold' (double): must be >= 0 -->
<!-- The physical stopping rule bounds the energy of the correction still to
     come (J): a negative bound has no meaning, and 0 switches the rule off. -->
<Node name="root" gravity="0 0 -9.81">
  <EulerImplicitSolver/>
  <NewtonRaphsonSolver name="newton" newtonDecrementThreshold="-1e-11"/>
  <SparseLDLSolver/>
  <MechanicalObject name="dofs" position="0 0 0  1 0 0"/>
  <UniformMass vertexMass="1"/>
  <FixedProjectiveConstraint indices="0"/>
</Node>
