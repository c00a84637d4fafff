// Uniaxial stretch of a tetrahedral cube, for every material of
// TetrahedronHyperelasticityFEMForceField (compressible, displacement form;
// ArrudaBoyce under SOFA's StandardTetrahedralFEMForceField tag), against the
// closed form.
//
// The cube [0, L]^3 lies on three symmetry planes (x = 0, y = 0, z = 0: each
// fixes only its normal component, PartialFixedProjectiveConstraint); the face
// x = L is moved to x = lambda L and held in x; the faces y = L and z = L are
// free. StaticSolver finds the equilibrium from a start where only that face
// has moved. The exact solution is homogeneous, F = diag(lambda, t, t), which
// linear tetrahedra represent exactly, so the FEM must match it to the solver's
// precision, whatever the mesh.
//
// The closed form, independent of the code under test: each material's energy
// is written here as a function of the principal stretches, W(l1, l2, l3), and
// its principal Kirchhoff stresses tau_i = l_i dW/dl_i are derived by hand
// (checked below against finite differences of W). The lateral faces are free:
// tau_2(lambda, t, t) = 0 gives t (bisection). The axial Cauchy stress is
// sigma_11 = tau_1 / J, J = lambda t^2; the FEM's is its reaction force on the
// face x = L over the face's current area (t L)^2.

#include <array>
#include <cmath>
#include <cstdio>
#include <functional>
#include <sstream>

#include <gtest/gtest.h>

#include "components/state/MechanicalObject.h"

#include "support/TestScene.h"
#include "support/TetBox.h"

namespace flexgraph {
namespace {

using Stretches = std::array<double, 3>;

/// An isotropic material as functions of the principal stretches.
struct Analytic {
    const char* name;
    const char* parameterSet;
    std::function<double(const Stretches&)> energy;       ///< W (J/m^3)
    std::function<Stretches(const Stretches&)> kirchhoff; ///< tau_i = l_i dW/dl_i (Pa)
    const char* tag = "TetrahedronHyperelasticityFEMForceField";
};

double jacobian(const Stretches& l) {
    return l[0] * l[1] * l[2];
}
double firstInvariant(const Stretches& l) {
    return l[0] * l[0] + l[1] * l[1] + l[2] * l[2];
}
double secondInvariant(const Stretches& l) {
    const double a = l[0] * l[0], b = l[1] * l[1], c = l[2] * l[2];
    return a * b + b * c + c * a;
}

// NeoHookean [mu lambda]: W = mu/2 (I1 - 3) - mu ln J + lambda/2 ln^2 J;
// l_i dI1/dl_i = 2 l_i^2 and l_i dJ/dl_i = J give
// tau_i = mu (l_i^2 - 1) + lambda ln J.
Analytic neoHookean(double mu, double lambda) {
    return {"NeoHookean", "1e5 4e5",
            [=](const Stretches& l) {
                const double lnJ = std::log(jacobian(l));
                return 0.5 * mu * (firstInvariant(l) - 3) - mu * lnJ + 0.5 * lambda * lnJ * lnJ;
            },
            [=](const Stretches& l) {
                const double lnJ = std::log(jacobian(l));
                Stretches t;
                for (int i = 0; i < 3; ++i)
                    t[i] = mu * (l[i] * l[i] - 1) + lambda * lnJ;
                return t;
            }};
}

// MooneyRivlin [c1 c2 k0]: W = c1 (J^-2/3 I1 - 3) + c2 (J^-4/3 I2 - 3) + k0/2 ln^2 J;
// with l_i dI2/dl_i = 2 l_i^2 (I1 - l_i^2) and l_i d(J^p)/dl_i = p J^p:
// tau_i = c1 J^-2/3 (2 l_i^2 - 2/3 I1) + c2 J^-4/3 (2 l_i^2 (I1 - l_i^2) - 4/3 I2) + k0 ln J.
Analytic mooneyRivlin(double c1, double c2, double k0) {
    return {"MooneyRivlin", "4e4 1e4 1e6",
            [=](const Stretches& l) {
                const double J = jacobian(l), lnJ = std::log(J);
                return c1 * (std::pow(J, -2.0 / 3) * firstInvariant(l) - 3) +
                       c2 * (std::pow(J, -4.0 / 3) * secondInvariant(l) - 3) + 0.5 * k0 * lnJ * lnJ;
            },
            [=](const Stretches& l) {
                const double J = jacobian(l), I1 = firstInvariant(l), I2 = secondInvariant(l);
                Stretches t;
                for (int i = 0; i < 3; ++i) {
                    const double a = l[i] * l[i];
                    t[i] = c1 * std::pow(J, -2.0 / 3) * (2 * a - 2 * I1 / 3) +
                           c2 * std::pow(J, -4.0 / 3) * (2 * a * (I1 - a) - 4 * I2 / 3) + k0 * std::log(J);
                }
                return t;
            }};
}

// StVenantKirchhoff [mu lambda]: W = lambda/2 (tr E)^2 + mu tr E^2, E_i = (l_i^2 - 1)/2;
// dE_i/dl_i = l_i gives tau_i = l_i^2 (lambda tr E + 2 mu E_i).
Analytic stVenantKirchhoff(double mu, double lambda) {
    const auto strains = [](const Stretches& l) {
        return Stretches{(l[0] * l[0] - 1) / 2, (l[1] * l[1] - 1) / 2, (l[2] * l[2] - 1) / 2};
    };
    return {"StVenantKirchhoff", "1e5 4e5",
            [=](const Stretches& l) {
                const Stretches e = strains(l);
                const double tr = e[0] + e[1] + e[2];
                return 0.5 * lambda * tr * tr + mu * (e[0] * e[0] + e[1] * e[1] + e[2] * e[2]);
            },
            [=](const Stretches& l) {
                const Stretches e = strains(l);
                const double tr = e[0] + e[1] + e[2];
                Stretches t;
                for (int i = 0; i < 3; ++i)
                    t[i] = l[i] * l[i] * (lambda * tr + 2 * mu * e[i]);
                return t;
            }};
}

// ArrudaBoyce [mu k0] (SOFA's BoyceAndArruda, N = 8): W = mu sum_i a_i (Ib^i -
// 3^i) + k0/2 ln^2 J, Ib = J^-2/3 I1, a_i = c_i / 8^(i-1) with c = 1/2, 1/20,
// 11/1050, 19/7000, 519/673750; l_i dIb/dl_i = J^-2/3 (2 l_i^2 - 2/3 I1) gives
// tau_i = mu sum_i i a_i Ib^(i-1) J^-2/3 (2 l_i^2 - 2/3 I1) + k0 ln J. Run
// under SOFA's other tag, StandardTetrahedralFEMForceField.
Analytic arrudaBoyce(double mu, double k0) {
    static constexpr std::array<double, 5> c{0.5, 1.0 / 20, 11.0 / 1050, 19.0 / 7000, 519.0 / 673750};
    const auto coefficient = [](int i) {
        return c[i - 1] / std::pow(8.0, i - 1);
    };
    return {"ArrudaBoyce", "1e5 4e5",
            [=](const Stretches& l) {
                const double J = jacobian(l), lnJ = std::log(J), ib = std::pow(J, -2.0 / 3) * firstInvariant(l);
                double w = 0;
                for (int i = 1; i <= 5; ++i)
                    w += coefficient(i) * (std::pow(ib, i) - std::pow(3.0, i));
                return mu * w + 0.5 * k0 * lnJ * lnJ;
            },
            [=](const Stretches& l) {
                const double J = jacobian(l), I1 = firstInvariant(l), ib = std::pow(J, -2.0 / 3) * I1;
                double slope = 0; // dW/dIb / mu
                for (int i = 1; i <= 5; ++i)
                    slope += i * coefficient(i) * std::pow(ib, i - 1);
                Stretches t;
                for (int k = 0; k < 3; ++k)
                    t[k] = mu * slope * std::pow(J, -2.0 / 3) * (2 * l[k] * l[k] - 2 * I1 / 3) + k0 * std::log(J);
                return t;
            },
            "StandardTetrahedralFEMForceField"};
}

const std::vector<Analytic>& materials() {
    static const std::vector<Analytic> m = {neoHookean(1e5, 4e5), mooneyRivlin(4e4, 1e4, 1e6),
                                            stVenantKirchhoff(1e5, 4e5), arrudaBoyce(1e5, 4e5)};
    return m;
}

/// The lateral stretch t with tau_2(lambda, t, t) = 0, by bisection on a
/// bracket where tau_2 changes sign (tau_2 < 0 for a thin bar, > 0 for a fat one).
double lateralStretch(const Analytic& m, double lambda) {
    const auto tau2 = [&](double t) {
        return m.kirchhoff({lambda, t, t})[1];
    };
    double lo = 0.2, hi = 2.0;
    EXPECT_LT(tau2(lo), 0);
    EXPECT_GT(tau2(hi), 0);
    while (hi - lo > 1e-15) {
        const double mid = 0.5 * (lo + hi);
        (tau2(mid) < 0 ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}

constexpr double side = 0.02; // L (m)
constexpr int cells = 3;      // per side: 64 points, 162 tetrahedra

/// The cube scene: rest mesh, the face x = L moved to lambda L, symmetry planes.
std::string cubeScene(const Analytic& m, const test::TetBox& block, double lambda) {
    std::vector<Vec3> start = block.points;
    std::ostringstream faces[4]; // x = 0, y = 0, z = 0, x = L
    for (std::size_t p = 0; p < start.size(); ++p) {
        const Vec3& x = block.points[p];
        if (x.x() == 0)
            faces[0] << p << ' ';
        if (x.y() == 0)
            faces[1] << p << ' ';
        if (x.z() == 0)
            faces[2] << p << ' ';
        if (x.x() == side) {
            faces[3] << p << ' ';
            start[p].x() = lambda * side;
        }
    }
    std::ostringstream s;
    s << R"(<Node name="root" gravity="0 0 0">
  <NewtonRaphsonSolver name="newton" maxNbIterationsNewton="60" absoluteResidualStoppingThreshold="1e-12"
                       relativeInitialStoppingThreshold="1e-13"/>
  <StaticSolver newtonSolver="@newton"/>
  <SparseLDLSolver/>
  <MeshTopology name="mesh" position=")"
      << test::TetBox::text(block.points) << R"(" tetrahedra=")" << block.tetrahedraText() << R"("/>
  <MechanicalObject name="dofs" rest_position="@mesh.position" position=")"
      << test::TetBox::text(start) << R"("/>
  <)" << m.tag
      << R"( name="fem" materialName=")" << m.name << R"(" ParameterSet=")" << m.parameterSet << R"("/>
  <PartialFixedProjectiveConstraint name="symmetryX" fixedDirections="1 0 0" indices=")"
      << faces[0].str() << R"("/>
  <PartialFixedProjectiveConstraint name="symmetryY" fixedDirections="0 1 0" indices=")"
      << faces[1].str() << R"("/>
  <PartialFixedProjectiveConstraint name="symmetryZ" fixedDirections="0 0 1" indices=")"
      << faces[2].str() << R"("/>
  <PartialFixedProjectiveConstraint name="grip" fixedDirections="1 0 0" indices=")"
      << faces[3].str() << R"("/>
</Node>)";
    return s.str();
}

// The hand derivations above, against central differences of W.
TEST(HyperelasticStretch, HandDerivedStressesAreTheEnergyDerivatives) {
    const Stretches at{1.37, 0.81, 0.93};
    for (const Analytic& m : materials()) {
        SCOPED_TRACE(m.name);
        const Stretches tau = m.kirchhoff(at);
        for (int i = 0; i < 3; ++i) {
            const double h = 1e-6;
            Stretches up = at, down = at;
            up[i] += h;
            down[i] -= h;
            const double fd = at[i] * (m.energy(up) - m.energy(down)) / (2 * h);
            EXPECT_NEAR(tau[i], fd, 1e-7 * std::abs(m.kirchhoff({1.5, 1, 1})[0])) << "direction " << i;
        }
    }
}

TEST(HyperelasticStretch, CubeMatchesClosedFormForEveryMaterial) {
    const test::TetBox block = test::tetBox(cells, cells, cells, Vec3::Constant(side));
    for (const Analytic& m : materials())
        for (const double lambda : {1.3, 1.5, 0.8}) {
            SCOPED_TRACE(std::string(m.name) + " at lambda " + std::to_string(lambda));
            const double t = lateralStretch(m, lambda);
            const double sigma = m.kirchhoff({lambda, t, t})[0] / (lambda * t * t);

            auto sim = test::makeSimulation(cubeScene(m, block, lambda));
            sim->step();
            const auto& x = test::componentAt<MechanicalObject3>(*sim, "/dofs").d_position.value();

            // Every point at F X: the lateral stretch, measured on each point off the planes.
            double worstStretch = 0, worstAxial = 0;
            for (std::size_t p = 0; p < x.size(); ++p) {
                const Vec3& X = block.points[p];
                worstAxial = std::max(worstAxial, std::abs(x[p].x() - lambda * X.x()) / side);
                for (int a : {1, 2})
                    if (X[a] > 0)
                        worstStretch = std::max(worstStretch, std::abs(x[p][a] / X[a] - t) / t);
            }
            // The reaction on the face x = L: minus the elastic force on its points.
            MechanicalSystem& system = test::firstSystem(*sim);
            Configuration q;
            DofVector v;
            system.gather(q, v);
            DofVector f = DofVector::Zero(system.dofCount());
            ASSERT_EQ(system.forceFields.size(), 1u);
            system.forceFields.front()->addForce(q, f);
            double reaction = 0;
            for (std::size_t p = 0; p < x.size(); ++p)
                if (block.points[p].x() == side)
                    reaction -= f[3 * static_cast<int>(p)];
            // Equilibrium: no force left on the free DOFs. (MooneyRivlin at 1.3
            // once stopped at a 10 N residual: NewtonMinimizer took a negative
            // decrement, from an indefinite factor, for round-off.)
            double residual = 0;
            for (int d = 0; d < system.dofCount(); ++d)
                if (system.dofMap().isFree(d))
                    residual = std::max(residual, std::abs(f[d]));
            const double tFem = x[block.node(0, cells, 0)].y() / side;
            const double sigmaFem = reaction / (tFem * side * tFem * side);
            const double stressError = std::abs(sigmaFem - sigma) / std::abs(sigma);
            std::printf("%-17s lambda %.1f: t %.9f (FEM %.9f, worst point %.1e), sigma_11 %.6e Pa (FEM %.6e, "
                        "error %.1e), residual %.1e N, %ld Newton iterations\n",
                        m.name, lambda, t, tFem, worstStretch, sigma, sigmaFem, stressError, residual,
                        sim->statistics().newtonIterations);
            EXPECT_LT(worstStretch, 1e-6);
            EXPECT_LT(worstAxial, 1e-6);
            EXPECT_LT(residual, 1e-6 * std::abs(reaction));
            EXPECT_LT(stressError, 1e-6);
        }
}

} // namespace
} // namespace flexgraph
