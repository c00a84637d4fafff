// ForceField.h promises that force fields, masses and constraints can be
// evaluated from several threads at once (the TrajectoryOptimizer does, one
// sample per thread). Reading a Data value is not thread safe: a linked field
// copies its source into itself on the first read after the source changed.
// So evaluation must read no Data: a component copies what it needs in init
// (or when it changes, in setTime). These tests evaluate every force field,
// mass, contact and constraint of every shipped scene and count the Data
// reads on the thread, which must stay at zero; a new component or scene is
// covered without anyone listing it.

#include <algorithm>
#include <filesystem>
#include <regex>
#include <set>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "components/contact/ObstacleContactForceField.h"
#include "framework/core/BaseData.h"
#include "framework/core/Component.h"
#include "framework/io/SceneLoader.h"
#include "framework/simulation/Simulation.h"

#include "support/TestScene.h"

namespace flexgraph {
namespace {

namespace fs = std::filesystem;

/// Sums what it is given and keeps nothing else: large scenes have no room for a dense matrix.
class SummingAccumulator final : public MatrixAccumulator {
public:
    void add(int, int, double value) override { sum += value; }
    double sum = 0;
};

/// The Data reads of `evaluate` on this thread.
template <class F>
std::uint64_t readsDuring(F&& evaluate) {
    const std::uint64_t before = BaseData::readsOnThisThread();
    evaluate();
    return BaseData::readsOnThisThread() - before;
}

std::string nameOf(const Component& c) {
    return c.path() + " (" + c.tag() + ")";
}

/// Every evaluation a force field offers, at q (the masses' inertia too).
void evaluateForceField(const ForceField& f, const Configuration& q, int dofs) {
    DofVector g = DofVector::Zero(dofs), v = DofVector::Ones(dofs);
    SummingAccumulator k;
    (void)f.energy(q);
    f.addForce(q, g);
    (void)f.energyAndForce(q, g);
    f.addStiffness(q, k, 1.0);
    f.addForceAndStiffness(q, g, k, 1.0);
    f.addDamping(q, k, 1.0);
    (void)f.hasDamping();
    if (const auto* mass = dynamic_cast<const Mass*>(&f)) {
        mass->addMassMatrix(q, k, 1.0);
        (void)mass->kineticEnergy(q, v);
        mass->addInertialForce(q, v, g);
    }
    if (const auto* contact = dynamic_cast<const ObstacleContact*>(&f))
        (void)contact->measure(q);
}

/// Every slave hook a constraint offers, at q, with its own copy of the system's map (as a planner sample has).
void evaluateConstraint(const ProjectiveConstraint& c, const MechanicalSystem& system, const Configuration& q) {
    DofMap map = system.dofMap();
    Configuration enforced = q;
    SummingAccumulator h;
    c.updateCoefficients(q, map);
    c.enforce(enforced);
    c.addMapStiffness(q, DofVector::Ones(system.dofCount()), h);
}

/// The components of `system` that read Data while they evaluate, as "path (tag): N reads".
std::vector<std::string> readersIn(const MechanicalSystem& system) {
    Configuration q;
    DofVector v;
    system.gather(q, v);
    std::vector<std::string> readers;
    for (const ForceField* f : system.forceFields)
        if (const std::uint64_t n = readsDuring([&] { evaluateForceField(*f, q, system.dofCount()); }))
            readers.push_back(nameOf(*f) + ": " + std::to_string(n) + " reads");
    for (const ProjectiveConstraint* c : system.constraints)
        if (const std::uint64_t n = readsDuring([&] { evaluateConstraint(*c, system, q); }))
            readers.push_back(nameOf(*c) + ": " + std::to_string(n) + " reads");
    // What a planner sample calls on the system itself.
    if (const std::uint64_t n = readsDuring([&] {
            Configuration out;
            system.retract(q, DofVector::Zero(system.dofCount()), 0.5, out);
        }))
        readers.push_back("MechanicalSystem::retract: " + std::to_string(n) + " reads");
    return readers;
}

/// The shipped scenes that stand alone: every .xml under scenes/ that no other scene includes.
std::vector<fs::path> standaloneScenes() {
    const fs::path root = fs::path(FLEXGRAPH_SOURCE_DIR) / "scenes";
    std::vector<fs::path> all;
    std::set<std::string> included;
    const std::regex href(R"(<include\s+href=\"([^\"]+)\")");
    for (const fs::directory_entry& e : fs::recursive_directory_iterator(root)) {
        if (e.path().extension() != ".xml")
            continue;
        all.push_back(e.path());
        const std::string text = test::readFile(e.path().string());
        for (std::sregex_iterator m(text.begin(), text.end(), href), end; m != end; ++m)
            included.insert(fs::weakly_canonical(e.path().parent_path() / (*m)[1].str()).string());
    }
    std::vector<fs::path> out;
    for (const fs::path& p : all)
        if (!included.count(fs::weakly_canonical(p).string()))
            out.push_back(p);
    std::sort(out.begin(), out.end());
    return out;
}

TEST(EvaluationReadsNoData, TheCounterCountsThisThreadsReadsOnly) {
    // The counter itself: a component's field read counts, on this thread only.
    auto sim = test::makeSimulation(R"(<Node name="root" dt="0.01">
  <EulerImplicitSolver/> <SparseLDLSolver/>
  <MechanicalObject name="dofs" position="0 0 0  0 0 -0.1"/>
  <UniformMass name="mass" vertexMass="0.1"/>
</Node>)");
    const BaseData* field = test::findByPath(sim->root(), "/root/mass")->findField("vertexMass");
    ASSERT_NE(field, nullptr);
    EXPECT_EQ(readsDuring([&] { (void)field->text(); }), 1u);
    std::uint64_t otherThread = 0;
    std::thread([&] { otherThread = BaseData::readsOnThisThread(); }).join();
    EXPECT_EQ(otherThread, 0u);
}

TEST(EvaluationReadsNoData, EveryComponentOfEveryShippedScene) {
    const std::vector<fs::path> scenes = standaloneScenes();
    ASSERT_GE(scenes.size(), 8u) << "the shipped scenes were not found";
    std::size_t systems = 0;
    std::set<std::string> tags;
    for (const fs::path& file : scenes) {
        SCOPED_TRACE(file.string());
        Diagnostics notices;
        Simulation sim(loadScene(file.string(), notices));
        sim.init();
        for (const auto& system : sim.compiled().systems) {
            // Grasps switch on with the time: evaluate before and after every switch the scene has at its start.
            for (double t : {0.0, 1.0}) {
                system->setTime(t);
                for (const std::string& reader : readersIn(*system))
                    ADD_FAILURE() << reader << " at t = " << t << " s: copy the fields evaluation needs in init";
            }
            for (const ForceField* f : system->forceFields)
                tags.insert(f->tag());
            for (const ProjectiveConstraint* c : system->constraints)
                tags.insert(c->tag());
            ++systems;
        }
    }
    EXPECT_GE(systems, scenes.size());
    // The planner's scenes hold these; each must have been evaluated.
    for (const char* tag : {"TetrahedronHyperelasticityFEMForceField", "BeamFEMForceField", "ObstacleContactForceField",
                            "GraspConstraint", "MeshMatrixMass", "BeamMass", "HandController"})
        EXPECT_TRUE(tags.count(tag)) << tag << " is in no shipped scene any more: cover it with another";
}

} // namespace
} // namespace flexgraph
