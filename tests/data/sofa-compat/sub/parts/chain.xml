<!-- A fragment: the chain's components, included by ../included_chain.scn. -->
<Node name="chain">
    <EulerImplicitSolver name="solver"/>
    <SparseLDLSolver name="linear"/>
    <MechanicalObject name="dofs" position="0 0 0  0.1 0 0  0.2 0 0"/>
    <UniformMass name="mass" vertexMass="0.1"/>
    <FixedProjectiveConstraint name="anchor" indices="0"/>
    <SpringForceField name="springs" stiffness="100" indices1="0 1" indices2="1 2" lengths="0.1"/>
</Node>
