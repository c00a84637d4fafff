<?xml version="1.0"?>
<!-- The paper's Section IV plan: the tetrahedral ring of oring_tetra_world.xml
     (TorusMeshGenerator: 1088 nodes, 3072 tetrahedra, Mooney-Rivlin with
     per-element pressures, the `mixed` u/p formulation, its pressures
     condensed per element) is carried by two hands from flat above the
     cylinder to around it, 15 mm below the top face, over T = 10 samples in
     1 s (the hands move 19 mm). The world's straight path between the two
     poses drives the ring's +-y parts through the cylinder's top: the
     TrajectoryOptimizer pulls them out.
       flexgraph plan scenes/paper/oring_tetra_plan.xml --output out/tetra_plan/plan.json
     oring_tetra_replay.xml replays the plan in dynamics.
     Chosen here (the paper gives none):
       penalty continuation from 1e-3 w_p, x10 per stage
       w_l = 1e-3 J/m    (the path length only regularises the hands' motion)
       w_dev = 10 J/m^2  keeps the samples near the straight path (10 mm off costs 1e-3 J,
                         against ~5e-3 J of elastic energy). With w_dev = 0 the interior
                         samples stay above the cylinder and the ring is around it only
                         at the last sample: the samples are independent equilibria, and
                         nothing in Eqs. (12)-(15) ties one sample's object state to the
                         next (a known limit of the formulation at T = 10)
     Statics without gravity: the ring weighs 14 mN, against newtons of grasp
     and contact force; the world's friction acts in dynamics only. -->
<Node name="root" gravity="0 0 0" dt="1">
  <DefaultAnimationLoop/>
  <TrajectoryOptimizer name="planner" hands="@/handA/control @/handB/control" nbSamples="10" startTime="0"
                       endTime="1" lengthWeight="1e-3" deviationWeight="10" penaltyStart="1e-3" penaltyGrowth="10" tolerance="1e-7"
                       stageTolerance="1e-4" iterations="60" threads="2"/>
  <StaticSolver name="solver"/>
  <CholmodSolver name="linear"/>
  <include href="oring_tetra_world.xml"/>
</Node>
