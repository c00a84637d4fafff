// The pressure loads (components/mechanicalload/): SurfacePressureForceField,
// TrianglePressureForceField, QuadPressureForceField.
//
// * The derivative harness on closed and open surfaces, constant,
//   volume-dependent and pulsed pressure, and on the constant loads.
// * SOFA's force, p/6 (ab x ac) on each corner of each triangle, written out
//   here: equal to the energy's force at every vertex of a closed surface, and
//   at every vertex off the boundary of an open one.
// * The closed form: a NeoHookean cube under a pressure on its surface
//   deforms homogeneously, x = s X, which linear tetrahedra represent exactly.
//   The traction p n on the current surface gives the Cauchy stress p I, so
//   tau = J sigma: mu (s^2 - 1) + 3 lambda ln s = p s^3 (NeoHookean
//   W = mu/2 (I1 - 3) - mu ln J + lambda/2 ln^2 J, tau_i = mu (l_i^2 - 1) +
//   lambda ln J). With p = p0 V0 / V = p0 / s^3 (volumeConservationMode) the
//   right side is p0. Solved here by bisection, independently of the code.
// * TrianglePressure/QuadPressure: the total force is the pressure vector
//   times the loaded rest area, to round-off.

#include <cmath>
#include <cstdio>
#include <functional>
#include <sstream>

#include <gtest/gtest.h>

#include "components/mechanicalload/PressurePulse.h"
#include "components/state/MechanicalObject.h"
#include "framework/mechanics/TimeDependent.h"
#include "framework/testing/ForceFieldChecker.h"
#include "framework/topology/BoundarySurface.h"

#include "support/AllocationCounter.h"
#include "support/TestScene.h"
#include "support/TetBox.h"

namespace flexgraph {
namespace {

std::string trianglesText(const std::vector<Triangle>& triangles) {
    std::string s;
    for (const Triangle& t : triangles)
        s += std::to_string(t[0]) + " " + std::to_string(t[1]) + " " + std::to_string(t[2]) + "  ";
    return s;
}

/// The boundary of a tetrahedral box, outward.
std::vector<Triangle> boxSurface(const test::TetBox& box) {
    std::vector<Tetrahedron> tets;
    for (const auto& t : box.tetrahedra)
        tets.push_back(
            {static_cast<Index>(t[0]), static_cast<Index>(t[1]), static_cast<Index>(t[2]), static_cast<Index>(t[3])});
    return extractBoundarySurface(tets).triangles;
}

/// The triangles whose three corners have coordinate `axis` equal to `value` at rest.
std::vector<Triangle> facesOn(const test::TetBox& box, const std::vector<Triangle>& surface, int axis, double value) {
    std::vector<Triangle> out;
    for (const Triangle& t : surface)
        if (std::abs(box.points[t[0]][axis] - value) < 1e-12 && std::abs(box.points[t[1]][axis] - value) < 1e-12 &&
            std::abs(box.points[t[2]][axis] - value) < 1e-12)
            out.push_back(t);
    return out;
}

/// A scene: the box's points, a surface in a child node, and the load `load` on it.
std::string surfaceScene(const test::TetBox& box, const std::vector<Triangle>& surface, const std::string& load) {
    return R"(<Node name="root" gravity="0 0 0">
  <StaticSolver/> <SparseLDLSolver/>
  <MechanicalObject name="dofs" position=")" +
           box.positionText() + R"("/>
  <UniformMass vertexMass="1"/>
  <Node name="surface">
    <MeshTopology name="faces" triangles=")" +
           trianglesText(surface) + R"("/>
    )" + load +
           R"(
  </Node>
</Node>)";
}

const ForceField& loadOf(MechanicalSystem& system, const std::string& tag) {
    for (const ForceField* ff : system.forceFields)
        if (ff->tag() == tag)
            return *ff;
    throw std::runtime_error("no " + tag);
}

void expectHarnessPasses(const std::string& xml, const std::string& tag, double amplitude, double time = -1) {
    auto sim = test::makeSimulation(xml);
    MechanicalSystem& system = test::firstSystem(*sim);
    const ForceField& load = loadOf(system, tag);
    if (time >= 0)
        const_cast<TimeDependent&>(dynamic_cast<const TimeDependent&>(load)).setTime(time);
    Configuration q;
    DofVector v;
    system.gather(q, v);
    for (unsigned seed = 1; seed <= 3; ++seed) {
        const testing::DerivativeCheck r =
            testing::checkForceField(load, system, testing::perturbed(system, q, amplitude, seed));
        EXPECT_TRUE(r.passed) << tag << " seed " << seed << ": force error " << r.forceError << ", stiffness error "
                              << r.stiffnessError << ", asymmetry " << r.symmetryError << ", combined "
                              << r.combinedError << "; worst " << r.worst;
    }
}

const test::TetBox& unitBox() {
    static const test::TetBox box = test::tetBox(2, 2, 2, Vec3::Constant(1.0));
    return box;
}

TEST(PressureLoads, HarnessOnClosedSurface) {
    const auto surface = boxSurface(unitBox());
    expectHarnessPasses(surfaceScene(unitBox(), surface, R"(<SurfacePressureForceField pressure="3.5e3"/>)"),
                        "SurfacePressureForceField", 0.1);
    expectHarnessPasses(surfaceScene(unitBox(), surface, R"(<SurfacePressureForceField pressure="-2e3"
        volumeConservationMode="true"/>)"),
                        "SurfacePressureForceField", 0.1);
    expectHarnessPasses(surfaceScene(unitBox(), surface, R"(<SurfacePressureForceField pressure="5e4"
        pulseMode="true" pressureSpeed="2e4" pressureLowerBound="-1e4"/>)"),
                        "SurfacePressureForceField", 0.1, 1.7);
}

TEST(PressureLoads, HarnessOnOpenSurfaceWithApex) {
    const auto surface = boxSurface(unitBox());
    std::vector<Triangle> open = facesOn(unitBox(), surface, 0, 1.0);
    const auto top = facesOn(unitBox(), surface, 2, 1.0);
    open.insert(open.end(), top.begin(), top.end());
    expectHarnessPasses(
        surfaceScene(unitBox(), open, R"(<SurfacePressureForceField pressure="800" coneApex="0.2 -0.1 0.3"/>)"),
        "SurfacePressureForceField", 0.1);
}

TEST(PressureLoads, HarnessOnConstantLoads) {
    const test::TetBox& box = unitBox();
    const auto surface = boxSurface(box);
    expectHarnessPasses(
        surfaceScene(box, surface, R"(<TrianglePressureForceField pressure="1 -2 0.5" triangleList="0 3 7"/>)"),
        "TrianglePressureForceField", 0.1);
}

/// SOFA's follower force: p/6 (ab x ac) on each corner of each triangle.
DofVector sofaForce(const MechanicalSystem& system, const Configuration& q, const std::vector<Triangle>& triangles,
                    double p) {
    DofVector f = DofVector::Zero(system.dofCount());
    const auto x = [&](Index i) {
        return Vec3(q.q[3 * i], q.q[3 * i + 1], q.q[3 * i + 2]);
    };
    for (const Triangle& t : triangles) {
        const Vec3 load = p / 6 * (x(t[1]) - x(t[0])).cross(x(t[2]) - x(t[0]));
        for (Index i : t)
            f.segment<3>(3 * i) += load;
    }
    return f;
}

TEST(PressureLoads, ForceIsSofasFollowerLoadOffTheBoundary) {
    const test::TetBox& box = unitBox();
    const auto surface = boxSurface(box);
    const auto open = facesOn(box, surface, 2, 1.0);
    for (const bool closed : {true, false}) {
        const auto& triangles = closed ? surface : open;
        auto sim = test::makeSimulation(surfaceScene(box, triangles,
                                                     std::string(R"(<SurfacePressureForceField pressure="1234")") +
                                                         (closed ? "" : R"( coneApex="0.5 0.5 0")") + "/>"));
        MechanicalSystem& system = test::firstSystem(*sim);
        Configuration q0;
        DofVector v;
        system.gather(q0, v);
        const Configuration q = testing::perturbed(system, q0, 0.1, 7);
        DofVector f = DofVector::Zero(system.dofCount());
        loadOf(system, "SurfacePressureForceField").addForce(q, f);
        const DofVector expected = sofaForce(system, q, triangles, 1234);
        double worst = 0, boundaryDifference = 0;
        for (std::size_t i = 0; i < box.points.size(); ++i) {
            const Vec3& X = box.points[i];
            const bool onBoundary = !closed && X.z() == 1.0 && (X.x() == 0 || X.x() == 1 || X.y() == 0 || X.y() == 1);
            const double d = (f.segment<3>(3 * i) - expected.segment<3>(3 * i)).norm();
            (onBoundary ? boundaryDifference : worst) = std::max(onBoundary ? boundaryDifference : worst, d);
        }
        std::printf("%s surface: largest difference from SOFA's force %.1e N off the boundary, %.1e N on it "
                    "(force scale %.1e N)\n",
                    closed ? "closed" : "open", worst, boundaryDifference, expected.cwiseAbs().maxCoeff());
        EXPECT_LT(worst, 1e-12 * expected.cwiseAbs().maxCoeff());
        if (!closed) { // the documented difference: open-surface boundary vertices
            EXPECT_GT(boundaryDifference, 1e-3 * expected.cwiseAbs().maxCoeff());
        }
    }
}

TEST(PressureLoads, ClosedSurfaceEnergyIsRigidMotionInvariant) {
    const auto surface = boxSurface(unitBox());
    auto sim = test::makeSimulation(surfaceScene(unitBox(), surface, R"(<SurfacePressureForceField pressure="900"/>)"));
    MechanicalSystem& system = test::firstSystem(*sim);
    Configuration q0;
    DofVector v;
    system.gather(q0, v);
    const Configuration q = testing::perturbed(system, q0, 0.1, 3);
    Configuration moved = q;
    const Mat3 R = Eigen::AngleAxisd(0.7, Vec3(1, 2, -0.5).normalized()).toRotationMatrix();
    for (std::size_t i = 0; i < q.q.size(); i += 3) {
        const Vec3 y = R * Vec3(q.q[i], q.q[i + 1], q.q[i + 2]) + Vec3(3, -1, 2);
        for (int k = 0; k < 3; ++k)
            moved.q[i + k] = y[k];
    }
    const ForceField& load = loadOf(system, "SurfacePressureForceField");
    const double e = load.energy(q), em = load.energy(moved);
    EXPECT_NEAR(em, e, 1e-12 * std::abs(e));
    // E = -p (V - V_rest), V from the divergence theorem written out here: 1/6 sum a . (b x c).
    double volume = 0;
    const auto x = [&](Index i) {
        return Vec3(q.q[3 * i], q.q[3 * i + 1], q.q[3 * i + 2]);
    };
    for (const Triangle& t : surface)
        volume += x(t[0]).dot(x(t[1]).cross(x(t[2]))) / 6;
    EXPECT_NEAR(e, -900 * (volume - 1.0), 1e-11 * 900);
}

// A closed surface of quads (a unit cube's six faces, outward), each the two
// triangles (0 1 2) and (0 2 3) as in SOFA: the harness, and SOFA's quad force
// (p1 = p/6 (ab x ac) on corners 0 1 2, p2 = p/6 (ac x ad) on corners 0 2 3).
// The same cube with a selection box around its top face: an open surface
// with a free boundary, where the cone-volume load is not SOFA's.
TEST(PressureLoads, QuadSurfaces) {
    const std::string cube = R"(<Node name="root" gravity="0 0 0">
  <StaticSolver/> <SparseLDLSolver/>
  <MechanicalObject name="dofs" position="0 0 0  1 0 0  1 1 0  0 1 0  0 0 1  1 0 1  1 1 1  0 1 1"/>
  <UniformMass vertexMass="1"/>
  <MeshTopology quads="0 3 2 1  4 5 6 7  0 1 5 4  1 2 6 5  2 3 7 6  3 0 4 7"/>
  LOAD
</Node>)";
    const auto withLoad = [&](const std::string& load) {
        std::string xml = cube;
        return xml.replace(xml.find("LOAD"), 4, load);
    };
    expectHarnessPasses(withLoad(R"(<SurfacePressureForceField pressure="700"/>)"), "SurfacePressureForceField", 0.1);
    expectHarnessPasses(withLoad(R"(<SurfacePressureForceField pressure="700" volumeConservationMode="true"/>)"),
                        "SurfacePressureForceField", 0.1);

    auto sim = test::makeSimulation(withLoad(R"(<SurfacePressureForceField pressure="700"/>)"));
    MechanicalSystem& system = test::firstSystem(*sim);
    Configuration q0;
    DofVector v;
    system.gather(q0, v);
    const Configuration q = testing::perturbed(system, q0, 0.1, 11);
    DofVector f = DofVector::Zero(system.dofCount());
    loadOf(system, "SurfacePressureForceField").addForce(q, f);
    const std::vector<Triangle> halves = {{0, 3, 2}, {0, 2, 1}, {4, 5, 6}, {4, 6, 7}, {0, 1, 5}, {0, 5, 4},
                                          {1, 2, 6}, {1, 6, 5}, {2, 3, 7}, {2, 7, 6}, {3, 0, 4}, {3, 4, 7}};
    const DofVector expected = sofaForce(system, q, halves, 700);
    EXPECT_LT((f - expected).cwiseAbs().maxCoeff(), 1e-12 * expected.cwiseAbs().maxCoeff());

    // The box at rest around the top face selects that quad only.
    auto top = test::makeSimulation(withLoad(
        R"(<SurfacePressureForceField pressure="700" min="-0.1 -0.1 0.9" max="1.1 1.1 1.1" coneApex="0.5 0.5 0"/>)"));
    MechanicalSystem& topSystem = test::firstSystem(*top);
    Configuration rest;
    topSystem.gather(rest, v);
    DofVector g = DofVector::Zero(topSystem.dofCount());
    loadOf(topSystem, "SurfacePressureForceField").addForce(rest, g);
    Vec3 total = Vec3::Zero();
    for (int i = 0; i < 8; ++i) {
        if (i < 4) {
            EXPECT_EQ(g.segment<3>(3 * i).norm(), 0) << "point " << i << " is below the box";
        }
        total += g.segment<3>(3 * i);
    }
    // The limit of an open surface with a free boundary, made visible: the
    // cone's volume (1/3) A h grows by A/3 per unit lift of the face, so the
    // total force is p A / 3, not SOFA's follower p A. Exact only where the
    // boundary is held (fixed, or sliding in planes through the apex).
    EXPECT_NEAR(total.z(), 700.0 / 3, 1e-12);
    EXPECT_NEAR(total.head<2>().norm(), 0, 1e-12);
}

// --- The closed form: a pressurised NeoHookean cube --------------------------

constexpr double mu = 1e5, lambdaLame = 4e5, side = 1.0; // m: Newton stops at steps below 1e-10 max(1 m, |q|)

/// s with mu (s^2 - 1) + 3 lambda ln s = rhs(s), by bisection.
double homogeneousStretch(const std::function<double(double)>& rhs) {
    const auto g = [&](double s) {
        return mu * (s * s - 1) + 3 * lambdaLame * std::log(s) - rhs(s);
    };
    double lo = 0.5, hi = 1.5; // the stable branch: rhs ~ s^3 crosses again far above
    EXPECT_LT(g(lo), 0);
    EXPECT_GT(g(hi), 0);
    while (hi - lo > 1e-15)
        (g(0.5 * (lo + hi)) < 0 ? lo : hi) = 0.5 * (lo + hi);
    return 0.5 * (lo + hi);
}

std::string pressurisedCube(const test::TetBox& box, const std::vector<Triangle>& surface, const std::string& load) {
    std::ostringstream fixed[3];
    for (std::size_t p = 0; p < box.points.size(); ++p)
        for (int a = 0; a < 3; ++a)
            if (box.points[p][a] == 0)
                fixed[a] << p << ' ';
    std::ostringstream s;
    s << R"(<Node name="root" gravity="0 0 0">
  <NewtonRaphsonSolver name="newton" maxNbIterationsNewton="60" absoluteResidualStoppingThreshold="1e-13"
                       relativeInitialStoppingThreshold="1e-13"/>
  <StaticSolver newtonSolver="@newton"/>
  <SparseLDLSolver/>
  <MeshTopology name="mesh" position=")"
      << box.positionText() << R"(" tetrahedra=")" << box.tetrahedraText() << R"("/>
  <MechanicalObject name="dofs" position="@mesh.position"/>
  <TetrahedronHyperelasticityFEMForceField name="fem" materialName="NeoHookean" ParameterSet="1e5 4e5"/>
  <PartialFixedProjectiveConstraint fixedDirections="1 0 0" indices=")"
      << fixed[0].str() << R"("/>
  <PartialFixedProjectiveConstraint fixedDirections="0 1 0" indices=")"
      << fixed[1].str() << R"("/>
  <PartialFixedProjectiveConstraint fixedDirections="0 0 1" indices=")"
      << fixed[2].str() << R"("/>
  <Node name="surface">
    <MeshTopology name="faces" triangles=")"
      << trianglesText(surface) << R"("/>
    )" << load
      << R"(
  </Node>
</Node>)";
    return s.str();
}

struct CubeResult {
    double worst;    ///< max |x - s X| / L
    double stretch;  ///< the FEM's s at the corner (L, L, L)
    double residual; ///< the largest force on a free DOF (N)
};

CubeResult measure(Simulation& sim, const test::TetBox& box, double s) {
    const auto& x = test::componentAt<MechanicalObject3>(sim, "/dofs").d_position.value();
    CubeResult r{0, x[box.node(box.nx, box.ny, box.nz)].x() / side, 0};
    for (std::size_t p = 0; p < x.size(); ++p)
        r.worst = std::max(r.worst, (x[p] - s * box.points[p]).norm() / side);
    MechanicalSystem& system = test::firstSystem(sim);
    Configuration q;
    DofVector v;
    system.gather(q, v);
    DofVector f = DofVector::Zero(system.dofCount());
    for (const ForceField* ff : system.forceFields)
        ff->addForce(q, f);
    for (int d = 0; d < system.dofCount(); ++d)
        if (system.dofMap().isFree(d))
            r.residual = std::max(r.residual, std::abs(f[d]));
    return r;
}

struct CubeCase {
    const char* name;
    bool open;
    std::string load;
    std::function<double(double)> rhs; ///< the right side of the stretch equation
};

TEST(PressureLoads, PressurisedCubeMatchesClosedForm) {
    const test::TetBox box = test::tetBox(3, 3, 3, Vec3::Constant(side));
    const auto surface = boxSurface(box);
    std::vector<Triangle> outer; // the faces x, y, z = L: the octant of a cube of side 2 L
    for (int a = 0; a < 3; ++a) {
        const auto f = facesOn(box, surface, a, side);
        outer.insert(outer.end(), f.begin(), f.end());
    }
    const std::vector<CubeCase> cases = {
        {"closed, p = 1e5 Pa", false, R"(<SurfacePressureForceField pressure="1e5"/>)",
         [](double s) {
             return 1e5 * s * s * s;
         }},
        {"closed, p = -1.5e5 Pa", false, R"(<SurfacePressureForceField pressure="-1.5e5"/>)",
         [](double s) {
             return -1.5e5 * s * s * s;
         }},
        {"open octant, p = 1e5 Pa", true, R"(<SurfacePressureForceField pressure="1e5" coneApex="0 0 0"/>)",
         [](double s) {
             return 1e5 * s * s * s;
         }},
        {"closed, p0 V0 / V, p0 = 1e5 Pa", false,
         R"(<SurfacePressureForceField pressure="1e5" volumeConservationMode="true"/>)",
         [](double) {
             return 1e5;
         }},
    };
    for (const CubeCase& c : cases) {
        SCOPED_TRACE(c.name);
        const double s = homogeneousStretch(c.rhs);
        auto sim = test::makeSimulation(pressurisedCube(box, c.open ? outer : surface, c.load));
        // The first solve ends when no trial lowers the energy beyond its
        // round-off (NewtonMinimizer), near 1e-8 L here; a second solve from
        // there (the static solver's next step) goes to 1e-15 L.
        for (const double tolerance : {1e-7, 1e-12}) {
            sim->step();
            const CubeResult r = measure(*sim, box, s);
            std::printf("%-32s step %ld: s %.12f (FEM %.12f), worst point %.1e of L, volume ratio %.9f, "
                        "residual %.1e N, %ld Newton iterations in all\n",
                        c.name, sim->statistics().steps, s, r.stretch, r.worst, r.stretch * r.stretch * r.stretch,
                        r.residual, sim->statistics().newtonIterations);
            EXPECT_LT(r.worst, tolerance);
        }
    }
}

// --- The constant loads ----------------------------------------------------

TEST(PressureLoads, TotalForceIsPressureTimesRestArea) {
    // An irregular surface: the unit box with its points moved, at rest.
    test::TetBox box = unitBox();
    for (std::size_t i = 0; i < box.points.size(); ++i)
        box.points[i] += 0.1 * Vec3(std::sin(3.0 * i), std::cos(5.0 * i), std::sin(7.0 * i + 1));
    const auto surface = boxSurface(box);
    const Vec3 P(0.3, -1.2, 2.5);
    std::string list;
    double area = 0;
    for (std::size_t k = 0; k < surface.size(); k += 2) {
        list += std::to_string(k) + " ";
        const Triangle& t = surface[k];
        area += (box.points[t[1]] - box.points[t[0]]).cross(box.points[t[2]] - box.points[t[0]]).norm() / 2;
    }
    auto sim = test::makeSimulation(surfaceScene(
        box, surface, R"(<TrianglePressureForceField pressure="0.3 -1.2 2.5" triangleList=")" + list + "\"/>"));
    MechanicalSystem& system = test::firstSystem(*sim);
    Configuration q;
    DofVector v;
    system.gather(q, v);
    const Configuration moved = testing::perturbed(system, q, 0.2, 5); // the rest area counts, not the current
    DofVector f = DofVector::Zero(system.dofCount());
    loadOf(system, "TrianglePressureForceField").addForce(moved, f);
    Vec3 total = Vec3::Zero();
    for (int i = 0; i < system.dofCount(); i += 3)
        total += f.segment<3>(i);
    std::printf("TrianglePressure: total force error %.1e N for %.6f m^2\n", (total - P * area).norm(), area);
    EXPECT_LT((total - P * area).norm(), 1e-14 * P.norm() * area * 10);
}

TEST(PressureLoads, QuadTotalForceIsPressureTimesRestArea) {
    const std::string xml = R"(<Node name="root" gravity="0 0 0">
  <StaticSolver/> <SparseLDLSolver/>
  <MechanicalObject name="dofs" position="0 0 0  2 0 0  2 1 0.5  0 1.5 0  4 0 0  4 1 0"/>
  <UniformMass vertexMass="1"/>
  <MeshTopology quads="0 1 2 3  1 4 5 2"/>
  <QuadPressureForceField pressure="0 0 -3" quadList="0 1"/>
</Node>)";
    auto sim = test::makeSimulation(xml);
    MechanicalSystem& system = test::firstSystem(*sim);
    Configuration q;
    DofVector v;
    system.gather(q, v);
    DofVector f = DofVector::Zero(system.dofCount());
    loadOf(system, "QuadPressureForceField").addForce(q, f);
    const auto tri = [](Vec3 a, Vec3 b, Vec3 c) {
        return (b - a).cross(c - a).norm() / 2;
    };
    const Vec3 p0(0, 0, 0), p1(2, 0, 0), p2(2, 1, 0.5), p3(0, 1.5, 0), p4(4, 0, 0), p5(4, 1, 0);
    const double area = tri(p0, p1, p2) + tri(p0, p2, p3) + tri(p1, p4, p5) + tri(p1, p5, p2);
    Vec3 total = Vec3::Zero();
    for (int i = 0; i < system.dofCount(); i += 3)
        total += f.segment<3>(i);
    EXPECT_NEAR(total.z(), -3 * area, 1e-14 * 3 * area);
    EXPECT_EQ(total.x(), 0);
    EXPECT_NEAR(f[3 * 2 + 2], -3 * (tri(p0, p1, p2) + tri(p0, p2, p3) + tri(p1, p4, p5) + tri(p1, p5, p2)) / 4,
                1e-14); // point 2 is a corner of both quads
}

// A list linked to an engine that selected nothing (SOFA's examples have
// such BoxROIs): as in SOFA the load does nothing, with a warning; an empty
// list written in the scene is an error (tests/data/bad/pressure_triangle_list_empty.xml).
TEST(PressureLoads, EmptyLinkedSelectionLoadsNothing) {
    const auto surface = boxSurface(unitBox());
    auto sim = test::makeSimulation(surfaceScene(unitBox(), surface, R"(<BoxROI name="roi" box="5 5 5 6 6 6"
        position="@/root/dofs.position" triangles="@faces.triangles"/>
    <TrianglePressureForceField pressure="0 0 1" triangleList="@roi.triangleIndices"/>)"));
    MechanicalSystem& system = test::firstSystem(*sim);
    Configuration q;
    DofVector v;
    system.gather(q, v);
    DofVector f = DofVector::Zero(system.dofCount());
    const ForceField& load = loadOf(system, "TrianglePressureForceField");
    load.addForce(q, f);
    EXPECT_EQ(f.cwiseAbs().maxCoeff(), 0);
    EXPECT_EQ(load.energy(q), 0);
}

// --- pulseMode ---------------------------------------------------------------

// SOFA's stepped rule, from its source: p starts at 0 and moves by speed dt per
// step toward the current bound, clamped there, then turns.
TEST(PressureLoads, PulseMatchesSofasSteppedRuleOnWholeSteps) {
    const double pressure = 5e4, lower = -1e4, speed = 2e4, dt = 0.01;
    const PressurePulse pulse{pressure, lower, speed};
    double sofa = 0;
    bool increase = pressure > 0;
    double worst = 0;
    for (int n = 1; n <= 2000; ++n) {
        if (increase) {
            sofa += speed * dt;
            if (sofa >= pressure) {
                sofa = pressure;
                increase = false;
            }
        } else {
            sofa -= speed * dt;
            if (sofa <= lower) {
                sofa = lower;
                increase = true;
            }
        }
        worst = std::max(worst, std::abs(pulse.at(n * dt) - sofa));
    }
    std::printf("pulse: largest difference from SOFA's steps over 2000 steps %.1e Pa\n", worst);
    EXPECT_LT(worst, 1e-6 * pressure);
}

// --- No allocation in a time step ---------------------------------------------

// A spring box under a pulsed pressure with volume conservation (its dense
// Hessian term uses a per-thread workspace) and a constant triangle load.
TEST(PressureLoads, NoAllocationInATimeStep) {
    const auto surface = boxSurface(unitBox());
    std::string xml = surfaceScene(unitBox(), surface,
                                   R"(<SurfacePressureForceField pressure="50" pulseMode="true" pressureSpeed="500"
        volumeConservationMode="true"/>
    <TrianglePressureForceField pressure="0 0 -2" triangleList="0 1 2"/>)");
    xml.replace(xml.find("<StaticSolver/> <SparseLDLSolver/>"), 34, "<EulerImplicitSolver/> <CholmodSolver/>");
    xml.replace(xml.find("<UniformMass vertexMass=\"1\"/>"), 28,
                "<UniformMass vertexMass=\"1\"/>\n  <MeshTopology tetrahedra=\"" + unitBox().tetrahedraText() +
                    "\"/>\n  <MeshSpringForceField stiffness=\"1e3\"/>");
    auto sim = test::makeSimulation(xml);
    EXPECT_EQ(test::allocationsDuringSteps(*sim, 20), 0);
}

} // namespace
} // namespace flexgraph
