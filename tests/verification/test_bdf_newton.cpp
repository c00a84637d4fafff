// BDFOdeSolver takes its Newton settings from a NewtonRaphsonSolver, found in
// its node (or an ancestor) or by the newtonSolver link, as SOFA's does: the
// stopping thresholds change the iteration counts as documented (a looser
// residual threshold, or a correction threshold, stops earlier), and a
// solve that cannot converge within maxNbIterationsNewton fails the step with
// the located error that names the solver, the order and the dominant force.

#include <string>

#include <gtest/gtest.h>

#include "support/TestScene.h"

namespace flexgraph {
namespace {

/// A chain of stiff springs falling under gravity from a bent shape: nonlinear,
/// several Newton iterations per step at dt = 0.02 s.
std::string chain(const std::string& newton, const std::string& link = "") {
    return R"(<Node name="root" gravity="0 0 -9.81" dt="0.02">
  <BDFOdeSolver name="solver" order="2" rayleighMass="0.1" )" +
           link + R"(/>
  )" + newton +
           R"(
  <SparseLDLSolver/>
  <MechanicalObject name="dofs" position="0 0 0  0.3 0 0  0.6 0 0.1  0.9 0 0  1.2 0 0.2"/>
  <UniformMass vertexMass="0.2"/>
  <FixedProjectiveConstraint indices="0"/>
  <SpringForceField name="springs" spring="0 1 2000 0 0.3  1 2 2000 0 0.3  2 3 2000 0 0.3  3 4 2000 0 0.3"/>
</Node>)";
}

long iterations(const std::string& xml, int steps = 20) {
    auto sim = test::makeSimulation(xml);
    for (int i = 0; i < steps; ++i)
        sim->step();
    return sim->statistics().newtonIterations;
}

const std::string tight =
    R"(<NewtonRaphsonSolver name="tight" absoluteResidualStoppingThreshold="1e-12" relativeInitialStoppingThreshold="0"/>)";
const std::string loose =
    R"(<NewtonRaphsonSolver name="loose" absoluteResidualStoppingThreshold="1e-2" relativeInitialStoppingThreshold="0"/>)";

TEST(BDFNewton, ResidualThresholdsSetTheIterationCount) {
    const long tightCount = iterations(chain(tight)), looseCount = iterations(chain(loose));
    std::printf("Newton iterations over 20 BDF-2 steps: %ld (|r| < 1e-12 N), %ld (|r| < 1e-2 N)\n", tightCount,
                looseCount);
    EXPECT_GT(tightCount, looseCount);
    EXPECT_GE(looseCount, 20); // at least one iteration per step
}

TEST(BDFNewton, CorrectionThresholdStopsEarlier) {
    const std::string correction = R"(<NewtonRaphsonSolver absoluteResidualStoppingThreshold="1e-12"
        relativeInitialStoppingThreshold="0" absoluteEstimateDifferenceThreshold="1e-3"/>)";
    const long tightCount = iterations(chain(tight)), correctionCount = iterations(chain(correction));
    std::printf("Newton iterations over 20 BDF-2 steps: %ld, %ld with |dx| < 1e-3 m\n", tightCount, correctionCount);
    EXPECT_LT(correctionCount, tightCount);
}

TEST(BDFNewton, TheLinkChoosesAmongSeveral) {
    // Two in the node: the context lookup would be ambiguous, the link decides.
    const long linked = iterations(chain(tight + loose, R"(newtonSolver="@loose")"));
    EXPECT_EQ(linked, iterations(chain(loose)));
    EXPECT_THROW(test::makeSimulation(chain(tight + loose)), SceneError);
}

TEST(BDFNewton, TooFewIterationsFailTheStepWithALocatedError) {
    const std::string one = R"(<NewtonRaphsonSolver maxNbIterationsNewton="1" absoluteResidualStoppingThreshold="1e-12"
        relativeInitialStoppingThreshold="0"/>)";
    auto sim = test::makeSimulation(chain(one));
    try {
        for (int i = 0; i < 20; ++i)
            sim->step();
        FAIL() << "one Newton iteration converged a nonlinear step to 1e-12 N";
    } catch (const SceneError& e) {
        const std::string what = e.what();
        EXPECT_NE(what.find("test.xml:2"), std::string::npos) << what;
        EXPECT_NE(what.find("/root/solver"), std::string::npos) << what;
        EXPECT_NE(what.find("not converged in 1 iterations"), std::string::npos) << what;
        EXPECT_NE(what.find("BDF-1 step"), std::string::npos) << what; // the first step is BDF-1
        EXPECT_NE(what.find("/root/springs"), std::string::npos) << what;
    }
}

} // namespace
} // namespace flexgraph
