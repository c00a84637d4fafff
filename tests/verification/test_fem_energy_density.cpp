// TetrahedronHyperelasticityFEMForceField's elementEnergyDensity (J/m^3)
// against closed forms:
//  * a homogeneous deformation F = diag(1.3, 0.9, 0.95) prescribed on a cube
//    (no step: the output of the initial state, published at init): every
//    element holds W(F) of the formulation, and sum_e V_e w_e = E;
//  * a solved uniaxial stretch lambda = 1.5 of a nearly incompressible
//    Mooney-Rivlin cube: w = c10 (I1 - 3) + c01 (I2 - 3), I1 = lambda^2 +
//    2/lambda, I2 = 2 lambda + 1/lambda^2, within 0.5 %.

#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "support/TestScene.h"
#include "support/TetBox.h"

namespace flexgraph {
namespace {

std::vector<double> densities(Simulation& sim) {
    std::istringstream in(test::findByPath(sim.root(), "/root/fem")->findField("elementEnergyDensity")->text());
    std::vector<double> out;
    for (double x; in >> x;)
        out.push_back(x);
    return out;
}

TEST(FemEnergyDensity, HomogeneousDeformationGivesTheMaterialsDensityInEachFormulation) {
    const double mu = 1e5, lambda = 4e5, kappa = lambda + 2 * mu / 3;
    const Vec3 stretch(1.3, 0.9, 0.95);
    const double J = stretch.prod(), I1 = stretch.squaredNorm();
    const test::TetBox box = test::tetBox(2, 2, 2, Vec3(0.02, 0.02, 0.02));
    std::vector<Vec3> deformed = box.points;
    for (Vec3& x : deformed)
        x = x.cwiseProduct(stretch);
    for (const std::string formulation : {"displacement", "mixed", "nodalPressure"}) {
        SCOPED_TRACE(formulation);
        auto sim = test::makeSimulation(R"(<Node name="root" gravity="0 0 0">
  <StaticSolver/> <SparseLDLSolver/>
  <MeshTopology name="mesh" tetrahedra=")" +
                                        box.tetrahedraText() +
                                        R"("/>
  <MechanicalObject name="dofs" rest_position=")" +
                                        box.positionText() + "\" position=\"" + test::TetBox::text(deformed) + R"("/>
  <TetrahedronHyperelasticityFEMForceField name="fem" materialName="NeoHookean" ParameterSet="1e5 4e5"
      formulation=")" + formulation + R"("/>
</Node>)");
        const double expected = formulation == "displacement"
                                    ? mu / 2 * (I1 - 3) - mu * std::log(J) + lambda / 2 * std::log(J) * std::log(J)
                                    : mu / 2 * (std::pow(J, -2.0 / 3) * I1 - 3) + kappa / 2 * (J - 1) * (J - 1);
        const std::vector<double> w = densities(*sim);
        ASSERT_EQ(w.size(), box.tetrahedra.size());
        for (double x : w)
            EXPECT_NEAR(x, expected, 1e-10 * expected);
        // sum_e V_e w_e is the force field's energy.
        MechanicalSystem& system = test::firstSystem(*sim);
        Configuration q;
        DofVector v;
        system.gather(q, v);
        double sum = 0;
        for (std::size_t e = 0; e < w.size(); ++e) {
            const auto& t = box.tetrahedra[e];
            const Vec3 a = box.points[t[0]];
            sum += w[e] * (box.points[t[1]] - a).dot((box.points[t[2]] - a).cross(box.points[t[3]] - a)) / 6;
        }
        EXPECT_NEAR(sum, system.forceFields.front()->energy(q), 1e-12 * sum);
        std::printf("%s: w = %.10g J/m^3, closed form %.10g\n", formulation.c_str(), w.front(), expected);
    }
}

TEST(FemEnergyDensity, UniaxialStretchOfAMooneyRivlinCubeMatchesTheIncompressibleClosedForm) {
    const double c10 = 5.5e5, c01 = 1.33e5, mu = 2 * (c10 + c01), L = 0.01, stretch = 1.5;
    const test::TetBox box = test::tetBox(2, 2, 2, Vec3(L, L, L));
    std::vector<Vec3> start = box.points;
    for (Vec3& x : start)
        x.z() *= stretch;
    std::string fixed;
    const auto plane = [&](int axis, double value, const char* directions) {
        std::string indices;
        for (int i : box.pointsOn(axis, value))
            indices += std::to_string(i) + " ";
        fixed += "<PartialFixedProjectiveConstraint indices=\"" + indices + "\" fixedDirections=\"" + directions +
                 "\" name=\"fix" + std::to_string(fixed.size()) + "\"/>\n";
    };
    plane(0, 0, "1 0 0");
    plane(1, 0, "0 1 0");
    plane(2, 0, "0 0 1");
    plane(2, L, "0 0 1");
    char parameters[128];
    std::snprintf(parameters, sizeof parameters, "%.17g %.17g %.17g", c10, c01, 1e4 * mu);
    for (const std::string formulation : {"mixed", "nodalPressure"}) {
        SCOPED_TRACE(formulation);
        auto sim =
            test::makeSimulation(R"(<Node name="root" gravity="0 0 0">
  <StaticSolver/> <SparseLDLSolver/>
  <MeshTopology name="mesh" tetrahedra=")" +
                                 box.tetrahedraText() + "\"/>\n<MechanicalObject name=\"dofs\" rest_position=\"" +
                                 box.positionText() + "\" position=\"" + test::TetBox::text(start) + "\"/>\n" + fixed +
                                 R"(<TetrahedronHyperelasticityFEMForceField name="fem" materialName="MooneyRivlin"
      ParameterSet=")" + parameters +
                                 "\" formulation=\"" + formulation + "\"/>\n</Node>");
        sim->step();
        const double I1 = stretch * stretch + 2 / stretch, I2 = 2 * stretch + 1 / (stretch * stretch);
        const double expected = c10 * (I1 - 3) + c01 * (I2 - 3);
        const std::vector<double> w = densities(*sim);
        ASSERT_EQ(w.size(), box.tetrahedra.size());
        double mean = 0;
        for (double x : w)
            mean += x / static_cast<double>(w.size());
        std::printf("%s: mean w = %.6g J/m^3, incompressible closed form %.6g, error %.3g %%\n", formulation.c_str(),
                    mean, expected, 100 * (mean - expected) / expected);
        EXPECT_NEAR(mean, expected, 5e-3 * expected);
        for (double x : w) // a homogeneous stretch: every element alike
            EXPECT_NEAR(x, mean, 5e-3 * expected);
    }
}

} // namespace
} // namespace flexgraph
