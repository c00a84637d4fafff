// Snapshot frames of scenes: every paper scene renders its objects with a
// coverage in a stated range, frames are byte-identical across runs, several
// cameras get a folder each, bad input fails before any step, and a run that
// fails keeps the frames it finished.

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include <gtest/gtest.h>

#include "framework/io/SceneLoader.h"
#include "framework/render/Renderer.h"
#include "framework/render/SnapshotRecorder.h"
#include "framework/render/VisualModel.h"
#include "framework/simulation/Simulation.h"

#include "support/TestScene.h"

namespace flexgraph {
namespace {

namespace fs = std::filesystem;

const fs::path paperScenes = fs::path(FLEXGRAPH_SOURCE_DIR) / "scenes" / "paper";

std::string quoted(const std::string& s) {
    return "'" + s + "'";
}

struct Coverage {
    double objects = 0; ///< fraction of the image's pixels not background, without the ground
    bool touchesBorder = false;
};

/// The scene's first camera, the ground off: the fraction of pixels the objects cover.
Coverage objectCoverage(const std::string& scene, long steps) {
    Diagnostics notices;
    Simulation sim(loadScene((paperScenes / scene).string(), notices));
    sim.init();
    for (long k = 0; k < steps; ++k)
        sim.step();
    const SnapshotRecorder recorder(sim, test::temporaryFolder("coverage"), {});
    RenderScene drawn = recorder.gatherScene();
    drawn.ground = false;
    drawn.background = {1, 1, 1};
    EXPECT_FALSE(sim.compiled().cameras.empty()) << scene << " has no OffscreenCamera";
    const Image image = Renderer().render(drawn, sim.compiled().cameras.front()->view());
    Coverage c;
    long covered = 0;
    for (int y = 0; y < image.height; ++y)
        for (int x = 0; x < image.width; ++x) {
            const std::uint8_t* p = image.pixel(x, y);
            if (p[0] != 255 || p[1] != 255 || p[2] != 255) {
                ++covered;
                c.touchesBorder = c.touchesBorder || y == image.height - 1 || x == 0 || x == image.width - 1;
            }
        }
    c.objects = static_cast<double>(covered) / (static_cast<double>(image.width) * image.height);
    std::printf("%s after %ld step(s): objects cover %.4f of the frame\n", scene.c_str(), steps, c.objects);
    return c;
}

// The ranges: measured coverage (beam scenes 0.150 at the start, the FEM ring 0.053 stretched)
// with margins; below the range something is missing, above it the camera is too close.
TEST(Snapshots, BeamRingScenesCoverTheirStatedRange) {
    for (const char* scene : {"oring_beam_success.xml", "oring_beam_failure.xml"}) {
        const Coverage c = objectCoverage(scene, 0);
        EXPECT_GT(c.objects, 0.12) << scene;
        EXPECT_LT(c.objects, 0.35) << scene;
        EXPECT_FALSE(c.touchesBorder) << scene << ": the cylinder should be wholly in view";
    }
}

TEST(Snapshots, TetrahedralRingSceneCoversItsStatedRange) {
    const Coverage c = objectCoverage("oring_fem_pull.xml", 1);
    EXPECT_GT(c.objects, 0.03);
    EXPECT_LT(c.objects, 0.15);
    EXPECT_FALSE(c.touchesBorder);
}

// The scenes that share the tetrahedral world (the plan and its dynamic
// replay) and the CHOMP scene (the beam world), at their start.
TEST(Snapshots, PlanningScenesCoverTheirStatedRange) {
    for (const char* scene : {"oring_tetra_plan.xml", "oring_tetra_replay.xml", "oring_beam_chomp.xml"}) {
        const Coverage c = objectCoverage(scene, 0);
        EXPECT_GT(c.objects, 0.12) << scene;
        EXPECT_LT(c.objects, 0.35) << scene;
        EXPECT_FALSE(c.touchesBorder) << scene << ": the cylinder should be wholly in view";
    }
}

TEST(Snapshots, RenderCommandIsDeterministic) {
    const std::string a = test::temporaryFolder("render-a"), b = test::temporaryFolder("render-b");
    const std::string scene = quoted((paperScenes / "oring_beam_success.xml").string());
    const test::CommandResult ra = test::runFlexgraph("render " + scene + " --output " + quoted(a));
    const test::CommandResult rb = test::runFlexgraph("render " + scene + " --output " + quoted(b));
    ASSERT_EQ(ra.exitCode, 0) << ra.output;
    ASSERT_EQ(rb.exitCode, 0) << rb.output;
    const std::string first = test::readFile(a + "/frame_000000.png");
    EXPECT_GT(first.size(), 10000u);
    EXPECT_EQ(first, test::readFile(b + "/frame_000000.png"));
    const Image image = decodePng(first);
    EXPECT_EQ(image.width, 1280);
    EXPECT_EQ(image.height, 720);
    fs::remove_all(a);
    fs::remove_all(b);
}

TEST(Snapshots, FramesDoNotDependOnLlvmpipesThreadCount) {
    // llvmpipe rasterises tiles in threads (LP_NUM_THREADS; 0 draws in the calling thread).
    const std::string scene = quoted((paperScenes / "oring_fem_pull.xml").string());
    std::vector<std::string> frames;
    for (const char* threads : {"0", "1", "3"}) {
        const std::string dir = test::temporaryFolder(std::string("threads-") + threads);
        ::setenv("LP_NUM_THREADS", threads, 1);
        const test::CommandResult r = test::runFlexgraph("render " + scene + " --output " + quoted(dir) + " --quiet");
        ::unsetenv("LP_NUM_THREADS");
        ASSERT_EQ(r.exitCode, 0) << r.output;
        frames.push_back(test::readFile(dir + "/frame_000000.png"));
        fs::remove_all(dir);
    }
    EXPECT_EQ(frames[0], frames[1]);
    EXPECT_EQ(frames[0], frames[2]);
}

TEST(Snapshots, RunWritesFramesAtTheChosenTimesAndRenderReadsTheSummary) {
    const std::string dir = test::temporaryFolder("snapshots-times");
    const std::string scene = quoted((paperScenes / "oring_beam_success.xml").string());
    const test::CommandResult r =
        test::runFlexgraph("run " + scene + " --steps 30 --output " + quoted(dir + "/out") + " --snapshots " +
                           quoted(dir + "/snap") + " --at-times 0,0.1,0.25 --quiet");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    for (const char* f : {"frame_000000.png", "frame_000010.png", "frame_000025.png"})
        EXPECT_TRUE(fs::exists(dir + "/snap/" + f)) << f;
    // The three frames and the transaction's manifest (OutputTransaction.h).
    EXPECT_EQ(std::distance(fs::directory_iterator(dir + "/snap"), fs::directory_iterator()), 4);
    // The summary's final states give the same frame as the run's last one.
    const test::CommandResult rr =
        test::runFlexgraph("render " + scene + " --state " + quoted(dir + "/out/summary.json") + " --output " +
                           quoted(dir + "/render") + " --quiet");
    ASSERT_EQ(rr.exitCode, 0) << rr.output;
    const Image fromRun = decodePng(test::readFile(dir + "/snap/frame_000025.png"));
    const Image fromSummary = decodePng(test::readFile(dir + "/render/frame_000030.png"));
    const Image initial = decodePng(test::readFile(dir + "/snap/frame_000000.png"));
    EXPECT_NE(fromSummary.rgb, initial.rgb) << "the summary's states were not applied";
    long differing = 0;
    for (std::size_t i = 0; i < fromRun.rgb.size(); ++i)
        differing += fromRun.rgb[i] != fromSummary.rgb[i];
    EXPECT_LT(differing, static_cast<long>(fromRun.rgb.size() / 20)) << "t = 0.25 s and 0.30 s look alike";
    fs::remove_all(dir);
}

TEST(Snapshots, SeveralCamerasGetAFolderEach) {
    const std::string dir = test::temporaryFolder("snapshots-cameras");
    test::writeFile(dir + "/scene.xml", R"(<Node name="root" gravity="0 0 -9.81">
  <BoxObstacle name="box" center="0 0 0" halfExtents="0.1 0.1 0.1"/>
  <ObstacleModel obstacle="@box" color="orange"/>
  <OffscreenCamera name="front" position="0 -1 0.3" lookAt="0 0 0" width="160" height="120"/>
  <OffscreenCamera name="top" position="0 0 1" lookAt="0 0 0" up="0 1 0" width="100" height="100"/>
</Node>)");
    const test::CommandResult r = test::runFlexgraph("render " + quoted(dir + "/scene.xml") + " --output " +
                                                     quoted(dir + "/frames") + " --quiet");
    ASSERT_EQ(r.exitCode, 0) << r.output;
    EXPECT_EQ(decodePng(test::readFile(dir + "/frames/front/frame_000000.png")).width, 160);
    EXPECT_EQ(decodePng(test::readFile(dir + "/frames/top/frame_000000.png")).width, 100);
    fs::remove_all(dir);
}

TEST(Snapshots, UnwritableFolderFailsBeforeAnyStep) {
    const std::string dir = test::temporaryFolder("snapshots-unwritable");
    test::writeFile(dir + "/file", "not a folder\n");
    const std::string scene = quoted((paperScenes / "oring_beam_success.xml").string());
    const test::CommandResult r = test::runFlexgraph("run " + scene + " --steps 450 --output " + quoted(dir + "/out") +
                                                     " --snapshots " + quoted(dir + "/file/snap"));
    EXPECT_EQ(r.exitCode, 1) << r.output;
    EXPECT_NE(r.output.find(dir + "/file/snap"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(dir + "/out/summary.json"));
    // No step ran: the output folder holds no VTK frame and no force log.
    EXPECT_TRUE(!fs::exists(dir + "/out") || fs::is_empty(dir + "/out"));
    const test::CommandResult rr = test::runFlexgraph("render " + scene + " --output " + quoted(dir + "/file/x"));
    EXPECT_EQ(rr.exitCode, 1) << rr.output;
    fs::remove_all(dir);
}

TEST(Snapshots, BadScheduleAndMissingVisualsFailBeforeAnyStep) {
    const std::string dir = test::temporaryFolder("snapshots-schedule");
    const std::string scene = quoted((paperScenes / "oring_beam_success.xml").string());
    const std::string common =
        "run " + scene + " --steps 450 --output " + quoted(dir + "/out") + " --snapshots " + quoted(dir + "/snap");
    test::CommandResult r = test::runFlexgraph(common + " --at-times 1,0.5");
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.output.find("increasing"), std::string::npos) << r.output;
    r = test::runFlexgraph(common + " --every 5 --at-times 1");
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.output.find("either --every or --at-times"), std::string::npos) << r.output;
    test::writeFile(dir + "/plain.xml", R"(<Node name="root"><MechanicalObject position="0 0 0"/></Node>)");
    r = test::runFlexgraph("run " + quoted(dir + "/plain.xml") + " --output " + quoted(dir + "/out") + " --snapshots " +
                           quoted(dir + "/snap"));
    EXPECT_EQ(r.exitCode, 1);
    EXPECT_NE(r.output.find("no visual model"), std::string::npos) << r.output;
    EXPECT_FALSE(fs::exists(dir + "/out/summary.json"));
    fs::remove_all(dir);
}

// A run that fails commits no frame: the frames it rendered are kept in
// snap/failed-run/ for inspection, whole, and snap/ itself is as it was.
TEST(Snapshots, AFailedRunKeepsItsFramesAsideForInspection) {
    // A file stands where the exporter writes a folder: the run's outputs cannot be saved.
    const std::string dir = test::temporaryFolder("snapshots-failure");
    test::writeFile(dir + "/scene.xml", R"(<Node name="root" gravity="0 0 -9.81">
  <EulerImplicitSolver/> <SparseLDLSolver/>
  <MechanicalObject name="dofs" position="0 0 0  0.1 0 0  0 0.1 0"/>
  <MeshTopology name="surface" triangles="0 1 2"/>
  <UniformMass vertexMass="0.01"/>
  <OglModel color="red"/>
  <OffscreenCamera position="0.3 -0.6 0.3" lookAt="0 0 -0.05" width="64" height="48"/>
  <VTKExporter filename="blocker/points" exportEveryNumberOfSteps="3"/>
</Node>)");
    fs::create_directories(dir + "/out");
    test::writeFile(dir + "/out/blocker", "a file where the exporter wants a folder\n");
    const test::CommandResult r =
        test::runFlexgraph("run " + quoted(dir + "/scene.xml") + " --steps 3 --output " + quoted(dir + "/out") +
                           " --snapshots " + quoted(dir + "/snap") + " --every 1");
    EXPECT_EQ(r.exitCode, 1) << r.output;
    EXPECT_NE(r.output.find("is a file, where the run wrote a folder"), std::string::npos) << r.output;
    const auto names = [](const std::string& folder) {
        std::vector<std::string> out;
        for (const fs::directory_entry& e : fs::directory_iterator(folder))
            out.push_back(e.path().filename().string());
        std::sort(out.begin(), out.end());
        return out;
    };
    EXPECT_EQ(names(dir + "/snap"), (std::vector<std::string>{"failed-run", "failed.json"}));
    EXPECT_EQ(names(dir + "/snap/failed-run"), (std::vector<std::string>{"frame_000000.png", "frame_000001.png",
                                                                         "frame_000002.png", "frame_000003.png"}));
    for (const std::string& n : names(dir + "/snap/failed-run")) {
        const Image image = decodePng(test::readFile(dir + "/snap/failed-run/" + n)); // whole, readable frames
        EXPECT_EQ(image.width, 64);
    }
    EXPECT_EQ(test::readFile(dir + "/out/blocker"), "a file where the exporter wants a folder\n");
    fs::remove_all(dir);
}

} // namespace
} // namespace flexgraph
