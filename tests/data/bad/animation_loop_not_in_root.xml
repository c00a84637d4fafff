<!-- expect: an animation loop belongs in the root node -->
<Node name="root">
  <Node name="body">
    <DefaultAnimationLoop/>
    <EulerImplicitSolver/>
    <SparseLDLSolver/>
    <MechanicalObject name="dofs" position="0 0 0"/>
  </Node>
</Node>
