#pragma once
/// The mass matrix of a system of Vec3 points as a dense matrix, and the
/// total mass it holds, for the mass verification tests.

#include <Eigen/Dense>

#include "framework/linalg/MatrixAccumulator.h"
#include "framework/mechanics/MechanicalSystem.h"

namespace flexgraph::test {

/// M assembled at the system's current configuration.
inline Eigen::MatrixXd denseMassMatrix(const MechanicalSystem& system) {
    Configuration q;
    DofVector v;
    system.gather(q, v);
    DenseAccumulator m(system.dofCount());
    system.addMassMatrix(q, m, 1.0);
    return m.matrix;
}

/// The x-x entries of M summed: the total mass (kg) of Vec3 points.
inline double totalMass(const Eigen::MatrixXd& m) {
    double total = 0;
    for (int i = 0; i < m.rows(); i += 3)
        for (int j = 0; j < m.rows(); j += 3)
            total += m(i, j);
    return total;
}

} // namespace flexgraph::test
