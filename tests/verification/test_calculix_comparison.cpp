// External reference: CalculiX (Debian package calculix-ccx, program ccx)
// against TetrahedronHyperelasticityFEMForceField on a nonlinear,
// inhomogeneous Mooney-Rivlin problem, the same C3D4 mesh, material and loads
// in both. Every node's displacement must agree within 1 % of the largest.
//
// The problem: a bar 80 x 20 x 20 mm (16 x 4 x 4 cells, each split into six
// tetrahedra: 425 nodes, 1536 C3D4 elements), clamped at x = 0, with a dead
// load of 8 N along z on the face x = L, shared by the face's nodes with the
// bilinear weights of a uniform traction (corners 1/4, edges 1/2, inside 1 of a
// cell's share). The tip deflects by a third of the length and the tip face
// turns: large rotations, not a small-strain problem.
//
// The material: flexgraph's MooneyRivlin [c1 c2 k0] is
//   W = c1 (J^-2/3 I1 - 3) + c2 (J^-4/3 I2 - 3) + k0/2 ln^2 J,
// CalculiX's *HYPERELASTIC, MOONEY-RIVLIN [C10 C01 D1] is the same deviatoric
// part with the volumetric term (J - 1)^2 / D1. With D1 = 2 / k0 the two agree
// to second order in J - 1 (their Kirchhoff pressures, k0 ln J and
// k0 J (J - 1), differ by 1.5 k0 (J - 1)^2). k0 = 100 mu keeps J - 1 small
// without locking the coarse mesh solid. The test does not assume the
// difference negligible: it computes its first-order effect on the
// displacements (one linear solve with flexgraph's stiffness, below), prints
// it, and checks that adding it brings the two codes closer than 0.1 %, so the
// 1 % agreement is not a coincidence of compensating errors
// (docs/verification.md has the numbers).
//
// If ccx is missing, the test is SKIPPED and says why; with
// FLEXGRAPH_REQUIRE_CCX=1 (set by .ci/run) a missing ccx is a failure instead.

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include "components/state/MechanicalObject.h"
#include "framework/linalg/MatrixAccumulator.h"

#include "support/Calculix.h"
#include "support/TestScene.h"
#include "support/TetBox.h"

namespace flexgraph {
namespace {

constexpr double length = 0.08, width = 0.02; // m
constexpr int cellsX = 16, cellsYZ = 4;
constexpr double c10 = 1.2e5, c01 = 3e4, bulk = 3e7; // Pa: mu = 3e5, k0 / mu = 100
constexpr double load = 8.0;                         // N along z on the tip face

struct Problem {
    test::TetBox mesh = test::tetBox(cellsX, cellsYZ, cellsYZ, Vec3(length, width, width));
    std::vector<Index> clamped, tip;
    std::vector<double> tipForce; ///< z force per tip node (N)

    Problem() {
        for (std::size_t p = 0; p < mesh.points.size(); ++p) {
            const Vec3& x = mesh.points[p];
            if (x.x() == 0)
                clamped.push_back(static_cast<Index>(p));
            if (x.x() == length) {
                tip.push_back(static_cast<Index>(p));
                const auto weight = [](double s) {
                    return s == 0 || s == width ? 0.5 : 1.0;
                };
                tipForce.push_back(load * weight(x.y()) * weight(x.z()) / (cellsYZ * cellsYZ));
            }
        }
    }
};

std::string calculixInput(const Problem& p) {
    std::ostringstream s;
    s << "*HEADING\nflexgraph comparison: Mooney-Rivlin cantilever under a tip load\n" << test::calculixMesh(p.mesh);
    s << "*NSET, NSET=Nclamp\n";
    for (std::size_t k = 0; k < p.clamped.size(); ++k)
        s << p.clamped[k] + 1 << (k % 8 == 7 || k + 1 == p.clamped.size() ? "\n" : ", ");
    s << "*MATERIAL, NAME=Rubber\n*HYPERELASTIC, MOONEY-RIVLIN\n"
      << test::ccxNumber(c10) << ", " << test::ccxNumber(c01) << ", " << test::ccxNumber(2 / bulk) << '\n'
      << "*SOLID SECTION, ELSET=Eall, MATERIAL=Rubber\n"
      << "*STEP, NLGEOM, INC=1000\n*STATIC\n0.1, 1.0\n"
      // Residual and correction criteria 1e-7 (CalculiX's defaults: 0.005 and 0.01).
      << "*CONTROLS, PARAMETERS=FIELD\n1e-7, 1e-7\n"
      << "*BOUNDARY\nNclamp, 1, 3\n*CLOAD\n";
    for (std::size_t k = 0; k < p.tip.size(); ++k)
        s << p.tip[k] + 1 << ", 3, " << test::ccxNumber(p.tipForce[k]) << '\n';
    s << "*NODE PRINT, NSET=Nall\nU\n*END STEP\n";
    return s.str();
}

std::string commandOutput(const std::string& command) {
    std::string out;
    FILE* pipe = ::popen(command.c_str(), "r");
    if (pipe == nullptr)
        return out;
    char buffer[4096];
    std::size_t n;
    while ((n = std::fread(buffer, 1, sizeof buffer, pipe)) > 0)
        out.append(buffer, n);
    ::pclose(pipe);
    return out;
}

/// Runs ccx on the problem in a fresh folder; returns the displacements.
std::vector<Vec3> runCalculix(const Problem& p) {
    const test::CalculixResult r = test::runCalculix(calculixInput(p), p.mesh.points.size());
    std::printf("CalculiX: %d increments, %d iterations\n", r.increments, r.iterations);
    return r.displacements;
}

std::string flexgraphScene(const Problem& p) {
    std::ostringstream clamped, tip, forces;
    for (Index i : p.clamped)
        clamped << i << ' ';
    for (std::size_t k = 0; k < p.tip.size(); ++k) {
        tip << p.tip[k] << ' ';
        forces << "0 0 " << p.tipForce[k] << "  ";
    }
    std::ostringstream s;
    s.precision(17);
    s << R"(<Node name="root" gravity="0 0 0">
  <NewtonRaphsonSolver name="newton" maxNbIterationsNewton="100" absoluteResidualStoppingThreshold="1e-11"
                       relativeInitialStoppingThreshold="1e-12"/>
  <StaticSolver newtonSolver="@newton"/>
  <SparseLDLSolver/>
  <MeshTopology name="mesh" position=")"
      << test::TetBox::text(p.mesh.points) << R"(" tetrahedra=")" << p.mesh.tetrahedraText() << R"("/>
  <MechanicalObject name="dofs" position="@mesh.position"/>
  <TetrahedronHyperelasticityFEMForceField name="fem" materialName="MooneyRivlin" ParameterSet=")"
      << c10 << ' ' << c01 << ' ' << bulk << R"("/>
  <FixedProjectiveConstraint name="clamp" indices=")"
      << clamped.str() << R"("/>
  <ConstantForceField name="load" indices=")"
      << tip.str() << R"(" forces=")" << forces.str() << R"("/>
</Node>)";
    return s.str();
}

/// The first-order effect of the volumetric model difference: CalculiX's
/// energy is flexgraph's plus D = sum_e V k0/2 [(J - 1)^2 - ln^2 J], so its
/// equilibrium is near u + du with H du = -dD/dx on the free DOFs (H the
/// flexgraph stiffness at u). dD/dF = V k0 [J (J - 1) - ln J] F^-T, mapped to
/// the nodes as the FEM maps P (written out here, not taken from the code under
/// test). Also returns max |J - 1|.
std::vector<Vec3> volumetricCorrection(const Problem& p, MechanicalSystem& system, const Configuration& q,
                                       double& largestVolumeChange) {
    const int n = system.dofCount();
    DofVector gradient = DofVector::Zero(n);
    largestVolumeChange = 0;
    for (const auto& t : p.mesh.tetrahedra) {
        Mat3 rest, now;
        for (int a = 0; a < 3; ++a)
            for (int i = 0; i < 3; ++i) {
                const auto node = static_cast<int>(t[static_cast<std::size_t>(a) + 1]);
                rest(i, a) = p.mesh.points[static_cast<std::size_t>(node)][i] - p.mesh.points[t[0]][i];
                now(i, a) = q.q[static_cast<std::size_t>(3 * node + i)] - q.q[3 * t[0] + static_cast<std::size_t>(i)];
            }
        const Mat3 restInverse = rest.inverse();
        const Mat3 F = now * restInverse;
        const double J = F.determinant(), volume = rest.determinant() / 6;
        largestVolumeChange = std::max(largestVolumeChange, std::abs(J - 1));
        const Mat3 h = volume * bulk * (J * (J - 1) - std::log(J)) * F.inverse().transpose() * restInverse.transpose();
        for (int a = 0; a < 3; ++a) {
            gradient.segment<3>(3 * static_cast<int>(t[static_cast<std::size_t>(a) + 1])) += h.col(a);
            gradient.segment<3>(3 * static_cast<int>(t[0])) -= h.col(a);
        }
    }
    DenseAccumulator stiffness(n);
    system.addStiffness(q, stiffness, 1.0);
    std::vector<int> free;
    for (int d = 0; d < n; ++d)
        if (system.dofMap().isFree(d))
            free.push_back(d);
    const auto m = static_cast<int>(free.size());
    Eigen::MatrixXd h(m, m);
    Eigen::VectorXd rhs(m);
    for (int r = 0; r < m; ++r) {
        rhs[r] = -gradient[free[static_cast<std::size_t>(r)]];
        for (int c = 0; c < m; ++c)
            h(r, c) = stiffness.matrix(free[static_cast<std::size_t>(r)], free[static_cast<std::size_t>(c)]);
    }
    const Eigen::VectorXd du = h.ldlt().solve(rhs);
    std::vector<Vec3> correction(p.mesh.points.size(), Vec3::Zero());
    for (int r = 0; r < m; ++r)
        correction[static_cast<std::size_t>(free[static_cast<std::size_t>(r)] / 3)]
                  [free[static_cast<std::size_t>(r)] % 3] = du[r];
    return correction;
}

TEST(CalculixComparison, MooneyRivlinCantileverMatchesWithinOnePercent) {
    FLEXGRAPH_SKIP_UNLESS_CALCULIX();
    std::printf("%s", commandOutput("ccx -v 2>&1 | grep -i version").c_str());

    const Problem p;
    const std::vector<Vec3> reference = runCalculix(p);

    auto sim = test::makeSimulation(flexgraphScene(p));
    sim->step();
    const auto& x = test::componentAt<MechanicalObject3>(*sim, "/dofs").d_position.value();

    MechanicalSystem& system = test::firstSystem(*sim);
    Configuration q;
    DofVector v;
    system.gather(q, v);
    double volumeChange = 0;
    const std::vector<Vec3> correction = volumetricCorrection(p, system, q, volumeChange);

    double largest = 0, worstDifference = 0, worstCorrected = 0, largestCorrection = 0;
    std::size_t worstNode = 0;
    for (std::size_t n = 0; n < x.size(); ++n) {
        largest = std::max(largest, reference[n].norm());
        const Vec3 u = x[n] - p.mesh.points[n];
        const double d = (u - reference[n]).norm();
        if (d > worstDifference) {
            worstDifference = d;
            worstNode = n;
        }
        worstCorrected = std::max(worstCorrected, (u + correction[n] - reference[n]).norm());
        largestCorrection = std::max(largestCorrection, correction[n].norm());
    }
    const double relative = worstDifference / largest;
    const Index corner = p.mesh.node(cellsX, 0, 0);
    const Vec3 uCorner = x[corner] - p.mesh.points[corner];
    std::printf("tip corner (%.3f, 0, 0) m: flexgraph u = (%.6e, %.6e, %.6e) m, ccx u = (%.6e, %.6e, %.6e) m\n", length,
                uCorner.x(), uCorner.y(), uCorner.z(), reference[corner].x(), reference[corner].y(),
                reference[corner].z());
    std::printf("max |u_ccx| %.6e m; max |u_fg - u_ccx| %.3e m at node %zu: relative %.3e; flexgraph %ld Newton "
                "iterations\n",
                largest, worstDifference, worstNode + 1, relative, sim->statistics().newtonIterations);
    std::printf("volumetric model difference: max |J - 1| %.3e, first-order displacement change %.3e relative; "
                "with it, max |u_fg + du - u_ccx| relative %.3e\n",
                volumeChange, largestCorrection / largest, worstCorrected / largest);
    EXPECT_GT(largest, 0.25 * length); // a large deflection: the problem is nonlinear
    EXPECT_LT(relative, 0.01);
    EXPECT_LT(worstCorrected / largest, 1e-3); // what the volumetric model does not explain
}

} // namespace
} // namespace flexgraph
