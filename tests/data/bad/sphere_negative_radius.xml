<!-- expect: radius.sph:3: sphere radius '-1' must be > 0 -->
<Node name="root">
  <SphereLoader name="loader" filename="mesh/radius.sph"/>
</Node>
