// Hyperelastic materials of the tetrahedral FEM (NeoHookean, MooneyRivlin,
// StVenantKirchhoff, ArrudaBoyce): the stress against central differences of the energy,
// the tangent against central differences of the stress and its major
// symmetry, frame indifference, the stress-free rest state and the isotropic
// small-strain tangent, the closed-form uniaxial stretch of an incompressible
// Mooney-Rivlin solid, SOFA's Arruda-Boyce energy and second Piola-Kirchhoff
// stress written out term by term, inversion, and the ParameterSet validators.

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "components/fem/material/HyperelasticMaterial.h"

namespace flexgraph::fem {
namespace {

/// Rubber-like moduli (Pa), so that round-off is checked at realistic scales.
std::vector<HyperelasticMaterial> materials() {
    return {NeoHookean{1.4e6, 6.8e6}, MooneyRivlin{4.1e5, 1.2e5, 2.0e7}, StVenantKirchhoff{1.5e6, 3.1e6},
            // Negative c2 (common in rubber fits) exercises the I2 terms with the other sign.
            MooneyRivlin{6.0e5, -1.5e5, 5.0e6}, ArrudaBoyce{1.3e6, 2.4e7}};
}

/// The material's name and its small-strain moduli, for the failure traces.
std::string nameOf(const HyperelasticMaterial& m) {
    return std::visit(
        [](const auto& x) {
            return std::string(x.name) + " (mu " + std::to_string(x.shearModulus()) + " Pa, kappa " +
                   std::to_string(x.bulkModulus()) + " Pa)";
        },
        m);
}

double energy(const HyperelasticMaterial& m, const Mat3& F) {
    return std::visit([&](const auto& x) { return x.energy(F); }, m);
}
Mat3 stress(const HyperelasticMaterial& m, const Mat3& F) {
    return std::visit([&](const auto& x) { return x.stress(F); }, m);
}
Mat9 tangent(const HyperelasticMaterial& m, const Mat3& F) {
    return std::visit([&](const auto& x) { return x.tangent(F); }, m);
}

Mat3 randomRotation(std::mt19937& rng) {
    std::normal_distribution<double> n(0.0, 1.0);
    Quat q(n(rng), n(rng), n(rng), n(rng));
    return q.normalized().toRotationMatrix();
}

struct Deformation {
    std::string label;
    Mat3 F;
};

/// Random F near identity, and large deformations: uniaxial stretch 1.8,
/// simple shear, compression, and each of those rotated.
std::vector<Deformation> deformations() {
    std::mt19937 rng(20261214);
    std::uniform_real_distribution<double> u(-0.1, 0.1);
    std::vector<Deformation> out;
    for (int n = 0; n < 5; ++n) {
        Mat3 F = Mat3::Identity();
        for (int k = 0; k < 9; ++k)
            F.data()[k] += u(rng);
        out.push_back({"near identity " + std::to_string(n), F});
    }
    const double s = 1.8;
    const Mat3 stretch = Vec3(s, 1 / std::sqrt(s) * 1.05, 1 / std::sqrt(s) * 0.97).asDiagonal();
    Mat3 shear = Mat3::Identity();
    shear(0, 1) = 1.0;
    Mat3 compression = Vec3(0.55, 0.9, 1.1).asDiagonal();
    compression(1, 2) = 0.3;
    Mat3 mixed;
    mixed << 1.8, 0.6, -0.2, 0.1, 0.8, 0.3, 0.0, -0.25, 0.9;
    for (const auto& [label, F] : std::vector<Deformation>{
             {"stretch 1.8", stretch}, {"simple shear 1", shear}, {"compression", compression}, {"mixed", mixed}}) {
        out.push_back({label, F});
        out.push_back({label + " rotated", randomRotation(rng) * F});
    }
    return out;
}

constexpr double fdStep = 1e-6;

Mat3 centralDifferenceOfEnergy(const HyperelasticMaterial& m, const Mat3& F) {
    Mat3 P;
    for (int a = 0; a < 9; ++a) {
        Mat3 Fp = F, Fm = F;
        Fp.data()[a] += fdStep;
        Fm.data()[a] -= fdStep;
        P.data()[a] = (energy(m, Fp) - energy(m, Fm)) / (2 * fdStep);
    }
    return P;
}

Mat9 centralDifferenceOfStress(const HyperelasticMaterial& m, const Mat3& F) {
    Mat9 A;
    for (int b = 0; b < 9; ++b) {
        Mat3 Fp = F, Fm = F;
        Fp.data()[b] += fdStep;
        Fm.data()[b] -= fdStep;
        A.col(b) = (vec(stress(m, Fp)) - vec(stress(m, Fm))) / (2 * fdStep);
    }
    return A;
}

TEST(HyperelasticMaterial, StressIsTheEnergyGradient) {
    for (const auto& m : materials())
        for (const auto& d : deformations()) {
            SCOPED_TRACE(nameOf(m) + ", " + d.label);
            const Mat3 P = stress(m, d.F);
            const double error = (centralDifferenceOfEnergy(m, d.F) - P).norm() / P.norm();
            EXPECT_LT(error, 1e-6);
        }
}

TEST(HyperelasticMaterial, TangentIsTheStressGradientAndSymmetric) {
    for (const auto& m : materials())
        for (const auto& d : deformations()) {
            SCOPED_TRACE(nameOf(m) + ", " + d.label);
            const Mat9 A = tangent(m, d.F);
            EXPECT_LT((centralDifferenceOfStress(m, d.F) - A).norm() / A.norm(), 1e-6);
            EXPECT_LT((A - A.transpose()).norm() / A.norm(), 1e-14);
        }
}

TEST(HyperelasticMaterial, FrameIndifference) {
    std::mt19937 rng(7);
    for (const auto& m : materials())
        for (const auto& d : deformations())
            for (int n = 0; n < 3; ++n) {
                SCOPED_TRACE(nameOf(m) + ", " + d.label);
                const Mat3 R = randomRotation(rng);
                const Mat3 RF = R * d.F;
                EXPECT_NEAR(energy(m, RF), energy(m, d.F), 1e-12 * std::abs(energy(m, d.F)));
                const Mat3 P = stress(m, d.F);
                EXPECT_LT((stress(m, RF) - R * P).norm(), 1e-12 * P.norm());
                // dP(RF)/dF = (I kron R) dP(F)/dF (I kron R)^T, as vec(R dF) = (I kron R) vec(dF).
                const Mat9 IR = leftProduct(R);
                const Mat9 A = tangent(m, d.F);
                EXPECT_LT((tangent(m, RF) - IR * A * IR.transpose()).norm(), 1e-12 * A.norm());
            }
}

/// lambda d_iJ d_kL + mu (d_ik d_JL + d_iL d_kJ) over vec indices.
Mat9 isotropicElasticity(double lambda, double mu) {
    Mat9 A = Mat9::Zero();
    auto d = [](int a, int b) {
        return a == b ? 1.0 : 0.0;
    };
    for (int i = 0; i < 3; ++i)
        for (int J = 0; J < 3; ++J)
            for (int k = 0; k < 3; ++k)
                for (int L = 0; L < 3; ++L)
                    A(vecIndex(i, J), vecIndex(k, L)) =
                        lambda * d(i, J) * d(k, L) + mu * (d(i, k) * d(J, L) + d(i, L) * d(k, J));
    return A;
}

TEST(HyperelasticMaterial, RestStateIsStressFreeWithTheIsotropicTangent) {
    const Mat3 I = Mat3::Identity();
    struct Expected {
        HyperelasticMaterial m;
        double mu, kappa;
    };
    const std::vector<Expected> cases{
        {NeoHookean{1.4e6, 6.8e6}, 1.4e6, 6.8e6 + 2 * 1.4e6 / 3},
        {MooneyRivlin{4.1e5, 1.2e5, 2.0e7}, 2 * (4.1e5 + 1.2e5), 2.0e7},
        {MooneyRivlin{6.0e5, -1.5e5, 5.0e6}, 2 * (6.0e5 - 1.5e5), 5.0e6},
        {StVenantKirchhoff{1.5e6, 3.1e6}, 1.5e6, 3.1e6 + 2 * 1.5e6 / 3},
        // The eight-chain model's small-strain shear modulus, N = 8 (Arruda and
        // Boyce 1993): mu (1 + 3/(5N) + 99/(175N^2) + 513/(875N^3) + 42039/(67375N^4)).
        {ArrudaBoyce{1.3e6, 2.4e7},
         1.3e6 * (1 + 3.0 / 40 + 99.0 / (175 * 64) + 513.0 / (875 * 512) + 42039.0 / (67375 * 4096)), 2.4e7}};
    for (const auto& c : cases) {
        SCOPED_TRACE(nameOf(c.m));
        EXPECT_EQ(energy(c.m, I), 0.0);
        EXPECT_LT(stress(c.m, I).norm(), 1e-15 * c.kappa);
        const Mat9 expected = isotropicElasticity(c.kappa - 2 * c.mu / 3, c.mu);
        EXPECT_LT((tangent(c.m, I) - expected).norm(), 1e-14 * expected.norm());
        const double mu = std::visit([](const auto& x) { return x.shearModulus(); }, c.m);
        const double kappa = std::visit([](const auto& x) { return x.bulkModulus(); }, c.m);
        EXPECT_DOUBLE_EQ(mu, c.mu);
        EXPECT_DOUBLE_EQ(kappa, c.kappa);
    }
}

TEST(HyperelasticMaterial, IncompressibleMooneyRivlinUniaxialStretch) {
    const double c1 = 4.1e5, c2 = 1.2e5, l = 1.5;
    const MooneyRivlin m{c1, c2, 2.0e7};
    const Mat3 F = Vec3(l, 1 / std::sqrt(l), 1 / std::sqrt(l)).asDiagonal();
    const Mat3 sigma = m.stress(F) * F.transpose() / F.determinant(); // Cauchy stress
    const double expected = 2 * (l * l - 1 / l) * (c1 + c2 / l);
    EXPECT_NEAR(sigma(0, 0) - sigma(1, 1), expected, 1e-12 * expected);
    EXPECT_NEAR(sigma(1, 1), sigma(2, 2), 1e-12 * expected);
    EXPECT_LT((sigma - Mat3(sigma.diagonal().asDiagonal())).norm(), 1e-12 * expected);
}

/// SOFA's BoyceAndArruda energy, each term as its header writes it (J^-2i/3 I1^i).
double sofaArrudaBoyceEnergy(double mu, double k0, const Mat3& F) {
    const double J = F.determinant(), I1 = F.squaredNorm();
    return mu * (0.5 * (std::pow(J, -2.0 / 3) * I1 - 3) + (1.0 / 160) * (std::pow(J, -4.0 / 3) * I1 * I1 - 9) +
                 (11.0 / (1050 * 64)) * (std::pow(J, -2.0) * I1 * I1 * I1 - 27) +
                 (19.0 / (7000 * 512)) * (std::pow(J, -8.0 / 3) * std::pow(I1, 4) - 81) +
                 (519.0 / (673750.0 * 4096)) * (std::pow(J, -10.0 / 3) * std::pow(I1, 5) - 243)) +
           0.5 * k0 * std::log(J) * std::log(J);
}

/// SOFA's BoyceAndArruda second Piola-Kirchhoff stress, S = 2 dW/dC, term by term.
Mat3 sofaArrudaBoyceStress(double mu, double k0, const Mat3& F) {
    const double J = F.determinant();
    const Mat3 C = F.transpose() * F, Ci = C.inverse(), I = Mat3::Identity();
    const double I1 = C.trace();
    const Mat3 series =
        (Ci * (-1.0 / 3) * I1 + I) * 0.5 * std::pow(J, -2.0 / 3) +
        (Ci * (-2.0 / 3) * I1 * I1 + I * 2 * I1) * (1.0 / 160) * std::pow(J, -4.0 / 3) +
        (I * 3 * I1 * I1 - Ci * I1 * I1 * I1) * (11.0 / (1050 * 64)) * std::pow(J, -2.0) +
        (Ci * (-4.0 / 3) * std::pow(I1, 4) + I * 4 * std::pow(I1, 3)) * (19.0 / (7000 * 512)) * std::pow(J, -8.0 / 3) +
        (Ci * (-5.0 / 3) * std::pow(I1, 5) + I * 5 * std::pow(I1, 4)) * (519.0 / (673750.0 * 4096)) *
            std::pow(J, -10.0 / 3);
    return 2 * mu * series + k0 * std::log(J) * Ci;
}

TEST(HyperelasticMaterial, ArrudaBoyceIsSofasEnergyAndStress) {
    const double mu = 3448.2759, k0 = 31034.483; // SOFA's StandardTetrahedralFEMForceField example
    const ArrudaBoyce m{mu, k0};
    double worstEnergy = 0, worstStress = 0;
    for (const auto& d : deformations()) {
        SCOPED_TRACE(d.label);
        const double w = sofaArrudaBoyceEnergy(mu, k0, d.F);
        EXPECT_NEAR(m.energy(d.F), w, 1e-12 * std::abs(w) + 1e-12 * mu);
        const Mat3 S = d.F.inverse() * m.stress(d.F); // P = F S
        const Mat3 expected = sofaArrudaBoyceStress(mu, k0, d.F);
        EXPECT_LT((S - expected).norm(), 1e-12 * expected.norm() + 1e-12 * mu);
        worstEnergy = std::max(worstEnergy, std::abs(m.energy(d.F) - w) / (std::abs(w) + mu));
        worstStress = std::max(worstStress, (S - expected).norm() / (expected.norm() + mu));
    }
    std::printf("ArrudaBoyce against SOFA's formulas: energy %.2g, second Piola-Kirchhoff stress %.2g (relative)\n",
                worstEnergy, worstStress);
}

TEST(HyperelasticMaterial, InvertedOrFlatElementsHaveInfiniteEnergy) {
    Mat3 flat = Mat3::Identity();
    flat(2, 2) = 0;
    const Mat3 mirror = Vec3(-1, 1, 1).asDiagonal();
    Mat3 turnedInside = Vec3(1.2, 0.9, -0.05).asDiagonal();
    turnedInside(0, 1) = 0.3;
    const double inf = std::numeric_limits<double>::infinity();
    for (const auto& m : materials())
        for (const Mat3& F : {flat, mirror, turnedInside, Mat3(-Mat3::Identity())}) {
            SCOPED_TRACE(nameOf(m));
            EXPECT_EQ(energy(m, F), inf);
        }
    // NeoHookean and MooneyRivlin have no stress there (ln J): documented as NaN.
    for (const auto& m :
         {HyperelasticMaterial(NeoHookean{1e6, 1e6}), HyperelasticMaterial(MooneyRivlin{1e6, 0, 1e6})}) {
        EXPECT_TRUE(stress(m, mirror).array().isNaN().all());
        EXPECT_TRUE(tangent(m, flat).array().isNaN().all());
    }
}

TEST(HyperelasticMaterial, ParameterSetsAreValidated) {
    const double nan = std::numeric_limits<double>::quiet_NaN();
    const std::vector<double> ok2{1e6, 2e6}, ok3{4e5, 1e5, 2e7};
    EXPECT_EQ(validateHyperelasticParameters("NeoHookean", ok2), "");
    EXPECT_EQ(validateHyperelasticParameters("MooneyRivlin", ok3), "");
    EXPECT_EQ(validateHyperelasticParameters("StVenantKirchhoff", ok2), "");
    EXPECT_EQ(validateHyperelasticParameters("NeoHookean", std::vector<double>{1e6, 0}), "");
    EXPECT_EQ(validateHyperelasticParameters("MooneyRivlin", std::vector<double>{6e5, -1e5, 1e6}), "");
    EXPECT_EQ(validateHyperelasticParameters("StVenantKirchhoff", std::vector<double>{3e6, -1.9e6}), "");
    EXPECT_EQ(validateHyperelasticParameters("ArrudaBoyce", ok2), "");

    struct Bad {
        std::string material;
        std::vector<double> parameters;
        std::string expect; // a piece of the message
    };
    const std::vector<Bad> bad{
        {"NeoHookean", {1e6}, "needs 2 values, got 1"},
        {"NeoHookean", {1e6, 2e6, 3e6}, "[mu lambda]"},
        {"NeoHookean", {0, 2e6}, "mu (ParameterSet[0], shear modulus) must be > 0"},
        {"NeoHookean", {1e6, -1}, "lambda (ParameterSet[1], first Lame parameter) must be >= 0"},
        {"NeoHookean", {nan, 1e6}, "value 0 is not a finite number"},
        {"MooneyRivlin", {1e6, 1e6}, "needs 3 values, got 2"},
        {"MooneyRivlin", {1e5, -1e5, 1e6}, "c1 + c2"},
        {"MooneyRivlin", {1e5, 1e5, 0}, "k0 (ParameterSet[2], bulk modulus) must be > 0"},
        {"MooneyRivlin", {1e5, 1e5, std::numeric_limits<double>::infinity()}, "value 2 is not a finite"},
        {"StVenantKirchhoff", {-1e6, 1e6}, "mu (ParameterSet[0], shear modulus) must be > 0"},
        {"StVenantKirchhoff", {3e6, -2e6}, "lambda + 2 mu / 3 (the bulk modulus) must be > 0"},
        {"ArrudaBoyce", ok3, "ArrudaBoyce ParameterSet is [mu k0] (Pa): it needs 2 values, got 3"},
        {"ArrudaBoyce", {0, 1e6}, "mu (ParameterSet[0], chain modulus) must be > 0"},
        {"ArrudaBoyce", {1e6, 0}, "k0 (ParameterSet[1], bulk modulus) must be > 0"},
        {"NeoHokean", ok2, "did you mean 'NeoHookean'"},
        {"Ogden", ok3, "unknown hyperelastic material 'Ogden'"},
    };
    for (const auto& b : bad) {
        const std::string message = validateHyperelasticParameters(b.material, b.parameters);
        EXPECT_NE(message.find(b.expect), std::string::npos) << b.material << ": " << message;
        EXPECT_THROW(makeHyperelasticMaterial(b.material, b.parameters), std::invalid_argument);
    }
}

TEST(HyperelasticMaterial, FactoryKeepsSofaParameterOrder) {
    const std::vector<double> two{1.1e6, 2.2e6}, three{3e5, 1e5, 7e6};
    const auto nh = std::get<NeoHookean>(makeHyperelasticMaterial("NeoHookean", two));
    EXPECT_EQ(nh.mu, 1.1e6);
    EXPECT_EQ(nh.lambda, 2.2e6);
    const auto mr = std::get<MooneyRivlin>(makeHyperelasticMaterial("MooneyRivlin", three));
    EXPECT_EQ(mr.c1, 3e5);
    EXPECT_EQ(mr.c2, 1e5);
    EXPECT_EQ(mr.k0, 7e6);
    // SOFA's STVenantKirchhoff reads parameterArray[0] as mu, [1] as lambda.
    const auto svk = std::get<StVenantKirchhoff>(makeHyperelasticMaterial("StVenantKirchhoff", two));
    EXPECT_EQ(svk.mu, 1.1e6);
    EXPECT_EQ(svk.lambda, 2.2e6);
    // SOFA's BoyceAndArruda reads parameterArray[0] as mu, [1] as k0.
    const auto ab = std::get<ArrudaBoyce>(makeHyperelasticMaterial("ArrudaBoyce", two));
    EXPECT_EQ(ab.mu, 1.1e6);
    EXPECT_EQ(ab.k0, 2.2e6);
}

} // namespace
} // namespace flexgraph::fem
