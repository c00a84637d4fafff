#pragma once
/// MechanicalObject<Vec3d | Rigid3d | Vec1d | Vec2d | Rigid2d>: the
/// positions, velocities and rest positions of a set of points (of 3, 1 or 2
/// coordinates) or rigid frames (SOFA's tag and fields). The placement
/// fields act on a Vec1/Vec2 point as on (x, 0, 0) / (x, y, 0), and on a
/// planar frame's origin likewise (it turns by the rotation about z).
/// Units: m, m/s; rotations as unit quaternions (Rigid3d) or an angle about
/// z in rad (Rigid2d: "x y theta"), angular velocity in rad/s about world axes.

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
    // SOFA's old names of the placement, which SOFA's MechanicalObject still
    // parses: either these or translation / rotation / scale3d.
    Data<double> d_dx{this, "dx", 0.0, "SOFA's old name of translation's x part (m); unset parts are 0"};
    Data<double> d_dy{this, "dy", 0.0, "SOFA's old name of translation's y part (m)"};
    Data<double> d_dz{this, "dz", 0.0, "SOFA's old name of translation's z part (m)"};
    Data<double> d_rx{this, "rx", 0.0, "SOFA's old name of rotation's x angle (degrees); unset angles are 0"};
    Data<double> d_ry{this, "ry", 0.0, "SOFA's old name of rotation's y angle (degrees)"};
    Data<double> d_rz{this, "rz", 0.0, "SOFA's old name of rotation's z angle (degrees)"};
    Data<double> d_uniformScale{this, "scale", 1.0, "SOFA's old uniform scale3d"};
    Data<Vec3> d_translation2{this, "translation2", Vec3::Zero(),
                              "translation of the positions after the rest positions are taken from them (m), "
                              "as SOFA's: the body starts moved away from its rest shape"};
    Data<Vec3> d_rotation2{this, "rotation2", Vec3::Zero(),
                           "rotation (Euler angles in degrees, as 'rotation') of the positions after the rest "
                           "positions are taken from them, applied before translation2"};
    // SOFA's exporter writes every vector of a state. Those SOFA recomputes at
    // each step are accepted (sizes checked, with a notice); those that would
    // change the motion are accepted only at their neutral value.
    Data<std::vector<Deriv>> d_force{
        this,
        "force",
        {},
        "SOFA's force accumulator, recomputed from the force fields at every step: "
        "the values written are ignored (none, one for all or one per point; a notice says so)"};
    Data<std::vector<Deriv>> d_externalForce{
        this,
        "externalForce",
        {},
        "SOFA's external forces, added to the force fields' at every step; flexgraph has no such term, so only "
        "zeros are accepted (apply loads with a force field, e.g. ConstantForceField)"};
    Data<std::vector<Deriv>> d_derivX{this,
                                      "derivX",
                                      {},
                                      "SOFA's solver increment (dx), recomputed at every step: the values written "
                                      "are ignored (none, one for all or one per point; a notice says so)"};
    Data<std::vector<Coord>> d_freePosition{
        this,
        "free_position",
        {},
        "SOFA's free-motion positions (FreeMotionAnimationLoop), recomputed at "
        "every step: ignored (none, one for all or one per point; a notice says so)"};
    Data<std::vector<Deriv>> d_freeVelocity{this,
                                            "free_velocity",
                                            {},
                                            "SOFA's free-motion velocities, recomputed at every step: ignored (0 "
                                            "or one per point; a notice says so)"};
    Data<double> d_restScale{this, "restScale", 1.0,
                             "SOFA's scaling of the rest positions (pre-tension); flexgraph does not scale them, "
                             "so only 1 is accepted",
                             Rule<double>{"= 1", [](const double& s) {
                                              return s == 1 ? std::string()
                                                            : std::string("must be 1: flexgraph does not scale rest "
                                                                          "positions (write rest_position instead)");
                                          }}};
    Link<Base> l_src{this, "src", "copy same-named fields (position, ...) from this object, e.g. a loader", "object",
                     BaseLink::Role::Source};
    Link<Topology> l_topology{this, "topology",
                              "topology giving the initial positions when none are written; "
                              "default: one in this node",
                              "Topology"};

    StateKind kind() const override { return Types::kind; }
    int size() const override { return static_cast<int>(d_position.value().size()); }

    void init(InitContext& ctx) override;
    /// position and velocity may be written during a run, at the state's
    /// size: the ODE solvers read them at each step's start.
    bool applyFieldChange(const BaseData& field) override;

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
    void checkSofaStepVectors(InitContext& ctx) const;
    static void transform(std::vector<Coord>& coords, const Vec3& scale, const Vec3& rotationDegrees,
                          const Vec3& translation);
    void applyPlacement(std::vector<Coord>& coords) const;
    /// translation, rotation (degrees) and scale, from the fields or their old names.
    struct Placement {
        Vec3 translation, rotation, scale;
    };
    Placement placement() const;

    std::size_t initialSize_ = 0; ///< the points at init: a run keeps them
};

using MechanicalObject3 = MechanicalObject<Vec3Types>;
using MechanicalObjectRigid3 = MechanicalObject<Rigid3Types>;
using MechanicalObject1 = MechanicalObject<Vec1Types>;
using MechanicalObject2 = MechanicalObject<Vec2Types>;
using MechanicalObjectRigid2 = MechanicalObject<Rigid2Types>;

} // namespace flexgraph
