/// HexahedronFEMForceField<Vec3d> (SOFA's tag and fields): corotational
/// linear elasticity on trilinear hexahedra, from a RegularGridTopology or
/// any topology with hexahedra (MeshTopology, loaders), corners in SOFA's
/// order (components/fem/HexahedronShape.h).
///
/// Per element (CorotatedHexahedron.h): the stiffness K of the trilinear
/// element by 2 x 2 x 2 Gauss points in its rest frame, and the energy
/// E = 1/2 u^T K u of the corotated displacement u = Q^T (x - c) - p0, Q the
/// frame of `method`: small (the identity: linear elasticity), large
/// (Gram-Schmidt of the averaged x and y edges), polar (the polar
/// decomposition of the averaged edges). The force is -dE/dx exactly, which
/// is SOFA's corotated force plus a term quadratic in u (zero at rest and
/// under rigid motions); the stiffness is the exact Hessian. On a
/// SparseGridTopology each cell's K is scaled by its stiffness coefficient,
/// as SOFA scales it (SparseGridTopology.h: 0.5 on boundary cells with
/// fillWeighted; a region's on SparseGridMultipleTopology).
///
/// HexahedralFEMForceField (SOFA's other hexahedron, for dynamic
/// topologies) is the same element where SOFA computes the same stiffness:
/// its closed-form integral holds for axis-aligned rectangular boxes, so
/// that tag refuses any other rest shape, and `small`, which it lacks.

#include <string>
#include <vector>

#include "components/fem/HexahedronFEMFields.h"
#include "components/topology/SparseGridTopology.h"
#include "framework/core/ObjectFactory.h"

namespace flexgraph {

namespace {

using fem::hex::HexahedronFEMFields;
using fem::hex::linearStiffness;
using fem::hex::Nodes;

class HexahedronFEMForceField : public HexahedronFEMFields<ForceField> {
public:
    void init(InitContext& ctx) override {
        const Topology& topology = initFields(ctx);
        const std::size_t count = topology.hexahedra().size();
        const auto* grid = dynamic_cast<const SparseGridTopology*>(&topology);
        const std::vector<double> coefficients =
            grid != nullptr ? grid->stiffnessCoefficients() : std::vector<double>(count, 1.0);
        buildElements(topology, [&](std::size_t e, const Nodes& p0) -> fem::hex::Mat24 {
            return coefficients[e] *
                   linearStiffness(p0, perElement(d_youngModulus, e, count), perElement(d_poissonRatio, e, count));
        });
    }

    double energy(const Configuration& q) const override { return elements_.energy(q); }
    void addForce(const Configuration& q, DofVector& f) const override { elements_.energyAndForce(q, f); }
    double energyAndForce(const Configuration& q, DofVector& f) const override {
        return elements_.energyAndForce(q, f);
    }
    void addStiffness(const Configuration& q, MatrixAccumulator& K, double scale) const override {
        elements_.addStiffness(q, K, scale);
    }
    std::string explainInvalid(const Configuration& q) const override { return explainElements(q); }
};

/// SOFA's HexahedralFEMForceField: large or polar, on axis-aligned boxes
/// (edge 0-1 along +x, 0-3 along +y, 0-4 along +z), where its closed-form
/// stiffness is the Gauss-integrated one used here.
class HexahedralFEMForceField final : public HexahedronFEMForceField {
public:
    HexahedralFEMForceField() { requireAxisAlignedBoxes("HexahedronFEMForceField"); }
};

const bool registered =
    registerComponent<HexahedronFEMForceField>(
        {.tag = "HexahedronFEMForceField",
         .description = "Corotational linear elasticity on trilinear hexahedra (SOFA's method small, large, "
                        "polar), with an energy whose gradient and Hessian are the force and stiffness",
         .templateName = "Vec3d",
         .templateAliases = {"Vec3f"}}) &&
    registerComponent<HexahedralFEMForceField>(
        {.tag = "HexahedralFEMForceField",
         .description = "SOFA's HexahedralFEMForceField: HexahedronFEMForceField's element (large, polar) on "
                        "axis-aligned boxes, where SOFA's closed-form stiffness is the same",
         .templateName = "Vec3d",
         .templateAliases = {"Vec3f"}});

} // namespace
} // namespace flexgraph
