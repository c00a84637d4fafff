<?xml version="1.0"?>
<!-- A soft block clamped at one end sags under gravity; what is drawn is not its
     tetrahedra but a finer, smooth surface mapped onto them, as SOFA's scenes
     draw a liver or an armadillo: a visual model in a child node, fed by a
     loader, moved by a BarycentricMapping.

     The block: 0.4 x 0.1 x 0.1 m, a RegularGridTopology of 11 x 4 x 4 nodes
     whose hexahedra a Hexa2TetraTopologicalMapping splits into 540 tetrahedra,
     neo-Hookean rubber (mu = 60 kPa, K = 600 kPa; E ~ 0.17 MPa; the free end sags 0.1 m), 1000 kg/m^3,
     clamped at x = 0, backward Euler with a little Rayleigh damping.
     The surface: data/rounded_block.obj (MeshOBJLoader), a rounded block
     (superellipsoid, exponent 8) of 1802 vertices and 1800 quads, 3 % inside
     the block, written by tools/make-rounded-block-obj.py (which also writes
     it as data/rounded_block.msh for a MeshGmshLoader: the same points and quads). The picture of
     docs/rendering.md: frames at 0, 0.1, 0.2 and 1 s (flexgraph run with
     at-times 0,0.1,0.2,1, then tools/film-strip.py). -->
<Node name="root" dt="0.01" gravity="0 -9.81 0" endTime="1">
  <DefaultAnimationLoop/>
  <OffscreenCamera name="camera" position="0.3 0.1 1.05" lookAt="0.2 -0.04 0.05" up="0 1 0"
                   fieldOfView="32" width="960" height="540"/>
  <Node name="block">
    <EulerImplicitSolver rayleighMass="1" rayleighStiffness="0.01"/>
    <SparseLDLSolver/>
    <RegularGridTopology name="grid" n="11 4 4" min="0 0 0" max="0.4 0.1 0.1"/>
    <TetrahedronSetTopologyContainer name="tets"/>
    <Hexa2TetraTopologicalMapping input="@grid" output="@tets"/>
    <MechanicalObject name="dofs" position="@grid.position"/>
    <MeshMatrixMass massDensity="1000" topology="@tets"/>
    <!-- [mu K] (Pa) -->
    <TetrahedronHyperelasticityFEMForceField name="fem" materialName="NeoHookean" ParameterSet="6e4 6e5"
                                             topology="@tets"/>
    <BoxROI name="clamp" box="-0.001 -0.001 -0.001 0.001 0.101 0.101" topology="@tets"/>
    <FixedProjectiveConstraint indices="@clamp.indices"/>
    <Node name="Visu">
      <MeshOBJLoader name="surface" filename="data/rounded_block.obj"/>
      <OglModel name="Visual" src="@surface"
                material="Default Diffuse 1 0.85 0.42 0.32 1 Ambient 1 0.17 0.084 0.064 1 Specular 1 0.3 0.3 0.3 1 Emissive 0 0 0 0 1 Shininess 1 40"/>
      <BarycentricMapping input="@.." output="@Visual" topology="@../tets"/>
    </Node>
  </Node>
</Node>
