<?xml version="1.0"?>
<!-- CHOMP on the paper's Section III world (oring_beam_world.xml): the hands'
     path is planned from the straight line of oring_beam_failure.xml, with the
     40-node beam ring's internal energy at equilibrium (elastic plus the
     cylinder's contact penalty) from quasi-static solves at each waypoint:
       flexgraph plan scenes/paper/oring_beam_chomp.xml --output out/chomp/plan.json
     Weights (the paper gives none): smoothnessWeight 1e-3 J s/m^2 makes the
     straight 4 s path's smoothness cost (~3e-7 J) small against the ring's
     energy along it (~4e-2 J, mostly contact penalty), so the energy shapes
     the path.
     criteria="@/ring/seated": the report records the RingPlacementCriterion
     at the end equilibrium of the initial and the planned path (the planner's
     own prediction of the outcome; it is not in the cost).

     Status (a known gap, measured; tests/planner/test_chomp_beam_ring.cpp):
     60 iterations, 0.8 to 3.6 s (shared 2-core machine), U 4.13e-2 -> 6.1e-5 J, not converged (exit 1, no
     plan.json; the report's bestIterate holds the last path). Replayed in
     the failure scene's world the best iterate leaves the ring on the top
     face (belowTopMargin -4.4 mm), as the straight line does (-5.1 mm).
     What is known about why:
     - not the model: the waypoint equilibria are solved one after the other
       from the previous one with the friction anchored there, and that model
       reproduces the dynamic outcomes: straight line unseated (quasi-static
       margin -5.1 mm), a horizontal-then-vertical path seated (+1.5 mm
       quasi-static, +2.2 mm dynamic);
     - not the missing tilt: that path moves positions only;
     - the cost: U is lowest for paths that keep the ring off the cylinder
       until the last interval (the plan lifts the ring to z = 73 mm and
       lowers it 40 mm in the last 0.24 s; the end pose's equilibrium is not
       in U, and so large a jump between waypoints lets the static solve
       tunnel through the top face: the best iterate's end equilibrium is
       seated in the model, +13.5 mm, and not in the dynamic run); the seating path costs 20x the straight
       line's energy (0.87 J: it stretches the ring);
     - the landscape: seating is a branch choice. Along the segment from the
       straight line to the seating path the end state's margin stays
       between -4.6 and -5.7 mm up to 70 % of the way, is seated at 80 %,
       unseated (winding 0) at 90 %, seated at 100 %. A smoothed seating
       term (height above the top face minus the section radius, plus the
       radial distance to the rim) on the end state, or on the last
       waypoint's, was tried with finite-difference gradients: the descent
       stalls unseated in 2 to 5 iterations. Of 300 random smooth
       perturbations of the straight line (covariance sigma^2 A0^-1, sigma
       2, 4, 8 mm) none seated, most static solves failed. The
       paper's CHOMP obstacle cost on the contact-free ring (ref. [5]'s
       formulation; tried in the same way) keeps the ring above the top
       face and drops it at the end too: replayed, unseated.
     A local method from the straight line needs a different start (the
     paper, Section IV: "another framework to explore the candidate of the
     initial guess"). -->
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
