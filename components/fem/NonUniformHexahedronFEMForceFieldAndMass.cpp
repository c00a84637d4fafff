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
/// What differs from SOFA: gravity weighs the row sums of this M (the
/// integral of rho N_a over the inside), where SOFA uses rho V / 8 per corner
/// scaled by the coarse cell's weight; SOFA's element mass matrices are not
/// the trilinear ones (HexahedronFEMForceFieldAndMass.h). useMass="false"
/// (SOFA then spreads totalMass per element for gravity only) is refused.

#include <array>

#include "components/fem/HexahedronFEMForceFieldAndMass.h"
#include "components/fem/HexahedronSubcells.h"
#include "components/topology/SparseGridTopology.h"
#include "framework/core/ObjectFactory.h"

namespace flexgraph {

namespace {

using fem::hex::Mat24;
using fem::hex::Mat8;
using fem::hex::Nodes;

class NonUniformHexahedronFEMForceFieldAndMass final : public HexahedronFEMForceFieldAndMass {
public:
    Data<int> d_nbVirtualFinerLevels{this, "nbVirtualFinerLevels", 0,
                                     "levels of sub-cells (8 per level) integrated into each hexahedron's "
                                     "stiffness and mass; the SparseGridTopology must voxelise at least as many",
                                     rules::inRange<int>(0, 6)};
    Data<bool> d_useMass{this, "useMass", true,
                         "SOFA: act as the mass too; only true is accepted (for no mass, use "
                         "HexahedronFEMForceField with a separate mass)"};
    Data<double> d_totalMass{this, "totalMass", 0.0,
                             "SOFA's mass for useMass=\"false\" only; refused (the mass comes from density)"};

protected:
    void prepare(InitContext&, const Topology& topology) override {
        if (!d_useMass.value())
            throw ComponentError("useMass=\"false\" is not supported: SOFA then weighs totalMass spread over the "
                                 "elements without an inertia of its own; use HexahedronFEMForceField and a mass "
                                 "component");
        if (d_totalMass.isSet())
            throw ComponentError("totalMass has no meaning here: the mass is density times the voxelised volume");
        grid_ = dynamic_cast<const SparseGridTopology*>(&topology);
        levels_ = d_nbVirtualFinerLevels.value();
        if (grid_ == nullptr)
            throw ComponentError("needs a SparseGridTopology (its voxelisation tells which sub-cells are inside), "
                                 "not " +
                                 topology.path() + "; on other hexahedra use HexahedronFEMForceFieldAndMass");
        if (grid_->virtualFinerLevels() < levels_)
            throw ComponentError("nbVirtualFinerLevels = " + std::to_string(levels_) + ", but " + grid_->path() +
                                 " voxelises " + std::to_string(grid_->virtualFinerLevels()) +
                                 " finer levels: set its nbVirtualFinerLevels to at least " + std::to_string(levels_));
    }

    void elementMatrices(std::size_t e, const Nodes& p0, Mat24& stiffness, Mat8& mass) const override {
        stiffness.setZero();
        mass.setZero();
        const int side = 1 << levels_;
        for (int k = 0; k < side; ++k)
            for (int j = 0; j < side; ++j)
                for (int i = 0; i < side; ++i) {
                    const double ws = grid_->finerStiffnessCoefficient(e, levels_, {i, j, k});
                    const double wm = grid_->finerMassCoefficient(e, levels_, {i, j, k});
                    if (ws == 0 && wm == 0)
                        continue;
                    const Mat8 p = fem::hex::subCellInterpolation(levels_, {i, j, k});
                    const Nodes corners = fem::hex::subCellCorners(p0, p);
                    fem::hex::addCondensed(fem::hex::linearStiffness(corners, youngModulus(e), poissonRatio(e)), p, ws,
                                           stiffness);
                    fem::hex::addCondensed(fem::hex::consistentMass(corners, density()), p, wm, mass);
                }
        stiffness = 0.5 * (stiffness + stiffness.transpose()).eval(); // exactly symmetric, as linearStiffness
        mass = 0.5 * (mass + mass.transpose()).eval();
    }

private:
    const SparseGridTopology* grid_ = nullptr;
    int levels_ = 0;
};

const bool registered = registerComponent<NonUniformHexahedronFEMForceFieldAndMass>(
    {.tag = "NonUniformHexahedronFEMForceFieldAndMass",
     .description = "HexahedronFEMForceFieldAndMass on a SparseGridTopology's hexahedra with the stiffness and mass "
                    "of their sub-cells inside the voxelised surface, nbVirtualFinerLevels levels finer",
     .templateName = "Vec3d",
     .templateAliases = {"Vec3f"}});

} // namespace
} // namespace flexgraph
