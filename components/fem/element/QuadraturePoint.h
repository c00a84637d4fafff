#pragma once
/// A point of a quadrature rule on an element's reference (natural) domain:
/// its natural coordinates and its weight, so that
///   integral over the reference element of f  ~  sum_q weight_q f(xi_q).
/// The weights of a rule sum to the reference element's volume.

#include <array>

#include "framework/math/Types.h"

namespace flexgraph::fem::element {

struct QuadraturePoint {
    Vec3 xi;       ///< natural coordinates
    double weight; ///< weight (reference volume units)
};

/// The 2-point Gauss-Legendre rule on [-1, 1]: nodes -+1/sqrt(3), weights 1;
/// exact for polynomials of degree 3.
inline std::array<double, 2> gaussLegendre2() {
    return {-0.57735026918962576451, 0.57735026918962576451};
}

/// The 3-point Gauss-Legendre rule on [0, 1]: nodes (1 -+ sqrt(3/5)) / 2 and
/// 1/2, weights 5/18, 8/18, 5/18; exact for polynomials of degree 5.
struct GaussLegendre3OnUnitInterval {
    static constexpr std::array<double, 3> nodes{0.11270166537925831148, 0.5, 0.88729833462074168852};
    static constexpr std::array<double, 3> weights{5.0 / 18, 8.0 / 18, 5.0 / 18};
};

} // namespace flexgraph::fem::element
