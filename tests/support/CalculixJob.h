#pragma once
/// Running CalculiX (Debian's calculix-ccx, program ccx) on an input deck
/// from a test: availability, number formatting, the job in a fresh folder,
/// the nodal displacements of its *NODE PRINT block at step time 1.

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "framework/math/Types.h"

#include "support/TestScene.h"

namespace flexgraph::test {

inline bool calculixAvailable() {
    return std::system("command -v ccx > /dev/null 2>&1") == 0;
}

/// Whether a missing ccx must fail the test (FLEXGRAPH_REQUIRE_CCX=1, set by .ci/run) rather than skip it.
inline bool calculixRequired() {
    const char* require = std::getenv("FLEXGRAPH_REQUIRE_CCX");
    return require != nullptr && std::string(require) == "1";
}

/// A number as CalculiX reads it back exactly (its fields hold 20 characters).
inline std::string ccxNumber(double v) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.13g", v);
    return buffer;
}

/// The displacements of job.dat's last "displacements" block, which must be at time 1.
inline std::vector<Vec3> calculixDisplacements(const std::string& datFile, std::size_t nodes) {
    std::ifstream in(datFile);
    std::vector<Vec3> u;
    double time = -1;
    bool inBlock = false;
    for (std::string line; std::getline(in, line);) {
        if (const auto at = line.find("displacements (vx,vy,vz)"); at != std::string::npos) {
            time = std::stod(line.substr(line.find("time") + 4));
            u.assign(nodes, Vec3::Constant(std::nan("")));
            inBlock = true;
            continue;
        }
        std::istringstream fields(line);
        std::size_t node;
        Vec3 d;
        if (inBlock && fields >> node >> d.x() >> d.y() >> d.z()) {
            if (node < 1 || node > nodes)
                throw std::runtime_error(datFile + ": node " + std::to_string(node) + " out of range");
            u[node - 1] = d;
        }
    }
    if (std::abs(time - 1.0) > 1e-12)
        throw std::runtime_error(datFile + ": no displacements at step time 1: CalculiX did not finish the step");
    for (std::size_t n = 0; n < nodes; ++n)
        if (std::isnan(u[n].x()))
            throw std::runtime_error(datFile + ": no displacement for node " + std::to_string(n + 1));
    return u;
}

/// Runs `ccx -i job` on `input` in a fresh folder (one thread: the result
/// must not depend on the machine) and returns the nodes' displacements.
inline std::vector<Vec3> runCalculix(const std::string& input, std::size_t nodes) {
    const std::string dir = temporaryFolder("ccx");
    writeFile(dir + "/job.inp", input);
    const std::string command = "cd '" + dir + "' && OMP_NUM_THREADS=1 ccx -i job > ccx.log 2>&1";
    if (const int code = std::system(command.c_str()); code != 0)
        throw std::runtime_error("ccx failed (status " + std::to_string(code) + "); see " + dir + "/ccx.log");
    std::vector<Vec3> u = calculixDisplacements(dir + "/job.dat", nodes);
    std::filesystem::remove_all(dir);
    return u;
}

} // namespace flexgraph::test
