<!-- Helper of include_error_inside.xml: the error is on line 4 of this file. -->
<Node name="part">

  <UniformMass name="mass" vertexMas="1"/>
</Node>
