#pragma once
/// A hexahedron's sub-cells and the condensation of their matrices onto its
/// corners (SOFA's virtual finer levels: NonUniformHexahedronFEMForceFieldAndMass).
///
/// Sub-cell (i, j, k) of level L is the natural box
/// [-1 + 2 i / 2^L, -1 + 2 (i + 1) / 2^L] x ... of the coarse element. Its
/// corners' displacements are the coarse trilinear field there, u_fine = P u
/// with P(b, a) = N_a(xi_b), xi_b the sub-cell's corner b; the restriction
/// of a trilinear map to a natural sub-box is trilinear, so the sub-cell as
/// an element of its own is exactly that part of the coarse element. A
/// matrix of the sub-cell (stiffness, mass) seen on the coarse corners is
/// P^T K P (with P (x) I3 on 24 DOFs), and summing these over all sub-cells
/// gives back the coarse element's matrix where the quadrature is exact
/// (parallelepipeds). P reproduces rigid motions (it reproduces every linear
/// field), so condensed stiffnesses keep zero energy under them.

#include <array>

#include "components/fem/HexahedronMass.h"

namespace flexgraph::fem::hex {

/// P for sub-cell `cell` (each index in [0, 2^level)) of level `level`.
Mat8 subCellInterpolation(int level, const std::array<int, 3>& cell);

/// The sub-cell's corners: corners * P^T (m).
inline Nodes subCellCorners(const Nodes& corners, const Mat8& interpolation) {
    return corners * interpolation.transpose();
}

/// coarse += weight * P^T fine P, on 24 DOFs (node-major).
void addCondensed(const Mat24& fine, const Mat8& interpolation, double weight, Mat24& coarse);
/// coarse += weight * P^T fine P, on 8 nodes (one direction).
void addCondensed(const Mat8& fine, const Mat8& interpolation, double weight, Mat8& coarse);

} // namespace flexgraph::fem::hex
