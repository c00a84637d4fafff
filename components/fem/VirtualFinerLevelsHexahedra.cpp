#include "components/fem/VirtualFinerLevelsHexahedra.h"

#include "components/fem/HexahedronSubcells.h"

namespace flexgraph {

void VirtualFinerLevelsHexahedra::prepare(InitContext&, const Topology& topology) {
    if (d_useMass.value() && d_totalMass.isSet())
        throw ComponentError("totalMass is the mass with useMass=\"false\" only; with useMass=\"true\" the mass is "
                             "density times the voxelised volume");
    if (!d_useMass.value() && !d_totalMass.isSet())
        throw ComponentError("useMass=\"false\" needs totalMass (kg), the mass it lumps on the corners");
    cornerMass_ = d_totalMass.value() / (8.0 * static_cast<double>(topology.hexahedra().size()));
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

fem::hex::Mat8 VirtualFinerLevelsHexahedra::elementMass(std::size_t e, const fem::hex::Nodes& p0) const {
    if (!d_useMass.value())
        return cornerMass_ * fem::hex::Mat8::Identity();
    fem::hex::Mat8 mass = fem::hex::Mat8::Zero();
    const int side = 1 << levels_;
    for (int k = 0; k < side; ++k)
        for (int j = 0; j < side; ++j)
            for (int i = 0; i < side; ++i) {
                const double w = grid_->finerMassCoefficient(e, levels_, {i, j, k});
                if (w == 0)
                    continue;
                const fem::hex::Mat8 p = fem::hex::subCellInterpolation(levels_, {i, j, k});
                fem::hex::addCondensed(fem::hex::consistentMass(fem::hex::subCellCorners(p0, p), density()), p, w,
                                       mass);
            }
    return 0.5 * (mass + mass.transpose());
}

} // namespace flexgraph
