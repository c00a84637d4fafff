// TetrahedronDiffusionFEMForceField<Vec1d> and MeshMatrixMass<Vec1,Vec3>:
// the derivative harness, no flux in a uniform field (K 1 = 0), one
// tetrahedron's K against its closed form (isotropic and anisotropic), steady
// conduction through a bar (the linear profile is exact: a patch test), and
// the decay of the first mode sin(pi x / L) of the heat equation against
// exp(-D pi^2 t / (rho L^2)), with the consistent P1 mass, and a step of the
// scene's kind (an end heated by LinearMovementProjectiveConstraint<Vec1>)
// that allocates nothing.

#include <cmath>
#include <cstdio>
#include <string>

#include <Eigen/Cholesky>
#include <gtest/gtest.h>

#include "framework/linalg/MatrixAccumulator.h"
#include "framework/testing/ForceFieldChecker.h"

#include "support/AllocationCounter.h"
#include "support/TestScene.h"
#include "support/TetBox.h"

namespace flexgraph {
namespace {

/// The field's node is a child of the geometry's, as in SOFA's scene: the
/// Vec3 state tagged "meca" holds the mesh, the Vec1 state the values.
std::string scene(const test::TetBox& box, const std::string& values, const std::string& fieldComponents,
                  const std::string& solver = "<StaticSolver/> <SparseLDLSolver/>") {
    return R"(<Node name="root" gravity="0 0 0">
  <MeshTopology name="mesh" tetrahedra=")" +
           box.tetrahedraText() + R"("/>
  <MechanicalObject name="geometry" tags="meca" position=")" +
           box.positionText() + R"("/>
  <Node name="heat">
    )" + solver +
           R"(
    <MechanicalObject name="u" template="Vec1" position=")" +
           values + R"("/>
    )" + fieldComponents +
           R"(
  </Node>
</Node>)";
}

template <class F>
std::string valuesOf(const test::TetBox& box, F value) {
    std::string s;
    char buffer[40];
    for (const Vec3& x : box.points) {
        std::snprintf(buffer, sizeof buffer, "%.17g ", value(x));
        s += buffer;
    }
    return s;
}

const ForceField& diffusionOf(const MechanicalSystem& system) {
    for (const ForceField* f : system.forceFields)
        if (f->tag() == "TetrahedronDiffusionFEMForceField")
            return *f;
    throw std::runtime_error("no diffusion force field");
}

Eigen::MatrixXd stiffnessOf(const ForceField& f, const MechanicalSystem& system, const Configuration& q) {
    DenseAccumulator k(system.dofCount());
    f.addStiffness(q, k, 1.0);
    return k.matrix;
}

constexpr const char* diffusion = R"(<TetrahedronDiffusionFEMForceField name="diffusion" topology="@../mesh")";

TEST(TetrahedronDiffusion, DerivativesMatchFiniteDifferences) {
    const test::TetBox box = test::tetBox(2, 1, 1, Vec3(0.2, 0.1, 0.1));
    std::string perTetrahedron, directions;
    for (std::size_t e = 0; e < box.tetrahedra.size(); ++e) {
        perTetrahedron += std::to_string(1.0 + 0.25 * static_cast<double>(e)) + " ";
        directions += e % 2 ? "0 0.6 0.8  " : "1 0 0  ";
    }
    for (const std::string& extra : {std::string(" constantDiffusionCoefficient=\"40\""),
                                     " tetraDiffusionCoefficient=\"" + perTetrahedron +
                                         "\" anisotropyRatio=\"4\" transverseAnisotropyArray=\"" + directions + "\""}) {
        SCOPED_TRACE(extra);
        auto sim = test::makeSimulation(
            scene(box, valuesOf(box, [](const Vec3& x) { return 300 + 20 * x.x(); }), diffusion + extra + "/>"));
        MechanicalSystem& system = test::firstSystem(*sim);
        Configuration q;
        DofVector v;
        system.gather(q, v);
        for (unsigned seed = 1; seed <= 3; ++seed) {
            const testing::DerivativeCheck r =
                testing::checkForceField(diffusionOf(system), system, testing::perturbed(system, q, 5.0, seed));
            EXPECT_TRUE(r.passed) << "force " << r.forceError << ", stiffness " << r.stiffnessError << " at "
                                  << r.worst;
        }
    }
}

TEST(TetrahedronDiffusion, UniformFieldCarriesNoFlux) {
    const test::TetBox box = test::tetBox(3, 2, 2, Vec3(0.3, 0.2, 0.2));
    auto sim = test::makeSimulation(scene(box, valuesOf(box, [](const Vec3&) { return 293.15; }),
                                          diffusion + std::string(" constantDiffusionCoefficient=\"1500\"/>")));
    MechanicalSystem& system = test::firstSystem(*sim);
    Configuration q;
    DofVector v;
    system.gather(q, v);
    const ForceField& field = diffusionOf(system);
    DofVector f = DofVector::Zero(system.dofCount());
    field.addForce(q, f);
    const Eigen::MatrixXd K = stiffnessOf(field, system, q);
    // Against the size of one row's terms times the field: K's diagonal times 293 K.
    const double scale = K.diagonal().maxCoeff() * 293.15;
    EXPECT_LT(f.lpNorm<Eigen::Infinity>(), 1e-12 * scale);
    EXPECT_LT(std::abs(field.energy(q)), 1e-12 * scale * 293.15);
    EXPECT_LT((K * Eigen::VectorXd::Ones(K.rows())).lpNorm<Eigen::Infinity>(), 1e-13 * K.diagonal().maxCoeff());
    EXPECT_LT((K - K.transpose()).norm(), 1e-15 * K.norm());
}

// The corner tetrahedron (0,0,0), (a,0,0), (0,a,0), (0,0,a): V = a^3/6,
// gradients (-1,-1,-1)/a, e_x/a, e_y/a, e_z/a, so K = D a/6 [3 -1 -1 -1; -1 1 0
// 0; -1 0 1 0; -1 0 0 1]; with r along x, A = diag(r, 1, 1) and K = D a/6
// [r+2 -r -1 -1; -r r 0 0; -1 0 1 0; -1 0 0 1].
TEST(TetrahedronDiffusion, SingleTetrahedronClosedForm) {
    const double a = 0.3, D = 7.0, r = 2.5;
    test::TetBox tet;
    tet.points = {Vec3(0, 0, 0), Vec3(a, 0, 0), Vec3(0, a, 0), Vec3(0, 0, a)};
    tet.tetrahedra = {{0, 1, 2, 3}};
    Eigen::Matrix4d isotropic, anisotropic;
    isotropic << 3, -1, -1, -1, -1, 1, 0, 0, -1, 0, 1, 0, -1, 0, 0, 1;
    anisotropic << r + 2, -r, -1, -1, -r, r, 0, 0, -1, 0, 1, 0, -1, 0, 0, 1;
    for (const bool along : {false, true}) {
        const std::string extra = along ? " anisotropyRatio=\"2.5\" transverseAnisotropyArray=\"1 0 0\"" : "";
        auto sim = test::makeSimulation(
            scene(tet, "1 2 3 4", diffusion + std::string(" constantDiffusionCoefficient=\"7\"") + extra + "/>"));
        MechanicalSystem& system = test::firstSystem(*sim);
        Configuration q;
        DofVector v;
        system.gather(q, v);
        const Eigen::MatrixXd K = stiffnessOf(diffusionOf(system), system, q);
        const Eigen::Matrix4d expected = D * a / 6 * (along ? anisotropic : isotropic);
        EXPECT_LT((K - expected).norm(), 1e-14 * expected.norm()) << K;
        const Eigen::Vector4d u(1, 2, 3, 4);
        EXPECT_NEAR(diffusionOf(system).energy(q), 0.5 * u.dot(expected * u), 1e-14 * u.dot(expected * u));
    }
}

// u = 0 at x = 0 and u = 1 at x = L, insulated elsewhere: the exact solution
// u = x / L is linear, so P1 elements hold it at every node to round-off.
TEST(TetrahedronDiffusion, SteadyConductionThroughABarIsLinear) {
    const double L = 0.5;
    const test::TetBox box = test::tetBox(10, 2, 2, Vec3(L, 0.1, 0.08));
    std::string ends;
    for (int i : box.pointsOn(0, 0.0))
        ends += std::to_string(i) + " ";
    for (int i : box.pointsOn(0, L))
        ends += std::to_string(i) + " ";
    auto sim =
        test::makeSimulation(scene(box, valuesOf(box, [&](const Vec3& x) { return x.x() == L ? 1.0 : 0.0; }),
                                   diffusion + std::string(" constantDiffusionCoefficient=\"45\"/>") +
                                       R"(<FixedProjectiveConstraint template="Vec1" indices=")" + ends + R"("/>)"));
    sim->step();
    const auto& u = test::componentAt<MechanicalState>(*sim, "/root/heat/u");
    const std::vector<Vec3> values = u.centers();
    double worst = 0;
    for (std::size_t i = 0; i < values.size(); ++i)
        worst = std::max(worst, std::abs(values[i].x() - box.points[i].x() / L));
    std::printf("steady bar: largest |u - x/L| = %.3g over %zu nodes\n", worst, values.size());
    EXPECT_LT(worst, 1e-12);
}

/// Backward Euler on the free DOFs, (M + h K) u_n+1 = M u_n: the scheme of
/// SOFA's EulerImplicitSolver firstOrder="1" for this linear problem.
Eigen::VectorXd implicitEuler(const Eigen::MatrixXd& M, const Eigen::MatrixXd& K, Eigen::VectorXd u, double h,
                              int steps) {
    const Eigen::LDLT<Eigen::MatrixXd> step(M + h * K);
    for (int n = 0; n < steps; ++n)
        u = step.solve(M * u);
    return u;
}

/// The heat problem restricted to the nodes `free`: K and M (the assembled
/// diffusion and capacity at the start) and the start values mode(x).
struct FreeProblem {
    Eigen::MatrixXd K, M;
    Eigen::VectorXd u0;
};

template <class Mode>
FreeProblem freeProblem(Simulation& sim, const test::TetBox& box, const std::vector<int>& free, Mode mode) {
    MechanicalSystem& system = test::firstSystem(sim);
    Configuration q;
    DofVector v;
    system.gather(q, v);
    const Eigen::MatrixXd K = stiffnessOf(diffusionOf(system), system, q);
    DenseAccumulator m(system.dofCount());
    system.masses.front()->addMassMatrix(q, m, 1.0);
    const int n = static_cast<int>(free.size());
    FreeProblem p{Eigen::MatrixXd(n, n), Eigen::MatrixXd(n, n), Eigen::VectorXd(n)};
    for (int a = 0; a < n; ++a) {
        p.u0[a] = mode(box.points[free[a]]);
        for (int b = 0; b < n; ++b) {
            p.K(a, b) = K(free[a], free[b]);
            p.M(a, b) = m.matrix(free[a], free[b]);
        }
    }
    return p;
}

/// The nodes with 0 < x < L (the ends x = 0 and x = L stay at 0).
std::vector<int> interiorNodes(const test::TetBox& box, double L) {
    std::vector<int> free;
    for (std::size_t i = 0; i < box.points.size(); ++i)
        if (box.points[i].x() > 1e-12 && box.points[i].x() < L - 1e-12)
            free.push_back(static_cast<int>(i));
    return free;
}

// The first mode of the heat equation rho du/dt = D u'' on [0, L], u(0) =
// u(L) = 0, decays as exp(-lambda t), lambda = D pi^2 / (rho L^2). Errors: P1
// in space (the Rayleigh quotient with the consistent mass overestimates
// lambda by about (pi h/L)^2 / 12) and backward Euler in time (n (h lambda)^2 / 2).
TEST(TetrahedronDiffusion, FirstModeDecaysAsTheHeatEquation) {
    const double L = 1.0, D = 2.0, rho = 3.0, pi = std::acos(-1.0);
    const double lambda = D * pi * pi / (rho * L * L);
    const test::TetBox box = test::tetBox(40, 1, 1, Vec3(L, 0.05, 0.05));
    const auto mode = [&](const Vec3& x) {
        return std::sin(pi * x.x() / L);
    };
    auto sim = test::makeSimulation(
        scene(box, valuesOf(box, mode),
              diffusion + std::string(" constantDiffusionCoefficient=\"2\"/>") +
                  R"(<MeshMatrixMass name="capacity" template="Vec1,Vec3" massDensity="3" topology="@../mesh"
                     geometryState="@../geometry"/>)"));
    const FreeProblem p = freeProblem(*sim, box, interiorNodes(box, L), mode);
    const Eigen::MatrixXd &Kf = p.K, &Mf = p.M;
    const Eigen::VectorXd& u0 = p.u0;
    const double rayleigh = u0.dot(Kf * u0) / u0.dot(Mf * u0);
    const double t = 0.1, h = 1e-4;
    const int steps = static_cast<int>(std::lround(t / h));
    const Eigen::VectorXd u = implicitEuler(Mf, Kf, u0, h, steps);
    const double amplitude = u.dot(Mf * u0) / u0.dot(Mf * u0); // projection on the initial mode
    const double exact = std::exp(-lambda * t);
    std::printf("first mode: lambda %.6g, Rayleigh quotient %.6g (%.3g %%); amplitude at t = %.2g s: %.6g, exact "
                "%.6g (%.3g %%)\n",
                lambda, rayleigh, 100 * (rayleigh / lambda - 1), t, amplitude, exact, 100 * (amplitude / exact - 1));
    EXPECT_NEAR(rayleigh / lambda, 1.0, 1e-3);
    EXPECT_NEAR(amplitude / exact, 1.0, 1e-3);
}

// EulerImplicitSolver firstOrder="1" on the same mode: each step minimises
// 1/(2h) |u - u0|_M^2 + 1/2 u.K u, that is (M + h K) u = M u0, the dense
// backward Euler above, to the Newton tolerance. The Rayleigh fields SOFA's
// scene sets have no effect in the first-order scheme (a notice says so).
TEST(TetrahedronDiffusion, EulerImplicitFirstOrderIsBackwardEulerOfTheHeatEquation) {
    const double L = 1.0, pi = std::acos(-1.0), h = 1e-4;
    const int steps = 200;
    const test::TetBox box = test::tetBox(40, 1, 1, Vec3(L, 0.05, 0.05));
    const auto mode = [&](const Vec3& x) {
        return std::sin(pi * x.x() / L);
    };
    const std::vector<int> free = interiorNodes(box, L);
    std::string ends;
    for (std::size_t i = 0, k = 0; i < box.points.size(); ++i) {
        if (k < free.size() && free[k] == static_cast<int>(i))
            ++k;
        else
            ends += std::to_string(i) + " ";
    }
    const std::string components =
        diffusion + std::string(" constantDiffusionCoefficient=\"2\"/>") +
        R"(<MeshMatrixMass name="capacity" template="Vec1,Vec3" massDensity="3" topology="@../mesh"
                     geometryState="@../geometry"/>
           <FixedProjectiveConstraint template="Vec1" indices=")" +
        ends + R"("/>)";
    std::string xml = scene(box, valuesOf(box, mode), components,
                            R"(<EulerImplicitSolver firstOrder="1" rayleighMass="0.1" rayleighStiffness="0.1"/>
                               <SparseLDLSolver/>)");
    xml.replace(xml.find(R"(gravity="0 0 0")"), 15, R"(gravity="0 0 0" dt="1e-4")");
    auto sim = test::makeSimulation(xml);
    const FreeProblem p = freeProblem(*sim, box, free, mode);
    const Eigen::VectorXd expected = implicitEuler(p.M, p.K, p.u0, h, steps);
    const int n = static_cast<int>(free.size());
    for (int k = 0; k < steps; ++k)
        sim->step();
    const std::vector<Vec3> u = test::componentAt<MechanicalState>(*sim, "/root/heat/u").centers();
    double worst = 0;
    for (int a = 0; a < n; ++a)
        worst = std::max(worst, std::abs(u[free[a]].x() - expected[a]));
    std::printf("first order, %d steps: largest |u - backward Euler| = %.3g (amplitude %.6g); %ld Newton "
                "iterations\n",
                steps, worst, expected.maxCoeff(), sim->statistics().newtonIterations);
    EXPECT_LT(worst, 1e-9);
    EXPECT_LT(expected.maxCoeff(), 0.99); // the mode has decayed
}

// The P1 mass of a Vec1 field: its entries sum to rho V, lumped or consistent,
// and a uniform rate u' = w has kinetic energy 1/2 rho V w^2 either way.
// Without geometryState the geometry is the state in the topology's context
// (SOFA's default): the same matrix.
TEST(TetrahedronDiffusion, ScalarMeshMatrixMassHoldsTheCapacity) {
    const Vec3 size(0.4, 0.2, 0.1);
    const double rho = 4.2e6, volume = size.prod(), w = 0.3;
    const test::TetBox box = test::tetBox(4, 2, 1, size);
    for (const char* lumping : {"false", "true"}) {
        SCOPED_TRACE(lumping);
        auto sim = test::makeSimulation(scene(
            box, valuesOf(box, [](const Vec3& x) { return x.y(); }),
            std::string(R"(<MeshMatrixMass template="Vec1,Vec3" massDensity="4.2e6" geometryState="@../geometry" )") +
                "topology=\"@../mesh\" lumping=\"" + lumping + "\"/>"));
        MechanicalSystem& system = test::firstSystem(*sim);
        Configuration q;
        DofVector v;
        system.gather(q, v);
        DenseAccumulator m(system.dofCount());
        system.masses.front()->addMassMatrix(q, m, 1.0);
        EXPECT_NEAR(m.matrix.sum(), rho * volume, 1e-12 * rho * volume);
        EXPECT_LT((m.matrix - m.matrix.transpose()).norm(), 1e-15 * m.matrix.norm());
        const DofVector uniform = DofVector::Constant(system.dofCount(), w);
        EXPECT_NEAR(system.masses.front()->kineticEnergy(q, uniform), 0.5 * rho * volume * w * w,
                    1e-12 * rho * volume * w * w);

        auto fromContext = test::makeSimulation(
            scene(box, valuesOf(box, [](const Vec3& x) { return x.y(); }),
                  std::string(R"(<MeshMatrixMass template="Vec1,Vec3" massDensity="4.2e6" topology="@../mesh" )") +
                      "lumping=\"" + lumping + "\"/>"));
        MechanicalSystem& other = test::firstSystem(*fromContext);
        DenseAccumulator m2(other.dofCount());
        other.masses.front()->addMassMatrix(q, m2, 1.0);
        EXPECT_EQ(m2.matrix, m.matrix);
    }
}

// The SOFA scene's arrangement, a Vec1 field under EulerImplicitSolver with a
// consistent capacity and one end's value driven in time, steps without
// allocating, and heat flows in from the driven end.
TEST(TetrahedronDiffusion, NoAllocationInATimeStep) {
    const test::TetBox box = test::tetBox(6, 2, 2, Vec3(0.3, 0.1, 0.1));
    std::string hot;
    for (int i : box.pointsOn(0, 0.0))
        hot += std::to_string(i) + " ";
    auto sim = test::makeSimulation(
        scene(box, valuesOf(box, [](const Vec3&) { return 0.0; }),
              diffusion + std::string(" constantDiffusionCoefficient=\"1500\"/>") +
                  R"(<MeshMatrixMass template="Vec1,Vec3" massDensity="1" topology="@../mesh"
                     geometryState="@../geometry"/>
                   <LinearMovementProjectiveConstraint template="Vec1" keyTimes="0 0.01" movements="0 1"
                     indices=")" +
                  hot + R"("/>)",
              R"(<EulerImplicitSolver rayleighMass="0.1" rayleighStiffness="0.1"/> <CholmodSolver/>)"));
    EXPECT_EQ(test::allocationsDuringSteps(*sim, 20), 0);
    const std::vector<Vec3> u = test::componentAt<MechanicalState>(*sim, "/root/heat/u").centers();
    EXPECT_GT(u[box.node(1, 1, 1)].x(), 0.0);
}

} // namespace
} // namespace flexgraph
