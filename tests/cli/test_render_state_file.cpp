// flexgraph render --state FILE checks the summary it reads: each type error
// names the file and the place in it (states["/root/dofs"][1][2], steps), and a
// "steps" that is not a whole number >= 0 is refused instead of becoming a
// frame number such as frame_-9223372036854775808.png.

#include <filesystem>

#include <gtest/gtest.h>

#include "support/TestScene.h"

namespace flexgraph {
namespace {

namespace fs = std::filesystem;

const char* scene = R"(<Node name="root">
  <MechanicalObject name="dofs" position="0 0 0  1 0 0"/>
</Node>
)";

struct Rendered {
    test::CommandResult result;
    std::string summary;
    std::string frames;
};

Rendered render(const std::string& summaryText) {
    const std::string dir = test::temporaryFolder("render-state");
    test::writeFile(dir + "/scene.xml", scene);
    test::writeFile(dir + "/summary.json", summaryText);
    Rendered r{test::runFlexgraph("render '" + dir + "/scene.xml' --state '" + dir + "/summary.json' --output '" + dir +
                                  "/frames' --quiet"),
               dir + "/summary.json", dir + "/frames"};
    return r;
}

void expectRefused(const std::string& summaryText, const std::string& place, const std::string& what) {
    const Rendered r = render(summaryText);
    EXPECT_EQ(r.result.exitCode, 1) << r.result.output;
    EXPECT_NE(r.result.output.find(r.summary + ": " + place + ": " + what), std::string::npos) << r.result.output;
    EXPECT_TRUE(!fs::exists(r.frames) || fs::is_empty(r.frames)) << "a refused state wrote frames";
    fs::remove_all(fs::path(r.summary).parent_path());
}

TEST(RenderStateFile, ATypeErrorNamesTheFileAndThePlace) {
    expectRefused(R"({"steps": 3, "states": {"/root/dofs": [[0, 0, 0], [1, 0, "x"]]}})",
                  R"(states["/root/dofs"][1][2])", "expected a finite number, found string");
    expectRefused(R"({"states": {"/root/dofs": [[0, 0, 0], 7]}})", R"(states["/root/dofs"][1])",
                  "expected an array of 3 numbers, found number");
    expectRefused(R"({"states": {"/root/dofs": [[0, 0, 0], [1, 0]]}})", R"(states["/root/dofs"][1])",
                  "expected an array of 3 numbers, found an array of 2");
    expectRefused(R"({"states": {"/root/dofs": {"a": 1}}})", R"(states["/root/dofs"])",
                  "expected an array of points, found object");
    expectRefused(R"({"states": {"/root/dofs": [[0, 0, 0]]}})", R"(states["/root/dofs"])",
                  "has 1 entries, the scene's state has 2");
    expectRefused(R"({"states": {"/root/nothing": []}})", R"(states["/root/nothing"])",
                  "not a mechanical state of the scene");
    expectRefused(R"([1, 2])", "the top level", "expected a JSON object");
}

TEST(RenderStateFile, StepsMustBeAWholeNumber) {
    const std::string states = R"("states": {"/root/dofs": [[0, 0, 0], [1, 0, 0]]})";
    expectRefused("{\"steps\": 2.5, " + states + "}", "steps",
                  "expected a whole number of steps from 0 to 1000000000, found the number 2.5");
    expectRefused("{\"steps\": 1e30, " + states + "}", "steps", "expected a whole number of steps");
    expectRefused("{\"steps\": -1, " + states + "}", "steps", "expected a whole number of steps");
    expectRefused("{\"steps\": \"12\", " + states + "}", "steps",
                  "expected a whole number of steps from 0 to 1000000000, found string");
}

} // namespace
} // namespace flexgraph
