#pragma once
/// SOFA's rigid mass file (.rigid, "Xsp 3.0"), which UniformMass<Rigid3d>
/// reads through its `filename`: a body's mass, volume and inertia.
///
///     Xsp 3.0
///     mass 5              (or vertexMass; kg)
///     volm 8.745          (m^3)
///     inrt 1.39 0 0  0 3.22 0  0 0 1.95    (inertia per unit mass, m^2, body axes)
///     cntr 0.018 0 0      (or center: the centre of mass in the body frame, m)
///
/// Other keywords are refused, so that a file flexgraph cannot read fully
/// does not load as a partial mass.

#include <string>

#include "framework/math/Types.h"

namespace flexgraph {

struct RigidMassFile {
    RigidMass mass;    ///< mass and inertia per unit mass
    double volume = 0; ///< m^3
    Vec3 center = Vec3::Zero();
};

/// Reads `path` (a regular file of at most 1 MiB); throws
/// std::runtime_error "PATH:LINE: ..." on anything else.
RigidMassFile readRigidMassFile(const std::string& path);
/// The same from the file's text, `path` naming it in messages.
RigidMassFile parseRigidMassFile(const std::string& text, const std::string& path);

} // namespace flexgraph
