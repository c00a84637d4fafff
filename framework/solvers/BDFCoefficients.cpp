#include "framework/solvers/BDFCoefficients.h"

namespace flexgraph {

BDFCoefficients BDFCoefficients::compute(double next, const double* past, int order) {
    // Nodes in units of h, the new time at 0: tau[0] = 0, tau[j] = (t_{n+1-j} - t_{n+1}) / h.
    const double h = next - past[0];
    std::array<double, maxOrder + 1> tau{};
    for (int j = 1; j <= order; ++j)
        tau[j] = (past[j - 1] - next) / h;
    // c[j] = h l_j'(t_{n+1}): for j = 0 the sum of 1 / (0 - tau_m); for j > 0
    // the product over m != 0, j of (0 - tau_m) / (tau_j - tau_m), over (tau_j - 0).
    double c0 = 0;
    for (int m = 1; m <= order; ++m)
        c0 += 1.0 / -tau[m];
    BDFCoefficients r;
    r.order = order;
    for (int j = 1; j <= order; ++j) {
        double cj = 1.0 / tau[j];
        for (int m = 1; m <= order; ++m)
            if (m != j)
                cj *= -tau[m] / (tau[j] - tau[m]);
        r.a[j] = -cj / c0;
    }
    r.b = 1.0 / c0;
    return r;
}

} // namespace flexgraph
