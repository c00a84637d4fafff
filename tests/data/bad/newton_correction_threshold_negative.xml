<!-- expect: bad value for 'estimateCorrectionThreshold' (double): must be >= 0 -->
<!-- The largest remaining correction allowed (m or rad) cannot be negative;
     0 drops that condition from the physical stopping rule. -->
<Node name="root" gravity="0 0 -9.81">
  <EulerImplicitSolver/>
  <NewtonRaphsonSolver name="newton" newtonDecrementThreshold="1e-11" estimateCorrectionThreshold="-1e-9"/>
  <SparseLDLSolver/>
  <MechanicalObject name="dofs" position="0 0 0  1 0 0"/>
  <UniformMass vertexMass="1"/>
  <FixedProjectiveConstraint indices="0"/>
</Node>
