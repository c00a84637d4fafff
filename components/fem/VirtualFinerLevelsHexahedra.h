#pragma once
/// What SOFA's hexahedra on a sparse grid's virtual finer levels share
/// (NonUniformHexahedronFEMForceFieldAndMass, HexahedronCompositeFEMForceFieldAndMass):
/// the fields nbVirtualFinerLevels, useMass and totalMass, the checks on the
/// SparseGridTopology, and the mass. Each coarse hexahedron is cut into 8^L
/// sub-cells (HexahedronSubcells.h), sub-cell s with the grid's mass
/// coefficient wm_s at level L, and
///   M = sum over sub-cells of wm_s P_s^T M_s P_s
/// with M_s the sub-cell's consistent trilinear mass and P_s the coarse
/// trilinear interpolation onto its corners: rho times the integral of
/// N_a N_b over the material. Gravity weighs its row sums. SOFA uses rho V / 8
/// per corner, scaled by the coarse cell's coefficient, for gravity;
/// useMass="false" (SOFA then spreads totalMass per element, for gravity
/// only) is refused.

#include "components/fem/HexahedronFEMForceFieldAndMass.h"
#include "components/topology/SparseGridTopology.h"

namespace flexgraph {

class VirtualFinerLevelsHexahedra : public HexahedronFEMForceFieldAndMass {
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
    /// Checks the fields and the topology (a SparseGridTopology with at least L finer levels).
    void prepare(InitContext& ctx, const Topology& topology) override;

    /// M of hexahedron e (kg, per direction) on its centred rest corners p0.
    fem::hex::Mat8 subCellMass(std::size_t e, const fem::hex::Nodes& p0) const;

    const SparseGridTopology& sparseGrid() const { return *grid_; }
    int levels() const { return levels_; }

private:
    const SparseGridTopology* grid_ = nullptr;
    int levels_ = 0;
};

} // namespace flexgraph
