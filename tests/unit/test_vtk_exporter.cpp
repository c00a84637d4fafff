// VTKExporter: the files it writes (names, VTK XML and legacy contents, the
// .pvd collection), checked against the state of a running simulation, and
// its errors for bad input. The suite is named in lower case so that
// `ctest -R vtk` selects it.

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "components/BuiltinComponents.h"
#include "components/state/MechanicalObject.h"

#include "support/TestScene.h"

namespace flexgraph {
namespace {

namespace fs = std::filesystem;

/// Five points, two edges and two tetrahedra, falling under gravity. The
/// exporter writes the state's positions and velocities, a scalar and a Vec3
/// point field and an index cell field (2 edges + 2 tetras = 4 cells).
std::string scene(const std::string& exporterAttributes, const std::string& filename = "out") {
    return R"(
<Node name="root" dt="0.01" gravity="0 -9.81 0">
  <DefaultAnimationLoop/>
  <EulerImplicitSolver rayleighMass="0.1"/>
  <SparseLDLSolver/>
  <MechanicalObject name="dofs" position="0 0 0  1 0 0  0 1 0  0 0 1  1 1 1"/>
  <UniformMass totalMass="1"/>
  <FixedProjectiveConstraint indices="0"/>
  <MeshTopology name="mesh" edges="0 1  3 4" tetrahedra="0 1 2 3  1 2 3 4"/>
  <MeshSpringForceField stiffness="50"/>
  <RestShapeSpringsForceField name="anchor" points="0 1 2 3 4" stiffness="1 2 3 4 5"/>
  <ConstantForceField name="load" indices="1 2 3 4" force="0 0 0.5"/>
  <VTKExporter name="vtk" filename=")" +
           filename + "\" " + exporterAttributes + R"(/>
</Node>)";
}

const std::string fields = R"(tetras="1" pointsDataFields="k=@anchor.stiffness dofs.rest_position" )"
                           R"(cellsDataFields="ids=load.indices")";

/// A fresh temporary folder, removed at the end of the test.
struct Folder {
    const std::string path = test::temporaryFolder("vtk");
    Folder() = default;
    Folder(const Folder&) = delete;
    Folder& operator=(const Folder&) = delete;
    ~Folder() {
        std::error_code ignored;
        fs::remove_all(path, ignored);
    }
};

/// The state after a step: simulated time, positions and velocities, flat.
struct Frame {
    double time = 0;
    std::vector<double> positions, velocities;
};

Frame capture(const Simulation& sim, const MechanicalObject3& dofs) {
    Frame f{sim.time(), {}, {}};
    for (const Vec3& p : dofs.d_position.value())
        f.positions.insert(f.positions.end(), {p.x(), p.y(), p.z()});
    for (const Vec3& v : dofs.d_velocity.value())
        f.velocities.insert(f.velocities.end(), {v.x(), v.y(), v.z()});
    return f;
}

/// Runs `steps` steps of `xml` with its outputs in `dir` (set before init, so
/// that exportAtBegin writes there too), then finishes the run. Returns the
/// state before the first step and after each step.
std::vector<Frame> run(const std::string& xml, const std::string& dir, int steps) {
    EXPECT_GT(builtinComponentCount(), 0);
    Diagnostics notices;
    Simulation sim(loadSceneFromText(xml, "vtk.xml", notices));
    sim.setOutputDirectory(dir);
    sim.init();
    const auto& dofs = test::componentAt<MechanicalObject3>(sim, "/root/dofs");
    std::vector<Frame> frames{capture(sim, dofs)};
    for (int k = 0; k < steps; ++k) {
        sim.step();
        frames.push_back(capture(sim, dofs));
    }
    sim.finish();
    return frames;
}

/// The error message of a scene that fails to initialise, "" if it does not fail.
std::string initError(const std::string& xml) {
    try {
        test::makeSimulation(xml);
    } catch (const SceneError& e) {
        return e.what();
    }
    return {};
}

std::vector<double> numbers(const std::string& text) {
    std::vector<double> out;
    const char* p = text.c_str();
    for (char* end = nullptr;; p = end) {
        const double v = std::strtod(p, &end);
        if (end == p)
            break;
        out.push_back(v);
    }
    return out;
}

/// The numbers of the XML DataArray named `name`; fails the test if absent.
std::vector<double> dataArray(const std::string& xml, const std::string& name) {
    const std::size_t at = xml.find("Name=\"" + name + "\"");
    if (at == std::string::npos) {
        ADD_FAILURE() << "no DataArray named " << name;
        return {};
    }
    const std::size_t begin = xml.find('>', at) + 1;
    return numbers(xml.substr(begin, xml.find("</DataArray>", begin) - begin));
}

/// The value of attribute `name` at its first occurrence at or after `from`.
std::string attribute(const std::string& xml, const std::string& name, std::size_t from = 0) {
    const std::size_t at = xml.find(" " + name + "=\"", from);
    if (at == std::string::npos)
        return {};
    const std::size_t begin = at + name.size() + 3;
    return xml.substr(begin, xml.find('"', begin) - begin);
}

/// The (file, timestep) pairs of a .pvd collection.
std::vector<std::pair<std::string, double>> collection(const std::string& pvd) {
    std::vector<std::pair<std::string, double>> out;
    for (std::size_t at = pvd.find("<DataSet"); at != std::string::npos; at = pvd.find("<DataSet", at + 1))
        out.emplace_back(attribute(pvd, "file", at), std::stod(attribute(pvd, "timestep", at)));
    return out;
}

/// The numbers following `keyword`'s line, up to the next line starting with a letter.
std::vector<double> legacySection(const std::string& text, const std::string& keyword) {
    const std::size_t at = text.find("\n" + keyword);
    if (at == std::string::npos) {
        ADD_FAILURE() << "no section " << keyword;
        return {};
    }
    const std::size_t begin = text.find('\n', at + 1 + keyword.size()) + 1;
    std::size_t end = begin;
    while (end < text.size() && !std::isalpha(static_cast<unsigned char>(text[end]))) {
        const std::size_t next = text.find('\n', end);
        end = next == std::string::npos ? text.size() : next + 1;
    }
    return numbers(text.substr(begin, end - begin));
}

const std::vector<double> expectedConnectivity{0, 1, 3, 4, 0, 1, 2, 3, 1, 2, 3, 4};
const std::vector<double> restPositions{0, 0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 1, 1, 1};

TEST(vtkExporter, WritesNumberedVtuFilesMatchingTheState) {
    const Folder folder;
    const std::string& dir = folder.path;
    const auto frames = run(scene(fields + R"( exportEveryNumberOfSteps="2")"), dir, 6);
    for (int n = 0; n < 3; ++n) {
        const std::string file = dir + "/out" + std::to_string(n) + ".vtu";
        ASSERT_TRUE(fs::exists(file)) << file;
        const std::string vtu = test::readFile(file);
        const Frame& frame = frames[2 * (n + 1)]; // written after steps 2, 4, 6
        EXPECT_NE(vtu.find("<VTKFile type=\"UnstructuredGrid\""), std::string::npos);
        EXPECT_EQ(attribute(vtu, "NumberOfPoints"), "5");
        EXPECT_EQ(attribute(vtu, "NumberOfCells"), "4");
        EXPECT_NE(vtu.find("<DataArray type=\"Float64\" Name=\"Points\" NumberOfComponents=\"3\""), std::string::npos);
        EXPECT_EQ(dataArray(vtu, "Points"), frame.positions) << file;
        EXPECT_EQ(dataArray(vtu, "velocity"), frame.velocities) << file;
        EXPECT_EQ(dataArray(vtu, "connectivity"), expectedConnectivity);
        EXPECT_EQ(dataArray(vtu, "offsets"), (std::vector<double>{2, 4, 8, 12}));
        EXPECT_EQ(dataArray(vtu, "types"), (std::vector<double>{3, 3, 10, 10}));
        EXPECT_EQ(dataArray(vtu, "k"), (std::vector<double>{1, 2, 3, 4, 5}));
        EXPECT_EQ(dataArray(vtu, "rest_position"), restPositions);
        EXPECT_EQ(dataArray(vtu, "ids"), (std::vector<double>{1, 2, 3, 4}));
        EXPECT_NE(vtu.find("<DataArray type=\"UInt32\" Name=\"ids\""), std::string::npos);
    }
    EXPECT_FALSE(fs::exists(dir + "/out3.vtu"));
    // The points move, and the velocities written are not trivially zero.
    EXPECT_NE(frames[2].positions, frames[6].positions);
    EXPECT_NE(frames[6].velocities, std::vector<double>(15, 0.0));
}

TEST(vtkExporter, CollectionListsEveryFileWithItsTime) {
    const Folder folder;
    const std::string& dir = folder.path;
    const auto frames = run(scene(R"(exportEveryNumberOfSteps="2" exportAtEnd="1")"), dir, 6);
    const auto entries = collection(test::readFile(dir + "/out.pvd"));
    ASSERT_EQ(entries.size(), 4u);
    const std::vector<std::pair<std::string, double>> expected{{"out0.vtu", frames[2].time},
                                                               {"out1.vtu", frames[4].time},
                                                               {"out2.vtu", frames[6].time},
                                                               {"out3.vtu", frames[6].time}};
    EXPECT_EQ(entries, expected);
    EXPECT_NEAR(frames[6].time, 0.06, 1e-15);
    for (const auto& [file, time] : entries)
        EXPECT_TRUE(fs::exists(dir + "/" + file)) << file;
}

TEST(vtkExporter, ExportAtBeginWritesTheInitialState) {
    const Folder folder;
    const std::string& dir = folder.path;
    const auto frames = run(scene(R"(exportAtBegin="1")", "sub/start.vtu"), dir, 3);
    const std::string vtu = test::readFile(dir + "/sub/start0.vtu");
    EXPECT_EQ(dataArray(vtu, "Points"), restPositions);
    EXPECT_EQ(dataArray(vtu, "Points"), frames[0].positions);
    // Edges only (the default): two lines.
    EXPECT_EQ(attribute(vtu, "NumberOfCells"), "2");
    EXPECT_EQ(dataArray(vtu, "connectivity"), (std::vector<double>{0, 1, 3, 4}));
    EXPECT_EQ(collection(test::readFile(dir + "/sub/start.pvd")),
              (std::vector<std::pair<std::string, double>>{{"start0.vtu", 0.0}}));
    EXPECT_FALSE(fs::exists(dir + "/sub/start1.vtu"));
}

TEST(vtkExporter, LegacyFormat) {
    const Folder folder;
    const std::string& dir = folder.path;
    const auto frames = run(scene(fields + R"( XMLformat="0" exportEveryNumberOfSteps="3")"), dir, 6);
    EXPECT_FALSE(fs::exists(dir + "/out_2.vtk"));
    for (int n = 0; n < 2; ++n) {
        const std::string file = dir + "/out_" + std::to_string(n) + ".vtk";
        ASSERT_TRUE(fs::exists(file)) << file;
        const std::string vtk = test::readFile(file);
        const Frame& frame = frames[3 * (n + 1)];
        EXPECT_EQ(vtk.rfind("# vtk DataFile Version 3.0\n", 0), 0u);
        EXPECT_NE(vtk.find("\nASCII\nDATASET UNSTRUCTURED_GRID\n"), std::string::npos);
        EXPECT_NE(vtk.find("\nPOINTS 5 double\n"), std::string::npos);
        EXPECT_EQ(legacySection(vtk, "POINTS"), frame.positions);
        EXPECT_NE(vtk.find("\nCELLS 4 16\n2 0 1\n2 3 4\n4 0 1 2 3\n4 1 2 3 4\n"), std::string::npos);
        EXPECT_EQ(legacySection(vtk, "CELL_TYPES 4"), (std::vector<double>{3, 3, 10, 10}));
        EXPECT_NE(vtk.find("\nPOINT_DATA 5\nFIELD FieldData 3\nvelocity 3 5 double\n"), std::string::npos);
        EXPECT_EQ(legacySection(vtk, "velocity 3 5 double"), frame.velocities);
        EXPECT_EQ(legacySection(vtk, "k 1 5 double"), (std::vector<double>{1, 2, 3, 4, 5}));
        EXPECT_EQ(legacySection(vtk, "rest_position 3 5 double"), restPositions);
        EXPECT_NE(vtk.find("\nCELL_DATA 4\nFIELD FieldData 1\nids 1 4 unsigned_int\n1\n2\n3\n4\n"), std::string::npos);
    }
    EXPECT_EQ(
        collection(test::readFile(dir + "/out.pvd")),
        (std::vector<std::pair<std::string, double>>{{"out_0.vtk", frames[3].time}, {"out_1.vtk", frames[6].time}}));
}

TEST(vtkExporter, OverwriteWritesOneFile) {
    const Folder folder;
    const std::string& dir = folder.path;
    const auto frames = run(scene(R"(overwrite="1" exportEveryNumberOfSteps="1")"), dir, 4);
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(dir))
        names.push_back(entry.path().filename().string());
    std::sort(names.begin(), names.end());
    EXPECT_EQ(names, (std::vector<std::string>{"out.pvd", "out.vtu"}));
    EXPECT_EQ(dataArray(test::readFile(dir + "/out.vtu"), "Points"), frames[4].positions);
    EXPECT_EQ(collection(test::readFile(dir + "/out.pvd")),
              (std::vector<std::pair<std::string, double>>{{"out.vtu", frames[4].time}}));
}

TEST(vtkExporter, SameRunGivesByteIdenticalFiles) {
    const Folder first, second;
    const std::string &a = first.path, &b = second.path;
    const std::string xml = scene(fields + R"( exportEveryNumberOfSteps="2" exportAtBegin="1")");
    run(xml, a, 4);
    run(xml, b, 4);
    std::vector<std::string> names;
    for (const auto& entry : fs::directory_iterator(a)) {
        const std::string name = entry.path().filename().string();
        names.push_back(name);
        const std::string content = test::readFile(a + "/" + name);
        EXPECT_FALSE(content.empty()) << name;
        EXPECT_EQ(content, test::readFile(b + "/" + name)) << name;
    }
    std::sort(names.begin(), names.end());
    EXPECT_EQ(names, (std::vector<std::string>{"out.pvd", "out0.vtu", "out1.vtu", "out2.vtu"}));
}

TEST(vtkExporter, RigidFramesGiveTheirOrigins) {
    const Folder folder;
    const std::string& dir = folder.path;
    Diagnostics notices;
    Simulation sim(loadSceneFromText(R"(
<Node name="root">
  <MechanicalObject template="Rigid3d" position="1 2 3 0 0 0 1  -4 5.5 0.25 0 0 0.7071068 0.7071068"/>
  <MeshTopology edges="0 1"/>
  <VTKExporter filename="frames" exportAtBegin="1"/>
</Node>)",
                                     "rigid.xml", notices));
    sim.setOutputDirectory(dir);
    sim.init();
    sim.step(); // the run starts: exportAtBegin writes the initial state
    const std::string vtu = test::readFile(dir + "/frames0.vtu");
    EXPECT_EQ(dataArray(vtu, "Points"), (std::vector<double>{1, 2, 3, -4, 5.5, 0.25}));
    EXPECT_EQ(vtu.find("velocity"), std::string::npos); // velocities are written for Vec3 states
}

TEST(vtkExporter, PositionOverridesTheState) {
    const Folder folder;
    const std::string& dir = folder.path;
    run(scene(R"(position="0 0 0  2 0 0  0 2 0  0 0 2  2 2 2" exportAtEnd="1")"), dir, 2);
    const std::string vtu = test::readFile(dir + "/out0.vtu");
    EXPECT_EQ(dataArray(vtu, "Points"), (std::vector<double>{0, 0, 0, 2, 0, 0, 0, 2, 0, 0, 0, 2, 2, 2, 2}));
    EXPECT_EQ(vtu.find("velocity"), std::string::npos); // the points are not the state's
}

TEST(vtkExporter, UnresolvedFieldPathIsAnError) {
    const std::string noField = initError(scene(R"(pointsDataFields="dofs.nosuchfield")"));
    EXPECT_NE(noField.find("pointsDataFields entry 'dofs.nosuchfield'"), std::string::npos) << noField;
    EXPECT_NE(noField.find("/root/vtk"), std::string::npos) << noField;
    const std::string noObject = initError(scene(R"(cellsDataFields="v=nothing.indices")"));
    EXPECT_NE(noObject.find("cellsDataFields entry 'v=nothing.indices'"), std::string::npos) << noObject;
}

TEST(vtkExporter, FieldOfWrongSizeOrTypeIsAnError) {
    const std::string size = initError(scene(R"(cellsDataFields="anchor.stiffness")"));
    EXPECT_NE(size.find("5 values but 2 cells"), std::string::npos) << size;
    const std::string type = initError(scene(R"(pointsDataFields="dofs.translation")"));
    EXPECT_NE(type.find("'translation' is a Vec3"), std::string::npos) << type;
    const std::string twice = initError(scene(R"(pointsDataFields="velocity=dofs.position")"));
    EXPECT_NE(twice.find("another point array is named 'velocity'"), std::string::npos) << twice;
}

TEST(vtkExporter, ElementBeyondThePointsIsAnError) {
    const std::string xml = R"(
<Node name="root">
  <MechanicalObject position="0 0 0  1 0 0  0 1 0"/>
  <MeshTopology edges="0 1" triangles="0 1 7"/>
  <VTKExporter edges="0" triangles="1"/>
</Node>)";
    const std::string error = initError(xml);
    EXPECT_NE(error.find("triangles: element 0 uses point 7 but only 3 points"), std::string::npos) << error;
    // Unselected cell types are not checked.
    EXPECT_EQ(initError(R"(
<Node name="root">
  <MechanicalObject position="0 0 0  1 0 0  0 1 0"/>
  <MeshTopology edges="0 1" triangles="0 1 7"/>
  <VTKExporter/>
</Node>)"),
              "");
}

// Beside several topologies (SOFA takes the first), the exporter needs them
// to agree on what it writes: the chosen cells (and the points, when no state
// gives them).
TEST(vtkExporter, SeveralTopologiesMustAgreeOnWhatIsWritten) {
    const auto twoTopologies = [](const std::string& second, const std::string& exporter) {
        return R"(
<Node name="root">
  <MechanicalObject name="dofs" position="0 0 0  1 0 0  0 1 0  0 0 1"/>
  <MeshTopology name="mesh" triangles="0 1 2  0 2 3" edges="0 1"/>
  <MeshTopology name="other" )" +
               second + R"(/>
  )" + exporter +
               R"(
</Node>)";
    };
    const Folder folder;
    run(twoTopologies(R"(triangles="0 1 2  0 2 3" edges="2 3")",
                      R"(<VTKExporter name="vtk" filename="out" edges="0" triangles="1" exportAtEnd="1"/>)"),
        folder.path, 1);
    EXPECT_TRUE(fs::exists(folder.path + "/out0.vtu")); // the edges differ, but are not written
    const std::string edges = initError(twoTopologies(R"(triangles="0 1 2  0 2 3" edges="2 3")",
                                                      R"(<VTKExporter name="vtk" edges="1" triangles="1"/>)"));
    EXPECT_NE(edges.find("has more than one topology (mesh, other) and they differ in what this exporter writes "
                         "(edges); choose one with a link"),
              std::string::npos)
        << edges;
    const std::string triangles =
        initError(twoTopologies(R"(triangles="0 1 2")", R"(<VTKExporter name="vtk" edges="0" triangles="1"/>)"));
    EXPECT_NE(triangles.find("(triangles)"), std::string::npos) << triangles;
    EXPECT_EQ(initError(twoTopologies(R"(triangles="0 1 2")",
                                      R"(<VTKExporter name="vtk" topology="@other" edges="0" triangles="1"/>)")),
              "");
}

TEST(vtkExporter, UnwritableOutputFolderIsAnError) {
    const Folder folder;
    const std::string& dir = folder.path;
    test::writeFile(dir + "/file", "not a folder");
    try {
        run(scene(R"(exportEveryNumberOfSteps="1")"), dir + "/file/sub", 1);
        FAIL() << "no error for an output folder inside a file";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find(dir + "/file/sub"), std::string::npos) << e.what();
    }
}

} // namespace
} // namespace flexgraph
