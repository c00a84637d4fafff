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

#include <array>

#include "components/fem/HarmonicCondensation.h"
#include "components/fem/VirtualFinerLevelsHexahedra.h"
#include "framework/core/ObjectFactory.h"

namespace flexgraph {

namespace {

using fem::hex::Mat24;
using fem::hex::Mat8;
using fem::hex::Nodes;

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

protected:
    void prepare(InitContext& ctx, const Topology& topology) override {
        VirtualFinerLevelsHexahedra::prepare(ctx, topology);
        for (const BaseData* d :
             {static_cast<const BaseData*>(&d_completeInterpolation), static_cast<const BaseData*>(&d_finestToCoarse),
              static_cast<const BaseData*>(&d_homogenizationMethod)})
            if (d->isSet())
                ctx.diagnostics().notice(location(), path(),
                                         d->name() + " has no effect: the stiffness is the harmonic condensation of "
                                                     "the finest level (see the component's description)");
    }

    void elementMatrices(std::size_t e, const Nodes& p0, Mat24& stiffness, Mat8& mass) const override {
        const SparseGridTopology& grid = sparseGrid();
        const int level = levels();
        stiffness = fem::hex::harmonicStiffness(
            p0, level, [&](const std::array<int, 3>& sub) { return grid.finerStiffnessCoefficient(e, level, sub); },
            youngModulus(e), poissonRatio(e));
        mass = subCellMass(e, p0);
    }
};

const bool registered = registerComponent<HexahedronCompositeFEMForceFieldAndMass>(
    {.tag = "HexahedronCompositeFEMForceFieldAndMass",
     .description = "HexahedronFEMForceFieldAndMass on a SparseGridTopology's hexahedra with the stiffness of their "
                    "heterogeneous sub-cells condensed through the harmonic (multiscale) interpolation",
     .templateName = "Vec3d",
     .templateAliases = {"Vec3f"}});

} // namespace
} // namespace flexgraph
