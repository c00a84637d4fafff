#pragma once
/// MechanicalObject<Vec3d | Rigid3d>: the positions, velocities and rest
/// positions of a set of points or rigid frames (SOFA's tag and fields).
/// Units: m, m/s; rotations as unit quaternions, angular velocity in rad/s
/// about world axes.

#include <vector>

#include "framework/core/Data.h"
#include "framework/mechanics/MechanicalState.h"
#include "framework/topology/Topology.h"

namespace flexgraph {

template <class Types>
class MechanicalObject final : public MechanicalState {
public:
    using Coord = typename Types::Coord;
    using Deriv = typename Types::Deriv;

    Data<std::vector<Coord>> d_position{this, "position", {}, "current positions"};
    Data<std::vector<Deriv>> d_velocity{this, "velocity", {}, "velocities; one value is used for every point"};
    Data<std::vector<Coord>> d_restPosition{
        this, "rest_position", {}, "rest positions; default: the initial positions"};
    /// A bound on size: it allocates several vectors of that many points.
    static constexpr int maxSize = 10'000'000;
    Data<int> d_size{this, "size", 0, "number of points, when no positions are given", rules::inRange(0, maxSize)};
    Data<Vec3> d_translation{this, "translation", Vec3::Zero(), "translation applied to the initial positions (m)"};
    Data<Vec3> d_rotation{this, "rotation", Vec3::Zero(),
                          "rotation applied to the initial positions: Euler angles in degrees, "
                          "about x, then y, then z (fixed axes), as in SOFA"};
    Data<Vec3> d_scale{this, "scale3d", Vec3::Ones(), "scale applied to the initial positions (first)"};
    Link<Base> l_src{this, "src", "copy same-named fields (position, ...) from this object, e.g. a loader", "object",
                     BaseLink::Role::Source};
    Link<Topology> l_topology{this, "topology",
                              "topology giving the initial positions when none are written; "
                              "default: one in this node",
                              "Topology"};

    StateKind kind() const override { return Types::kind; }
    int size() const override { return static_cast<int>(d_position.value().size()); }

    void init(InitContext& ctx) override;

    void writePositions(double* q) const override;
    void readPositions(const double* q) override;
    void writeRestPositions(double* q) const override;
    void writeVelocities(double* v) const override;
    void readVelocities(const double* v) override;
    std::vector<Vec3> centers() const override;
    std::vector<Vec3> restCenters() const override;

private:
    void initialPositions(InitContext& ctx);
    std::vector<Coord> positionsFromMapping(InitContext& ctx) const;
    void applyPlacement(std::vector<Coord>& coords) const;
};

using MechanicalObject3 = MechanicalObject<Vec3Types>;
using MechanicalObjectRigid3 = MechanicalObject<Rigid3Types>;

} // namespace flexgraph
