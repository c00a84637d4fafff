// The flexgraph program as a user meets it: --version, doc, check, run and
// its summary.json, determinism, output-folder errors, and a scene written in
// SOFA v24's own syntax.

#include <filesystem>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "components/BuiltinComponents.h"
#include "framework/core/ObjectFactory.h"
#include "framework/core/Text.h"

#include "support/TestScene.h"

namespace flexgraph {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

const std::string sourceDir = FLEXGRAPH_SOURCE_DIR;
const std::string chainScene = sourceDir + "/scenes/examples/hanging_chain.xml";
const std::string sofaScene = sourceDir + "/tests/data/scenes/sofa_syntax.scn";

bool contains(const std::string& text, const std::string& part) {
    return text.find(part) != std::string::npos;
}

/// The numbers of a field's text form ("0 0 0  0.1 0 0 ...").
std::vector<double> numbers(const std::string& text) {
    std::vector<double> out;
    for (std::string_view token : text::tokens(text))
        out.push_back(text::parseDouble(token).value());
    return out;
}

/// Runs `scene` for `steps` into a fresh folder and returns the folder.
std::string runInto(const std::string& scene, int steps, const std::string& hint) {
    const std::string out = test::temporaryFolder(hint);
    const test::CommandResult r =
        test::runFlexgraph("run '" + scene + "' --steps " + std::to_string(steps) + " --output '" + out + "'");
    EXPECT_EQ(r.exitCode, 0) << r.output;
    EXPECT_TRUE(fs::is_regular_file(out + "/summary.json")) << r.output;
    return out;
}

/// The text of summary.json after its `"states":` line: the final positions.
std::string statesSection(const std::string& summaryFile) {
    const std::string text = test::readFile(summaryFile);
    const std::size_t at = text.find("\n  \"states\":");
    return at == std::string::npos ? std::string() : text.substr(at);
}

TEST(Cli, VersionPrintsTheVersion) {
    const test::CommandResult r = test::runFlexgraph("--version");
    EXPECT_EQ(r.exitCode, 0);
    EXPECT_EQ(r.output, std::string("flexgraph ") + FLEXGRAPH_VERSION + "\n");
}

TEST(Cli, DocListsTheComponents) {
    const test::CommandResult r = test::runFlexgraph("doc");
    EXPECT_EQ(r.exitCode, 0) << r.output;
    EXPECT_TRUE(contains(r.output, "\nMechanicalObject ")) << r.output;
    EXPECT_TRUE(contains(r.output, "\nUniformMass ")) << r.output;
}

TEST(Cli, DocOfOneComponentShowsItsFieldsWithHelp) {
    ASSERT_GT(builtinComponentCount(), 0);
    const auto variants = ObjectFactory::instance().variants("UniformMass");
    ASSERT_FALSE(variants.empty());
    const std::unique_ptr<Component> mass = ObjectFactory::instance().create(*variants.front());
    const BaseData* totalMass = mass->findField("totalMass");
    ASSERT_NE(totalMass, nullptr);

    const test::CommandResult r = test::runFlexgraph("doc UniformMass");
    EXPECT_EQ(r.exitCode, 0) << r.output;
    EXPECT_TRUE(contains(r.output, "UniformMass<Vec3d>")) << r.output;
    EXPECT_TRUE(contains(r.output, "totalMass (double)")) << r.output;
    EXPECT_TRUE(contains(r.output, totalMass->help())) << r.output;
}

// The scene's own fields (dt, gravity, endTime) are documented like a component's.
TEST(Cli, DocOfNodeListsTheRootsFields) {
    const test::CommandResult r = test::runFlexgraph("doc Node");
    EXPECT_EQ(r.exitCode, 0) << r.output;
    for (const char* field : {"dt (double) = 0.01", "gravity (Vec3)", "endTime (double)"})
        EXPECT_TRUE(contains(r.output, field)) << field << "\n" << r.output;
    EXPECT_TRUE(contains(r.output, "flexgraph run without --steps runs endTime / dt steps")) << r.output;
}

TEST(Cli, DocOfAMisspelledTagSuggestsTheRightOne) {
    const test::CommandResult r = test::runFlexgraph("doc UniformMas");
    EXPECT_NE(r.exitCode, 0) << r.output;
    EXPECT_LT(r.exitCode, 128) << r.output;
    EXPECT_TRUE(contains(r.output, "did you mean 'UniformMass'")) << r.output;
}

TEST(Cli, CheckOnAGoodScenePrintsOk) {
    const test::CommandResult r = test::runFlexgraph("check '" + chainScene + "'");
    EXPECT_EQ(r.exitCode, 0) << r.output;
    EXPECT_TRUE(contains(r.output, chainScene + ": OK: 1 mechanical system(s), 18 DOFs")) << r.output;
}

TEST(Cli, RunsAreDeterministic) {
    const std::string a = runInto(chainScene, 200, "determinism-a");
    const std::string b = runInto(chainScene, 200, "determinism-b");
    const std::string statesA = statesSection(a + "/summary.json");
    const std::string statesB = statesSection(b + "/summary.json");
    EXPECT_TRUE(contains(statesA, "\"/root/chain/dofs\"")) << statesA;
    EXPECT_EQ(statesA, statesB);
    fs::remove_all(a);
    fs::remove_all(b);
}

TEST(Cli, SummaryHoldsTheRunsFigures) {
    const std::string out = runInto(chainScene, 200, "summary");
    const Json j = Json::parse(test::readFile(out + "/summary.json"));
    EXPECT_EQ(j.at("steps").get<int>(), 200);
    EXPECT_NEAR(j.at("simulatedTime").get<double>(), 2.0, 1e-9);
    EXPECT_GT(j.at("wallTime").get<double>(), 0.0);
    const int total = j.at("newtonIterations").at("total").get<int>();
    const int maxPerStep = j.at("newtonIterations").at("maxPerStep").get<int>();
    EXPECT_GE(total, 200); // at least one iteration per step: gravity moves the chain
    EXPECT_GE(maxPerStep, 1);
    EXPECT_LE(maxPerStep, total);
    EXPECT_TRUE(j.at("finalEnergy").at("total").is_number());
    const Json& chain = j.at("states").at("/root/chain/dofs");
    ASSERT_EQ(chain.size(), 6u);
    EXPECT_EQ(chain[0], Json::array({0.0, 0.0, 0.0})); // the anchor
    EXPECT_LT(chain[5][2].get<double>(), -0.5);        // the free end hangs lower than at rest
    fs::remove_all(out);
}

TEST(Cli, AnOutputPathThatCannotBeCreatedFailsBeforeRunning) {
    const std::string dir = test::temporaryFolder("bad-output");
    const std::string blocker = dir + "/a-file";
    test::writeFile(blocker, "not a folder");
    const std::string output = blocker + "/out";
    // A broken scene shows the order: the folder is refused before the scene is even read.
    const std::string brokenScene = sourceDir + "/tests/data/bad/unknown_tag.xml";
    for (const std::string& scene : {chainScene, brokenScene}) {
        const test::CommandResult r = test::runFlexgraph("run '" + scene + "' --steps 5 --output '" + output + "'");
        EXPECT_EQ(r.exitCode, 1) << r.output;
        EXPECT_TRUE(contains(r.output, "cannot create output folder '" + output + "'")) << r.output;
        EXPECT_FALSE(contains(r.output, "unknown component")) << r.output;
        EXPECT_FALSE(contains(r.output, "steps, t =")) << r.output;
    }
    EXPECT_EQ(test::readFile(blocker), "not a folder");
    fs::remove_all(dir);
}

TEST(Cli, SofaSyntaxSceneLoadsAndRunsWithFixedPointsUnmoved) {
    const test::CommandResult check = test::runFlexgraph("check '" + sofaScene + "'");
    EXPECT_EQ(check.exitCode, 0) << check.output;
    EXPECT_TRUE(contains(check.output, ": OK: 1 mechanical system(s), 48 DOFs")) << check.output;

    // The fixed points and their initial positions, from the scene itself.
    auto sim = test::makeSimulation(test::readFile(sofaScene), sofaScene);
    const BaseData* fixed = test::findByPath(sim->root(), "/root/beam/fixed")->findField("indices");
    const BaseData* initial = test::findByPath(sim->root(), "/root/beam/dofs")->findField("position");
    ASSERT_TRUE(fixed != nullptr && initial != nullptr);
    EXPECT_EQ(fixed->text(), "0 4 8 12");
    const std::vector<double> start = numbers(initial->text());
    ASSERT_EQ(start.size(), 48u);

    const std::string out = runInto(sofaScene, 50, "sofa-syntax");
    const Json j = Json::parse(test::readFile(out + "/summary.json"));
    EXPECT_EQ(j.at("steps").get<int>(), 50);
    const Json& points = j.at("states").at("/root/beam/dofs");
    ASSERT_EQ(points.size(), 16u);
    for (int i : {0, 4, 8, 12})
        for (int k = 0; k < 3; ++k)
            EXPECT_EQ(points[i][k].get<double>(), start[3 * i + k]) << "point " << i;
    EXPECT_LT(points[15][1].get<double>(), start[3 * 15 + 1] - 1e-3) << "the free end sags";
    fs::remove_all(out);
}

} // namespace
} // namespace flexgraph
