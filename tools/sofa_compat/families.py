"""Which of SOFA's components belong to a planned piece of work (an issue).

The compatibility report labels each missing component with the issue meant
to add it, so that the scenes blocked only by the next issues' components can
be listed. The sets follow the issues' texts: issue 14 (mappings, loaders),
issue 15 (SOFA's elastic FEM family and its solvers) and issue 16 (the
collision pipeline and SOFA's Lagrangian contact). A family is a set of exact
tags plus tag endings (every SOFA tag ending in "CollisionModel" is a
collision model).
"""

from dataclasses import dataclass


@dataclass(frozen=True)
class Family:
    key: str  # short label printed in tables
    title: str
    tags: frozenset
    endings: tuple = ()
    # Tags that match an ending but are not part of the family.
    exceptions: frozenset = frozenset()

    def contains(self, tag):
        if tag in self.exceptions:
            return False
        return tag in self.tags or any(tag.endswith(e) for e in self.endings)


MAPPINGS_AND_LOADERS = Family(
    key="14",
    title="issue 14: mappings, loaders, visual models",
    tags=frozenset(
        {
            "IdentityMapping",
            "SubsetMapping",
            "BarycentricMapping",
            "RigidMapping",
            "SubsetMultiMapping",
            "MeshOBJLoader",
            "MeshSTLLoader",
            "MeshGmshLoader",
            "MeshVTKLoader",
            "SphereLoader",
            "OglModel",
            "LineAxis",
        }
    ),
)

ELASTIC_FEM = Family(
    key="15",
    title="issue 15: SOFA's elastic FEM family and its solvers",
    tags=frozenset(
        {
            "TetrahedronFEMForceField",
            "HexahedronFEMForceField",
            "TetrahedralCorotationalFEMForceField",
            "FastTetrahedralCorotationalForceField",
            "TriangularFEMForceField",
            "TriangleFEMForceField",
            "TriangularBendingSprings",
            "QuadBendingSprings",
            "LinearSmallStrainFEMForceField",
            "CorotationalFEMForceField",
            "FEMMass",
            "NodalMassDensity",
            "PlaneForceField",
            "TrianglePressureForceField",
            "QuadPressureForceField",
            "SurfacePressureForceField",
            "FixedPlaneProjectiveConstraint",
            "LinearMovementProjectiveConstraint",
            "RegularGridSpringForceField",
            "EulerExplicitSolver",
            "PCGLinearSolver",
            "BTDLinearSolver",
            "SparseGridTopology",
        }
    ),
    # The rest of SOFA's FEM elements and bending springs (HexahedronFEMForceFieldAndMass,
    # TriangularFEMForceFieldOptim, FastTriangularBendingSprings, ...).
    endings=("FEMForceField", "FEMForceFieldAndMass", "BendingSprings"),
    # flexgraph has it (components/fem).
    exceptions=frozenset({"TetrahedronHyperelasticityFEMForceField"}),
)

COLLISION = Family(
    key="16",
    title="issue 16: the collision pipeline and SOFA's Lagrangian contact",
    tags=frozenset(
        {
            "CollisionPipeline",
            "DefaultPipeline",
            "CompositeCollisionPipeline",
            "SubCollisionPipeline",
            "BruteForceDetection",
            "DirectSAP",
            "IncrSAP",
            "LocalMinDistance",
            "CollisionResponse",
            "FreeMotionAnimationLoop",
            "FrictionContactConstraint",
        }
    ),
    endings=(
        "CollisionModel",
        "Intersection",
        "BroadPhase",
        "NarrowPhase",
        "ContactManager",
        "CollisionGroupManager",
        "ConstraintSolver",
        "ConstraintCorrection",
        "LagrangianConstraint",
    ),
)

FAMILIES = (MAPPINGS_AND_LOADERS, ELASTIC_FEM, COLLISION)
# The next issues' work: the scenes blocked only by these are listed apart.
NEXT_ISSUES = (ELASTIC_FEM, COLLISION)


def family_of(tag):
    """The family a SOFA tag belongs to, or None."""
    for family in FAMILIES:
        if family.contains(tag):
            return family
    return None
