<?xml version="1.0"?>
<!-- Replays a plan of oring_tetra_plan.xml in dynamics (issue 5): the world of
     oring_tetra_world.xml under gravity, with inertia, and friction on the
     cylinder; the grasps open at t = 1.2 s and the ring is left 0.8 s to settle.
       flexgraph plan scenes/paper/oring_tetra_plan.xml --output out/tetra/plan.json
       flexgraph run scenes/paper/oring_tetra_replay.xml --trajectory out/tetra/plan.json --output out/tetra/replay
     (200 steps: the root's endTime, 2 s)
     summary.json reports "success" with the RingPlacementCriterion's margins
     (measured: 8.7 mm below the top face, winding number 1, 1228 Newton
     iterations; the hands' peak force is 20 N, at 0.85 s, when the plan's last
     sample spreads them from 26.56 to 28.5 mm with the ring already around the
     cylinder). The plan keeps the grasped sections at 26.56 mm from the axis,
     just clear of the rim, while it lowers them, so the ring's +-y parts ride
     on the rim's edge and slide down over it (t = 0.6 - 0.65 s).
     Without --trajectory the hands follow the world's straight path, which
     spreads them while lowering: the ring is stretched along x, its +-y parts
     are drawn inwards onto the top face and stay there (friction); the
     released ring springs back onto the top face and the run fails
     (margin -4.2 mm). The friction window in which the two outcomes differ is
     stated in oring_tetra_world.xml.

     Chosen here:
       dt = 10 ms       as the beam scenes (the paper's): 100 steps for the plan's 1 s
       rayleighMass 1/s the hyperelastic ring has no dissipation of its own, and
                        backward Euler at this dt damps only its fast modes; mass
                        damping settles the slow ones (the released ring's swing)
                        in about a second. rayleighStiffness 0: backward Euler
                        already damps the stiff (volumetric, k0 = 100 mu) modes,
                        for which omega dt >> 1 -->
<Node name="root" dt="0.01" gravity="0 0 -9.81" endTime="2">
  <DefaultAnimationLoop/>
  <EulerImplicitSolver name="solver" rayleighMass="1" rayleighStiffness="0"/>
  <CholmodSolver name="linear"/>
  <HandForceLogger name="forces" filename="hand_forces.csv"/>
  <include href="oring_tetra_world.xml"/>
</Node>
