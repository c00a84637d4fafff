<?xml version="1.0"?>
<!-- A chain of 5 point masses (0.1 kg each) hung from a fixed point by
     springs of 100 N/m and rest length 0.1 m, released from rest while
     horizontal: it swings down like a whip and, damped (Rayleigh mass damping
     0.5 /s), settles hanging below the fixed point.
     The teaching example of the README: run it with
       flexgraph run scenes/examples/hanging_chain.xml --steps 200 -->
<Node name="root" dt="0.01" gravity="0 0 -9.81">
  <DefaultAnimationLoop/>
  <Node name="chain">
    <EulerImplicitSolver name="solver" rayleighMass="0.5"/>
    <SparseLDLSolver name="linear"/>
    <MechanicalObject name="dofs" template="Vec3d"
        position="0 0 0  0.1 0 0  0.2 0 0  0.3 0 0  0.4 0 0  0.5 0 0"/>
    <UniformMass name="mass" vertexMass="0.1"/>
    <FixedProjectiveConstraint name="anchor" indices="0"/>
    <MeshTopology name="topology" edges="0 1  1 2  2 3  3 4  4 5"/>
    <SpringForceField name="springs" stiffness="100" damping="0"
        indices1="0 1 2 3 4" indices2="1 2 3 4 5" lengths="0.1"/>
    <!-- Frames for ParaView every 10 steps: output/.../chain0.vtu, ... and chain.pvd -->
    <VTKExporter filename="chain" edges="1" exportEveryNumberOfSteps="10" exportAtBegin="1"/>
  </Node>
</Node>
