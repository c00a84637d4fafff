// The files a scene names for reading (meshes, trajectories) are regular
// files: a FIFO, a device or a folder is refused at once with a message
// naming it, and a reader never allocates what a header promises before the
// data arrives. An out-of-memory while initialising is a located error that
// names the component and what it wanted. Checks that could hang or take the
// machine's memory run in a child process with a time limit
// (support/ChildProcess.h).

#include <filesystem>
#include <string>
#include <sys/stat.h>

#include <gtest/gtest.h>

#include "components/loader/GmshReader.h"
#include "components/loader/ObjReader.h"
#include "components/loader/SphereReader.h"
#include "components/loader/StlReader.h"
#include "components/loader/VtkReader.h"
#include "components/trajectory/TrajectoryFile.h"
#include "framework/io/InputFile.h"

#include "support/ChildProcess.h"
#include "support/TestScene.h"

namespace flexgraph {
namespace {

namespace fs = std::filesystem;

/// True when `read(file)` throws an exception of type E whose message holds `fragment`.
template <class E, class Read>
bool refuses(Read read, const std::string& file, const std::string& fragment) {
    try {
        read(file);
    } catch (const E& e) {
        const std::string what = e.what();
        if (what.find(fragment) != std::string::npos)
            return true;
        std::fprintf(stderr, "%s: the message '%s' lacks '%s'\n", file.c_str(), what.c_str(), fragment.c_str());
        return false;
    }
    std::fprintf(stderr, "%s was read\n", file.c_str());
    return false;
}

const std::string notRegular = "cannot open the mesh file (not a regular file: a FIFO, socket or device)";

class InputFiles : public ::testing::Test {
protected:
    void SetUp() override { folder_ = test::temporaryFolder("input-files"); }
    void TearDown() override { fs::remove_all(folder_); }
    std::string fifo(const std::string& name) const {
        const std::string path = folder_ + "/" + name;
        EXPECT_EQ(::mkfifo(path.c_str(), 0600), 0) << path;
        return path;
    }
    std::string folder_;
};

TEST_F(InputFiles, MeshReadersRefuseAFifoWithoutBlocking) {
    const std::string msh = fifo("mesh.msh"), vtk = fifo("mesh.vtk");
    const test::ChildResult r = test::runInChild([&] {
        return refuses<std::runtime_error>(readGmsh, msh, msh + ": " + notRegular) &&
               refuses<std::runtime_error>(readLegacyVtk, vtk, vtk + ": " + notRegular);
    });
    EXPECT_FALSE(r.timedOut) << "a reader blocked on the FIFO";
    EXPECT_EQ(r.exitCode, 0);
}

TEST_F(InputFiles, MeshReadersRefuseADeviceAndAFolder) {
    const test::ChildResult r = test::runInChild([&] {
        return refuses<std::runtime_error>(readGmsh, "/dev/zero", "/dev/zero: " + notRegular) &&
               refuses<std::runtime_error>(readLegacyVtk, "/dev/zero", "/dev/zero: " + notRegular) &&
               refuses<std::runtime_error>(readGmsh, folder_, "cannot open the mesh file (a folder)") &&
               refuses<std::runtime_error>(readLegacyVtk, folder_ + "/none.vtk", "(no such file)");
    });
    EXPECT_FALSE(r.timedOut) << "a reader read the device";
    EXPECT_EQ(r.exitCode, 0);
}

TEST_F(InputFiles, TheOtherMeshReadersRefuseAFifoAndADevice) {
    const std::string obj = fifo("mesh.obj"), stl = fifo("mesh.stl"), vtu = fifo("mesh.vtu"), sph = fifo("mesh.sph");
    const auto readObj = [](const std::string& f) {
        return flexgraph::readObj(f, {});
    };
    const test::ChildResult r = test::runInChild([&] {
        return refuses<std::runtime_error>(readObj, obj, obj + ": " + notRegular) &&
               refuses<std::runtime_error>(readStl, stl, stl + ": " + notRegular) &&
               refuses<std::runtime_error>(readVtk, vtu, vtu + ": " + notRegular) &&
               refuses<std::runtime_error>(readSpheres, sph, sph + ": " + notRegular) &&
               refuses<std::runtime_error>(readObj, "/dev/zero", "/dev/zero: " + notRegular) &&
               refuses<std::runtime_error>(readStl, "/dev/zero", "/dev/zero: " + notRegular) &&
               refuses<std::runtime_error>(readVtk, "/dev/zero", "/dev/zero: " + notRegular) &&
               refuses<std::runtime_error>(readSpheres, "/dev/zero", "/dev/zero: " + notRegular);
    });
    EXPECT_FALSE(r.timedOut) << "a reader blocked on the FIFO or read the device";
    EXPECT_EQ(r.exitCode, 0);
}

TEST_F(InputFiles, TrajectoryFilesMustBeRegularFiles) {
    const std::string pipe = fifo("plan.json"), device = folder_ + "/zero.csv";
    fs::create_symlink("/dev/zero", device);
    fs::create_directory(folder_ + "/folder.json");
    const test::ChildResult r = test::runInChild([&] {
        const auto read = [](const std::string& f) {
            return readTrajectoryFile(f);
        };
        return refuses<TrajectoryFileError>(read, pipe, "cannot open the trajectory file (not a regular file") &&
               refuses<TrajectoryFileError>(read, device, "cannot open the trajectory file (not a regular file") &&
               refuses<TrajectoryFileError>(read, folder_ + "/folder.json",
                                            "cannot open the trajectory file (a folder)");
    });
    EXPECT_FALSE(r.timedOut) << "the trajectory reader blocked or read the device";
    EXPECT_EQ(r.exitCode, 0);
}

TEST_F(InputFiles, ALoaderNamingAFifoIsALocatedError) {
    const std::string msh = fifo("mesh.msh");
    const test::ChildResult r = test::runInChild([&] {
        try {
            test::makeSimulation("<Node name=\"root\">\n  <MeshGmshLoader name=\"loader\" filename=\"" + msh +
                                     "\"/>\n</Node>\n",
                                 folder_ + "/scene.xml");
        } catch (const SceneError& e) {
            const Diagnostic& d = e.diagnostics().front();
            return d.where.line == 2 && d.componentPath == "/root/loader" &&
                   d.message.find(notRegular) != std::string::npos;
        }
        return false;
    });
    EXPECT_FALSE(r.timedOut);
    EXPECT_EQ(r.exitCode, 0);
}

TEST_F(InputFiles, RegularFilesGiveTheirSize) {
    test::writeFile(folder_ + "/a.msh", "12345");
    EXPECT_EQ(requireRegularFile(folder_ + "/a.msh", "mesh file"), 5u);
}

// Header counts are not allocated before the data: each of these small files
// announces 10^8 to 2 x 10^9 entries (gigabytes) and holds one.
TEST(MeshHeaders, HugeCountsEndAtTheEndOfTheFileNotInBadAlloc) {
    const std::string bad = std::string(FLEXGRAPH_SOURCE_DIR) + "/tests/data/bad/mesh/";
    const test::ChildResult r = test::runInChild([&] {
        if (test::addressSpaceLimitWorks && !test::limitAddressSpace(std::size_t{512} << 20))
            return false;
        return refuses<std::runtime_error>(readGmsh, bad + "huge_node_block.msh", "unexpected end of file") &&
               refuses<std::runtime_error>(readLegacyVtk, bad + "huge_point_count.vtk", "unexpected end of file") &&
               refuses<std::runtime_error>(readLegacyVtk, bad + "huge_cell_count.vtk", "unexpected end of file");
    });
    EXPECT_FALSE(r.timedOut);
    EXPECT_EQ(r.exitCode, 0);
}

// A grid under the 10-million-node guard that needs more memory than the
// process may take: an error naming the grid and the size, not std::bad_alloc.
TEST(OutOfMemory, ARegularGridSaysWhatItWanted) {
    if (!test::addressSpaceLimitWorks)
        GTEST_SKIP() << "the sanitizers' shadow memory does not allow an address-space limit";
    const test::ChildResult r = test::runInChild([] {
        if (!test::limitAddressSpace(std::size_t{256} << 20))
            return false;
        try {
            test::makeSimulation("<Node name=\"root\">\n  <RegularGridTopology name=\"grid\" n=\"200 200 200\"/>\n"
                                 "</Node>\n");
        } catch (const SceneError& e) {
            const Diagnostic& d = e.diagnostics().front();
            std::fprintf(stderr, "%s\n", d.format().c_str());
            return d.where.line == 2 && d.componentPath == "/root/grid" &&
                   d.message.find("out of memory building the grid n = 200 200 200: 8000000 nodes and their "
                                  "elements need about ") != std::string::npos;
        }
        return false;
    });
    EXPECT_FALSE(r.timedOut);
    EXPECT_EQ(r.exitCode, 0);
}

} // namespace
} // namespace flexgraph
