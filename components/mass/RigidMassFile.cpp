#include "components/mass/RigidMassFile.h"

#include <fstream>
#include <sstream>
#include <stdexcept>

#include "framework/io/InputFile.h"

namespace flexgraph {

namespace {

/// A mass file is a few lines; anything far larger is not one.
constexpr std::uintmax_t largestFile = 1 << 20;

} // namespace

RigidMassFile readRigidMassFile(const std::string& path) {
    if (requireRegularFile(path, "rigid mass file") > largestFile)
        throw std::runtime_error(path + ": larger than 1 MiB; not a rigid mass file");
    std::ifstream in(path);
    std::ostringstream text;
    text << in.rdbuf();
    return parseRigidMassFile(text.str(), path);
}

RigidMassFile parseRigidMassFile(const std::string& text, const std::string& path) {
    std::istringstream in(text);
    RigidMassFile out;
    bool header = false, mass = false, inertia = false;
    std::string line;
    int lineNumber = 0;
    while (std::getline(in, line)) {
        ++lineNumber;
        std::istringstream words(line);
        std::string key;
        if (!(words >> key))
            continue;
        const auto fail = [&](const std::string& why) {
            throw std::runtime_error(path + ":" + std::to_string(lineNumber) + ": " + why);
        };
        const auto numbers = [&](double* values, int count) {
            for (int i = 0; i < count; ++i)
                if (!(words >> values[i]))
                    fail("'" + key + "' needs " + std::to_string(count) + " numbers");
        };
        if (key == "Xsp") {
            header = true;
        } else if (!header) {
            fail("not a rigid mass file: it must start with 'Xsp 3.0'");
        } else if (key == "mass" || key == "vertexMass") {
            numbers(&out.mass.mass, 1);
            if (!(out.mass.mass > 0))
                fail("the mass must be > 0");
            mass = true;
        } else if (key == "volm") {
            numbers(&out.volume, 1);
        } else if (key == "inrt") {
            double m[9];
            numbers(m, 9);
            out.mass.inertia << m[0], m[1], m[2], m[3], m[4], m[5], m[6], m[7], m[8];
            inertia = true;
        } else if (key == "cntr" || key == "center") {
            numbers(out.center.data(), 3);
        } else {
            fail("unknown keyword '" + key + "' (flexgraph reads mass, vertexMass, volm, inrt, cntr, center)");
        }
    }
    if (!mass || !inertia)
        throw std::runtime_error(path + ": no " + std::string(!mass ? "mass" : "inrt") + " line");
    return out;
}

} // namespace flexgraph
