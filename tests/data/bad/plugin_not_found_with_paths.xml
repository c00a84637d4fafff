<!-- expect: plugin 'NoSuchPlugin' not found; searched: -->
<Node name="root">
  <!-- A name is looked for on FLEXGRAPH_PLUGIN_PATH, then in the install's plugin folder (next to the scene only with --allow-scene-plugins). -->
  <RequiredPlugin pluginName="NoSuchPlugin"/>
  <StaticSolver/>
  <SparseLDLSolver/>
  <MechanicalObject name="dofs" position="0 0 0"/>
</Node>
