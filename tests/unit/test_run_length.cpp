// How many steps a run makes (framework/simulation/RunLength.h): --steps,
// else the root node's endTime / dt (a whole number of steps), else one.

#include <gtest/gtest.h>

#include "framework/io/SceneLoader.h"
#include "framework/simulation/RunLength.h"

namespace flexgraph {
namespace {

std::unique_ptr<Node> root(const std::string& attributes) {
    Diagnostics notices;
    return loadSceneFromText("<Node name=\"root\" " + attributes + "/>", "length.xml", notices);
}

TEST(RunLength, CommandLineWinsOverEndTime) {
    const RunLength l = runLength(*root("dt=\"0.01\" endTime=\"4.5\""), 7);
    EXPECT_EQ(l.steps, 7);
    EXPECT_EQ(l.source, RunLength::Source::CommandLine);
}

TEST(RunLength, EndTimeOverDtIsTheStepCount) {
    const RunLength l = runLength(*root("dt=\"0.01\" endTime=\"4.5\""), std::nullopt);
    EXPECT_EQ(l.steps, 450); // 4.5 / 0.01 = 449.99999999999994 in doubles: within the tolerance
    EXPECT_EQ(l.source, RunLength::Source::EndTime);
    EXPECT_EQ(runLength(*root("dt=\"1\" endTime=\"1\""), std::nullopt).steps, 1);
    EXPECT_EQ(runLength(*root("endTime=\"2\""), std::nullopt).steps, 200); // the default dt, 0.01 s
}

TEST(RunLength, WithoutEitherOneStepIsRunAndTheAdviceSaysHowToSetIt) {
    const auto r = root("dt=\"0.01\"");
    const RunLength l = runLength(*r, std::nullopt);
    EXPECT_EQ(l.steps, 1);
    EXPECT_EQ(l.source, RunLength::Source::Default);
    EXPECT_NE(defaultRunLengthAdvice(*r).find("set endTime=\"T\" (s) on the root <Node> or pass --steps N"),
              std::string::npos);
}

std::string errorOf(const std::string& attributes) {
    try {
        runLength(*root(attributes), std::nullopt);
    } catch (const SceneError& e) {
        return e.what();
    }
    return "";
}

TEST(RunLength, EndTimeMustBeAWholeNumberOfSteps) {
    EXPECT_EQ(errorOf("dt=\"0.01\" endTime=\"0.015\""),
              "length.xml:1: error: /root: endTime 0.015 s with dt 0.01 s is 1.5 steps, not a whole number of "
              "steps: make endTime a multiple of dt (e.g. 0.02)");
    EXPECT_NE(errorOf("dt=\"0.01\" endTime=\"0.001\"").find("is 0.1 steps, not a whole number"), std::string::npos);
    EXPECT_NE(errorOf("dt=\"1e-12\" endTime=\"1e300\"").find("more than 1000000000; shorten the run"),
              std::string::npos);
}

TEST(RunLength, EndTimeMustBePositive) {
    Diagnostics notices;
    EXPECT_THROW(loadSceneFromText("<Node name=\"root\" endTime=\"0\"/>", "length.xml", notices), SceneError);
}

} // namespace
} // namespace flexgraph
