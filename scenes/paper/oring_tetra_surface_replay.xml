<?xml version="1.0"?>
<!-- oring_tetra_replay.xml with surface contact (see oring_tetra_surface_plan.xml):
     the ring touches the cylinder at 3 points inside each boundary triangle
     as well as at its nodes. Solvers, dt and damping are those of
     oring_tetra_replay.xml, whose header explains them.

     Measured (the plan of oring_tetra_surface_plan.xml, made once; each
     replay with the world's friction set to mu; "seated": the
     RingPlacementCriterion's success, with its margin below the top face):
       mu     plan's replay          straight path (no --trajectory)
       0.2    seated, 10.0 mm        seated, 9.8 mm
       0.3    seated,  8.8 mm        seated, 8.5 mm
       0.4    seated,  7.5 mm        fails (-4.2 mm: stuck on the top face)
       0.5    fails (-4.2 mm)        fails (-4.2 mm)
       0.6    fails (-4.1 mm)        fails (-4.2 mm)
       0.7    fails (-4.1 mm)        fails (-4.2 mm)
     With contact at the nodes only (oring_tetra_world.xml as written), the
     plan's replay seats the ring up to mu = 0.35 and the straight path up to
     0.25: the surface samples widen both windows by about 0.1, and the plan
     still seats the ring where the straight path fails (mu = 0.4). The
     replays take 12 to 23 s of wall time for the 2 s (800 to 1900 Newton
     iterations, at most 258 in a step). -->
<Node name="root" dt="0.01" gravity="0 0 -9.81" endTime="2">
  <DefaultAnimationLoop/>
  <EulerImplicitSolver name="solver" rayleighMass="1" rayleighStiffness="0"/>
  <CholmodSolver name="linear"/>
  <HandForceLogger name="forces" filename="hand_forces.csv"/>
  <include href="oring_tetra_world.xml" contact__samplesPerTriangle="3"/>
</Node>
