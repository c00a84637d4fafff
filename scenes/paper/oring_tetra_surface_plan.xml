<?xml version="1.0"?>
<!-- oring_tetra_plan.xml with surface contact: the ring touches the cylinder
     at 3 points inside each of its 2048 boundary triangles as well as at its
     nodes (ObstacleContactForceField samplesPerTriangle, docs/contact.md), so
     that its surface, not only its mesh nodes, rests on the rim. The
     planner's settings are those of oring_tetra_plan.xml, whose header
     explains them.
       flexgraph plan scenes/paper/oring_tetra_surface_plan.xml --output out/tetra_surface/plan.json
       flexgraph run scenes/paper/oring_tetra_surface_replay.xml --trajectory out/tetra_surface/plan.json --output out/tetra_surface/replay
     The measured outcome over friction is in oring_tetra_surface_replay.xml. -->
<Node name="root" gravity="0 0 0" dt="1">
  <DefaultAnimationLoop/>
  <TrajectoryOptimizer name="planner" hands="@/handA/control @/handB/control" nbSamples="10" startTime="0"
                       endTime="1" lengthWeight="1e-3" deviationWeight="10" penaltyStart="1e-3" penaltyGrowth="10" tolerance="1e-7"
                       stageTolerance="1e-4" iterations="60" threads="2"/>
  <StaticSolver name="solver"/>
  <CholmodSolver name="linear"/>
  <include href="oring_tetra_world.xml" contact__samplesPerTriangle="3"/>
</Node>
