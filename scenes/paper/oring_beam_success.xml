<?xml version="1.0"?>
<!-- The paper's Section III, successful case (Fig. 3): two force-controlled
     hands place the O-ring, a 40-node corotational beam, around a 50 mm
     cylinder (the world: oring_beam_world.xml). The hands hold the ring at two
     opposite points (front and back, y = +-26 mm) and, as in the paper, pull
     it first horizontally, then vertically:
       0 - 1 s  tilt the ring 40 degrees (left side down) and lower it: the
                left part goes down outside the cylinder's left side ("the left
                part is inserted and pulled downward", Fig. 3(c)); the hands
                spread to y = +-28.5 mm to keep the grasped points off the side
       1 - 2 s  pull horizontally (+x, 25 mm): the ring, hooked on the left
                side, stretches until its free right part clears the right rim
       2 - 3 s  lower vertically (21 mm) and level the ring: the right part
                slides down the right side
       3 - 4 s  centre the hands over the axis, which relaxes the stretch
       4 - 4.5 s hold
     Keyframes are joined by minimum-jerk segments. The paper's optimised path
     (from its ref. [5]) is not published; this one has the shape the paper
     describes and was tuned by hand. Run it (450 steps = the root's endTime 4.5 s) with
       flexgraph run scenes/paper/oring_beam_success.xml --output out/success
     summary.json reports "success" with the RingPlacementCriterion's margins;
     out/success/hand_forces.csv is the data of Fig. 5 (tools/plot-hand-forces.py). -->
<Node name="root" dt="0.01" gravity="0 0 -9.81" endTime="4.5">
  <DefaultAnimationLoop/>
  <Node name="plan">
    <Trajectory name="left" template="Rigid3d" interpolation="minimumJerk" times="0 1 2 3 4 4.5"
        positions="-0.015 0.02605 0.015 0 0 0 1
                   -0.015 0.0285 0.006 0 -0.3420201433 0 0.9396926208
                   0.01 0.0285 0.006 0 -0.3420201433 0 0.9396926208
                   0.01 0.0285 -0.015 0 0 0 1
                   0 0.0285 -0.015 0 0 0 1
                   0 0.0285 -0.015 0 0 0 1"/>
    <Trajectory name="right" template="Rigid3d" interpolation="minimumJerk" times="0 1 2 3 4 4.5"
        positions="-0.015 -0.02605 0.015 0 0 0 1
                   -0.015 -0.0285 0.006 0 -0.3420201433 0 0.9396926208
                   0.01 -0.0285 0.006 0 -0.3420201433 0 0.9396926208
                   0.01 -0.0285 -0.015 0 0 0 1
                   0 -0.0285 -0.015 0 0 0 1
                   0 -0.0285 -0.015 0 0 0 1"/>
  </Node>
  <include href="oring_beam_world.xml"/>
</Node>
