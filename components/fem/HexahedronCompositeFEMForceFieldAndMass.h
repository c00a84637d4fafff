#pragma once
/// HexahedronCompositeFEMForceFieldAndMass<Vec3d> (SOFA's tag and fields;
/// Nesme, Kry, Jerabkova, Faure 2009): HexahedronFEMForceFieldAndMass on the
/// coarse hexahedra of a SparseGridTopology (typically a
/// SparseGridMultipleTopology of several materials) whose stiffness is the
/// fine model's, condensed: each coarse hexahedron's 8^L sub-cells
/// (nbVirtualFinerLevels L), sub-cell s of modulus ws_s E (the grid's
/// stiffness coefficient), deform by the harmonic extension of the coarse
/// corners' motion (HarmonicCondensation.h), and
///   K = P^T K_fine P,
/// the fine model's energy under that field. Unlike the trilinear
/// interpolation of NonUniformHexahedronFEMForceFieldAndMass, the field bends
/// around a stiff inclusion and concentrates in a soft one, so a coarse
/// hexahedron holding both behaves as the materials inside it do. K acts in the
/// coarse element's corotated frame (CorotatedHexahedron.h); the energy
/// 1/2 u^T K u is exact and zero under rigid motions. The mass:
/// VirtualFinerLevelsHexahedra.h.
///
/// What differs from SOFA, which condenses level by level (or, with
/// finestToCoarse, once from the finest level): SOFA's interpolation is the
/// static condensation onto the corners with the cell's boundary free, then
/// masked to the trilinear element's support (each component on its own)
/// and normalised, which no longer reproduces rotations, and it fills voids
/// with a near-rigid material of fixed stiffness; here the boundary follows
/// the trilinear element (HarmonicCondensation.h says why), the
/// interpolation is computed in one step from the finest level, and voids
/// take the cell's stiffest coefficient, for the interpolation only. SOFA's
/// fine masses read the stiffness coefficients; here the mass coefficients.
/// completeInterpolation (a heuristic on SOFA's mapping's weights),
/// finestToCoarse and homogenizationMethod (which SOFA does not read) have
/// no effect and are noted; useRamification has none either, as flexgraph's
/// grids have no ramified cells.

#include "components/fem/HarmonicCondensation.h"
#include "components/fem/VirtualFinerLevelsHexahedra.h"

namespace flexgraph {

class HexahedronCompositeFEMForceFieldAndMass final : public VirtualFinerLevelsHexahedra {
public:
    Data<bool> d_completeInterpolation{this, "completeInterpolation", false,
                                       "SOFA: a heuristic on HexahedronCompositeFEMMapping's weights; no effect on "
                                       "the element (noted)"};
    Data<bool> d_useRamification{this, "useRamification", true,
                                 "SOFA: read the grid's ramified cells; no effect (flexgraph's grids have none)"};
    Data<bool> d_finestToCoarse{this, "finestToCoarse", false,
                                "SOFA: condense once from the finest level instead of level by level; no effect "
                                "(flexgraph condenses once, see the component's description; noted)"};
    Data<int> d_homogenizationMethod{this, "homogenizationMethod", 0,
                                     "SOFA: documented as 0 static, 1 constrained static, 2 modal, but not read; no "
                                     "effect (noted): the condensation is always the constrained one"};

    /// The coarse hexahedra (corners and corotated models), after init.
    const fem::hex::HexahedronElementSet& hexahedra() const { return elements_; }
    fem::hex::HexahedronMethod method() const { return method_; }
    int virtualLevels() const { return levels(); }
    /// The sparse grid the hexahedra come from.
    const SparseGridTopology& grid() const { return sparseGrid(); }
    /// P of hexahedron e, on its centred rest corners in its rest frame
    /// (HarmonicCondensation.h): what HexahedronCompositeFEMMapping interpolates.
    fem::hex::LatticeInterpolation interpolation(std::size_t e) const;

protected:
    void prepare(InitContext& ctx, const Topology& topology) override;
    void elementMatrices(std::size_t e, const fem::hex::Nodes& p0, fem::hex::Mat24& stiffness,
                         fem::hex::Mat8& mass) const override;

private:
    fem::hex::SubCellCoefficient coefficientsOf(std::size_t e) const;
};

} // namespace flexgraph
