#include "components/trajectory/Trajectory.h"

#include "components/trajectory/TrajectoryFile.h"
#include "framework/core/ObjectFactory.h"
#include "framework/core/Text.h"
#include "framework/mechanics/StateComponent.h"

namespace flexgraph {

namespace {

template <class Types>
class TrajectoryOf final : public Trajectory {
public:
    using Coord = typename Types::Coord;

    Data<std::vector<double>> d_times{this, "times", {}, "keyframe times (s), strictly increasing"};
    Data<std::vector<Coord>> d_positions{this,
                                         "positions",
                                         {},
                                         Types::kind == StateKind::Vec3
                                             ? "keyframe positions 'x y z' (m), one per time"
                                             : "keyframe poses 'x y z qx qy qz qw' (m, unit quaternion), one per time"};
    Data<FilePath> d_filename{this, "filename", FilePath(),
                              "trajectory file (.json or .csv, docs/trajectory-format.md) holding the keyframes; "
                              "instead of times and positions"};
    Data<std::string> d_hand{this, "hand", "",
                             "the hand to read from the file; may be omitted when the file holds one hand"};
    Data<std::string> d_interpolation{
        this, "interpolation", "linear",
        "between keyframes: linear (slerp on rotations), cubic (C1 Hermite, Bessel tangents, zero velocity at the "
        "ends) or minimumJerk (10u^3-15u^4+6u^5, stops at every keyframe)",
        rules::oneOf({"linear", "cubic", "minimumJerk"})};

    StateKind kind() const override { return Types::kind; }

    void init(InitContext&) override {
        Keyframes k = d_filename.isSet() ? fromFile() : inlineKeyframes();
        try {
            curve_ = KeyframeCurve(std::move(k), *parseInterpolation(d_interpolation.value()));
        } catch (const std::invalid_argument& e) {
            throw ComponentError(e.what());
        }
    }

private:
    Keyframes inlineKeyframes() const {
        if (!d_times.isSet() || !d_positions.isSet())
            throw ComponentError("no keyframes: set times and positions, or filename");
        if (d_hand.isSet())
            throw ComponentError("'hand' selects a hand in a file; it needs filename");
        Keyframes k{name(), Types::kind, d_times.value(), {}};
        for (const Coord& c : d_positions.value()) {
            Rigid3 pose;
            if constexpr (Types::kind == StateKind::Vec3)
                pose.center = c;
            else
                pose = c;
            k.poses.push_back(pose);
        }
        if (const std::string p = keyframeProblem(k); !p.empty())
            throw ComponentError(p);
        return k;
    }

    Keyframes fromFile() const {
        if (d_times.isSet() || d_positions.isSet())
            throw ComponentError("give the keyframes inline (times, positions) or in a file (filename), not both");
        const std::string file = resolveFile(d_filename.value());
        std::vector<Keyframes> hands = readTrajectoryFile(file);
        std::vector<std::string> names;
        for (const Keyframes& k : hands)
            names.push_back(k.hand);
        std::string list;
        for (const std::string& n : names)
            list += (list.empty() ? "" : ", ") + n;
        const Keyframes* chosen = nullptr;
        if (!d_hand.isSet()) {
            if (hands.size() > 1)
                throw ComponentError(file + " holds several hands (" + list + "); choose one with 'hand'");
            chosen = &hands.front();
        } else {
            for (const Keyframes& k : hands)
                if (k.hand == d_hand.value())
                    chosen = &k;
            if (chosen == nullptr)
                throw ComponentError(file + " has no hand '" + d_hand.value() + "' (it has: " + list + ")" +
                                     text::suggestion(d_hand.value(), names));
        }
        if (chosen->kind != Types::kind)
            throw ComponentError(file + ": hand '" + chosen->hand + "' is " + kindName(chosen->kind) +
                                 " but this Trajectory is " + Types::name + "; set template=\"" +
                                 kindName(chosen->kind) + "\"");
        return *chosen;
    }
};

const bool registered = registerForStateTypes<TrajectoryOf>(
    {.tag = "Trajectory",
     .description = "Reference poses of a hand over time: keyframes (inline or from a .json/.csv file) "
                    "interpolated linearly, by a C1 cubic or by minimum jerk"});

} // namespace
} // namespace flexgraph
