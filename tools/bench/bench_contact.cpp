// Time per step of surface contact (components/collision, docs/contact.md):
//
//   Rings/...   scenes/examples/rings_on_slab.xml: two rubber rings (2 x 2048
//               tetrahedra) dropped on a soft slab (384 tetrahedra); 40 steps
//               of 10 ms from the start, through both impacts
//   Organ/...   a liver-like body: a 26 x 13 x 8.5 cm grid of 12 x 8 x 6
//               hexahedra split into 3456 tetrahedra, neo-Hookean, carrying the
//               lobe surface of scenes/examples/meshes/organ.obj (2562
//               vertices, 5120 triangles) by a BarycentricMapping as its
//               collision surface, dropped 5 mm onto a static floor; 30 steps
//               of 10 ms
//
// Each in three variants: contact (the scene as written), noCCD
// (continuousCollision="false": no step limit) and noContact (the
// CollisionPipeline removed: the models join no contact, the bodies fall
// through each other). Loading and init are not timed; the counter ms/step
// is the wall time of the steps over their number.
//
//     bench_contact [benchmark flags]
//
// Results and machine: docs/performance.md.

#include <chrono>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>

#include <benchmark/benchmark.h>

#include "components/BuiltinComponents.h"
#include "framework/io/SceneLoader.h"
#include "framework/simulation/Simulation.h"

namespace fg = flexgraph;

namespace {

enum class Variant { Contact, NoCcd, NoContact };

std::string readText(const std::string& path) {
    std::ifstream in(path);
    if (!in)
        throw std::runtime_error("cannot read " + path);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

/// The scene text for a variant: the pipeline's tag edited or removed.
std::string variantOf(std::string xml, Variant variant) {
    const std::string tag = "<CollisionPipeline name=\"pipeline\"/>";
    const std::size_t at = xml.find(tag);
    if (at == std::string::npos)
        throw std::runtime_error("the scene has no " + tag);
    if (variant == Variant::NoCcd)
        xml.replace(at, tag.size(), "<CollisionPipeline name=\"pipeline\" continuousCollision=\"false\"/>");
    else if (variant == Variant::NoContact)
        xml.erase(at, tag.size());
    return xml;
}

const std::string examples = std::string(FLEXGRAPH_SOURCE_DIR) + "/scenes/examples/";

std::string organScene() {
    return R"(<Node name="root" dt="0.01" gravity="0 0 -9.81">
  <DefaultAnimationLoop/>
  <CollisionPipeline name="pipeline"/> <BruteForceBroadPhase/> <BVHNarrowPhase/>
  <MinProximityIntersection alarmDistance="0.003" contactDistance="0.0015"/>
  <CollisionResponse response="PenalityContactForceField" responseParams="mu=0.3"/>
  <Node name="floor">
    <MechanicalObject position="-1 -1 -0.05  1 -1 -0.05  1 1 -0.05  -1 1 -0.05"/>
    <MeshTopology triangles="0 1 2  0 2 3"/>
    <TriangleCollisionModel moving="false" simulated="false" contactStiffness="40"/>
  </Node>
  <Node name="organ">
    <EulerImplicitSolver rayleighMass="1"/> <SparseLDLSolver/>
    <RegularGridTopology name="grid" n="13 9 7" min="-0.135 -0.07 -0.045" max="0.135 0.07 0.05"/>
    <MechanicalObject name="dofs"/>
    <Node name="tetras">
      <TetrahedronSetTopologyContainer name="Container"/>
      <Hexa2TetraTopologicalMapping input="@../grid" output="@Container"/>
      <TetrahedronHyperelasticityFEMForceField materialName="NeoHookean" ParameterSet="2758.62 26666.7"/>
      <MeshMatrixMass massDensity="1060" lumping="true"/>
    </Node>
    <Node name="surface">
      <MeshOBJLoader name="loader" filename=")" +
           examples + R"(meshes/organ.obj"/>
      <MeshTopology name="mesh" src="@loader"/>
      <MechanicalObject name="points" position="@loader.position"/>
      <TriangleCollisionModel contactStiffness="40"/>
      <BarycentricMapping input="@../dofs" output="@points"/>
    </Node>
  </Node>
</Node>)";
}

void runSteps(benchmark::State& state, const std::string& xml, int steps) {
    double stepping = 0;
    for (auto _ : state) {
        state.PauseTiming();
        fg::Diagnostics notices;
        fg::Simulation sim(fg::loadSceneFromText(xml, "bench.xml", notices));
        sim.init();
        state.ResumeTiming();
        const auto start = std::chrono::steady_clock::now();
        for (int k = 0; k < steps; ++k)
            sim.step();
        stepping += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    }
    state.counters["ms/step"] = 1e3 * stepping / (static_cast<double>(state.iterations()) * steps);
}

void Rings(benchmark::State& state, Variant variant) {
    runSteps(state, variantOf(readText(examples + "rings_on_slab.xml"), variant), 40);
}

void Organ(benchmark::State& state, Variant variant) {
    runSteps(state, variantOf(organScene(), variant), 30);
}

BENCHMARK_CAPTURE(Rings, contact, Variant::Contact)->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(3);
BENCHMARK_CAPTURE(Rings, noCCD, Variant::NoCcd)->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(3);
BENCHMARK_CAPTURE(Rings, noContact, Variant::NoContact)->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(3);
BENCHMARK_CAPTURE(Organ, contact, Variant::Contact)->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(3);
BENCHMARK_CAPTURE(Organ, noCCD, Variant::NoCcd)->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(3);
BENCHMARK_CAPTURE(Organ, noContact, Variant::NoContact)->Unit(benchmark::kMillisecond)->Iterations(1)->Repetitions(3);

} // namespace

int main(int argc, char** argv) {
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv))
        return 2;
    if (fg::builtinComponentCount() == 0) { // links the component library's registrations
        std::fprintf(stderr, "bench_contact: built-in components are not registered\n");
        return 1;
    }
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
