#pragma once
/// The consistent mass matrices of a mesh's highest elements, per unit
/// density, for MeshMatrixMass (and their measures, for DiagonalMass):
///   linear simplex of n vertices and measure V (tetrahedron: volume, n = 4;
///   triangle: area, n = 3; edge: length, n = 2):
///       M_ab = V (1 + delta_ab) / (n (n + 1)),
///   the integral of N_a N_b over the element, each row summing to V / n;
///   trilinear hexahedron: M_ab = integral of N_a N_b dV by 2 x 2 x 2 Gauss
///   points (fem/HexahedronMass.h), its entries summing to V exactly;
///   bilinear quad: M_ab = integral of N_a N_b dA by 2 x 2 Gauss points
///   (shell/BilinearQuad.h), its entries summing to the area A.
/// Densities are then kg/m^3, kg/m^2 or kg/m. Elements come from the first
/// of tetrahedra, hexahedra, triangles, quads and edges that the topology has.

#include <string>
#include <vector>

#include "framework/math/Types.h"
#include "framework/topology/Topology.h"

namespace flexgraph::mass {

struct ElementMassMatrices {
    const char* kind = "";        ///< "tetrahedron", "hexahedron", "triangle", "quad" or "edge"
    int nodesPerElement = 0;      ///< 4, 8, 3, 4 or 2
    std::vector<Index> nodes;     ///< nodesPerElement per element
    std::vector<double> measures; ///< each element's volume, area or length
    /// Hexahedra and quads only, nodesPerElement^2 per element, row-major: a
    /// simplex's matrix follows from its measure.
    std::vector<double> fullMatrices;

    std::size_t size() const { return measures.size(); }
    const Index* elementNodes(std::size_t e) const { return nodes.data() + e * nodesPerElement; }
    /// M_ab of element e per unit density (m^3, m^2 or m).
    double entry(std::size_t e, int a, int b) const {
        const int n = nodesPerElement;
        if (!fullMatrices.empty())
            return fullMatrices[static_cast<std::size_t>(n * n) * e + static_cast<std::size_t>(n * a + b)];
        return measures[e] * (a == b ? 2.0 : 1.0) / (n * (n + 1));
    }
};

/// The elements of `topology` at the points `rest` of the state `statePath`.
/// Throws ComponentError when an element uses a point the state lacks, is
/// inverted or has no measure, or when the topology has no elements to weigh.
ElementMassMatrices elementMassMatrices(const Topology& topology, const std::vector<Vec3>& rest,
                                        const std::string& statePath);

} // namespace flexgraph::mass
