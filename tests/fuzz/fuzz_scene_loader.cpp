// libFuzzer target: the input bytes are a scene file. It is loaded and, when
// it loads, initialised. A SceneError is the expected answer to a bad scene;
// any other exception, a crash, a sanitizer report, a time-out or running out
// of memory is a bug to fix in the framework.

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string_view>

#include "components/BuiltinComponents.h"
#include "framework/core/Messages.h"
#include "framework/io/SceneLoader.h"
#include "framework/simulation/Simulation.h"

using namespace flexgraph;

extern "C" int LLVMFuzzerInitialize(int*, char***) {
    if (builtinComponentCount() == 0) {
        std::fprintf(stderr, "fuzz_scene_loader: no built-in components registered\n");
        std::abort();
    }
    messages::setSink([](const Diagnostic&) {}); // notices would only slow the fuzzer down
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string_view text(reinterpret_cast<const char*>(data), size);
    try {
        Diagnostics notices;
        Simulation simulation(loadSceneFromText(text, "fuzz.xml", notices));
        simulation.init();
    } catch (const SceneError& e) {
        // Expected. Every error must say what and where, as the CLI promises.
        for (const Diagnostic& d : e.diagnostics())
            if (d.message.empty() || !d.where.known()) {
                std::fprintf(stderr, "fuzz_scene_loader: error without text or location: %s\n", d.format().c_str());
                std::abort();
            }
    }
    return 0;
}
