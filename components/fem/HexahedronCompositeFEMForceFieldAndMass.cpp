#include "components/fem/HexahedronCompositeFEMForceFieldAndMass.h"

#include "framework/core/ObjectFactory.h"

namespace flexgraph {

using fem::hex::Mat24;
using fem::hex::Mat8;
using fem::hex::Nodes;

void HexahedronCompositeFEMForceFieldAndMass::prepare(InitContext& ctx, const Topology& topology) {
    VirtualFinerLevelsHexahedra::prepare(ctx, topology);
    for (const BaseData* d :
         {static_cast<const BaseData*>(&d_completeInterpolation), static_cast<const BaseData*>(&d_finestToCoarse),
          static_cast<const BaseData*>(&d_homogenizationMethod)})
        if (d->isSet())
            ctx.diagnostics().notice(location(), path(),
                                     d->name() + " has no effect: the stiffness is the harmonic condensation of "
                                                 "the finest level (see the component's description)");
}

fem::hex::SubCellCoefficient HexahedronCompositeFEMForceFieldAndMass::coefficientsOf(std::size_t e) const {
    const SparseGridTopology& grid = sparseGrid();
    const int level = levels();
    return [&grid, e, level](const std::array<int, 3>& sub) {
        return grid.finerStiffnessCoefficient(e, level, sub);
    };
}

void HexahedronCompositeFEMForceFieldAndMass::elementMatrices(std::size_t e, const Nodes& p0, Mat24& stiffness,
                                                              Mat8& mass) const {
    stiffness = fem::hex::harmonicStiffness(p0, levels(), coefficientsOf(e), youngModulus(e), poissonRatio(e));
    mass = elementMass(e, p0);
}

fem::hex::LatticeInterpolation HexahedronCompositeFEMForceFieldAndMass::interpolation(std::size_t e) const {
    return fem::hex::harmonicInterpolation(elements_.elements().at(e).model.centredRest(), levels(), coefficientsOf(e),
                                           youngModulus(e), poissonRatio(e));
}

namespace {
const bool registered = registerComponent<HexahedronCompositeFEMForceFieldAndMass>(
    {.tag = "HexahedronCompositeFEMForceFieldAndMass",
     .description = "HexahedronFEMForceFieldAndMass on a SparseGridTopology's hexahedra with the stiffness of their "
                    "heterogeneous sub-cells condensed through the harmonic (multiscale) interpolation",
     .templateName = "Vec3d",
     .templateAliases = {"Vec3f"}});
} // namespace

} // namespace flexgraph
