<!-- expect: /root/mass: DiagonalMass: hexahedron 0 is inverted or flat in the rest shape: reorder its vertices -->
<Node name="root">
  <EulerImplicitSolver/>
  <CGLinearSolver/>
  <MeshTopology name="mesh" hexahedra="0 3 2 1 4 7 6 5"
                position="0 0 0  1 0 0  1 1 0  0 1 0  0 0 1  1 0 1  1 1 1  0 1 1"/>
  <MechanicalObject name="dofs"/>
  <DiagonalMass name="mass" massDensity="1000"/>
</Node>
