#pragma once
/// The coefficients of a backward differentiation formula (BDF) step, for any
/// order k in 1..6 and any past step sizes.
///
/// The formula differentiates the polynomial that interpolates y at the new
/// time t_{n+1} and at the k past times t_n, ..., t_{n+1-k}, and sets that
/// derivative at t_{n+1} equal to f(y_{n+1}):
///
///     sum_{j=0..k} l_j'(t_{n+1}) y_{n+1-j} = f(y_{n+1})    (l_j: Lagrange basis)
///
/// which, solved for y_{n+1}, reads
///
///     y_{n+1} = sum_{j=1..k} a_j y_{n+1-j} + h b f(y_{n+1}),   h = t_{n+1} - t_n.
///
/// With equal steps this gives the classical table (Hairer and Wanner,
/// Solving ODEs II, section III.1; Wikipedia's "Backward differentiation
/// formula"): k = 1: a = (1), b = 1 (backward Euler); k = 2: a = (4/3, -1/3),
/// b = 2/3; k = 3: a = (18, -9, 2)/11, b = 6/11; k = 4: (48, -36, 16, -3)/25,
/// 12/25; k = 5: (300, -300, 200, -75, 12)/137, 60/137; k = 6: (360, -450, 400,
/// -225, 72, -10)/147, 60/147. Orders above 6 are not zero-stable.

#include <array>

namespace flexgraph {

struct BDFCoefficients {
    static constexpr int maxOrder = 6;

    int order = 0;
    std::array<double, maxOrder + 1> a{}; ///< a[j], j = 1..order (a[0] unused); they sum to 1
    double b = 0;                         ///< h b multiplies f(y_{n+1})

    /// The coefficients for the new time `next` and the past times
    /// past[0] = t_n > past[1] > ... > past[order - 1] (s), computed in units
    /// of h = next - t_n so that equal steps give b exactly 1 at order 1.
    static BDFCoefficients compute(double next, const double* past, int order);
};

} // namespace flexgraph
