/// HandModel: a robot hand for snapshots, drawn as a stylised two-finger
/// gripper whose fingertips meet at the hand's point or frame (the grasp
/// point): a wrist along the frame's local +z, a palm, and two fingers on
/// either side (along `fingerAxis`, local y by default) reaching down to the point. `size` (m) is the
/// finger length. A Vec3d hand has no orientation: the world's axes are used.

#include "components/visual/VisualColor.h"
#include "framework/core/Node.h"
#include "framework/core/ObjectFactory.h"
#include "framework/mechanics/IndexCheck.h"
#include "framework/mechanics/MechanicalState.h"
#include "framework/render/Primitives.h"
#include "framework/render/VisualModel.h"

namespace flexgraph {

namespace {

class HandModel final : public VisualModel {
public:
    Data<double> d_size{this, "size", 0.01, "finger length (m); the palm and wrist scale with it",
                        rules::positive<double>()};
    Data<Vec3> d_fingerAxis{this,
                            "fingerAxis",
                            Vec3::UnitY(),
                            "direction (in the hand's frame) from one fingertip to the other; the wrist is along "
                            "the frame's z",
                            {"non-zero, not along z", [](const Vec3& v) {
                                 return v.norm() > 0 && v.normalized().cross(Vec3::UnitZ()).norm() > 1e-3
                                            ? std::string()
                                            : std::string("must be non-zero and not along the wrist (z)");
                             }}};
    Data<Index> d_index{this, "handIndex", 0, "which point or frame of the state is the hand"};
    Data<std::string> d_color{this, "color", "0.3 0.42 0.62", "colour (name or 'r g b [a]')", colorRule()};
    Link<MechanicalState> l_state{this, "mstate", "the hand's state (Vec3d or Rigid3d); default: the one in context",
                                  "MechanicalState"};

    void init(InitContext& ctx) override {
        state_ = &resolveDependency(ctx, *this, l_state, "mechanical state");
        if (!(state_->kind() == StateKind::Vec3 || state_->kind() == StateKind::Rigid3))
            throw ComponentError("the state " + state_->path() + " is " + stateTemplateName(state_->kind()) +
                                 ": a hand is drawn at a 3-D point (Vec3d) or frame (Rigid3d)");
        requireIndexIn(d_index.value(), *state_, "handIndex", "entries");
        q_.resize(static_cast<std::size_t>(state_->coordCount()));
    }

    void draw(RenderScene& scene) const override {
        state_->writePositions(q_.data());
        const bool rigid = state_->kind() == StateKind::Rigid3;
        const double* f = &q_[static_cast<std::size_t>(d_index.value()) * (rigid ? 7 : 3)];
        const Vec3 tip(f[0], f[1], f[2]);
        const Mat3 r = rigid ? Quat(f[6], f[3], f[4], f[5]).normalized().toRotationMatrix() : Mat3::Identity();
        const double s = d_size.value();
        const RenderColor color = colorOf(d_color);
        SurfaceMesh& mesh = scene.addMesh();
        const Vec3 z = r.col(2);
        // The fingers' frame: y across the fingers (fingerAxis made perpendicular to z), z up the wrist.
        Vec3 y = r * d_fingerAxis.value();
        y = (y - y.dot(z) * z).normalized();
        Mat3 hand; // columns (y x z, y, z): right-handed
        hand.col(0) = y.cross(z);
        hand.col(1) = y;
        hand.col(2) = z;
        // Fingers: thin boxes from the tip level up to the palm, either side of the point.
        const Vec3 finger(0.25 * s, 0.1 * s, 0.5 * s);
        for (int side = -1; side <= 1; side += 2)
            appendBox(mesh, tip + side * 0.32 * s * y + 0.45 * s * z, hand, finger, color);
        appendBox(mesh, tip + 1.05 * s * z, hand, Vec3(0.3 * s, 0.45 * s, 0.12 * s), color); // palm
        appendCylinder(mesh, tip + 1.2 * s * z, tip + 2.2 * s * z, 0.18 * s, color, 24);     // wrist
    }

private:
    const MechanicalState* state_ = nullptr;
    mutable std::vector<double> q_;
};

const bool registered = registerComponent<HandModel>(
    {.tag = "HandModel",
     .description = "Draws a robot hand as a two-finger gripper whose fingertips meet at the hand's frame"});

} // namespace
} // namespace flexgraph
