<!-- expect: plugin 'plugins/libNoSuchPlugin.so' not found; searched: -->
<Node name="root">
  <!-- A library path is taken from the scene's folder: the one file tried is named. -->
  <RequiredPlugin pluginName="plugins/libNoSuchPlugin.so"/>
  <StaticSolver/>
  <SparseLDLSolver/>
  <MechanicalObject name="dofs" position="0 0 0"/>
</Node>
