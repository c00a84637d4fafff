#pragma once
/// The positions and velocities of a set of points or rigid frames: the base of
/// MechanicalObject. The state's Data fields hold the authored values and, after
/// every step, the current ones; solvers work on the system's flat vectors. A
/// state in a child node may be the output of a mapping (Mapping.h): its
/// values then follow its parent's, and it is not an unknown of the system.

#include <vector>

#include "framework/core/Component.h"
#include "framework/mechanics/MappingOutput.h"
#include "framework/mechanics/StateTypes.h"

namespace flexgraph {

class MechanicalState : public Component, public MappingOutput {
public:
    virtual StateKind kind() const = 0;
    /// Number of points (Vec1, Vec2, Vec3) or frames (Rigid3).
    virtual int size() const = 0;
    int coordCount() const { return size() * coordSize(kind()); }
    int dofCount() const { return size() * dofSize(kind()); }

    const StateLayout& layout() const { return layout_; }
    void setLayout(StateLayout l) { layout_ = l; }

    /// Current positions into q (at the layout's offset) and back.
    virtual void writePositions(double* q) const = 0;
    virtual void readPositions(const double* q) = 0;
    /// Rest positions into q.
    virtual void writeRestPositions(double* q) const = 0;
    /// Velocities into v (at the DOF offset) and back.
    virtual void writeVelocities(double* v) const = 0;
    virtual void readVelocities(const double* v) = 0;

    /// The points' current (or rest) positions in 3-D, for rendering, exporters
    /// and geometric queries: a Rigid3 frame gives its origin, a Vec1 point x
    /// is (x, 0, 0) and a Vec2 point (x, y, 0).
    virtual std::vector<Vec3> centers() const = 0;
    virtual std::vector<Vec3> restCenters() const = 0;

    void compileInto(SystemBuilder& builder) override;

    // As a mapping's output.
    StateKind mappedKind() const final { return kind(); }
    int mappedSize() const final { return size(); }
    void writeMappedRest(double* coords) const final { writeRestPositions(coords); }
    void readMapped(const double* coords) final { readPositions(coords); }
    void readMappedVelocities(const double* v) final { readVelocities(v); }
    const Component& mappedComponent() const final { return *this; }

private:
    StateLayout layout_;
};

} // namespace flexgraph
