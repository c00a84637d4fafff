<?xml version="1.0"?>
<!-- A soft organ hanging from ligaments, SOFA's multi-model structure made our
     own way (docs/mappings.md): one mechanical model and two mapped ones.
       - mechanics: a 26 x 13 x 8.5 cm box of 8 x 5 x 4 hexahedra
         (RegularGridTopology), each split into 6 tetrahedra in the child
         node "tetras", neo-Hookean (E = 8 kPa, nu = 0.45: a soft organ),
         1060 kg/m^3 (tissue);
       - ligaments: four points of the organ's upper face, embedded in the
         grid's cells by a BarycentricMapping, each tied to where it was by a
         RestShapeSpringsForceField (500 N/m): the only support. The springs
         act on the mapped points; their forces and stiffness reach the grid's
         nodes through the mapping;
       - visual: a finer lobe-shaped surface (meshes/organ.obj, 2562 vertices,
         written by tools/make-organ-mesh.py), embedded in the same cells and
         drawn in the snapshots, deforming with them.
     Released at rest, the organ sags under gravity onto its ligaments and,
     damped, settles. Run it with
       flexgraph run scenes/examples/soft_organ.xml --snapshots out/frames
     (150 steps of 10 ms: endTime below). -->
<Node name="root" dt="0.01" gravity="0 0 -9.81" endTime="1.5">
  <DefaultAnimationLoop/>
  <OffscreenCamera name="camera" position="0.12 -0.42 0.2" lookAt="0 0 -0.01" up="0 0 1" fieldOfView="35"
                   width="960" height="540"/>
  <Node name="organ">
    <EulerImplicitSolver name="solver" rayleighMass="3" rayleighStiffness="0.01"/>
    <SparseLDLSolver name="linear"/>
    <RegularGridTopology name="grid" n="9 6 5" min="-0.13 -0.065 -0.04" max="0.13 0.065 0.045"/>
    <MechanicalObject name="dofs"/>
    <Node name="tetras">
      <TetrahedronSetTopologyContainer name="Container"/>
      <Hexa2TetraTopologicalMapping input="@../grid" output="@Container"/>
      <!-- [mu k] (Pa): E = 8 kPa, nu = 0.45 -->
      <TetrahedronHyperelasticityFEMForceField name="fem" materialName="NeoHookean" ParameterSet="2758.62 26666.7"/>
      <MeshMatrixMass name="mass" massDensity="1060" lumping="true"/>
    </Node>
    <Node name="ligaments">
      <MechanicalObject name="anchors" position="-0.09 -0.02 0.02  -0.09 0.02 0.02  0.08 -0.03 0.035  0.08 0.03 0.035"/>
      <BarycentricMapping name="embedding"/>
      <RestShapeSpringsForceField name="springs" stiffness="500"/>
    </Node>
    <Node name="visual">
      <MeshOBJLoader name="surface" filename="meshes/organ.obj"/>
      <OglModel name="Visual" src="@surface" color="0.62 0.27 0.22"/>
      <BarycentricMapping name="embedding" input="@.." output="@Visual"/>
    </Node>
  </Node>
</Node>
