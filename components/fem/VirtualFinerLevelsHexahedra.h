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
/// per corner, scaled by the coarse cell's coefficient, for gravity.
/// With useMass="false" the mass is totalMass instead, lumped: each corner of
/// each of the n hexahedra gets totalMass / (8 n), so that the whole weighs
/// totalMass (SOFA gives every point totalMass / n, which weighs 8 totalMass
/// on a single hexahedron).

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
                         "true: the mass of the sub-cells' material (density); false: totalMass, lumped on the "
                         "hexahedra's corners"};
    Data<double> d_totalMass{this, "totalMass", 0.0,
                             "with useMass=\"false\": the whole mass (kg), lumped equally on every corner of every "
                             "hexahedron",
                             rules::positive<double>()};

protected:
    /// Checks the fields and the topology (a SparseGridTopology with at least L finer levels).
    void prepare(InitContext& ctx, const Topology& topology) override;

    /// M of hexahedron e (kg, per direction) on its centred rest corners p0.
    fem::hex::Mat8 elementMass(std::size_t e, const fem::hex::Nodes& p0) const;

    const SparseGridTopology& sparseGrid() const { return *grid_; }
    int levels() const { return levels_; }

private:
    const SparseGridTopology* grid_ = nullptr;
    int levels_ = 0;
    double cornerMass_ = 0; ///< useMass="false": totalMass / (8 hexahedra)
};

} // namespace flexgraph
