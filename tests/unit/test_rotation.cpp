// rotation::logMapWithInvLeftJacobian (the trigonometry-free Jacobian used by
// MechanicalSystem::difference) against logMap and invLeftJacobian, from tiny
// angles through the series switch to nearly a half turn, and for
// quaternions with w < 0 (the same rotation).

#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "framework/math/Rotation.h"

namespace flexgraph {
namespace {

TEST(Rotation, LogMapWithInvLeftJacobianMatchesTheSeparateCalls) {
    const Vec3 axis = Vec3(0.3, -0.5, 0.8).normalized();
    for (double angle : {0.0, 1e-13, 1e-8, 9.9e-6, 1.01e-5, 1e-3, 0.1, 1.0, 2.5, 3.1, 3.14159})
        for (double sign : {1.0, -1.0}) {
            Quat q(Eigen::AngleAxisd(angle, axis));
            q.coeffs() *= sign; // the same rotation
            Mat3 j;
            const Vec3 theta = rotation::logMapWithInvLeftJacobian(q, j);
            const Vec3 expected = rotation::logMap(q);
            const Mat3 expectedJ = rotation::invLeftJacobian(expected);
            EXPECT_LT((theta - expected).norm(), 1e-15 * (1 + angle)) << angle;
            EXPECT_LT((j - expectedJ).norm(), 1e-10 * expectedJ.norm()) << angle;
            // J_l^-1 theta = theta: the Jacobian leaves the axis alone.
            EXPECT_LT((j * theta - theta).norm(), 1e-14 * (1 + angle)) << angle;
        }
}

} // namespace
} // namespace flexgraph
