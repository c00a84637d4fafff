<?xml version="1.0"?>
<!-- CHOMP on the paper's Section III world (oring_beam_world.xml): the hands'
     path is planned from a coarse user sketch, with the 40-node beam ring's
     internal energy at equilibrium (elastic plus the cylinder's contact
     penalty) from quasi-static solves at each waypoint and at the end pose:
       flexgraph plan scenes/paper/oring_beam_chomp.xml --output out/chomp/plan.json
       flexgraph run scenes/paper/oring_beam_failure.xml --steps 450 \
           --trajectory out/chomp/plan.json --output out/chomp/replay
     The sketch (plan/left, plan/right; 4 keyframes, linear) is the paper's
     "pull horizontally first, then vertically" drawn coarsely: lower the ring
     to the top face's height with the hands at x = -15 mm (1 s), pull
     horizontally to x = +10 mm (2.5 s), go down to the end pose (4 s). It is
     not the success scene's tuned path (no tilt, no minimum-jerk timing).
     CHOMP resamples it into 16 waypoints per hand and descends on
     U = w_s F_smooth + w_e (sum of E* over the waypoints and the end pose).
     Why a sketch: from the failure scene's straight line no descent seats the
     ring (seating is a branch choice of the contact with friction; U is
     lowest on unseated paths; the paper's Section IV leaves the initial guess
     to "another framework"). keepCriteria="true" keeps the descent in the
     seating basin: a step is accepted only if the model's end equilibrium
     still meets criteria="@/ring/seated". Without it U falls to 3.97e-2 J on
     a path whose end equilibrium is unseated (margin -4.0 mm) and the
     planner refuses it (exit 1).
     Weights (the paper gives none): smoothnessWeight 1e-3 J s/m^2 keeps the
     smoothness (~1e-6 J) small against the energy (~0.1 J): the energy
     shapes the path. maxStep 2 mm bounds each step's largest waypoint move.
     Convergence: the gradient holds the friction anchors fixed, so with
     friction it is inexact, and the descent ends where no step moving a
     waypoint by stepTolerance = 1 um or more lowers U (the report's
     "convergence" states it).
     Measured (tests/planner/test_chomp_beam_ring.cpp, release, shared 2-core
     machine): 8 iterations, 0.6 s; U 0.421 -> 0.108 J (smoothness 8.5e-7 ->
     7.0e-7 J); jerk cost (third differences at the waypoints) 0.137 -> 0.130
     m^2/s^5. Replayed in the failure scene's world (450 steps):
       plan     success, below-top margin +1.19 mm, radial clearance +1.58 mm,
                winding 1, peak hand force 4.73 N
       sketch   success, +2.04 mm, +1.58 mm, winding 1, peak force 11.46 N
       straight failure, -5.09 mm, -19.4 mm, peak force 4.07 N
     CHOMP lowers the stretch (energy, peak force) of a seating sketch; it
     does not find the seating path by itself. -->
<Node name="root" dt="0.01" gravity="0 0 -9.81">
  <DefaultAnimationLoop/>
  <ChompPlanner name="planner" hands="@/leftHand/control @/rightHand/control" linearSolver="@/linear"
                nbWaypoints="16" startTime="0" endTime="4" smoothnessWeight="1e-3" energyWeight="1"
                iterations="60" criteria="@/ring/seated" keepCriteria="true"
                maxStep="0.002" relativeTolerance="1e-6" stepTolerance="1e-6"/>
  <Node name="plan">
    <Trajectory name="left" template="Rigid3d" interpolation="linear" times="0 1 2.5 4 4.5"
        positions="-0.015 0.02605 0.015 0 0 0 1
                   -0.015 0.0285 -0.003 0 0 0 1
                   0.01 0.0285 -0.003 0 0 0 1
                   0 0.0285 -0.015 0 0 0 1
                   0 0.0285 -0.015 0 0 0 1"/>
    <Trajectory name="right" template="Rigid3d" interpolation="linear" times="0 1 2.5 4 4.5"
        positions="-0.015 -0.02605 0.015 0 0 0 1
                   -0.015 -0.0285 -0.003 0 0 0 1
                   0.01 -0.0285 -0.003 0 0 0 1
                   0 -0.0285 -0.015 0 0 0 1
                   0 -0.0285 -0.015 0 0 0 1"/>
  </Node>
  <include href="oring_beam_world.xml"/>
</Node>
