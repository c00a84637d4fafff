#pragma once
/// The consistent mass matrix of a mesh of one element kind (SOFA's
/// FEMMass): per element, M_ab = integral of rho N_a N_b dV (kg) over the
/// element's quadrature (IsoparametricElement.h), rho the density
/// interpolated from the nodes, rho(X) = sum_c rho_c N_c(X). Each element's
/// N x N scalar matrix acts on the three coordinates alike (M_ab I3).
/// Its rows sum to integral rho N_a dV, the nodal masses, which carry gravity.

#include <string>
#include <vector>

#include "components/fem/element/ElementSet.h"
#include "framework/linalg/MatrixAccumulator.h"
#include "framework/mechanics/Configuration.h"

namespace flexgraph::fem::element {

struct ConsistentMass {
    int nodesPerElement = 0;
    std::vector<Index> nodes;    ///< element-major, nodesPerElement each
    std::vector<double> entries; ///< element-major, row-major N x N each (kg)
    std::vector<double> rowSums; ///< per point (kg)

    std::size_t elementCount() const { return nodesPerElement == 0 ? 0 : nodes.size() / nodesPerElement; }
    double total() const;
    /// 1/2 v^T M v (J).
    double kineticEnergy(const StateLayout& l, const DofVector& v) const;
    void addMassMatrix(const StateLayout& l, MatrixAccumulator& M, double scale) const;
};

/// The mass of `kind`'s elements of `topology` at rest positions `rest`
/// (m), with densities `density` (kg/m^3, one per point). Throws
/// ComponentError naming an element that is out of range or invalid.
ConsistentMass consistentMass(ElementKind kind, const Topology& topology, const std::vector<Vec3>& rest,
                              const std::vector<double>& density, const std::string& statePath);

} // namespace flexgraph::fem::element
