// signedSvd (Eigen's JacobiSVD with reflections moved into the last singular
// value) against its definition: F = U S V^T to round-off, U and V proper
// rotations, sigma_1 >= sigma_2 >= |sigma_3| with sigma_3 of the sign of
// det F, on random, inverted, nearly flat, repeated-singular-value and
// exactly diagonal matrices.

#include <random>
#include <vector>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "components/fem/material/SignedSvd.h"

#include "support/RandomRotation.h"

namespace flexgraph::fem {
namespace {

using test::randomRotation;

/// Matrices R1 diag(s) R2 with chosen singular values, and random ones.
std::vector<Mat3> samples() {
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> u(-1, 1);
    std::vector<Mat3> out;
    const std::vector<Vec3> spectra = {{1, 1, 1},       {1, 1, -1},      {2, 1, 0.5},   {1.2, 1.2, 0.7},
                                       {3, 1e-3, 1e-3}, {1, 0.9, 1e-9},  {1, 1e-12, 0}, {1e6, 1, -1e-6},
                                       {1, 1, 1e-8},    {0.5, 0.5, 0.5}, {2, 2, -2},    {1 + 1e-12, 1, 1 - 1e-12}};
    for (const Vec3& s : spectra)
        for (int k = 0; k < 20; ++k)
            out.push_back(randomRotation(rng) * s.asDiagonal() * randomRotation(rng).transpose());
    for (int k = 0; k < 500; ++k) {
        Mat3 F;
        for (int i = 0; i < 9; ++i)
            F.data()[i] = u(rng);
        out.push_back(F);
        out.push_back(Mat3::Identity() + 0.1 * F); // near the rest shape
    }
    out.push_back(Mat3::Identity());
    out.push_back(Vec3(3, -2, 0.5).asDiagonal());
    out.push_back(Mat3::Zero());
    return out;
}

TEST(SignedSvd, ReconstructsWithRotationsAndOrderedSignedValues) {
    for (const Mat3& F : samples()) {
        const SignedSvd d = signedSvd(F);
        const double scale = std::max(1.0, F.norm());
        EXPECT_LT((d.U * d.sigma.asDiagonal() * d.V.transpose() - F).norm(), 1e-14 * scale) << F;
        EXPECT_LT((d.U.transpose() * d.U - Mat3::Identity()).norm(), 1e-14);
        EXPECT_LT((d.V.transpose() * d.V - Mat3::Identity()).norm(), 1e-14);
        EXPECT_NEAR(d.U.determinant(), 1, 1e-14);
        EXPECT_NEAR(d.V.determinant(), 1, 1e-14);
        EXPECT_GE(d.sigma[0], d.sigma[1] - 1e-15 * scale);
        EXPECT_GE(d.sigma[1], std::abs(d.sigma[2]) - 1e-15 * scale);
        EXPECT_GE(d.sigma[1], -1e-15 * scale);
        if (std::abs(F.determinant()) > 1e-12 * scale * scale * scale) {
            EXPECT_EQ(d.sigma[2] < 0, F.determinant() < 0) << F;
        }
    }
}

TEST(SignedSvd, IsExactAtTheRestShapeAndOnDiagonals) {
    const SignedSvd rest = signedSvd(Mat3::Identity());
    EXPECT_EQ(rest.U, Mat3::Identity());
    EXPECT_EQ(rest.V, Mat3::Identity());
    EXPECT_EQ(rest.sigma, Vec3::Ones());
    const SignedSvd stretch = signedSvd(Vec3(1.5, 1.0, 0.5).asDiagonal());
    EXPECT_EQ(stretch.sigma, Vec3(1.5, 1.0, 0.5));
    EXPECT_EQ(stretch.U * stretch.V.transpose(), Mat3::Identity());
}

} // namespace
} // namespace flexgraph::fem
