/// NonUniformHexahedronFEMForceFieldAndMass<Vec3d> (SOFA's tag and fields;
/// Nesme, Payan, Faure 2006): HexahedronFEMForceFieldAndMass on the coarse
/// hexahedra of a SparseGridTopology whose stiffness and mass come from
/// `nbVirtualFinerLevels` L virtual finer levels of the grid.
///
/// Each coarse hexahedron is cut into 8^L sub-cells (HexahedronSubcells.h),
/// each with the sparse grid's stiffness and mass coefficients ws, wm at
/// that level (SparseGridTopology.h: 1 inside the voxelised surface, 0.5 on
/// it with fillWeighted, 0 outside; a region's on SparseGridMultipleTopology;
/// means of the finer cells' when the grid has more levels than L). Then
///   K = sum over sub-cells of ws P^T K_fine P,  M = sum of wm P^T M_fine P,
/// K_fine and M_fine the trilinear sub-cell's stiffness and consistent mass
/// (2 x 2 x 2 Gauss), P the coarse trilinear interpolation onto its corners.
/// SOFA condenses level by level with its fine-to-coarse tables; the product
/// of those is the direct interpolation used here. K acts in the coarse
/// element's corotated frame (CorotatedHexahedron.h), so the energy
/// 1/2 u^T K u is exact and zero under rigid motions (P reproduces them).
/// With L = 0 each coarse cell is its own sub-cell (its coefficients).
///
/// The mass, and what differs from SOFA there: VirtualFinerLevelsHexahedra.h.

#include <array>

#include "components/fem/HexahedronSubcells.h"
#include "components/fem/VirtualFinerLevelsHexahedra.h"
#include "framework/core/ObjectFactory.h"

namespace flexgraph {

namespace {

using fem::hex::Mat24;
using fem::hex::Mat8;
using fem::hex::Nodes;

class NonUniformHexahedronFEMForceFieldAndMass final : public VirtualFinerLevelsHexahedra {
protected:
    void elementMatrices(std::size_t e, const Nodes& p0, Mat24& stiffness, Mat8& mass) const override {
        stiffness.setZero();
        const int side = 1 << levels();
        for (int k = 0; k < side; ++k)
            for (int j = 0; j < side; ++j)
                for (int i = 0; i < side; ++i) {
                    const double w = sparseGrid().finerStiffnessCoefficient(e, levels(), {i, j, k});
                    if (w == 0)
                        continue;
                    const Mat8 p = fem::hex::subCellInterpolation(levels(), {i, j, k});
                    const Nodes corners = fem::hex::subCellCorners(p0, p);
                    fem::hex::addCondensed(fem::hex::linearStiffness(corners, youngModulus(e), poissonRatio(e)), p, w,
                                           stiffness);
                }
        stiffness = 0.5 * (stiffness + stiffness.transpose()).eval(); // exactly symmetric, as linearStiffness
        mass = elementMass(e, p0);
    }
};

const bool registered = registerComponent<NonUniformHexahedronFEMForceFieldAndMass>(
    {.tag = "NonUniformHexahedronFEMForceFieldAndMass",
     .description = "HexahedronFEMForceFieldAndMass on a SparseGridTopology's hexahedra with the stiffness and mass "
                    "of their sub-cells inside the voxelised surface, nbVirtualFinerLevels levels finer",
     .templateName = "Vec3d",
     .templateAliases = {"Vec3f"}});

} // namespace
} // namespace flexgraph
