// The corotated material's two evaluation paths (PolarRotation.h's Newton
// iteration with the closed-form tangent, and the signed SVD) against each
// other and against their definitions:
//   - polarRotation gives a proper rotation R with R^T F symmetric positive
//     definite, equal to the SVD's U V^T, and declines inverted and nearly
//     flat matrices;
//   - energy, stress and tangent agree between the paths to round-off;
//   - P = dW/dF and dP/dF by central differences (Drake's constitutive
//     checks), on both paths, inverted elements included for svd.

#include <random>
#include <vector>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "components/fem/material/CorotatedElastic.h"
#include "components/fem/material/PolarRotation.h"

#include "support/RandomRotation.h"

namespace flexgraph::fem {
namespace {

constexpr double mu = 3.4e5, lambda = 3.1e6; // Pa: E = 1 MPa, nu = 0.45

using test::randomRotation;

/// R1 diag(s) R2 with det > 0: near rest, stretched, strongly anisotropic.
std::vector<Mat3> wellConditioned() {
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> u(-1, 1);
    std::vector<Mat3> out;
    const std::vector<Vec3> spectra = {{1, 1, 1},     {1.001, 0.999, 1},         {2, 1, 0.5},        {1.2, 1.2, 0.7},
                                       {5, 0.3, 0.2}, {1 + 1e-12, 1, 1 - 1e-12}, {0.05, 0.05, 0.05}, {10, 1, 0.1}};
    for (const Vec3& s : spectra)
        for (int k = 0; k < 20; ++k)
            out.push_back(randomRotation(rng) * s.asDiagonal() * randomRotation(rng).transpose());
    for (int k = 0; k < 200; ++k) {
        Mat3 h;
        for (int i = 0; i < 9; ++i)
            h.data()[i] = u(rng);
        out.push_back(randomRotation(rng) * (Mat3::Identity() + 0.2 * h));
    }
    out.push_back(Mat3::Identity());
    return out;
}

TEST(PolarRotation, IsTheSvdsRotationWithASymmetricStretch) {
    int iterated = 0;
    for (const Mat3& F : wellConditioned()) {
        Mat3 R;
        if (!polarRotation(F, R)) {
            // Only matrices the iteration is documented to leave to the SVD.
            EXPECT_LE(F.determinant(), polarIterationMinimumConditioning * std::pow(F.norm(), 3)) << F;
            continue;
        }
        ++iterated;
        const SignedSvd svd = signedSvd(F);
        EXPECT_LT((R - svd.U * svd.V.transpose()).norm(), 1e-12) << F;
        EXPECT_LT((R.transpose() * R - Mat3::Identity()).norm(), 1e-14);
        EXPECT_NEAR(R.determinant(), 1, 1e-14);
        const Mat3 S = R.transpose() * F;
        EXPECT_LT((S - S.transpose()).norm(), 1e-13 * F.norm()) << F;
        EXPECT_GT(Eigen::SelfAdjointEigenSolver<Mat3>(0.5 * (S + S.transpose())).eigenvalues().minCoeff(), 0);
    }
    EXPECT_GT(iterated, 350); // nearly all of them
}

TEST(PolarRotation, LeavesInvertedAndNearlyFlatMatricesToTheSvd) {
    Mat3 R;
    EXPECT_FALSE(polarRotation(Vec3(1, 1, -1).asDiagonal(), R));
    EXPECT_FALSE(polarRotation(Vec3(1, 1, 1e-6).asDiagonal(), R));
    EXPECT_FALSE(polarRotation(Mat3::Zero(), R));
    EXPECT_TRUE(polarRotation(Vec3(1, 1, 0.01).asDiagonal(), R));
    EXPECT_LT((R - Mat3::Identity()).norm(), 1e-15);
}

void expectSameEvaluation(const CorotatedElastic& m, const Mat3& F) {
    const CorotatedElastic::Evaluation fast = m.evaluate(F, true), svd = m.evaluateBySvd(F, true);
    const double scale = mu + lambda;
    EXPECT_NEAR(fast.energy, svd.energy, 1e-12 * scale * std::max(1.0, F.squaredNorm())) << F;
    EXPECT_LT((fast.stress - svd.stress).norm(), 1e-11 * scale * std::max(1.0, F.norm())) << F;
    EXPECT_LT((fast.tangent - svd.tangent).norm(), 1e-9 * scale) << F;
    EXPECT_LT((fast.tangent - fast.tangent.transpose()).norm(), 1e-9 * scale) << F;
}

TEST(CorotatedElastic, PolarIterationAgreesWithTheSvdToRoundOff) {
    for (bool invertible : {false, true})
        for (const Mat3& F : wellConditioned())
            expectSameEvaluation(CorotatedElastic{mu, lambda, invertible}, F);
}

/// Central differences of W for P, and of P for dP/dF, in every entry of F.
void expectDerivativesOfEnergy(const CorotatedElastic& m, const Mat3& F) {
    const CorotatedElastic::Evaluation e = m.evaluate(F, true);
    const double h = 1e-6 * std::max(1.0, F.norm());
    for (int k = 0; k < 9; ++k) {
        Mat3 plus = F, minus = F;
        plus.data()[k] += h;
        minus.data()[k] -= h;
        const double dW = (m.energy(plus) - m.energy(minus)) / (2 * h);
        EXPECT_NEAR(e.stress.data()[k], dW, 1e-6 * (mu + lambda)) << "P entry " << k << " of\n" << F;
        const Mat3 dP = (m.stress(plus) - m.stress(minus)) / (2 * h);
        for (int j = 0; j < 9; ++j)
            EXPECT_NEAR(e.tangent(j, k), dP.data()[j], 1e-5 * (mu + lambda)) << "tangent " << j << k << " of\n" << F;
    }
}

TEST(CorotatedElastic, StressAndTangentAreTheEnergysDerivatives) {
    std::mt19937 rng(3);
    const CorotatedElastic polar{mu, lambda, false}, svd{mu, lambda, true};
    std::vector<Mat3> samples = {Mat3::Identity(), Mat3(Vec3(1.3, 0.9, 0.7).asDiagonal())};
    for (int k = 0; k < 10; ++k)
        samples.push_back(randomRotation(rng) * Vec3(1.4, 0.8, 0.6).asDiagonal() * randomRotation(rng).transpose());
    for (const Mat3& F : samples) {
        Mat3 R;
        ASSERT_TRUE(polarRotation(F, R)); // these take the iteration
        expectDerivativesOfEnergy(polar, F);
    }
    // Inverted elements (svd only) take the SVD path.
    for (int k = 0; k < 10; ++k) {
        const Mat3 F = randomRotation(rng) * Vec3(1.2, 0.9, -0.3).asDiagonal() * randomRotation(rng).transpose();
        expectDerivativesOfEnergy(svd, F);
    }
}

TEST(CorotatedElastic, PolarRefusesInversionWhateverThePath) {
    const CorotatedElastic polar{mu, lambda, false};
    const Mat3 inverted = Vec3(1, 1, -0.5).asDiagonal();
    EXPECT_EQ(polar.energy(inverted), std::numeric_limits<double>::infinity());
    EXPECT_EQ(polar.evaluateBySvd(inverted, false).energy, std::numeric_limits<double>::infinity());
    EXPECT_TRUE(polar.stress(inverted).array().isNaN().all());
}

} // namespace
} // namespace flexgraph::fem
