// The rule for paths a scene names for writing (framework/io/OutputPath.h):
// relative, inside the output folder after normalisation, printable.

#include <gtest/gtest.h>

#include "framework/io/OutputPath.h"

namespace flexgraph {
namespace {

TEST(OutputPath, AcceptsRelativePathsInsideTheFolder) {
    for (const char* ok : {"ring", "ring.csv", "frames/ring", "a/b/c.vtu", "..ring", "ring..", "r.i.n.g"})
        EXPECT_EQ(outputPathViolation(ok), "") << ok;
}

TEST(OutputPath, RefusesEveryWayOut) {
    const std::vector<std::pair<std::string, std::string>> cases{
        {"", "is empty"},
        {"/home/user/.bashrc", "is absolute"},
        {"..", "holds '..'"},
        {"../x", "holds '..'"},
        {"a/../../x", "holds '..'"},
        {"a/..", "holds '..'"},
        {"frames/", "names a folder"},
        {"./x", "holds an empty or '.' component"},
        {"a//b", "holds an empty or '.' component"},
        {"a\\..\\b", "holds a backslash"},
        {std::string("a\nb"), "holds a control character"},
        {std::string("a\x7f"), "holds a control character"},
        {std::string("a\0b", 3), "holds a control character"},
    };
    for (const auto& [path, fragment] : cases) {
        const std::string why = outputPathViolation(path);
        EXPECT_NE(why.find(fragment), std::string::npos) << "'" << path << "': " << why;
        EXPECT_THROW(insideOutputFolder("/out", path), ComponentError) << path;
    }
}

TEST(OutputPath, JoinsAnAcceptedPathToTheFolder) {
    EXPECT_EQ(insideOutputFolder("/out", "frames/ring"), std::filesystem::path("/out/frames/ring"));
}

TEST(OutputPath, FieldRuleNamesThePath) {
    const Rule<FilePath> rule = rules::outputFile();
    EXPECT_EQ(rule.violation(FilePath{""}), "") << "empty: the component's default name";
    EXPECT_EQ(rule.violation(FilePath{"../x"}), "the output path '../x' holds '..': a scene writes only inside the "
                                                "run's output folder (--output)");
}

} // namespace
} // namespace flexgraph
