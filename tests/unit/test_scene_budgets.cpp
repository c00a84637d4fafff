// Resource bounds of the loader against hostile scenes, generated here at run
// time (not committed): include fan-out (files that include the next one
// twice), 100,000 siblings (name checks), a 5 MB tag and a 5 MB attribute
// name (closest-name suggestions and echoed tokens). Each must fail, or load,
// in bounded time and with a bounded message.

#include <chrono>
#include <filesystem>

#include <gtest/gtest.h>

#include "framework/core/Text.h"
#include "framework/io/SceneLoader.h"

#include "support/TestScene.h"

namespace flexgraph {
namespace {

namespace fs = std::filesystem;

double secondsSince(std::chrono::steady_clock::time_point start) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

/// Generous bounds: the fixed loader takes well under a second for each case
/// in Release (see docs/performance.md); ASan is a few times slower. Before
/// the fix the siblings took over 60 s and the long tag 15 s.
constexpr double maxSeconds = 20;

std::string loadError(const std::string& xml, const std::string& name = "hostile.xml") {
    Diagnostics notices;
    try {
        loadSceneFromText(xml, name, notices);
    } catch (const SceneError& e) {
        return e.what();
    }
    return "";
}

TEST(SceneBudgets, IncludeFanOutStopsAtTheElementBudgetNamingTheChain) {
    // 23 files, each including the next twice: 2^22 copies of the last one.
    const std::string dir = test::temporaryFolder("include-bomb");
    const int files = 23;
    for (int i = 0; i < files; ++i) {
        const std::string next = "f" + std::to_string(i + 1) + ".xml";
        const std::string body = i + 1 < files
                                     ? "  <include href=\"" + next + "\"/>\n  <include href=\"" + next + "\"/>\n"
                                     : "  <MechanicalObject position=\"0 0 0\"/>\n";
        // Included roots named "Group" insert their children (SOFA's rule), so the copies pile up in /n.
        const std::string root = i == 0 ? "n" : "Group";
        test::writeFile(dir + "/f" + std::to_string(i) + ".xml", "<Node name=\"" + root + "\">\n" + body + "</Node>\n");
    }
    const auto start = std::chrono::steady_clock::now();
    std::string error;
    try {
        Diagnostics notices;
        loadScene(dir + "/f0.xml", notices);
    } catch (const SceneError& e) {
        ASSERT_EQ(e.diagnostics().size(), 1u) << "one error, not one per element past the budget";
        error = e.diagnostics().front().format();
    }
    const double seconds = secondsSince(start);
    EXPECT_LT(seconds, maxSeconds);
    EXPECT_NE(error.find("error: /n: the scene expands more than 10000 <include> elements: the loader's bound on one "
                         "scene, against include fan-out (reached through the includes at " +
                         dir + "/f0.xml:2 > " + dir + "/f1.xml:2"),
              std::string::npos)
        << error;
    EXPECT_LT(error.size(), 8000u);
    std::printf("include fan-out (2^22 expansions): refused in %.3f s\n", seconds);
    fs::remove_all(dir);
}

TEST(SceneBudgets, ElementBudgetCoversOneLargeFileIncludedManyTimes) {
    // Few includes, each of many elements: the element budget, not the include one.
    const std::string dir = test::temporaryFolder("include-wide");
    std::string part = "<Node name=\"n\">\n";
    for (int i = 0; i < 1000; ++i)
        part += "  <Node name=\"c" + std::to_string(i) + "\"/>\n";
    test::writeFile(dir + "/part.xml", part + "</Node>\n");
    std::string scene = "<Node name=\"root\">\n";
    for (int i = 0; i < 300; ++i)
        scene += "  <Node name=\"p" + std::to_string(i) + "\"><include href=\"part.xml\"/></Node>\n";
    test::writeFile(dir + "/scene.xml", scene + "</Node>\n");
    std::string error;
    try {
        Diagnostics notices;
        loadScene(dir + "/scene.xml", notices);
    } catch (const SceneError& e) {
        ASSERT_EQ(e.diagnostics().size(), 1u);
        error = e.diagnostics().front().format();
    }
    EXPECT_NE(error.find("the scene expands to more than 250000 elements (nodes, components, includes)"),
              std::string::npos)
        << error;
    EXPECT_NE(error.find("(reached through the includes at " + dir + "/scene.xml:"), std::string::npos) << error;
    fs::remove_all(dir);
}

TEST(SceneBudgets, HundredThousandSiblingsLoadInLinearTime) {
    std::string xml = "<Node name=\"root\">\n";
    for (int i = 0; i < 100'000; ++i)
        xml += "  <Node name=\"n" + std::to_string(i) + "\"/>\n";
    xml += "  <Node name=\"n99999\"/>\n</Node>\n"; // the last name is taken: still found
    const auto start = std::chrono::steady_clock::now();
    const std::string error = loadError(xml);
    const double seconds = secondsSince(start);
    EXPECT_LT(seconds, maxSeconds);
    EXPECT_NE(error.find("hostile.xml:100002: error: /root: the name 'n99999' is already used by a child node"),
              std::string::npos)
        << error.substr(0, 2000);
    std::printf("100,000 sibling nodes: loaded in %.3f s\n", seconds);
}

TEST(SceneBudgets, HundredThousandUnnamedComponentsAreNamedInLinearTime) {
    std::string xml = "<Node name=\"root\">\n";
    for (int i = 0; i < 100'000; ++i)
        xml += "  <BoxROI box=\"0 0 0 1 1 1\"/>\n";
    const auto start = std::chrono::steady_clock::now();
    Diagnostics notices;
    const auto root = loadSceneFromText(xml + "</Node>\n", "many.xml", notices);
    const double seconds = secondsSince(start);
    EXPECT_LT(seconds, maxSeconds);
    EXPECT_EQ(root->components().back()->name(), "BoxROI100000");
    std::printf("100,000 unnamed sibling components: loaded in %.3f s\n", seconds);
}

TEST(SceneBudgets, FiveMegabyteTagIsEchoedShortAndNotSuggestedFor) {
    const std::string tag(5 << 20, 'A');
    const auto start = std::chrono::steady_clock::now();
    const std::string error = loadError("<Node name=\"root\">\n  <" + tag + "/>\n</Node>\n");
    const double seconds = secondsSince(start);
    EXPECT_LT(seconds, maxSeconds);
    EXPECT_NE(error.find("hostile.xml:2: error: /root/" + tag.substr(0, 64) +
                         "...(5242880 bytes): unknown component <" + tag.substr(0, 64) + "...(5242880 bytes)>"),
              std::string::npos)
        << error.substr(0, 2000);
    EXPECT_EQ(error.find("did you mean"), std::string::npos);
    EXPECT_LT(error.size(), 1000u);
    std::printf("5 MB tag: refused in %.3f s with a %zu-byte message\n", seconds, error.size());
}

TEST(SceneBudgets, FiveMegabyteAttributeNameIsEchoedShort) {
    const std::string name(5 << 20, 'x');
    const auto start = std::chrono::steady_clock::now();
    const std::string error =
        loadError("<Node name=\"root\">\n  <MechanicalObject " + name + "=\"1\" position=\"0 0 0\"/>\n</Node>\n");
    EXPECT_LT(secondsSince(start), maxSeconds);
    EXPECT_NE(error.find("unknown attribute '" + name.substr(0, 64) + "...(5242880 bytes)' of <MechanicalObject>"),
              std::string::npos)
        << error.substr(0, 2000);
    EXPECT_LT(error.size(), 1000u);
}

TEST(SceneBudgets, SuggestionsStillFindNearNames) {
    EXPECT_NE(loadError("<Node name=\"root\">\n  <MechanicalObjet position=\"0 0 0\"/>\n</Node>\n")
                  .find("unknown component <MechanicalObjet>; did you mean 'MechanicalObject'?"),
              std::string::npos);
    const std::vector<std::string> names{"totalMass", "vertexMass"};
    EXPECT_EQ(text::closestName("totalMas", names), "totalMass");
    EXPECT_EQ(text::closestName(std::string(text::maxSuggestedLength + 1, 'a'), names), std::nullopt);
}

TEST(SceneBudgets, QuotedTokensAreCutOnACharacterBoundary) {
    EXPECT_EQ(text::quoted("short"), "'short'");
    const std::string exact(text::maxEchoedLength, 'a');
    EXPECT_EQ(text::quoted(exact), "'" + exact + "'");
    // 63 ASCII bytes then a 2-byte character across the cut: it is left out whole.
    const std::string accented = std::string(63, 'a') + "\xC3\xA9" + "bc";
    EXPECT_EQ(text::abbreviated(accented), std::string(63, 'a') + "...(67 bytes)");
}

} // namespace
} // namespace flexgraph
