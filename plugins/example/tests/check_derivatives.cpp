// PlaneForceField against flexgraph's finite-difference harness, through the
// installed headers only: the plugin is loaded as a scene loads it, then
//   f = -dE/dq and K = d2E/dq2 (symmetric)
// are checked at perturbed configurations with points on both sides of the
// plane, and once more with a tilted plane.
//
//   check_derivatives PLUGIN_LIBRARY        exit status 0 when every check passes

#include <cstdio>
#include <exception>
#include <string>

#include "components/BuiltinComponents.h"
#include "framework/io/SceneLoader.h"
#include "framework/plugin/PluginLoader.h"
#include "framework/simulation/Simulation.h"
#include "framework/testing/ForceFieldChecker.h"

namespace {

using namespace flexgraph;

/// Runs the harness on the scene's force fields; returns the number of failures.
int check(const std::string& planeAttributes) {
    const std::string xml = R"(<Node name="root">
  <StaticSolver/> <SparseLDLSolver/>
  <MechanicalObject name="dofs" position="0 0.3 0  1 -0.2 0  0.5 -0.5 1  2 0.4 -1  -1 -0.3 0.5"/>
  <ExamplePlaneForceField name="plane" )" +
                            planeAttributes + R"(/>
</Node>)";
    Diagnostics notices;
    Simulation sim(loadSceneFromText(xml, "check_derivatives.xml", notices));
    sim.init();
    MechanicalSystem& system = *sim.compiled().systems.front();
    Configuration q;
    DofVector v;
    system.gather(q, v);
    int failures = 0;
    for (unsigned seed = 1; seed <= 3; ++seed) {
        // 0.05 m moves keep every point on its side of the plane (the nearest is 0.2 m away).
        const Configuration qp = testing::perturbed(system, q, 0.05, seed);
        for (const ForceField* ff : system.forceFields) {
            const testing::DerivativeCheck r = testing::checkForceField(*ff, system, qp);
            std::printf("%s [%s] seed %u: energy %.6g J, force error %.2e, stiffness error %.2e, asymmetry %.2e %s\n",
                        ff->path().c_str(), planeAttributes.c_str(), seed, ff->energy(qp), r.forceError,
                        r.stiffnessError, r.symmetryError, r.passed ? "ok" : ("FAILED at " + r.worst).c_str());
            // A plane touching nothing would pass vacuously: three points are below it.
            if (!r.passed || !(ff->energy(qp) > 0))
                ++failures;
        }
    }
    return failures;
}

} // namespace

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: check_derivatives PLUGIN_LIBRARY\n");
        return 2;
    }
    try {
        (void)builtinComponentCount(); // the built-in components are linked, and registered
        const LoadedPlugin& plugin = loadPlugin(argv[1], ".");
        std::printf("loaded %s %s from %s\n", plugin.name.c_str(), plugin.version.c_str(), plugin.path.c_str());
        const int failures = check("stiffness=\"800\"") + check("normal=\"0.3 1 -0.2\" d=\"0.05\" stiffness=\"2e3\"");
        std::printf(failures == 0 ? "all derivative checks passed\n" : "%d derivative check(s) failed\n", failures);
        return failures == 0 ? 0 : 1;
    } catch (const SceneError& e) {
        for (const Diagnostic& d : e.diagnostics())
            std::fprintf(stderr, "%s\n", d.format().c_str());
    } catch (const std::exception& e) {
        std::fprintf(stderr, "check_derivatives: %s\n", e.what());
    }
    return 1;
}
