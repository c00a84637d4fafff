// NewtonRaphsonSolver acceptAtIterationLimit: SOFA's one linearisation per
// step (maxNbIterationsNewton=1, the iterate kept unconverged). On a linear
// model one Newton iteration is the exact minimiser of the step's quadratic
// potential, so it matches the converged run to round-off; on the corotated
// bar it takes one iteration per step and stays close to the converged run;
// without the field the same settings are a located error.

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "framework/core/Error.h"

#include "support/TestScene.h"

namespace flexgraph {
namespace {

std::string barScene(const std::string& method, const std::string& newton, const std::string& solver = "") {
    return R"(<Node name="root" dt="0.01" gravity="0 -9.81 0">
  <EulerImplicitSolver )" +
           solver + R"(/>
  <CholmodSolver/>
  )" + newton +
           R"(
  <RegularGridTopology name="grid" min="0 0 0" max="0.05 0.05 0.4" n="3 3 12"/>
  <MechanicalObject name="state"/>
  <TetrahedronSetTopologyContainer name="tetras"/>
  <Hexa2TetraTopologicalMapping input="@grid" output="@tetras"/>
  <DiagonalMass massDensity="1000" topology="@tetras"/>
  <TetrahedronFEMForceField method=")" +
           method + R"(" youngModulus="2e6" poissonRatio="0.45" topology="@tetras"/>
  <BoxROI name="clamp" box="-0.001 -0.001 -0.001 0.051 0.051 0.0001"/>
  <FixedProjectiveConstraint indices="@clamp.indices"/>
</Node>)";
}

const char* const oneIteration = R"(<NewtonRaphsonSolver maxNbIterationsNewton="1" acceptAtIterationLimit="true"/>)";

struct Outcome {
    std::vector<double> q;
    long newtonIterations = 0;
};

Outcome run(const std::string& xml, int steps) {
    auto sim = test::makeSimulation(xml);
    for (int k = 0; k < steps; ++k)
        sim->step();
    Configuration q;
    DofVector v;
    test::firstSystem(*sim).gather(q, v);
    Outcome r{q.q, 0};
    r.newtonIterations = sim->statistics().newtonIterations;
    return r;
}

double maxDifference(const std::vector<double>& a, const std::vector<double>& b) {
    double d = 0;
    for (std::size_t i = 0; i < a.size(); ++i)
        d = std::max(d, std::abs(a[i] - b[i]));
    return d;
}

TEST(OneLinearisation, IsExactOnALinearModel) {
    const Outcome converged = run(barScene("small", ""), 20);
    const Outcome one = run(barScene("small", oneIteration), 20);
    EXPECT_LE(one.newtonIterations, 20);
    // Round-off of positions of order 0.4 m (and a tip deflection of mm).
    EXPECT_LT(maxDifference(converged.q, one.q), 1e-12);
}

TEST(OneLinearisation, TakesOneIterationPerStepOnTheCorotatedBar) {
    const Outcome converged = run(barScene("large", ""), 20);
    const Outcome one = run(barScene("large", oneIteration), 20);
    EXPECT_GT(converged.newtonIterations, 20); // the model is nonlinear: Newton needs more than one
    EXPECT_EQ(one.newtonIterations, 20);
    // The linearisation error of each step stays far below the tip deflection (~1 cm).
    EXPECT_LT(maxDifference(converged.q, one.q), 1e-4);
    EXPECT_GT(maxDifference(converged.q, one.q), 0.0);
}

TEST(OneLinearisation, WithoutTheFieldAnUnconvergedStepIsAnError) {
    try {
        run(barScene("large", R"(<NewtonRaphsonSolver maxNbIterationsNewton="1"/>)", R"(maxSubSteps="1")"), 3);
        FAIL() << "an unconverged step was accepted";
    } catch (const std::exception& e) {
        EXPECT_NE(std::string(e.what()).find("not converged in 1 iterations"), std::string::npos) << e.what();
    }
}

} // namespace
} // namespace flexgraph
