<!-- expect: not converged in 1 iterations -->
<!-- expect: force there from /root/chain/springs -->
<!-- fails-at: run -->
<!-- A sagging chain of springs, fixed at one end, under a heavy load at the
     other: far from linear. One Newton iteration cannot reach the tight
     thresholds, loadStepping="off" forbids the automatic remedy, and the
     message names the springs as the dominant force at the worst point. -->
<Node name="root" gravity="0 0 -9.81">
  <DefaultAnimationLoop/>
  <Node name="chain">
    <StaticSolver name="solver" newtonSolver="@newton" loadStepping="off"/>
    <NewtonRaphsonSolver name="newton" maxNbIterationsNewton="1"
        absoluteResidualStoppingThreshold="1e-14" relativeInitialStoppingThreshold="1e-14"/>
    <SparseLDLSolver name="linear"/>
    <MechanicalObject name="dofs" position="0 0 0  1 0 -0.2  2 0 -0.3  3 0 -0.2"/>
    <UniformMass name="mass" vertexMass="1"/>
    <FixedProjectiveConstraint name="anchor" indices="0"/>
    <ConstantForceField name="pull" indices="3" force="0 0 -500"/>
    <SpringForceField name="springs" stiffness="100" damping="0" indices1="0 1 2" indices2="1 2 3"/>
  </Node>
</Node>
