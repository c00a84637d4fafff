#pragma once
/// The finite-difference harness (framework/testing/ForceFieldChecker.h) as the
/// tests run it: one force field at a configuration moved by reproducible
/// random increments, seed by seed, each failure reported with its errors and
/// where the worst one is.

#include <gtest/gtest.h>

#include "framework/testing/ForceFieldChecker.h"

namespace flexgraph::test {

/// Checks `forceField` at q moved by up to `amplitude` per DOF (m, rad) for
/// the seeds 1 .. seeds.
inline void expectDerivativesMatch(const ForceField& forceField, const MechanicalSystem& system, const Configuration& q,
                                   double amplitude, const testing::CheckOptions& options = {}, unsigned seeds = 3) {
    for (unsigned seed = 1; seed <= seeds; ++seed) {
        const testing::DerivativeCheck r =
            testing::checkForceField(forceField, system, testing::perturbed(system, q, amplitude, seed), options);
        EXPECT_TRUE(r.passed) << forceField.path() << " (" << forceField.tag() << "<" << forceField.templateName()
                              << ">) seed " << seed << ": force error " << r.forceError << ", stiffness error "
                              << r.stiffnessError << ", asymmetry " << r.symmetryError << ", combined "
                              << r.combinedError << "; worst " << r.worst;
    }
}

} // namespace flexgraph::test
