<!-- expect: 'plugins/libNoSuchPlugin.so' is a library path: a scene names plugins by name only -->
<Node name="root">
  <!-- A scene may not name a library path (it would run code it brought along): refused before any file is opened. -->
  <RequiredPlugin pluginName="plugins/libNoSuchPlugin.so"/>
  <StaticSolver/>
  <SparseLDLSolver/>
  <MechanicalObject name="dofs" position="0 0 0"/>
</Node>
