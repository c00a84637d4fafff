#pragma once
/// Running CalculiX (Debian package calculix-ccx, program ccx) on an input
/// deck from a test and reading its nodal displacements back: the external
/// reference of the FEM comparisons (C3D4 tetrahedra, C3D8 hexahedra). The
/// helpers: availability, number formatting, the *NODE / *ELEMENT cards of a
/// tetrahedral mesh, the job in a fresh folder, the displacements of its
/// *NODE PRINT block at step time 1, and the increments and iterations of
/// job.sta. A test starts with FLEXGRAPH_SKIP_UNLESS_CALCULIX(): without ccx
/// it is SKIPPED and says why, or fails when FLEXGRAPH_REQUIRE_CCX=1 (.ci/run).

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "framework/math/Types.h"

#include "support/TestScene.h"
#include "support/TetBox.h"

namespace flexgraph::test {

inline bool calculixAvailable() {
    return std::system("command -v ccx > /dev/null 2>&1") == 0;
}

/// Whether a missing ccx must fail the test (FLEXGRAPH_REQUIRE_CCX=1, set by .ci/run) rather than skip it.
inline bool calculixRequired() {
    const char* require = std::getenv("FLEXGRAPH_REQUIRE_CCX");
    return require != nullptr && std::string(require) == "1";
}

/// A number CalculiX reads exactly as written: its fields hold 20 characters.
inline std::string ccxNumber(double v) {
    char buffer[32];
    std::snprintf(buffer, sizeof buffer, "%.13g", v);
    return buffer;
}

/// *NODE and *ELEMENT (C3D4) cards of a mesh, nodes and elements numbered from 1.
inline std::string calculixMesh(const TetBox& mesh) {
    std::ostringstream s;
    s << "*NODE, NSET=Nall\n";
    for (std::size_t n = 0; n < mesh.points.size(); ++n) {
        const Vec3& x = mesh.points[n];
        s << n + 1 << ", " << ccxNumber(x.x()) << ", " << ccxNumber(x.y()) << ", " << ccxNumber(x.z()) << '\n';
    }
    s << "*ELEMENT, TYPE=C3D4, ELSET=Eall\n";
    for (std::size_t e = 0; e < mesh.tetrahedra.size(); ++e) {
        s << e + 1;
        for (int n : mesh.tetrahedra[e])
            s << ", " << n + 1;
        s << '\n';
    }
    return s.str();
}

/// The displacements of the last "displacements" block of a .dat file, which
/// must be at step time 1.
inline std::vector<Vec3> readCalculixDisplacements(const std::string& datFile, std::size_t nodes) {
    std::ifstream in(datFile);
    std::string line;
    std::vector<Vec3> u;
    double time = -1;
    bool inBlock = false;
    while (std::getline(in, line)) {
        if (line.find("displacements (vx,vy,vz)") != std::string::npos) {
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
                throw std::runtime_error("node " + std::to_string(node) + " out of range in " + datFile);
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

struct CalculixResult {
    std::vector<Vec3> displacements;
    int increments = 0, iterations = 0; ///< from job.sta
};

/// Runs `ccx -i job` on `input` in a fresh folder, removed afterwards (one
/// thread: the result must not depend on the machine).
inline CalculixResult runCalculix(const std::string& input, std::size_t nodes) {
    const std::string dir = temporaryFolder("ccx");
    writeFile(dir + "/job.inp", input);
    const std::string command = "cd '" + dir + "' && OMP_NUM_THREADS=1 ccx -i job > ccx.log 2>&1";
    if (const int code = std::system(command.c_str()); code != 0)
        throw std::runtime_error("ccx failed (status " + std::to_string(code) + "); see " + dir + "/ccx.log");
    CalculixResult r{readCalculixDisplacements(dir + "/job.dat", nodes)};
    std::istringstream status(readFile(dir + "/job.sta")); // "STEP INC ATT ITRS ..." per converged increment
    for (std::string line; std::getline(status, line);) {
        std::istringstream fields(line);
        int step, increment, attempt, its;
        if (fields >> step >> increment >> attempt >> its)
            ++r.increments, r.iterations += its;
    }
    std::filesystem::remove_all(dir);
    return r;
}

} // namespace flexgraph::test

/// The first statement of a CalculiX test.
#define FLEXGRAPH_SKIP_UNLESS_CALCULIX()                                                                               \
    do {                                                                                                               \
        if (!::flexgraph::test::calculixAvailable()) {                                                                 \
            if (::flexgraph::test::calculixRequired())                                                                 \
                FAIL() << "ccx (Debian package calculix-ccx) is not installed but FLEXGRAPH_REQUIRE_CCX=1";            \
            GTEST_SKIP() << "ccx (Debian package calculix-ccx) is not installed: the CalculiX comparison did not run"; \
        }                                                                                                              \
    } while (false)
