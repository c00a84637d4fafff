#pragma once
/// ConstantForceField<Vec3d | Rigid3d | Vec1d | Vec2d | Rigid2d>: a constant
/// force on chosen points (SOFA's tag), an external load with potential
/// E = -sum_i f_i . x_i (J); on Vec1/Vec2 points the force has 1 or 2 components.
/// On rigid frames the force acts at the frame's origin. On a Rigid3 frame a
/// constant torque has no potential energy on rotations, so torques must be
/// zero; a planar frame's torque tau does work on its angle, E = -tau theta.

#include "framework/core/Data.h"
#include "framework/mechanics/ForceField.h"
#include "framework/mechanics/MechanicalState.h"

namespace flexgraph {

template <class Types>
class ConstantForceField final : public ForceField {
public:
    using Deriv = typename Types::Deriv;

    Data<std::vector<Index>> d_indices{this, "indices", {}, "points receiving the force; default: all"};
    Data<std::vector<Deriv>> d_forces{this, "forces", {}, "one force per index (N)"};
    Data<Deriv> d_force{this, "force", Deriv::Zero(), "the same force on every index (N)"};
    Data<Deriv> d_totalForce{this, "totalForce", Deriv::Zero(), "a total force shared equally by the indices (N)"};
    Data<bool> d_indexFromEnd{this, "indexFromEnd", false, "index i means point N-1-i"};
    Link<MechanicalState> l_state{this, "mstate", "the state; default: the one in this node or an ancestor",
                                  "MechanicalState"};

    void init(InitContext& ctx) override;
    /// forces, force and totalForce may change during a run (a Python controller's load).
    bool applyFieldChange(const BaseData& field) override;

    double energy(const Configuration& q) const override;
    void addForce(const Configuration& q, DofVector& f) const override;
    void addStiffness(const Configuration&, MatrixAccumulator&, double) const override {}
    LoadKind loadKind() const override { return LoadKind::External; }
    std::vector<const MechanicalState*> states() const override { return {state_}; }

private:
    /// forces_ from whichever of forces, force and totalForce is set.
    void readForces();

    const MechanicalState* state_ = nullptr;
    std::vector<Index> points_;
    /// The dual of a point's generalized coordinates: its 3-D position, or
    /// x y theta for a planar frame.
    static constexpr int loadSize = Types::kind == StateKind::Rigid2 ? 3 : Types::spatialSize;
    /// Per point of points_ (N, N m); 0 past a Vec1/Vec2 point's components.
    std::vector<Vec3> forces_;
};

} // namespace flexgraph
