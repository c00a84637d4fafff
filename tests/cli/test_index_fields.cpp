// Every index a scene can write is checked against what it indexes. The
// fields are found in the ObjectFactory, not listed by hand: each registered
// component is created and every field whose type holds indices (a list of
// indices, edges, triangles, ..., springs, or an unsigned number that is not
// a count) must have a fixture below, a minimal valid scene with @VALUE@
// where the index goes. A new component with an index field and no fixture
// fails IndexFields.EveryIndexFieldHasAFixture.
//
// Each fixture is first run with a valid value (so that it tests what it
// claims), then with 2^31, 2^32-2 (the largest index the parser takes), and
// the first values past the size: `flexgraph check` and `flexgraph run` must
// both refuse each with a located error and an exit code in 1..127.

#include <algorithm>
#include <cstdint>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>

#include <gtest/gtest.h>

#include "components/BuiltinComponents.h"
#include "framework/core/BaseData.h"
#include "framework/core/ObjectFactory.h"

#include "support/IndexFieldFixtures.h"
#include "support/TestScene.h"

namespace flexgraph {
namespace {

using test::IndexFieldFixture;

/// Type names whose values hold indices.
const std::set<std::string> indexTypes = {
    "unsigned",
    "list of indices",
    "Edge",
    "Triangle",
    "Quad/Tetra",
    "Hexa",
    "list of Edge",
    "list of Triangle",
    "list of Quad/Tetra",
    "list of Hexa",
    "list of Spring (i j ks kd L)",
    "list of Prism",
    "list of Pyramid",
};

/// Type names that hold no index (numbers, words, coordinates, paths).
const std::set<std::string> otherTypes = {
    "double",
    "int",
    "bool",
    "string",
    "file path",
    "list of words",
    "Vec1",
    "Vec2",
    "Vec3",
    "Vec6",
    "list of Vec1",
    "list of Vec2",
    "list of Vec3",
    "list of Vec6",
    "list of Rigid3",
    "list of Rigid2",
    "numbers",
    "list of numbers",
    "list of scalar",
    "RigidMass (mass volume I00 I01 ... I22, or mass)",
    "Rigid2Mass (mass volume inertia, or mass)",
};

/// Unsigned fields that are counts, and lists of labels (collision groups),
/// not indices (they have their own bounds, or none).
const std::set<std::pair<std::string, std::string>> countFields = {
    {"BDFOdeSolver", "order"},
    {"BTDLinearSolver", "blockSize"},
    {"BlockGaussSeidelConstraintSolver", "maxIterations"},
    {"CGLinearSolver", "iterations"},
    {"ChompPlanner", "iterations"},
    {"ChompPlanner", "nbWaypoints"},
    {"ChompPlanner", "newtonIterations"},
    {"EulerImplicitSolver", "maxSubSteps"},
    {"ImprovedJacobiConstraintSolver", "maxIterations"},
    {"LCPConstraintSolver", "maxIterations"},
    {"LineCollisionModel", "group"},
    {"NNCGConstraintSolver", "maxIterations"},
    {"NewtonRaphsonSolver", "maxNbIterationsLineSearch"},
    {"NewtonRaphsonSolver", "maxNbIterationsNewton"},
    {"ObstacleContactForceField", "samplesPerEdge"},
    {"ObstacleContactForceField", "samplesPerTriangle"},
    {"PCGLinearSolver", "iterations"},
    {"PointCollisionModel", "group"},
    {"PCGLinearSolver", "update_step"},
    {"PreconditionedMatrixFreeSystem", "assemblingRate"},
    {"SphereCollisionModel", "group"},
    {"StaticSolver", "newton_iterations"},
    {"TetrahedronCollisionModel", "group"},
    {"TrajectoryOptimizer", "iterations"},
    {"TrajectoryOptimizer", "nbSamples"},
    {"TrajectoryOptimizer", "staticIterations"},
    {"TrajectoryOptimizer", "threads"},
    {"TriangleCollisionModel", "group"},
    {"TriangleOctreeCollisionModel", "group"},
    {"UnbuiltGaussSeidelConstraintSolver", "maxIterations"},
    {"VTKExporter", "exportEveryNumberOfSteps"},
};

struct IndexField {
    std::string tag, templateName, field, typeName;
};

std::string describe(const IndexField& f) {
    return f.tag + (f.templateName.empty() ? "" : "<" + f.templateName + ">") + "." + f.field + " (" + f.typeName + ")";
}

/// Every settable field of every registered component whose type holds indices;
/// fails the test on a type name neither list knows. The count fields met go to `registeredCounts`.
std::vector<IndexField> registeredIndexFields(std::set<std::pair<std::string, std::string>>& registeredCounts) {
    EXPECT_GT(builtinComponentCount(), 0);
    std::vector<IndexField> out;
    const ObjectFactory& factory = ObjectFactory::instance();
    for (std::size_t e = 0; e < factory.entryCount(); ++e) {
        const ObjectFactory::Entry& entry = factory.entry(e);
        const std::unique_ptr<Component> c = factory.create(entry);
        for (const BaseData* d : c->fields()) {
            if (d->asLink() != nullptr || d->kind() == BaseData::Kind::Output)
                continue;
            const std::string type = d->typeName();
            if (otherTypes.count(type) != 0)
                continue;
            EXPECT_TRUE(indexTypes.count(type) != 0)
                << entry.info.tag << "." << d->name() << " has the type '" << type
                << "', which this test does not know: add it to indexTypes (it holds indices) or otherTypes";
            if ((type == "unsigned" || type == "list of indices") &&
                countFields.count({entry.info.tag, d->name()}) != 0) {
                registeredCounts.insert({entry.info.tag, d->name()});
                continue;
            }
            out.push_back({entry.info.tag, entry.info.templateName, d->name(), type});
        }
    }
    return out;
}

TEST(IndexFields, EveryIndexFieldHasAFixture) {
    std::set<std::tuple<std::string, std::string, std::string>> covered;
    for (const IndexFieldFixture& f : test::indexFieldFixtures())
        covered.insert({f.tag, f.templateName, f.field});
    std::set<std::pair<std::string, std::string>> counts;
    const std::vector<IndexField> fields = registeredIndexFields(counts);
    EXPECT_EQ(counts, countFields) << "countFields names a field that is not a registered unsigned field";
    EXPECT_GT(fields.size(), 30u);
    for (const IndexField& f : fields)
        EXPECT_TRUE(covered.count({f.tag, f.templateName, f.field}) != 0)
            << describe(f) << " holds indices but has no fixture in tests/support/IndexFieldFixtures.cpp";
    // A fixture whose field no longer exists would test nothing.
    std::set<std::tuple<std::string, std::string, std::string>> registered;
    for (const IndexField& f : fields)
        registered.insert({f.tag, f.templateName, f.field});
    for (const auto& key : covered)
        EXPECT_TRUE(registered.count(key) != 0) << std::get<0>(key) << "<" << std::get<1>(key) << ">."
                                                << std::get<2>(key) << ": a fixture for no registered index field";
}

std::string substitute(std::string scene, const std::string& value) {
    for (std::size_t at; (at = scene.find("@VALUE@")) != std::string::npos;)
        scene.replace(at, 7, value);
    return scene;
}

/// True when some line reads "FILE:LINE: error: ...NAMED..." with LINE within the file.
bool hasLocatedError(const std::string& output, const std::string& file, int lines, const std::string& named) {
    std::istringstream in(output);
    for (std::string line; std::getline(in, line);) {
        if (line.rfind(file + ":", 0) != 0)
            continue;
        std::size_t end = file.size() + 1;
        int number = 0;
        while (end < line.size() && std::isdigit(static_cast<unsigned char>(line[end])))
            number = number * 10 + (line[end++] - '0');
        if (number >= 1 && number <= lines && line.compare(end, 9, ": error: ") == 0 &&
            line.find(named, end) != std::string::npos)
            return true;
    }
    return false;
}

class IndexFieldTest : public ::testing::TestWithParam<IndexFieldFixture> {
protected:
    void SetUp() override { folder_ = test::temporaryFolder("index-field"); }
    void TearDown() override { std::filesystem::remove_all(folder_); }

    std::string writeScene(const std::string& value) const {
        const std::string file = folder_ + "/scene.xml";
        test::writeFile(file, substitute(GetParam().scene, value));
        return file;
    }
    std::string folder_;
};

// In range, the scene loads and runs: the fixture tests the index, nothing
// else. A field that no value makes valid is refused, for its own reason.
TEST_P(IndexFieldTest, AnInRangeValueLoadsAndRuns) {
    const IndexFieldFixture& f = GetParam();
    if (f.validValue.empty()) {
        const std::string scene = writeScene("1");
        const test::CommandResult check = test::runFlexgraph("check '" + scene + "'");
        const int lines = static_cast<int>(std::count(f.scene.begin(), f.scene.end(), '\n')) + 1;
        EXPECT_EQ(check.exitCode, 1) << check.output;
        EXPECT_TRUE(hasLocatedError(check.output, scene, lines, f.noValidValue)) << check.output;
        return;
    }
    const std::string scene = writeScene(f.validValue);
    const test::CommandResult check = test::runFlexgraph("check '" + scene + "'");
    EXPECT_EQ(check.exitCode, 0) << check.output;
    const test::CommandResult run = test::runFlexgraph("run --quiet '" + scene + "' --output '" + folder_ + "/out'");
    EXPECT_EQ(run.exitCode, 0) << run.output;
}

TEST_P(IndexFieldTest, OutOfRangeValuesAreLocatedErrors) {
    const IndexFieldFixture& f = GetParam();
    const std::uint64_t size = f.firstInvalid;
    for (const std::uint64_t value : {std::uint64_t{1} << 31, (std::uint64_t{1} << 32) - 2, size, size + 1}) {
        const std::string scene = writeScene(std::to_string(value));
        const int lines = static_cast<int>(std::count(f.scene.begin(), f.scene.end(), '\n')) + 1;
        for (const std::string command : {"check", "run"}) {
            const std::string extra = command == "run" ? " --output '" + folder_ + "/out'" : "";
            const test::CommandResult r = test::runFlexgraph(command + " '" + scene + "'" + extra);
            EXPECT_TRUE(r.exitCode >= 1 && r.exitCode <= 127)
                << command << " with " << f.field << " = " << value << ": exit " << r.exitCode << "\n"
                << r.output;
            // The message names the value, unless the field is refused whatever it holds.
            const std::string named = f.validValue.empty() ? "" : std::to_string(value);
            EXPECT_TRUE(hasLocatedError(r.output, scene, lines, named))
                << command << " with " << f.field << " = " << value << " gave no located error naming it:\n"
                << r.output;
        }
    }
}

INSTANTIATE_TEST_SUITE_P(Fixtures, IndexFieldTest, ::testing::ValuesIn(test::indexFieldFixtures()),
                         [](const ::testing::TestParamInfo<IndexFieldFixture>& info) { return info.param.name(); });

} // namespace
} // namespace flexgraph
