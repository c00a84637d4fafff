<?xml version="1.0"?>
<!-- Two force-controlled hands (the paper's Eq. (2), f = K (x - x_ref(t)),
     K = 3e10 N/m on each axis as in the paper) carry the ends of a rope: 8
     point masses (5 g each) joined by springs of 200 N/m and rest length
     5 cm, sagging under gravity.
       - the left hand's path is written inline, three keyframes joined by
         minimum-jerk segments (it stops at every keyframe);
       - the right hand's path is read from a trajectory file,
         data/hand_paths.json (format: docs/trajectory-format.md), and
         interpolated by a C1 cubic spline.
     Each HandController pulls its grasp point (index) of the rope towards
     the reference; with K this stiff the point follows to about
     (weight + inertia + rope tension) / K, a few picometres.
     The HandForceLogger writes the feedback force of both hands at every step
     to OUTPUT/hand_forces.csv (time, left.fx, left.fy, left.fz, right.fx, ...):
     the data of the paper's Fig. 5. After t = 3 s the hands hold and the rope
     comes to rest: the two vertical forces then add up to its weight. Run it with
       flexgraph run scenes/examples/hand_follows_trajectory.xml --steps 700 -->
<Node name="root" dt="0.01" gravity="0 0 -9.81">
  <DefaultAnimationLoop/>
  <HandForceLogger name="forces" filename="hand_forces.csv"/>
  <Node name="rope">
    <!-- With K = 3e10 N/m, a grasp point's force is only known to about
         K ulp(x) = 3e10 x 7e-18 m, a few 1e-7 N: the residual threshold is set
         to 1e-6 N, the resolution of the force. (With the default 1e-10 N the
         solves end on the Newton decrement at round-off instead, an iteration
         later.) -->
    <EulerImplicitSolver name="solver" rayleighMass="0.5" newtonSolver="@newton"/>
    <NewtonRaphsonSolver name="newton" absoluteResidualStoppingThreshold="1e-6"/>
    <SparseLDLSolver name="linear"/>
    <MechanicalObject name="dofs" template="Vec3d"
        position="0 0 0  0.05 0 0  0.1 0 0  0.15 0 0  0.2 0 0  0.25 0 0  0.3 0 0  0.35 0 0"/>
    <UniformMass name="mass" vertexMass="0.005"/>
    <SpringForceField name="springs" stiffness="200" indices1="0 1 2 3 4 5 6" indices2="1 2 3 4 5 6 7"
        lengths="0.05"/>
    <Trajectory name="leftPath" times="0 1.5 3" positions="0 0 0  -0.05 0 0.1  0 0 0.2"
        interpolation="minimumJerk"/>
    <Trajectory name="rightPath" filename="data/hand_paths.json" hand="right" interpolation="cubic"/>
    <!-- The rope's end points are the grasp points; label names the hand in the force log. -->
    <HandController name="leftHand" label="left" trajectory="@leftPath" index="0" stiffness="3e10 3e10 3e10"/>
    <HandController name="rightHand" label="right" trajectory="@rightPath" index="7" stiffness="3e10"/>
    <VTKExporter filename="rope" edges="0" exportEveryNumberOfSteps="10" exportAtBegin="1"/>
  </Node>
</Node>
