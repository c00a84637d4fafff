<!-- A ring of 40 points joined by springs (a stand-in for the paper's O-ring
     beam: centre-line radius 26.05 mm, cross-section radius 1.55 mm) put
     around a rigid cylinder of diameter 50 mm standing on a table. The ring
     must stretch to about 26.55 mm to go around; its stretch presses it on
     the cylinder, and friction (mu = 0.5) holds it up against gravity.
     summary.json "reports" gives the contacts at the end. -->
<Node name="root" gravity="0 0 -9.81" dt="0.005">
  <EulerImplicitSolver rayleighMass="2"/>
  <SparseLDLSolver/>
  <CylinderObstacle name="cylinder" center="0 0 0.05" axis="0 0 1" radius="0.025" height="0.1"/>
  <BoxObstacle name="table" center="0 0 -0.01" halfExtents="0.2 0.2 0.01"/>
  <Node name="ring">
    <MechanicalObject name="dofs" position="
      0.02605 0 0.05  0.0257292813 0.00407511781 0.05  0.0247750222 0.0080498927 0.05  0.02321072 0.0118264525 0.05
      0.0210748927 0.0153118058 0.05  0.0184201316 0.0184201316 0.05  0.0153118058 0.0210748927 0.05  0.0118264525 0.02321072 0.05
      0.0080498927 0.0247750222 0.05  0.00407511781 0.0257292813 0.05  1.59510246e-18 0.02605 0.05  -0.00407511781 0.0257292813 0.05
      -0.0080498927 0.0247750222 0.05  -0.0118264525 0.02321072 0.05  -0.0153118058 0.0210748927 0.05  -0.0184201316 0.0184201316 0.05
      -0.0210748927 0.0153118058 0.05  -0.02321072 0.0118264525 0.05  -0.0247750222 0.0080498927 0.05  -0.0257292813 0.00407511781 0.05
      -0.02605 3.19020491e-18 0.05  -0.0257292813 -0.00407511781 0.05  -0.0247750222 -0.0080498927 0.05  -0.02321072 -0.0118264525 0.05
      -0.0210748927 -0.0153118058 0.05  -0.0184201316 -0.0184201316 0.05  -0.0153118058 -0.0210748927 0.05  -0.0118264525 -0.02321072 0.05
      -0.0080498927 -0.0247750222 0.05  -0.00407511781 -0.0257292813 0.05  -4.78530737e-18 -0.02605 0.05  0.00407511781 -0.0257292813 0.05
      0.0080498927 -0.0247750222 0.05  0.0118264525 -0.02321072 0.05  0.0153118058 -0.0210748927 0.05  0.0184201316 -0.0184201316 0.05
      0.0210748927 -0.0153118058 0.05  0.02321072 -0.0118264525 0.05  0.0247750222 -0.0080498927 0.05  0.0257292813 -0.00407511781 0.05"/>
    <MeshTopology name="edges" edges="0 1 1 2 2 3 3 4 4 5 5 6 6 7 7 8 8 9 9 10 10 11 11 12 12 13 13 14 14 15 15 16 16 17 17 18 18 19 19 20 20 21 21 22 22 23 23 24 24 25 25 26 26 27 27 28 28 29 29 30 30 31 31 32 32 33 33 34 34 35 35 36 36 37 37 38 38 39 39 0"/>
    <UniformMass totalMass="0.004"/>
    <MeshSpringForceField linesStiffness="8.17543777"/>
    <ObstacleContactForceField name="contact" obstacles="@/cylinder @/table" contactRadius="1.55e-3"
                               stiffness="5000" samplesPerEdge="1" friction="0.5"/>
  </Node>
</Node>
