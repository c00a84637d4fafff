<?xml version="1.0"?>
<!-- A soft bar clamped at one end, sagging under gravity, made SOFA's way: a
     RegularGridTopology split into tetrahedra by Hexa2TetraTopologicalMapping
     (6 x 6 x 20 nodes, 2850 tetrahedra), TetrahedronFEMForceField with
     SOFA's default method (large, evaluated as the exact corotated energy),
     E = 2 MPa, nu = 0.45, backward Euler at dt = 10 ms.
     flexgraph run scenes/examples/sofa/TetrahedronFEMForceField_bar.xml -->
<Node name="root" dt="0.01" gravity="0 -9.81 0" endTime="0.5">
    <RequiredPlugin pluginName="Sofa.Component.SolidMechanics.FEM.Elastic"/>
    <DefaultAnimationLoop/>
    <Node name="bar">
        <EulerImplicitSolver rayleighMass="0.1" rayleighStiffness="0.01"/>
        <SparseLDLSolver/>
        <RegularGridTopology name="grid" min="0 -0.01 -0.01" max="0.2 0.01 0.01" n="20 6 6"/>
        <MechanicalObject name="dofs" template="Vec3d"/>
        <TetrahedronSetTopologyContainer name="tetrahedra"/>
        <Hexa2TetraTopologicalMapping input="@grid" output="@tetrahedra"/>
        <DiagonalMass massDensity="1000"/>
        <TetrahedronFEMForceField name="fem" youngModulus="2e6" poissonRatio="0.45" method="large"
                                  computeVonMisesStress="1"/>
        <BoxROI name="clamp" box="-0.001 -0.02 -0.02  0.001 0.02 0.02"/>
        <FixedProjectiveConstraint indices="@clamp.indices"/>
    </Node>
</Node>
