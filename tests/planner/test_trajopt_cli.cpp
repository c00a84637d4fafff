// `flexgraph plan` on scenes the TrajectoryOptimizer must refuse at plan time
// (tests/data/bad/plan/: valid scenes, so `check` and `run` accept them):
// each announces its message in a first-line `<!-- expect: FRAGMENT -->`.
// The plan exits with 1, says why (naming FILE:LINE: for scene errors), and
// writes no trajectory file; a plan that does not converge still writes its
// report, with the best iterate, as plan.report.failed.json.

#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "support/TestScene.h"

namespace {

namespace fs = std::filesystem;

std::string expectation(const fs::path& file) {
    std::ifstream in(file);
    std::string line;
    std::getline(in, line);
    const std::string open = "<!-- expect: ", close = " -->";
    if (line.rfind(open, 0) != 0 || line.size() < open.size() + close.size())
        return {};
    return line.substr(open.size(), line.size() - open.size() - close.size());
}

std::string quoted(const std::string& s) {
    return "'" + s + "'";
}

TEST(TrajectoryOptimizerCli, RefusesEveryBadPlanWithAClearMessageAndNoTrajectory) {
    const fs::path folder = fs::path(FLEXGRAPH_SOURCE_DIR) / "tests" / "data" / "bad" / "plan";
    int cases = 0;
    for (const fs::directory_entry& e : fs::directory_iterator(folder)) {
        if (e.path().extension() != ".xml")
            continue;
        ++cases;
        const std::string fragment = expectation(e.path());
        ASSERT_FALSE(fragment.empty()) << e.path() << ": no expect comment on the first line";
        const std::string dir = flexgraph::test::temporaryFolder("trajopt_cli");
        const std::string output = dir + "/plan.json";
        const auto r =
            flexgraph::test::runFlexgraph("plan " + quoted(e.path().string()) + " --output " + quoted(output));
        EXPECT_EQ(r.exitCode, 1) << e.path() << "\n" << r.output;
        EXPECT_NE(r.output.find(fragment), std::string::npos) << e.path() << "\n" << r.output;
        EXPECT_FALSE(fs::exists(output)) << e.path();
        if (fragment == "did not converge") {
            EXPECT_FALSE(fs::exists(dir + "/plan.report.json")); // kept for a converged plan's report
            std::ifstream in(dir + "/plan.report.failed.json");
            ASSERT_TRUE(in.good());
            const nlohmann::json report = nlohmann::json::parse(in);
            EXPECT_FALSE(report["converged"].get<bool>());
            EXPECT_TRUE(report.contains("bestIterate"));
            EXPECT_FALSE(report["failure"].get<std::string>().empty());
        } else {
            EXPECT_NE(r.output.find(e.path().filename().string() + ":3:"), std::string::npos) << r.output;
        }
    }
    EXPECT_GE(cases, 3);
}

TEST(TrajectoryOptimizerCli, WritesTheSampledTrajectoryOfAConvergedPlan) {
    const std::string dir = flexgraph::test::temporaryFolder("trajopt_cli_ok");
    const fs::path scene = fs::path(dir) / "chain.xml";
    {
        // The coarse ring of not_converging.xml, allowed enough iterations.
        std::ifstream in(fs::path(FLEXGRAPH_SOURCE_DIR) / "tests" / "data" / "bad" / "plan" / "not_converging.xml");
        std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
        const std::string from = "iterations=\"2\"", to = "iterations=\"60\"";
        text.replace(text.find(from), from.size(), to);
        std::ofstream(scene) << text;
    }
    const auto r =
        flexgraph::test::runFlexgraph("plan " + quoted(scene.string()) + " --output " + quoted(dir + "/plan.json"));
    ASSERT_EQ(r.exitCode, 0) << r.output;
    std::ifstream in(dir + "/plan.json");
    const nlohmann::json plan = nlohmann::json::parse(in);
    std::ifstream reportIn(dir + "/plan.report.json");
    const nlohmann::json report = nlohmann::json::parse(reportIn);
    EXPECT_TRUE(report["converged"].get<bool>());
    EXPECT_LE(report["final"]["maxPenetration"].get<double>(), 1e-4);
    EXPECT_GT(report["history"].size(), 2u);
    EXPECT_FALSE(plan.dump().empty());
}

} // namespace
