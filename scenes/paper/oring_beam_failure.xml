<?xml version="1.0"?>
<!-- The paper's Section III, failure case (Fig. 4): the same world
     (oring_beam_world.xml) and the same start and goal poses as
     oring_beam_success.xml, but the plain, non-optimised path: a straight
     line from start to goal, linearly interpolated, in 4 s. The ring is
     carried flat and touches the top face early (Fig. 4(b)); its left part
     goes down the left side, but the right part stays stuck on the upper face
     (Fig. 4(g)), and the ring stays stretched, so the hands' residual vertical
     force is larger than in the successful run (Fig. 5). Run it (450 steps = the root's endTime 4.5 s) with
       flexgraph run scenes/paper/oring_beam_failure.xml --output out/failure
     summary.json reports "success": false with the criterion's margins. -->
<Node name="root" dt="0.01" gravity="0 0 -9.81" endTime="4.5">
  <DefaultAnimationLoop/>
  <Node name="plan">
    <Trajectory name="left" template="Rigid3d" interpolation="linear" times="0 4 4.5"
        positions="-0.015 0.02605 0.015 0 0 0 1
                   0 0.0285 -0.015 0 0 0 1
                   0 0.0285 -0.015 0 0 0 1"/>
    <Trajectory name="right" template="Rigid3d" interpolation="linear" times="0 4 4.5"
        positions="-0.015 -0.02605 0.015 0 0 0 1
                   0 -0.0285 -0.015 0 0 0 1
                   0 -0.0285 -0.015 0 0 0 1"/>
  </Node>
  <include href="oring_beam_world.xml"/>
</Node>
