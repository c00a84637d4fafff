#pragma once
/// Helpers for the mesh loader tests: mesh files written by the test into a
/// fresh folder, a one-loader scene that reads them, and the located error a
/// bad file gives.

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "components/loader/MeshLoader.h"

#include "support/TestScene.h"

namespace flexgraph::test {

class MeshFiles : public ::testing::Test {
protected:
    void SetUp() override { folder_ = temporaryFolder("mesh-files"); }
    void TearDown() override { std::filesystem::remove_all(folder_); }

    /// Writes `content` (bytes) to FOLDER/name and returns its path.
    std::string write(const std::string& name, const std::string& content) const {
        const std::string path = folder_ + "/" + name;
        writeFile(path, content);
        return path;
    }

    /// A scene of one `tag` named "loader" reading `file`, initialised.
    std::unique_ptr<Simulation> load(const std::string& tag, const std::string& file,
                                     const std::string& attributes = "") const {
        return makeSimulation("<Node name=\"root\">\n  <" + tag + " name=\"loader\" filename=\"" + file + "\" " +
                              attributes + "/>\n</Node>\n");
    }
    static MeshLoader& loader(Simulation& sim) { return componentAt<MeshLoader>(sim, "/loader"); }

    /// The message of the error loading `file` gives; fails the test when it loads.
    std::string error(const std::string& tag, const std::string& file, const std::string& attributes = "") const {
        try {
            load(tag, file, attributes);
        } catch (const std::exception& e) {
            return e.what();
        }
        ADD_FAILURE() << file << " loaded";
        return {};
    }

    /// What `flexgraph check` prints for the scene of `load` (notices and warnings included).
    std::string checkOutput(const std::string& tag, const std::string& file, const std::string& attributes = "") const {
        const std::string scene =
            write("scene.xml", "<Node name=\"root\">\n  <" + tag + " name=\"loader\" filename=\"" + file + "\" " +
                                   attributes + "/>\n</Node>\n");
        const CommandResult r = runFlexgraph("check '" + scene + "'");
        EXPECT_EQ(r.exitCode, 0) << r.output;
        return r.output;
    }

    std::string folder_;
};

/// The error names the component, the file and what is wrong.
#define EXPECT_LOCATED(message, where, what)                                                                           \
    do {                                                                                                               \
        const std::string m_ = (message);                                                                              \
        EXPECT_NE(m_.find("/root/loader"), std::string::npos) << m_;                                                   \
        EXPECT_NE(m_.find(where), std::string::npos) << m_;                                                            \
        EXPECT_NE(m_.find(what), std::string::npos) << m_;                                                             \
    } while (false)

} // namespace flexgraph::test
