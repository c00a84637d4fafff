<!-- expect: BDFOdeSolver advances points (Vec1d, Vec2d, Vec3d) only -->
<!-- expect: /root/body/frame' is Rigid3d -->
<!-- A combination of past orientations with BDF weights is no orientation:
     the solver refuses frames rather than drift off the rotation group. -->
<Node name="root" gravity="0 0 -9.81">
  <Node name="body">
    <BDFOdeSolver name="solver" order="2"/>
    <SparseLDLSolver/>
    <MechanicalObject name="frame" template="Rigid3d" position="0 0 0 0 0 0 1"/>
    <UniformMass vertexMass="1 1 [1 0 0,0 1 0,0 0 1]"/>
  </Node>
</Node>
