<!-- expect: unknown attribute 'dx' of <MeshGmshLoader>; SOFA's old name for the translation's x part (m): write 'translation' -->
<Node name="root">
  <MeshGmshLoader name="loader" filename="mesh/unused.msh" dx="1"/>
</Node>
