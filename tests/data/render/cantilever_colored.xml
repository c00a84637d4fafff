<Node name="root" gravity="0 0 -9.81" dt="0.01">
  <EulerImplicitSolver name="solver" rayleighMass="1" rayleighStiffness="0"/>
  <SparseLDLSolver name="linear"/>
  <OffscreenCamera name="camera" position="0.15 -0.45 0.05" lookAt="0.15 0 -0.03" up="0 0 1" fieldOfView="35"
                   width="320" height="180"/>
  <MechanicalObject name="frames" template="Rigid3d"
      position="0 0 0 0 0 0 1  0.05 0 0 0 0 0 1  0.1 0 0 0 0 0 1  0.15 0 0 0 0 0 1  0.2 0 0 0 0 0 1  0.25 0 0 0 0 0 1  0.3 0 0 0 0 0 1"/>
  <MeshTopology name="line" lines="0 1  1 2  2 3  3 4  4 5  5 6"/>
  <BeamFEMForceField name="beam" youngModulus="4.1e6" poissonRatio="0.49" radius="5e-3"/>
  <BeamMass name="mass" massDensity="1150"/>
  <FixedProjectiveConstraint name="clamp" indices="0"/>
  <BeamTubeModel name="tube" radius="@beam.radius" colorField="@beam.elementEnergyDensity" showColorBar="true"
                 colorBarTitle="bending energy" colorBarUnit="J/m"/>
</Node>
