// libFuzzer target: the input bytes are a rigid mass file (.rigid,
// components/mass/RigidMassFile.h). A std::runtime_error is the expected
// answer to a bad file; any other exception or a crash is a bug. What is
// read must be a positive, finite mass with a finite inertia.

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>

#include "components/mass/RigidMassFile.h"

using namespace flexgraph;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    RigidMassFile f;
    try {
        f = parseRigidMassFile(text, "fuzz.rigid");
    } catch (const std::runtime_error&) {
        return 0; // expected
    }
    if (!(f.mass.mass > 0) || !std::isfinite(f.mass.mass) || !f.mass.inertia.allFinite()) {
        std::fprintf(stderr, "fuzz_rigid_mass_file: a file read to a mass that is not positive and finite\n");
        std::abort();
    }
    return 0;
}
