// Every malformed scene of tests/data/bad/ must be refused by `flexgraph check`
// and `flexgraph run` with a clear message: exit code 1-127 (no crash), the
// message fragment the scene announces, and FILE:LINE: of the faulty line.
//
// A case announces what it expects in comments at its top:
//   <!-- expect: FRAGMENT -->      (first line; more expect lines may follow)
//   <!-- expect-in: include/x.xml --> the error is located in that file (relative)
//   <!-- fails-at: run -->         the scene is valid and only the run fails
// Files named *.inc.xml (and the include/ folder) are helpers, not cases.

#include <algorithm>
#include <filesystem>
#include <sstream>

#include <gtest/gtest.h>

#include "support/TestScene.h"

namespace flexgraph {
namespace {

namespace fs = std::filesystem;

const fs::path badFolder = fs::path(FLEXGRAPH_SOURCE_DIR) / "tests" / "data" / "bad";

struct BadScene {
    std::string file;                   ///< absolute path of the case
    std::vector<std::string> fragments; ///< all must appear in the error line
    std::string locatedIn;              ///< file the error names (the case, or an included file)
    bool failsAtRun = false;            ///< `check` accepts it; only `run` fails
    bool headerOk = false;              ///< the first line is an expect comment
};

void PrintTo(const BadScene& c, std::ostream* os) {
    *os << c.file;
}

std::string stem(const BadScene& c) {
    return fs::path(c.file).stem().string();
}

/// The text of `<!-- KEY: VALUE -->` if `line` is such a comment, else "".
std::string directive(const std::string& line, const std::string& key) {
    const std::string open = "<!-- " + key + ": ", close = " -->";
    if (line.rfind(open, 0) != 0 || line.size() < open.size() + close.size() ||
        line.compare(line.size() - close.size(), close.size(), close) != 0)
        return {};
    return line.substr(open.size(), line.size() - open.size() - close.size());
}

BadScene readCase(const fs::path& file) {
    BadScene c{file.string(), {}, file.string()};
    std::istringstream in(test::readFile(file.string()));
    std::string line;
    for (int n = 1; std::getline(in, line) && line.rfind("<!--", 0) == 0; ++n) {
        if (const std::string f = directive(line, "expect"); !f.empty()) {
            c.fragments.push_back(f);
            c.headerOk = c.headerOk || n == 1;
        } else if (const std::string where = directive(line, "expect-in"); !where.empty()) {
            c.locatedIn = (file.parent_path() / where).lexically_normal().string();
        } else if (directive(line, "fails-at") == "run") {
            c.failsAtRun = true;
        }
    }
    return c;
}

std::vector<BadScene> listCases() {
    std::vector<BadScene> cases;
    for (const fs::directory_entry& e : fs::directory_iterator(badFolder)) {
        const std::string name = e.path().filename().string();
        const bool helper = name.size() > 8 && name.ends_with(".inc.xml");
        if (e.is_regular_file() && e.path().extension() == ".xml" && !helper)
            cases.push_back(readCase(e.path()));
    }
    std::sort(cases.begin(), cases.end(), [](const auto& a, const auto& b) { return a.file < b.file; });
    return cases;
}

int lineCount(const std::string& file) {
    const std::string text = test::readFile(file);
    return static_cast<int>(std::count(text.begin(), text.end(), '\n')) + (text.empty() || text.back() == '\n' ? 0 : 1);
}

/// True when some line of `output` reads "FILE:LINE: error: ..." with a line of
/// FILE and contains every fragment.
bool hasLocatedError(const std::string& output, const BadScene& c) {
    const int lines = std::max(1, lineCount(c.locatedIn));
    std::istringstream in(output);
    std::string line;
    while (std::getline(in, line)) {
        if (line.rfind(c.locatedIn + ":", 0) != 0)
            continue;
        std::size_t end = c.locatedIn.size() + 1;
        int number = 0;
        while (end < line.size() && std::isdigit(static_cast<unsigned char>(line[end])))
            number = number * 10 + (line[end++] - '0');
        if (end == c.locatedIn.size() + 1 || line.compare(end, 9, ": error: ") != 0 || number < 1 || number > lines)
            continue;
        if (std::all_of(c.fragments.begin(), c.fragments.end(),
                        [&](const std::string& f) { return line.find(f) != std::string::npos; }))
            return true;
    }
    return false;
}

std::string quoted(const std::string& path) {
    return "'" + path + "'";
}

class BadSceneTest : public ::testing::TestWithParam<BadScene> {};

TEST_P(BadSceneTest, CheckAndRunRefuseItWithALocatedMessage) {
    const BadScene& c = GetParam();
    ASSERT_TRUE(c.headerOk) << c.file << ": the first line must be <!-- expect: FRAGMENT -->";
    ASSERT_TRUE(fs::is_regular_file(c.locatedIn)) << c.locatedIn;

    const test::CommandResult check = test::runFlexgraph("check " + quoted(c.file));
    if (c.failsAtRun) {
        EXPECT_EQ(check.exitCode, 0) << check.output;
        EXPECT_NE(check.output.find(": OK:"), std::string::npos) << check.output;
    } else {
        EXPECT_GT(check.exitCode, 0) << check.output;
        EXPECT_LT(check.exitCode, 128) << "check crashed:\n" << check.output;
        EXPECT_TRUE(hasLocatedError(check.output, c))
            << "check output lacks '" << c.locatedIn << ":LINE: error:' with the expected text:\n"
            << check.output;
    }

    const std::string out = test::temporaryFolder("bad-" + stem(c));
    const test::CommandResult run = test::runFlexgraph("run " + quoted(c.file) + " --output " + quoted(out));
    EXPECT_GT(run.exitCode, 0) << run.output;
    EXPECT_LT(run.exitCode, 128) << "run crashed:\n" << run.output;
    EXPECT_TRUE(hasLocatedError(run.output, c))
        << "run output lacks '" << c.locatedIn << ":LINE: error:' with the expected text:\n"
        << run.output;
    EXPECT_FALSE(fs::exists(fs::path(out) / "summary.json")) << "a failed run left a summary";
    fs::remove_all(out);
}

std::string caseName(const ::testing::TestParamInfo<BadScene>& info) {
    std::string name = stem(info.param);
    for (char& ch : name)
        if (!std::isalnum(static_cast<unsigned char>(ch)))
            ch = '_';
    return name;
}

INSTANTIATE_TEST_SUITE_P(Cases, BadSceneTest, ::testing::ValuesIn(listCases()), caseName);

TEST(BadScenes, FolderHoldsEnoughCases) {
    const std::vector<BadScene> cases = listCases();
    EXPECT_GE(cases.size(), 25u);
    const auto runOnly = std::count_if(cases.begin(), cases.end(), [](const BadScene& c) { return c.failsAtRun; });
    // A few errors exist only once the run computes something (a diverging
    // Newton solve, a matrix's structure, a configuration the first step
    // reaches); every other must be caught by check.
    EXPECT_LE(runOnly * 50, static_cast<std::ptrdiff_t>(cases.size()))
        << runOnly << " of " << cases.size() << " cases fail only at the run: most must be caught before it";
}

// An empty file cannot carry an expect comment: it is written here.
TEST(BadScenes, EmptyFileIsRefused) {
    const std::string dir = test::temporaryFolder("empty-scene");
    const std::string file = dir + "/empty.xml";
    test::writeFile(file, "");
    for (const std::string& command : {"check " + quoted(file), "run " + quoted(file) + " --output " + quoted(dir)}) {
        const test::CommandResult r = test::runFlexgraph(command);
        EXPECT_EQ(r.exitCode, 1) << r.output;
        EXPECT_NE(r.output.find(file + ":1: error: the scene holds no element"), std::string::npos) << r.output;
    }
    EXPECT_FALSE(fs::exists(fs::path(dir) / "summary.json"));
    fs::remove_all(dir);
}

TEST(BadScenes, MissingSceneFileIsRefused) {
    const std::string file = (badFolder / "no_such_scene.xml").string();
    const test::CommandResult r = test::runFlexgraph("check " + quoted(file));
    EXPECT_EQ(r.exitCode, 1) << r.output;
    EXPECT_NE(r.output.find("cannot open scene file '" + file + "': no such file"), std::string::npos) << r.output;
}

} // namespace
} // namespace flexgraph
