// HexahedronCompositeFEMForceFieldAndMass: the harmonic condensation of a
// heterogeneous hexahedron (components/fem/HarmonicCondensation.h) against
// references (docs/verification.md, "Composite hexahedra"):
//   rigid motions   carry no energy;
//   affine fields   the condensed and the trilinear element agree on a
//                   homogeneous cell (both reproduce them exactly);
//   energy bound    the harmonic field has the least energy among fields with
//                   the trilinear boundary values: U^T K U never exceeds the
//                   trilinear condensation's (NonUniformHexahedron...);
//   layers          a cell of two materials in parallel with the pull gives
//                   the rule of mixtures exactly; in series it lies between
//                   the series (Reuss) and the parallel (Voigt) values, and
//                   nearer Reuss, the exact value, than the trilinear cell;
//   derivatives     force and stiffness against finite differences of the
//                   energy, rigid motions free of energy, no allocation in a
//                   step, on two cells holding a stiff inclusion;
//   the mapping     HexahedronCompositeFEMMapping: forces and stiffnesses on
//                   mapped points against finite differences of their energy
//                   through it (J and the geometric stiffness), exact rigid
//                   motion of the mapped points;
//   bars            four coarse cells of layered material under an end load,
//                   and a homogeneous cantilever under a tip load, against
//                   the fully resolved fine model (and the closed form): a
//                   conforming Galerkin model, stiffer than the fine one, and
//                   nearer to it than the non-uniform (trilinear) cells.

#include <cmath>
#include <cstdio>
#include <functional>
#include <random>
#include <sstream>

#include <Eigen/Geometry>
#include <gtest/gtest.h>

#include "components/fem/HarmonicCondensation.h"
#include "components/fem/HexahedronSubcells.h"
#include "components/state/MechanicalObject.h"
#include "framework/mechanics/MappedForceField.h"
#include "framework/testing/ForceFieldChecker.h"

#include "support/AllocationCounter.h"
#include "support/MappedConfiguration.h"
#include "support/TestScene.h"

namespace flexgraph {
namespace {

using fem::hex::Mat24;
using fem::hex::Mat8;
using fem::hex::Nodes;
using Vec24 = Eigen::Matrix<double, 24, 1>;
using Coefficient = std::function<double(const std::array<int, 3>&)>;

/// A box [0, a] x [0, b] x [0, c] in RegularGridTopology's corner order.
Nodes box(double a, double b, double c) {
    Nodes x;
    for (int k = 0; k < 8; ++k) {
        const Vec3 s = fem::hex::cornerSign(k);
        x.col(k) = Vec3((s[0] + 1) / 2 * a, (s[1] + 1) / 2 * b, (s[2] + 1) / 2 * c);
    }
    return x;
}

/// The trilinear condensation, sum_s c_s P^T K_s P (NonUniformHexahedronFEMForceFieldAndMass's).
Mat24 trilinearStiffness(const Nodes& corners, int level, const Coefficient& coefficient, double E, double nu) {
    Mat24 k = Mat24::Zero();
    const int side = 1 << level;
    for (int z = 0; z < side; ++z)
        for (int y = 0; y < side; ++y)
            for (int x = 0; x < side; ++x) {
                const Mat8 p = fem::hex::subCellInterpolation(level, {x, y, z});
                fem::hex::addCondensed(fem::hex::linearStiffness(fem::hex::subCellCorners(corners, p), E, nu), p,
                                       coefficient({x, y, z}), k);
            }
    return k;
}

/// Corner displacements of the field u(X) = A X + t.
Vec24 affineField(const Nodes& corners, const Mat3& a, const Vec3& t) {
    Vec24 u;
    for (int k = 0; k < 8; ++k)
        u.segment<3>(3 * k) = a * corners.col(k) + t;
    return u;
}

/// The spring constant of a cell pulled along x: its x = max corners move by
/// (d, 0, 0), the others stay; u^T K u = k d^2 (k = E_eff A / L).
double axialStiffness(const Mat24& k, double d) {
    Vec24 u = Vec24::Zero();
    for (int c = 0; c < 8; ++c)
        if (fem::hex::cornerSign(c)[0] > 0)
            u[3 * c] = d;
    return u.dot(k * u) / (d * d);
}

TEST(HexahedronComposite, RigidMotionsAffineFieldsAndTheEnergyBound) {
    const Nodes corners = box(0.8, 0.5, 0.6);
    const Coefficient inclusion = [](const std::array<int, 3>& s) {
        return (s[0] >= 1 && s[0] <= 2 && s[1] >= 1 && s[1] <= 2 && s[2] >= 1 && s[2] <= 2) ? 50.0 : 1.0;
    };
    const Coefficient uniform = [](const std::array<int, 3>&) {
        return 1.0;
    };
    for (const auto& [name, coefficient] : {std::pair{"uniform", uniform}, std::pair{"stiff inclusion", inclusion}}) {
        SCOPED_TRACE(name);
        const Mat24 k = fem::hex::harmonicStiffness(corners, 2, coefficient, 1000, 0.3);
        const Mat24 kt = trilinearStiffness(corners, 2, coefficient, 1000, 0.3);
        const double scale = k.cwiseAbs().maxCoeff();
        EXPECT_LT((k - k.transpose()).cwiseAbs().maxCoeff(), 1e-14 * scale);
        // rigid motions: translations and small rotations (their linear part, the skew matrices)
        for (int axis = 0; axis < 3; ++axis) {
            Mat3 skew = Mat3::Zero();
            skew((axis + 1) % 3, (axis + 2) % 3) = -1;
            skew((axis + 2) % 3, (axis + 1) % 3) = 1;
            EXPECT_LT((k * affineField(corners, skew, Vec3::Zero())).norm(), 1e-10 * scale);
            EXPECT_LT((k * affineField(corners, Mat3::Zero(), Vec3::Unit(axis))).norm(), 1e-10 * scale);
        }
        // the least energy: no corner motion does better with the trilinear field
        std::mt19937 random(7);
        std::uniform_real_distribution<double> d(-1, 1);
        double worstRatio = 0;
        for (int trial = 0; trial < 20; ++trial) {
            Vec24 u;
            for (int i = 0; i < 24; ++i)
                u[i] = d(random);
            const double harmonic = u.dot(k * u), trilinear = u.dot(kt * u);
            EXPECT_LE(harmonic, trilinear * (1 + 1e-12));
            worstRatio = std::max(worstRatio, harmonic / trilinear);
        }
        std::printf("%s: harmonic / trilinear energy of random corner motions at most %.6f\n", name, worstRatio);
        if (std::string(name) == "uniform") { // affine fields are exact in both
            Mat3 a;
            a << 0.01, 0.003, -0.002, 0.004, -0.006, 0.001, 0.002, 0.005, 0.008;
            const Vec24 u = affineField(corners, a, Vec3(0.1, 0.2, 0.3));
            EXPECT_NEAR(u.dot(k * u), u.dot(kt * u), 1e-12 * u.dot(kt * u));
        }
    }
}

TEST(HexahedronComposite, LayersInParallelAndInSeries) {
    const double E = 1000, e1 = 1, e2 = 9; // coefficients of the two halves
    const Nodes corners = box(1, 1, 1);
    const double voigt = E * (e1 + e2) / 2, reuss = E / ((1 / e1 + 1 / e2) / 2); // unit cube: k = E_eff
    std::printf("unit cube, halves of E and 9 E, nu = 0: parallel (Voigt) %.6f N/m, series (Reuss) %.6f N/m\n", voigt,
                reuss);
    for (int level = 1; level <= 3; ++level) {
        const int half = 1 << (level - 1);
        const Coefficient alongY = [&](const std::array<int, 3>& s) {
            return s[1] < half ? e1 : e2;
        };
        const Coefficient alongX = [&](const std::array<int, 3>& s) {
            return s[0] < half ? e1 : e2;
        };
        const double parallel = axialStiffness(fem::hex::harmonicStiffness(corners, level, alongY, E, 0), 1e-3);
        const double series = axialStiffness(fem::hex::harmonicStiffness(corners, level, alongX, E, 0), 1e-3);
        const double seriesTrilinear = axialStiffness(trilinearStiffness(corners, level, alongX, E, 0), 1e-3);
        std::printf("L = %d: parallel %.6f N/m; series %.6f N/m (trilinear %.6f)\n", level, parallel, series,
                    seriesTrilinear);
        EXPECT_NEAR(parallel, voigt, 1e-9 * voigt);
        EXPECT_GT(series, reuss);
        EXPECT_LT(series, seriesTrilinear);
        EXPECT_NEAR(seriesTrilinear, voigt, 1e-9 * voigt); // the trilinear field strains both halves alike
    }
}

// ---- bars of four coarse cells --------------------------------------------------

/// An axis-aligned box as an OBJ of 12 outward triangles in `folder`.
std::string writeBox(const std::string& folder, const std::string& name, const Vec3& lo, const Vec3& hi) {
    std::ostringstream obj;
    obj.precision(17);
    for (int k = 0; k < 8; ++k)
        obj << "v " << ((k & 1) ? hi.x() : lo.x()) << " " << ((k & 2) ? hi.y() : lo.y()) << " "
            << ((k & 4) ? hi.z() : lo.z()) << "\n";
    obj << "f 1 3 4\nf 1 4 2\nf 5 6 8\nf 5 8 7\nf 1 2 6\nf 1 6 5\nf 3 7 8\nf 3 8 4\nf 1 5 7\nf 1 7 3\nf 2 4 8\n"
           "f 2 8 6\n";
    const std::string path = folder + "/" + name + ".obj";
    test::writeFile(path, obj.str());
    return path;
}

/// The bar [0, 4] x [0, 1] x [0, 1] m, the x = 0 end fixed, a total force
/// `load` (N) on the x = 4 end as a uniform traction; results are the mean
/// displacement of the end face's four corners.
struct Bar {
    std::string regions, stiffnessCoefs, massCoefs;
    double poisson = 0;
    Vec3 load = Vec3::Zero();

    /// The coarse model: 4 cells of `tag`; nodes x slowest, so x = 0 is 0-3 and x = 4 is 16-19.
    Vec3 coarse(const std::string& tag, int level, const std::string& extra = "") const {
        std::ostringstream force;
        force.precision(17);
        force << load.x() << " " << load.y() << " " << load.z();
        auto sim = test::makeSimulation(R"(<Node name="root" gravity="0 0 0">
  <StaticSolver/> <SparseLDLSolver/>
  <SparseGridMultipleTopology name="grid" n="5 2 2" min="0 0 0" max="4 1 1" nbVirtualFinerLevels=")" +
                                        std::to_string(level) + R"(" finestConnectivity="false" fillWeighted="false"
      fileTopologies=")" + regions + "\" stiffnessCoefs=\"" +
                                        stiffnessCoefs + "\" massCoefs=\"" + massCoefs + R"("/>
  <MechanicalObject name="dofs"/>
  <)" + tag + " nbVirtualFinerLevels=\"" +
                                        std::to_string(level) + "\" youngModulus=\"1000\" poissonRatio=\"" +
                                        std::to_string(poisson) + "\" method=\"small\" density=\"1\" " + extra + R"(/>
  <FixedProjectiveConstraint indices="0 1 2 3"/>
  <ConstantForceField indices="16 17 18 19" totalForce=")" +
                                        force.str() + R"("/>
</Node>)");
        sim->step();
        const std::vector<Vec3>& x = test::componentAt<MechanicalObject3>(*sim, "/dofs").d_position.value();
        const std::vector<Vec3>& x0 = test::componentAt<MechanicalObject3>(*sim, "/dofs").d_restPosition.value();
        Vec3 end = Vec3::Zero();
        for (int n = 16; n < 20; ++n)
            end += (x[std::size_t(n)] - x0[std::size_t(n)]) / 4;
        return end;
    }

    /// The fully resolved model: a regular grid of 2^L cells per metre, cell
    /// (i, j, k) of modulus 1000 youngOf(i, j, k) (i along x, per metre).
    Vec3 fine(int level, const std::function<double(int, int, int)>& youngOf) const {
        const int perMetre = 1 << level, nx = 4 * perMetre, ny = perMetre, nodesX = nx + 1, nodesY = ny + 1;
        std::ostringstream young, forces;
        forces.precision(17);
        for (int k = 0; k < ny; ++k)
            for (int j = 0; j < ny; ++j)
                for (int i = 0; i < nx; ++i)
                    young << 1000 * youngOf(i, j, k) << " ";
        std::string fixed, loaded;
        const auto weight = [&](int j) {
            return (j == 0 || j == ny ? 0.5 : 1.0) / ny;
        }; // a uniform traction
        for (int k = 0; k < nodesY; ++k)
            for (int j = 0; j < nodesY; ++j) {
                fixed += std::to_string(nodesX * (j + nodesY * k)) + " ";
                loaded += std::to_string(nx + nodesX * (j + nodesY * k)) + " ";
                const Vec3 f = load * weight(j) * weight(k);
                forces << f.x() << " " << f.y() << " " << f.z() << "  ";
            }
        auto sim =
            test::makeSimulation(R"(<Node name="root" gravity="0 0 0">
  <StaticSolver/> <SparseLDLSolver/>
  <RegularGridTopology name="grid" n=")" +
                                 std::to_string(nodesX) + " " + std::to_string(nodesY) + " " + std::to_string(nodesY) +
                                 R"(" min="0 0 0" max="4 1 1"/>
  <MechanicalObject name="dofs"/>
  <HexahedronFEMForceField youngModulus=")" +
                                 young.str() + "\" poissonRatio=\"" + std::to_string(poisson) + R"(" method="small"/>
  <FixedProjectiveConstraint indices=")" +
                                 fixed +
                                 R"("/>
  <ConstantForceField indices=")" +
                                 loaded + "\" forces=\"" + forces.str() + R"("/>
</Node>)");
        sim->step();
        const std::vector<Vec3>& x = test::componentAt<MechanicalObject3>(*sim, "/dofs").d_position.value();
        const std::vector<Vec3>& x0 = test::componentAt<MechanicalObject3>(*sim, "/dofs").d_restPosition.value();
        Vec3 end = Vec3::Zero();
        for (int k : {0, ny})
            for (int j : {0, ny}) {
                const std::size_t n = std::size_t(nx + nodesX * (j + nodesY * k));
                end += (x[n] - x0[n]) / 4;
            }
        return end;
    }
};

// Each metre of the bar half soft (E) and half stiff (9 E) along x, nu = 0,
// pulled by 2 N: u = F / E (2 x 0.5 / 1 + 2 ... ) = F / E sum L_i / c_i exactly.
TEST(HexahedronComposite, LayeredBarAgainstTheFineModel) {
    const std::string folder = test::temporaryFolder("composite-bar");
    Bar bar;
    bar.regions = writeBox(folder, "bar", Vec3(0.02, 0.02, 0.02), Vec3(3.98, 0.98, 0.98));
    for (int c = 0; c < 4; ++c)
        bar.regions +=
            " " + writeBox(folder, "stiff" + std::to_string(c), Vec3(c + 0.52, 0.01, 0.01), Vec3(c + 0.98, 0.99, 0.99));
    bar.stiffnessCoefs = "1 9 9 9 9";
    bar.massCoefs = "1 1 1 1 1";
    bar.load = Vec3(2, 0, 0);
    const double exact = 2.0 / 1000 * 4 * (0.5 / 1 + 0.5 / 9);
    for (int level = 1; level <= 2; ++level) {
        const int perMetre = 1 << level;
        const double fine =
            bar.fine(level, [&](int i, int, int) { return i % perMetre < perMetre / 2 ? 1.0 : 9.0; }).x();
        const double composite = bar.coarse("HexahedronCompositeFEMForceFieldAndMass", level).x();
        const double nonUniform = bar.coarse("NonUniformHexahedronFEMForceFieldAndMass", level).x();
        std::printf("layered bar, L = %d: end displacement fine %.9e, composite %.9e, non-uniform %.9e m (closed "
                    "form %.9e)\n",
                    level, fine, composite, nonUniform, exact);
        EXPECT_NEAR(fine, exact, 1e-10 * exact); // nu = 0: the fine model is exact
        EXPECT_LT(composite, fine);              // a conforming Galerkin model is stiffer than the fine one
        EXPECT_GT(composite, nonUniform);
    }
}

// A homogeneous cantilever, nu = 0.3, 0.01 N across at the tip: the trilinear
// cells lock in bending; the condensed ones bend as the fine lattice inside.
TEST(HexahedronComposite, HomogeneousCantileverAgainstTheFineModel) {
    const std::string folder = test::temporaryFolder("composite-cantilever");
    Bar bar;
    bar.regions = writeBox(folder, "bar", Vec3(0.02, 0.02, 0.02), Vec3(3.98, 0.98, 0.98));
    bar.stiffnessCoefs = "1";
    bar.massCoefs = "1";
    bar.poisson = 0.3;
    bar.load = Vec3(0, 0, 0.01);
    for (int level = 1; level <= 2; ++level) {
        const double fine = bar.fine(level, [](int, int, int) { return 1.0; }).z();
        const double composite = bar.coarse("HexahedronCompositeFEMForceFieldAndMass", level).z();
        const double nonUniform = bar.coarse("NonUniformHexahedronFEMForceFieldAndMass", level).z();
        std::printf("cantilever, L = %d: tip deflection fine %.9e, composite %.9e, non-uniform %.9e m\n", level, fine,
                    composite, nonUniform);
        EXPECT_LT(composite, fine); // conforming: stiffer than the fine model
        EXPECT_GT(composite, nonUniform);
    }
}

// ---- the component on a grid with an inclusion -------------------------------------

/// Two cells of 1 m with a stiff box (coefficient 20) across their middle, L = 2.
std::string inclusionScene(const std::string& folder, const std::string& extra, const std::string& more = "") {
    const std::string body = writeBox(folder, "body", Vec3(0.05, 0.05, 0.05), Vec3(1.95, 0.95, 0.95));
    const std::string stiff = writeBox(folder, "stiff", Vec3(0.6, 0.3, 0.3), Vec3(1.4, 0.7, 0.7));
    return R"(<Node name="root" gravity="0 0 -9.81" dt="0.01">
  <EulerImplicitSolver rayleighMass="0" rayleighStiffness="0"/> <SparseLDLSolver/>
  <SparseGridMultipleTopology name="grid" n="3 2 2" min="0 0 0" max="2 1 1" nbVirtualFinerLevels="2"
      finestConnectivity="false" fileTopologies=")" +
           body + " " + stiff + R"(" stiffnessCoefs="1 20" massCoefs="1 3"/>
  <MechanicalObject name="dofs"/>
  <HexahedronCompositeFEMForceFieldAndMass name="fem" nbVirtualFinerLevels="2" youngModulus="3e4" poissonRatio="0.3"
      density="900" )" +
           extra + "/>" + more + "\n</Node>";
}

TEST(HexahedronComposite, DerivativesRigidMotionsAndNoAllocation) {
    const std::string folder = test::temporaryFolder("composite-inclusion");
    const Mat3 rotation = Eigen::AngleAxisd(2.4, Vec3(-1, 2, 0.7).normalized()).toRotationMatrix();
    for (const char* method : {"small", "large", "polar"}) {
        SCOPED_TRACE(method);
        auto sim = test::makeSimulation(inclusionScene(folder, std::string("method=\"") + method + "\""));
        MechanicalSystem& system = test::firstSystem(*sim);
        const Mat3 turn = Eigen::AngleAxisd(0.9, Vec3(0.3, 1, -0.4).normalized()).toRotationMatrix();
        const Configuration q = testing::perturbed(
            system,
            test::mapped(system,
                         [&](const Vec3& x) -> Vec3 {
                             return turn * Vec3(1.15 * x.x() + 0.1 * x.y(), 0.95 * x.y(), x.z() - 0.1 * x.x());
                         }),
            1e-3, 9);
        ASSERT_EQ(system.forceFields.size(), 2u);
        for (const ForceField* ff : system.forceFields) {
            const testing::DerivativeCheck r =
                testing::checkForceField(*ff, system, q, {.step = 1e-7, .tolerance = 1e-5});
            EXPECT_TRUE(r.passed) << "force " << r.forceError << ", stiffness " << r.stiffnessError << ", asymmetry "
                                  << r.symmetryError << ", combined " << r.combinedError << " at " << r.worst;
        }
        if (std::string(method) == "small")
            continue;
        const ForceField& elastic = *system.forceFields[1];
        DofVector f = DofVector::Zero(system.dofCount());
        const double stretch = elastic.energyAndForce(
            test::mapped(system, [](const Vec3& x) -> Vec3 { return Vec3(x.x(), 1.01 * x.y(), x.z()); }), f);
        const double stretchForce = f.cwiseAbs().maxCoeff();
        f.setZero();
        const double rigid = elastic.energyAndForce(
            test::mapped(system, [&](const Vec3& x) -> Vec3 { return rotation * x + Vec3(1, 2, -3); }), f);
        std::printf("%s: rigid energy %.2e J (1 %% stretch %.2e J), force %.2e N (%.2e N)\n", method, rigid, stretch,
                    f.cwiseAbs().maxCoeff(), stretchForce);
        EXPECT_LT(std::abs(rigid), 1e-12 * stretch);
        EXPECT_LT(f.cwiseAbs().maxCoeff(), 1e-9 * stretchForce);
    }
    // useMass="false": totalMass lumped on the corners, totalMass / 16 at each of each hexahedron's
    auto lumped = test::makeSimulation(inclusionScene(folder, "useMass=\"false\" totalMass=\"3\""));
    MechanicalSystem& lumpedSystem = test::firstSystem(*lumped);
    Configuration q0;
    DofVector unit;
    lumpedSystem.gather(q0, unit);
    for (Eigen::Index n = 0; n < unit.size() / 3; ++n)
        unit.segment<3>(3 * n) = Vec3(0, 0, 1);
    EXPECT_NEAR(lumpedSystem.masses.front()->kineticEnergy(q0, unit), 0.5 * 3, 1e-12);
    DofVector single = DofVector::Zero(lumpedSystem.dofCount());
    single[0] = 1; // node 0: a corner of the first hexahedron only
    EXPECT_NEAR(2 * lumpedSystem.masses.front()->kineticEnergy(q0, single), 3.0 / 16, 1e-14);
    std::string fixedScene = inclusionScene(folder, "", "<FixedProjectiveConstraint indices=\"0 1 2 3\"/>");
    fixedScene.replace(fixedScene.find("<SparseLDLSolver/>"), 18, "<CholmodSolver/>");
    auto sim = test::makeSimulation(fixedScene);
    EXPECT_EQ(test::allocationsDuringSteps(*sim, 10), 0);
}

// ---- HexahedronCompositeFEMMapping -------------------------------------------------

std::string mappedScene(const std::string& folder, const std::string& method) {
    return inclusionScene(folder, "method=\"" + method + "\"", R"(
  <Node name="surface">
    <MechanicalObject name="points" position="0.3 0.4 0.5  1.2 0.7 0.2  1.8 0.1 0.9  0.95 0.5 0.5  1.0 0.45 0.55"/>
    <HexahedronCompositeFEMMapping/>
    <UniformMass vertexMass="0.2"/>
    <RestShapeSpringsForceField stiffness="300"/>
    <ConstantForceField indices="0 2" forces="1 -2 0.5  -0.3 0.4 2"/>
  </Node>)");
}

TEST(HexahedronComposite, TheMappingCarriesEnergiesAndRigidMotionsExactly) {
    const std::string folder = test::temporaryFolder("composite-mapping");
    const Mat3 rotation = Eigen::AngleAxisd(1.3, Vec3(0.2, -1, 0.6).normalized()).toRotationMatrix();
    for (const char* method : {"small", "large", "polar"}) {
        SCOPED_TRACE(method);
        auto sim = test::makeSimulation(mappedScene(folder, method));
        MechanicalSystem& system = test::firstSystem(*sim);
        ASSERT_FALSE(system.mappedSpace().empty());
        // about a turned and stretched state, so that the frames move
        const Configuration base = test::mapped(system, [&](const Vec3& x) -> Vec3 {
            return rotation * Vec3(1.1 * x.x() + 0.05 * x.z(), 0.97 * x.y(), x.z()) + Vec3(0.2, -0.1, 0.3);
        });
        int mapped = 0;
        for (const ForceField* ff : system.forceFields) {
            mapped +=
                dynamic_cast<const MappedForceField*>(ff) != nullptr || dynamic_cast<const MappedMass*>(ff) != nullptr;
            for (unsigned seed = 1; seed <= 2; ++seed) {
                const Configuration q = testing::perturbed(system, base, 1e-2, seed);
                const testing::DerivativeCheck r =
                    testing::checkForceField(*ff, system, q, {.step = 1e-6, .tolerance = 2e-6});
                EXPECT_TRUE(r.passed) << ff->path() << " seed " << seed << ": force " << r.forceError << ", stiffness "
                                      << r.stiffnessError << ", asymmetry " << r.symmetryError << ", combined "
                                      << r.combinedError << " at " << r.worst;
            }
        }
        EXPECT_EQ(mapped, 3) << "the mass and the two force fields on the mapped points";
        if (std::string(method) == "small")
            continue;
        // a rigid motion of the grid carries the mapped points rigidly
        Configuration q;
        DofVector v;
        system.gather(q, v);
        const MechanicalState& grid = *system.states.front();
        for (int i = 0; i < grid.size(); ++i)
            q.set<Vec3Types>(grid.layout(), static_cast<Index>(i),
                             rotation * q.point(grid.layout(), static_cast<Index>(i)) + Vec3(1, -2, 3));
        system.publishMapped(q, v);
        const auto& points = test::componentAt<MechanicalState>(*sim, "/root/surface/points");
        const std::vector<Vec3> rest = points.restCenters(), now = points.centers();
        double worst = 0;
        for (std::size_t k = 0; k < rest.size(); ++k)
            worst = std::max(worst, (now[k] - (rotation * rest[k] + Vec3(1, -2, 3))).norm());
        std::printf("%s: mapped points under a rigid motion off by %.1e m at most\n", method, worst);
        EXPECT_LT(worst, 1e-13);
    }
}

} // namespace
} // namespace flexgraph
