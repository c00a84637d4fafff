#pragma once
/// Reads SOFA's sphere files (.sph): a first line "sph 1.0", then
/// "sphe INDEX X Y Z RADIUS" lines, an optional "nums COUNT", and '#'
/// comments. The index is not used (SOFA's files repeat it); a sphere's
/// radius must be > 0; when "nums" is given the file must hold that many
/// spheres. Errors are std::runtime_error "FILE:LINE: what".

#include <string>
#include <vector>

#include "framework/math/Types.h"

namespace flexgraph {

struct LoadedSpheres {
    std::vector<Vec3> centers;
    std::vector<double> radii;
};

LoadedSpheres readSpheres(const std::string& file);

} // namespace flexgraph
