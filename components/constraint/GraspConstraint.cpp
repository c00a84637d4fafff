/// GraspConstraint<Vec3d | Rigid3d>: binds object points rigidly to a hand's
/// frame, the Dirichlet condition d_f = r(x_hand) of the paper's Eq. (9).
///
/// While the grasp is active, each grasped point i keeps the offset it had
/// in the hand frame when the grasp closed:
///   p_i = p_h + R_h o_i,   R_i = R_h Q_i   (Rigid3 object and Rigid3 hand)
/// with o_i = R_h^T (p_i - p_h) and Q_i = R_h^T R_i at closing. A Vec3 hand
/// has no orientation: the offsets stay constant in the world and a Rigid3
/// object's orientations stay free. The grasped DOFs are eliminated (slaves
/// of the hand's DOFs, see DofMap.h); the linearised map is
///   dp_i = dp_h + dtheta_h x r_i,  dtheta_i = dtheta_h,   r_i = R_h o_i,
/// and its curvature adds sym(g_i r_i^T) - (g_i . r_i) I to the hand's
/// rotational stiffness (g_i: the energy gradient at p_i).
///
/// Outputs: the force (N) and moment (N m, about the hand's origin) the hand
/// applies to the object, from the converged solve (also in summary.json);
/// the force the object applies to the hand is their opposite.

#include <algorithm>
#include <cmath>
#include <limits>

#include "framework/core/Node.h"
#include "framework/core/ObjectFactory.h"
#include "framework/core/Text.h"
#include "framework/io/ResultReporter.h"
#include "framework/math/Rotation.h"
#include "framework/mechanics/IndexCheck.h"
#include "framework/mechanics/MechanicalState.h"
#include "framework/mechanics/ProjectiveConstraint.h"
#include "framework/mechanics/StateComponent.h"
#include "framework/mechanics/SystemBuilder.h"
#include "framework/mechanics/TimeDependent.h"

namespace flexgraph {

namespace {

/// The hand's pose at q, where the hand's values sit at `layout`: a Vec3
/// hand has the identity orientation.
Rigid3 handPose(const MechanicalState& hand, const StateLayout& layout, const Configuration& q, Index i) {
    if (hand.kind() == StateKind::Rigid3)
        return q.frame(layout, i);
    Rigid3 pose;
    pose.center = q.point(layout, i);
    return pose;
}

Rigid3 handPose(const MechanicalState& hand, const Configuration& q, Index i) {
    return handPose(hand, hand.layout(), q, i);
}

template <class Types>
class GraspConstraint final : public ProjectiveConstraint, public TimeDependent, public ResultReporter {
public:
    Data<std::vector<Index>> d_indices{this, "indices", {}, "object points the hand holds"};
    Link<MechanicalState> l_object{
        this, "mstate", "the grasped object's state; default: the one in this node or an ancestor", "MechanicalState"};
    Link<MechanicalState> l_hand{this, "hand", "the hand's state (Vec3d or Rigid3d), solved by the same ODE solver",
                                 "MechanicalState"};
    Data<Index> d_handIndex{this, "handIndex", 0, "which point or frame of the hand's state holds the object"};
    Data<double> d_graspTime{this, "graspTime", 0.0,
                             "time (s) the grasp closes; the offsets are those of the points at that time",
                             rules::nonNegative<double>()};
    Data<double> d_releaseTime{this, "releaseTime", 0.0,
                               "time (s) the grasp opens; unset: it holds to the end (must follow graspTime)",
                               rules::nonNegative<double>()};
    Data<bool> d_active{
        this, "active", false, "whether the grasp holds at the current time", {}, BaseData::Kind::Output};
    Data<Vec3> d_reactionForce{this,         "reactionForce",
                               Vec3::Zero(), "force (N) the hand applies to the object at the last converged solve",
                               {},           BaseData::Kind::Output};
    Data<Vec3> d_reactionMoment{
        this,         "reactionMoment",
        Vec3::Zero(), "moment (N m) about the hand's origin that the hand applies to the object",
        {},           BaseData::Kind::Output};

    void init(InitContext& ctx) override {
        object_ = &resolveState<Types>(ctx, *this, l_object);
        MechanicalState* hand = l_hand.get();
        if (hand == nullptr)
            throw ComponentError("no hand: set hand=\"@path/to/hand/state\"");
        ctx.require(*hand);
        if (!(hand->kind() == StateKind::Vec3 || hand->kind() == StateKind::Rigid3))
            throw ComponentError("the hand " + hand->path() + " is " + stateTemplateName(hand->kind()) +
                                 ": a hand is a 3-D point (Vec3d) or frame (Rigid3d)");
        hand_ = hand;
        if (hand_ == object_)
            throw ComponentError("the hand and the grasped object are the same state " + hand_->path());
        requireIndexIn(d_handIndex.value(), *hand_, "handIndex");
        if (d_indices.value().empty())
            throw ComponentError("no indices: list the object points the hand holds");
        requireIndicesIn(d_indices.value(), *object_);
        if (d_releaseTime.isSet() && !(d_releaseTime.value() > d_graspTime.value()))
            throw ComponentError("releaseTime " + text::formatDouble(d_releaseTime.value()) +
                                 " s must be after graspTime " + text::formatDouble(d_graspTime.value()) + " s");
        indices_ = d_indices.value();
        handIndex_ = d_handIndex.value();
        offsets_.resize(indices_.size());
        relative_.resize(indices_.size());
        firstTerm_.resize(indices_.size());
    }

    std::vector<const MechanicalState*> states() const override { return {object_, hand_}; }

    void compileInto(SystemBuilder& builder) override {
        ProjectiveConstraint::compileInto(builder);
        builder.addTimeDependent(*this);
    }

    void setTime(double t) override {
        const bool active =
            reached(t, d_graspTime.value()) && (!d_releaseTime.isSet() || !reached(t, d_releaseTime.value()));
        if (active == active_)
            return;
        if (active)
            close();
        active_ = active;
        d_active.setValue(active);
        ++version_;
    }

    std::uint64_t structureVersion() const override { return version_; }

    void declareDofs(DofMap& map) override;
    void updateCoefficients(const Configuration& q, DofMap& map) const override;
    void enforce(Configuration& q) const override;
    void addMapStiffness(const Configuration& q, const DofVector& gradient, MatrixAccumulator& H) const override;
    void recordReactions(const Configuration& q, const DofVector& gradient) override;

    /// summary.json "results": the grasp at the run's end.
    nlohmann::ordered_json result() const override {
        const auto vector = [](const Vec3& v) {
            return nlohmann::ordered_json::array({v.x(), v.y(), v.z()});
        };
        return {{"active", d_active.value()},
                {"reactionForce", vector(d_reactionForce.value())},
                {"reactionMoment", vector(d_reactionMoment.value())}};
    }

private:
    /// Whether time t has reached T. Solve times are sums of steps (0.09 + 0.01
    /// = 0.09999999999999999), so a time within 1e-9 relative counts as reached:
    /// a switch at 0.1 s acts on the step that ends at 0.1 s.
    static bool reached(double t, double T) { return t >= T - 1e-9 * std::max(1.0, std::abs(T)); }
    bool rigidHand() const { return hand_->kind() == StateKind::Rigid3; }
    /// Whether the object's orientations are bound too.
    bool bindsOrientation() const { return Types::kind == StateKind::Rigid3 && rigidHand(); }
    int handDof() const { return hand_->layout().dofOffset + dofSize(hand_->kind()) * static_cast<int>(handIndex_); }

    /// Records the offsets of the grasped points in the hand's frame, from
    /// the states' current values.
    void close();

    const MechanicalState* object_ = nullptr;
    const MechanicalState* hand_ = nullptr;
    // The fields the slave hooks need, copied in init (and active_ in
    // setTime): they run on the planner's threads, and evaluation reads no
    // Data (ForceField.h).
    std::vector<Index> indices_;
    Index handIndex_ = 0;
    bool active_ = false;
    std::vector<Vec3> offsets_;  ///< o_i, hand frame (m)
    std::vector<Quat> relative_; ///< Q_i = R_h^T R_i
    std::vector<int> firstTerm_; ///< each point's first slave term in the DofMap
    std::uint64_t version_ = 0;
};

template <class Types>
void GraspConstraint<Types>::close() {
    // Outside a solve: read the published values of both states.
    Configuration now;
    now.q.resize(static_cast<std::size_t>(hand_->coordCount() + object_->coordCount()));
    hand_->writePositions(now.q.data());
    object_->writePositions(now.q.data() + hand_->coordCount());
    const StateLayout handLayout{0, 0, hand_->size()};
    const StateLayout objectLayout{hand_->coordCount(), 0, object_->size()};
    const Rigid3 h = handPose(*hand_, handLayout, now, handIndex_);
    const auto& indices = indices_;
    for (std::size_t k = 0; k < indices.size(); ++k) {
        const auto c = now.get<Types>(objectLayout, indices[k]);
        offsets_[k] = h.orientation.conjugate() * (Types::center(c) - h.center);
        if constexpr (Types::kind == StateKind::Rigid3)
            relative_[k] = (h.orientation.conjugate() * c.orientation).normalized();
    }
}

template <class Types>
void GraspConstraint<Types>::declareDofs(DofMap& map) {
    if (!active_)
        return;
    const int h = handDof();
    const auto& indices = indices_;
    for (std::size_t k = 0; k < indices.size(); ++k) {
        const int d = dofIndex<Types>(object_->layout(), indices[k]);
        if (!rigidHand()) {
            firstTerm_[k] = map.makeSlave(d, {h});
            map.setCoefficient(firstTerm_[k], 1.0);
            map.makeSlave(d + 1, {h + 1});
            map.makeSlave(d + 2, {h + 2});
            map.setCoefficient(firstTerm_[k] + 1, 1.0);
            map.setCoefficient(firstTerm_[k] + 2, 1.0);
            continue;
        }
        // Terms per translation: the hand's translation, then two rotation
        // terms of dtheta x r (coefficients set by updateCoefficients).
        firstTerm_[k] = map.makeSlave(d, {h, h + 4, h + 5});
        map.makeSlave(d + 1, {h + 1, h + 5, h + 3});
        map.makeSlave(d + 2, {h + 2, h + 3, h + 4});
        for (int axis = 0; axis < 3; ++axis)
            map.setCoefficient(firstTerm_[k] + 3 * axis, 1.0);
        if (bindsOrientation())
            for (int axis = 0; axis < 3; ++axis)
                map.setCoefficient(map.makeSlave(d + 3 + axis, {h + 3 + axis}), 1.0);
    }
}

template <class Types>
void GraspConstraint<Types>::updateCoefficients(const Configuration& q, DofMap& map) const {
    if (!active_ || !rigidHand())
        return;
    const Rigid3 h = handPose(*hand_, q, handIndex_);
    for (std::size_t k = 0; k < offsets_.size(); ++k) {
        const Vec3 r = h.orientation * offsets_[k];
        const int t = firstTerm_[k];
        map.setCoefficient(t + 1, r.z()); // x: + dtheta_y r_z - dtheta_z r_y
        map.setCoefficient(t + 2, -r.y());
        map.setCoefficient(t + 4, r.x()); // y: + dtheta_z r_x - dtheta_x r_z
        map.setCoefficient(t + 5, -r.z());
        map.setCoefficient(t + 7, r.y()); // z: + dtheta_x r_y - dtheta_y r_x
        map.setCoefficient(t + 8, -r.x());
    }
}

template <class Types>
void GraspConstraint<Types>::enforce(Configuration& q) const {
    if (!active_)
        return;
    const Rigid3 h = handPose(*hand_, q, handIndex_);
    const auto& indices = indices_;
    for (std::size_t k = 0; k < indices.size(); ++k) {
        auto c = q.get<Types>(object_->layout(), indices[k]);
        const Vec3 p = h.center + h.orientation * offsets_[k];
        if constexpr (Types::kind == StateKind::Rigid3) {
            c.center = p;
            if (bindsOrientation())
                c.orientation = (h.orientation * relative_[k]).normalized();
        } else {
            c = p;
        }
        q.set<Types>(object_->layout(), indices[k], c);
    }
}

template <class Types>
void GraspConstraint<Types>::addMapStiffness(const Configuration& q, const DofVector& gradient,
                                             MatrixAccumulator& H) const {
    if (!active_ || !rigidHand())
        return;
    const Rigid3 h = handPose(*hand_, q, handIndex_);
    Mat3 block = Mat3::Zero();
    const auto& indices = indices_;
    for (std::size_t k = 0; k < indices.size(); ++k) {
        const Vec3 r = h.orientation * offsets_[k];
        const Vec3 g = gradient.segment<3>(dofIndex<Types>(object_->layout(), indices[k]));
        block += 0.5 * (g * r.transpose() + r * g.transpose()) - g.dot(r) * Mat3::Identity();
    }
    H.addBlock(handDof() + 3, handDof() + 3, block);
}

template <class Types>
void GraspConstraint<Types>::recordReactions(const Configuration& q, const DofVector& gradient) {
    if (!active_) {
        d_reactionForce.setValue(Vec3::Zero());
        d_reactionMoment.setValue(Vec3::Zero());
        return;
    }
    // At a solution the slave entries of the gradient (inertia minus applied
    // forces) are exactly what the hand must supply.
    const Rigid3 h = handPose(*hand_, q, handIndex_);
    Vec3 force = Vec3::Zero(), moment = Vec3::Zero();
    for (Index i : indices_) {
        const int d = dofIndex<Types>(object_->layout(), i);
        const Vec3 f = gradient.segment<3>(d);
        force += f;
        moment += (Types::center(q.get<Types>(object_->layout(), i)) - h.center).cross(f);
        if (bindsOrientation())
            moment += gradient.segment<3>(d + 3);
    }
    d_reactionForce.setValue(force);
    d_reactionMoment.setValue(moment);
}

const bool registered = registerForStateTypes<GraspConstraint>(
    {.tag = "GraspConstraint",
     .description = "Holds object points rigidly in a hand's frame between graspTime and releaseTime "
                    "(a Dirichlet condition by elimination; reports the grasp force and moment)"});

} // namespace
} // namespace flexgraph
