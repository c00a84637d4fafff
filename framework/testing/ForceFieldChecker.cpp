#include "framework/testing/ForceFieldChecker.h"

#include <algorithm>
#include <cmath>

#include "framework/core/Text.h"

namespace flexgraph::testing {

namespace {

double maxAbs(const Eigen::MatrixXd& m) {
    return m.size() == 0 ? 0.0 : m.cwiseAbs().maxCoeff();
}

Configuration moved(const MechanicalSystem& system, const Configuration& q, int dof, double h) {
    DofVector e = DofVector::Zero(system.dofCount());
    e[dof] = 1.0;
    Configuration out;
    system.retract(q, e, h, out);
    return out;
}

DofVector forceAt(const ForceField& ff, const MechanicalSystem& system, const Configuration& q) {
    DofVector f = DofVector::Zero(system.dofCount());
    ff.addForce(q, f);
    return f;
}

} // namespace

DerivativeCheck checkForceField(const ForceField& ff, const MechanicalSystem& system, const Configuration& q,
                                const CheckOptions& o) {
    const int n = system.dofCount();
    const DofVector f = forceAt(ff, system, q);
    DenseAccumulator stiffness(n);
    ff.addStiffness(q, stiffness, 1.0);
    const Eigen::MatrixXd& k = stiffness.matrix;

    DofVector forceFd(n);
    Eigen::MatrixXd stiffnessFd(n, n);
    for (int d = 0; d < n; ++d) {
        const Configuration plus = moved(system, q, d, o.step), minus = moved(system, q, d, -o.step);
        forceFd[d] = -(ff.energy(plus) - ff.energy(minus)) / (2 * o.step);
        stiffnessFd.col(d) = -(forceAt(ff, system, plus) - forceAt(ff, system, minus)) / (2 * o.step);
    }
    const Eigen::MatrixXd symmetricFd = 0.5 * (stiffnessFd + stiffnessFd.transpose());

    DerivativeCheck r;
    const double fScale = std::max(f.cwiseAbs().maxCoeff(), o.absoluteFloor);
    const double kScale = std::max(maxAbs(k), o.absoluteFloor);
    Eigen::Index fi = 0, ki = 0, kj = 0;
    r.forceError = n ? (f - forceFd).cwiseAbs().maxCoeff(&fi) / fScale : 0.0;
    r.stiffnessError = n ? (k - symmetricFd).cwiseAbs().maxCoeff(&ki, &kj) / kScale : 0.0;
    r.symmetryError = maxAbs(k - k.transpose()) / kScale;
    DofVector combinedForce = DofVector::Zero(n);
    const double energy = ff.energy(q), combinedEnergy = ff.energyAndForce(q, combinedForce);
    r.combinedError = std::max(std::abs(combinedEnergy - energy) / std::max(std::abs(energy), o.absoluteFloor),
                               n ? (combinedForce - f).cwiseAbs().maxCoeff() / fScale : 0.0);
    combinedForce.setZero();
    DenseAccumulator combinedStiffness(n);
    ff.addForceAndStiffness(q, combinedForce, combinedStiffness, 1.0);
    r.combinedError = std::max({r.combinedError, n ? (combinedForce - f).cwiseAbs().maxCoeff() / fScale : 0.0,
                                maxAbs(combinedStiffness.matrix - k) / kScale});
    combinedForce.setZero();
    DenseAccumulator allStiffness(n);
    const double allEnergy = ff.energyForceAndStiffness(q, combinedForce, allStiffness, 1.0);
    r.combinedError = std::max(
        {r.combinedError, std::abs(allEnergy - energy) / std::max(std::abs(energy), o.absoluteFloor),
         n ? (combinedForce - f).cwiseAbs().maxCoeff() / fScale : 0.0, maxAbs(allStiffness.matrix - k) / kScale});
    r.worst = "force at " + system.describeDof(static_cast<int>(fi)) + " (" + text::formatDouble(f[fi]) + " vs " +
              text::formatDouble(forceFd[fi]) + "); stiffness at (" + system.describeDof(static_cast<int>(ki)) + ", " +
              system.describeDof(static_cast<int>(kj)) + ") (" + text::formatDouble(k(ki, kj)) + " vs " +
              text::formatDouble(symmetricFd(ki, kj)) + ")";
    r.passed = r.forceError <= o.tolerance && r.stiffnessError <= o.tolerance && r.symmetryError <= o.tolerance &&
               r.combinedError <= 1e-12;
    return r;
}

Configuration perturbed(const MechanicalSystem& system, const Configuration& q, double amplitude, unsigned seed) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> u(-amplitude, amplitude);
    DofVector dx(system.dofCount());
    for (int i = 0; i < dx.size(); ++i)
        dx[i] = u(rng);
    Configuration out;
    system.retract(q, dx, 1.0, out);
    return out;
}

} // namespace flexgraph::testing
