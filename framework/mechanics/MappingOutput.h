#pragma once
/// What a mapping writes: the points of a mapped MechanicalObject, or the
/// vertices of a visual model (OglModel). x_out = phi(x_in) is computed by the
/// mapping (framework/mechanics/Mapping.h); the output only holds the values.
///
/// A mapping reads the output's rest coordinates once, at init, to place each
/// output point in its input (barycentric coordinates, a rigid body's local
/// coordinates), and gives it its current coordinates each time the system
/// publishes a configuration (after every step, and once at init).

#include "framework/mechanics/StateTypes.h"

namespace flexgraph {

class Component;

class MappingOutput {
public:
    virtual ~MappingOutput() = default;

    /// Vec3 points or Rigid3 frames; visual models are Vec3.
    virtual StateKind mappedKind() const = 0;
    /// Number of points (or frames).
    virtual int mappedSize() const = 0;
    /// The rest coordinates (3 per point, 7 per frame) into `coords`.
    virtual void writeMappedRest(double* coords) const = 0;
    /// Receives the current coordinates (3 per point, 7 per frame).
    virtual void readMapped(const double* coords) = 0;
    /// Receives the current velocities (3 per point, 6 per frame); visual
    /// models ignore them.
    virtual void readMappedVelocities(const double* velocities) { (void)velocities; }
    /// The component this output is, for messages and links.
    virtual const Component& mappedComponent() const = 0;
};

} // namespace flexgraph
