<?xml version="1.0"?>
<!-- Four point masses of 0.1 kg dropped from 0.2 m onto the example plugin's
     ExamplePlaneForceField (the plane y = 0, penalty stiffness 500 N/m). Implicit
     Euler with Rayleigh mass damping brings them to rest on the plane, sunk by
     m g / k = 0.1 x 9.81 / 500 = 1.962 mm: every final y is -1.962e-3 m.
     Without the plugin's plane they would fall freely (y = -19.4 m after 2 s).
     The plugin is found by name: next to this scene, on FLEXGRAPH_PLUGIN_PATH,
     or in the install's plugin folder.
       flexgraph run points_on_plane.xml --steps 200 -->
<Node name="root" dt="0.01" gravity="0 -9.81 0">
  <RequiredPlugin pluginName="FlexgraphExample"/>
  <DefaultAnimationLoop/>
  <Node name="points">
    <EulerImplicitSolver rayleighMass="2"/>
    <SparseLDLSolver/>
    <MechanicalObject name="dofs" position="0 0.2 0  0.3 0.2 0  0 0.2 0.3  0.3 0.25 0.3"/>
    <UniformMass vertexMass="0.1"/>
    <ExamplePlaneForceField name="floor" normal="0 1 0" d="0" stiffness="500"/>
  </Node>
</Node>
