<!-- expect: the root element of a scene must be <Node>, not <Scene> -->
<Scene name="root">
  <MechanicalObject position="0 0 0"/>
</Scene>
