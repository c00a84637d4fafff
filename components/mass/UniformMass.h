#pragma once
/// UniformMass<Vec3d | Rigid3d | Vec1d | Vec2d | Rigid2d>: the same mass on
/// every point of a state (SOFA's tag). Its potential energy is the weight,
/// E = -sum_i m g . x_i, with g the node's gravity (on a Vec1 or Vec2 point or
/// a planar frame, its first 1 or 2 components, as SOFA's). On Rigid3 frames
/// the mass matrix also holds the rotational inertia in world axes,
/// R (m I) R^T, and the inertial force is the gyroscopic torque -w x (I_w w).
/// A planar frame turns about z: its inertia m I_zz does not rotate and it
/// has no gyroscopic torque. Units: kg, kg m^2.

#include "framework/core/Data.h"
#include "framework/mechanics/ForceField.h"
#include "framework/mechanics/MechanicalState.h"
#include "framework/topology/Topology.h"

namespace flexgraph {

template <class Types>
class UniformMass final : public Mass {
public:
    /// Points: a mass (kg). Rigid3: SOFA's RigidMass "mass volume [inertia per
    /// unit mass]". Rigid2: SOFA's Rigid2dMass "mass volume inertia".
    using VertexMass = std::conditional_t<isPointKind(Types::kind), double,
                                          std::conditional_t<Types::kind == StateKind::Rigid2, Rigid2Mass, RigidMass>>;

    Data<VertexMass> d_vertexMass{this, "vertexMass", VertexMass{}, vertexMassHelp()};
    Data<double> d_totalMass{this, "totalMass", 0.0,
                             "mass of the whole object (kg), shared equally; give this or vertexMass. On "
                             "rigid frames the inertia per unit mass is the identity (m^2), as in SOFA",
                             rules::positive<double>()};
    Data<FilePath> d_filename{
        this, "filename", FilePath(),
        "Rigid3d: SOFA's rigid mass file (.rigid: mass, volm, inrt, cntr; RigidMassFile.h) "
        "giving each frame's mass and inertia instead of vertexMass; with totalMass, its inertia per unit mass"};
    Link<MechanicalState> l_state{this, "mstate", "the state; default: the one in this node or an ancestor",
                                  "MechanicalState"};
    Link<Topology> l_topology{this, "topology",
                              "SOFA's topology of the points: when linked, its point count must be the state's "
                              "(the mass is spread over the state's points)",
                              "Topology"};

    void init(InitContext& ctx) override;

    double energy(const Configuration& q) const override;
    void addForce(const Configuration& q, DofVector& f) const override;
    void addStiffness(const Configuration&, MatrixAccumulator&, double) const override {}
    void addMassMatrix(const Configuration& q, MatrixAccumulator& M, double scale) const override;
    double kineticEnergy(const Configuration& q, const DofVector& v) const override;
    void addInertialForce(const Configuration& q, const DofVector& v, DofVector& f) const override;
    std::vector<const MechanicalState*> states() const override { return {state_}; }

    /// The mass of each point (kg).
    double pointMass() const { return mass_.mass; }

private:
    /// Rigid3: vertexMass from the file named by `filename`.
    void readMassFile(InitContext& ctx);
    Mat3 fileInertia_ = Mat3::Identity(); ///< inertia per unit mass (m^2): the mass file's, or SOFA's identity
    static constexpr const char* vertexMassHelp() {
        if constexpr (isPointKind(Types::kind))
            return "mass of each point (kg); give this or totalMass";
        else if constexpr (Types::kind == StateKind::Rigid2)
            return "mass of each planar frame: 'mass volume inertia', the inertia about z per unit mass (m^2); "
                   "give this or totalMass";
        else
            return "mass of each frame: 'mass volume [I00 I01 I02,I10 ...]', inertia per unit mass (m^2) in body "
                   "axes; give this or totalMass";
    }
    /// The translational DOFs of a point or frame (1, 2 or 3).
    static constexpr int n = Types::spatialSize;
    /// World-frame inertia of frame i at q.
    Mat3 worldInertia(const Configuration& q, Index i) const;

    const MechanicalState* state_ = nullptr;
    /// For points only .mass is used; inertia is mass * (per-unit-mass tensor),
    /// of which a planar frame uses I_zz.
    RigidMass mass_;
    Vec3 gravity_ = Vec3::Zero();
};

} // namespace flexgraph
