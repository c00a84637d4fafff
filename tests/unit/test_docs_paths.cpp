// The documentation cites the repository's files by path (`framework/...`,
// `scenes/paper/...`, links such as images/...). Files move and are renamed;
// these tests keep every cited path true: each one in README.md and docs/*.md
// must exist. Paths may be written with a brace list (`Beam.{h,cpp}`), a
// wildcard (`tests/data/bad/beam_*.xml`, at least one match) or as a stem
// naming a file pair (`framework/render/ColorBar`); `framework/...` is a
// placeholder, not a path.

#include <algorithm>
#include <cctype>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include <gtest/gtest.h>

namespace {

namespace fs = std::filesystem;

/// A path as the text cites it, with the line it is on.
struct Citation {
    std::string path;
    int line = 0;
    bool link = false; ///< a Markdown link target: relative to the document's folder
};

/// The folders at the repository's root whose paths the documents cite.
constexpr std::string_view citedRoots[] = {"framework/", "components/", "scenes/",  "tests/",
                                           "tools/",     "docs/",       "plugins/", "cmake/"};

bool pathCharacter(char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || std::string_view("_./{},*+-").find(c) != std::string::npos;
}

/// Drops what ends a sentence or a clause, which is not part of the path.
std::string trimPunctuation(std::string p) {
    while (!p.empty() && std::string_view(".,:;").find(p.back()) != std::string::npos)
        p.pop_back();
    return p;
}

/// Repository paths in one line of text: runs of path characters that start
/// with a cited root and are not the tail of a longer word or path.
void repositoryPaths(std::string_view line, int number, std::vector<Citation>& out) {
    for (std::size_t i = 0; i < line.size(); ++i) {
        if (i > 0 && pathCharacter(line[i - 1]))
            continue;
        const auto root = std::find_if(std::begin(citedRoots), std::end(citedRoots),
                                       [&](std::string_view r) { return line.substr(i).starts_with(r); });
        if (root == std::end(citedRoots))
            continue;
        std::size_t end = i;
        while (end < line.size() && pathCharacter(line[end]))
            ++end;
        out.push_back({trimPunctuation(std::string(line.substr(i, end - i))), number, false});
        i = end;
    }
}

/// Markdown link targets `](target)` that are neither web addresses nor anchors.
void linkTargets(std::string_view line, int number, std::vector<Citation>& out) {
    for (std::size_t at = line.find("]("); at != std::string_view::npos; at = line.find("](", at + 2)) {
        const std::size_t close = line.find(')', at + 2);
        if (close == std::string_view::npos)
            break;
        std::string target(line.substr(at + 2, close - at - 2));
        target = target.substr(0, target.find('#'));
        if (target.empty() || target.find("://") != std::string::npos || target.starts_with("mailto:"))
            continue;
        out.push_back({target, number, true});
    }
}

std::vector<Citation> citations(const std::string& text) {
    std::vector<Citation> out;
    std::istringstream in(text);
    std::string line;
    for (int number = 1; std::getline(in, line); ++number) {
        repositoryPaths(line, number, out);
        linkTargets(line, number, out);
    }
    return out;
}

/// `a/{b,c}.h` -> `a/b.h`, `a/c.h` (one brace list per path is all the documents use; nested lists are not).
std::vector<std::string> expandBraces(const std::string& path) {
    const std::size_t open = path.find('{');
    const std::size_t close = path.find('}', open);
    if (open == std::string::npos || close == std::string::npos)
        return {path};
    std::vector<std::string> out;
    const std::string choices = path.substr(open + 1, close - open - 1);
    std::size_t start = 0;
    for (std::size_t comma = choices.find(',');; comma = choices.find(',', start)) {
        out.push_back(path.substr(0, open) + choices.substr(start, comma - start) + path.substr(close + 1));
        if (comma == std::string::npos)
            break;
        start = comma + 1;
    }
    return out;
}

/// Whether `name` matches `pattern`, whose '*' stands for any run of characters.
bool wildcardMatch(std::string_view pattern, std::string_view name) {
    const std::size_t star = pattern.find('*');
    if (star == std::string_view::npos)
        return pattern == name;
    if (!name.starts_with(pattern.substr(0, star)))
        return false;
    const std::string_view rest = pattern.substr(star + 1);
    for (std::size_t from = star; from <= name.size(); ++from)
        if (wildcardMatch(rest, name.substr(from)))
            return true;
    return false;
}

/// Whether one cited path (no braces) names something in the repository.
bool exists(const fs::path& base, const std::string& cited) {
    const fs::path p = base / cited;
    if (cited.ends_with("/"))
        return fs::is_directory(p);
    if (fs::exists(p))
        return true;
    const fs::path folder = p.parent_path();
    if (!fs::is_directory(folder))
        return false;
    const std::string name = p.filename().string();
    const bool wildcard = name.find('*') != std::string::npos;
    for (const fs::directory_entry& e : fs::directory_iterator(folder)) {
        const std::string entry = e.path().filename().string();
        // A wildcard matches; a stem names its files (ColorBar: ColorBar.h and ColorBar.cpp).
        if (wildcard ? wildcardMatch(name, entry) : entry.starts_with(name + "."))
            return true;
    }
    return false;
}

/// The cited paths of `document` that do not exist, as "file:line: path".
std::vector<std::string> missingPaths(const fs::path& root, const fs::path& document, int& checked) {
    std::ifstream in(document);
    std::stringstream text;
    text << in.rdbuf();
    std::vector<std::string> missing;
    for (const Citation& c : citations(text.str())) {
        if (c.path.find("...") != std::string::npos)
            continue; // a placeholder: framework/..., include/flexgraph/components/...
        const fs::path base = c.link ? document.parent_path() : root;
        for (const std::string& p : expandBraces(c.path)) {
            ++checked;
            if (!exists(base, p))
                missing.push_back(fs::relative(document, root).string() + ":" + std::to_string(c.line) + ": " + p);
        }
    }
    return missing;
}

std::vector<fs::path> documents(const fs::path& root) {
    std::vector<fs::path> out{root / "README.md"};
    for (const fs::directory_entry& e : fs::directory_iterator(root / "docs"))
        if (e.path().extension() == ".md")
            out.push_back(e.path());
    std::sort(out.begin(), out.end());
    return out;
}

TEST(DocsPaths, FindsPathsInProseCodeAndLinks) {
    const std::vector<Citation> found =
        citations("See `framework/core/Data.h`, and scenes/paper/x.xml.\n"
                  "![strip](images/a.png) [arch](docs/architecture.md#layout) [web](https://e.org/tools/x)\n"
                  "build/release/tools/flexgraph/flexgraph run tests/data/bad/*.xml\n");
    std::vector<std::string> paths;
    for (const Citation& c : found)
        paths.push_back(c.path + (c.link ? " (link)" : "") + " @" + std::to_string(c.line));
    // build/release/tools/... is a build product (the root is build/), not a cited source path.
    EXPECT_EQ(paths, (std::vector<std::string>{"framework/core/Data.h @1", "scenes/paper/x.xml @1",
                                               "docs/architecture.md @2", "images/a.png (link) @2",
                                               "docs/architecture.md (link) @2", "tests/data/bad/*.xml @3"}));
}

TEST(DocsPaths, BracesWildcardsAndStemsResolve) {
    EXPECT_EQ(expandBraces("components/beam/BeamElement.{h,cpp}"),
              (std::vector<std::string>{"components/beam/BeamElement.h", "components/beam/BeamElement.cpp"}));
    const fs::path root = FLEXGRAPH_SOURCE_DIR;
    EXPECT_TRUE(exists(root, "tests/data/bad/*.xml"));
    EXPECT_TRUE(exists(root, "framework/core/Data"));
    EXPECT_TRUE(exists(root, "framework/core/"));
    EXPECT_FALSE(exists(root, "framework/core/Data.h/"));
    EXPECT_FALSE(exists(root, "framework/core/NoSuchFile.h"));
    EXPECT_FALSE(exists(root, "tests/data/bad/*.nothing"));
    EXPECT_FALSE(exists(root, "framework/core/Dat")); // a stem is the whole name before the extension
}

TEST(DocsPaths, EveryCitedPathExists) {
    const fs::path root = FLEXGRAPH_SOURCE_DIR;
    int checked = 0;
    std::vector<std::string> missing;
    for (const fs::path& document : documents(root))
        for (std::string& m : missingPaths(root, document, checked))
            missing.push_back(std::move(m));
    EXPECT_GT(checked, 100) << "the documents cite far more paths than were found: is the scanner broken?";
    std::string report;
    for (const std::string& m : missing)
        report += "\n  " + m;
    EXPECT_TRUE(missing.empty()) << "paths cited in the documentation that do not exist:" << report;
}

} // namespace
