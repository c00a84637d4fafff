#pragma once
/// The keyframes of one hand: poses at increasing times. This is the data the
/// Trajectory component interpolates, the trajectory files hold (one entry per
/// hand, docs/trajectory-format.md) and the planner will write.
///
/// Units: times in s, positions in m; orientations as unit quaternions
/// (x y z w). A Vec3 hand has identity orientations and ignores them.

#include <string>
#include <vector>

#include "framework/mechanics/StateTypes.h"

namespace flexgraph {

struct Keyframes {
    std::string hand; ///< the hand's name ("left"); may be empty for an inline trajectory
    StateKind kind =
        StateKind::Vec3;       ///< Vec3: positions only; Rigid3: positions and orientations (a hand is never Vec1/Vec2)
    std::vector<double> times; ///< strictly increasing (s)
    std::vector<Rigid3> poses; ///< one per time

    bool operator==(const Keyframes&) const = default;
};

/// The canonical template name of a kind ("Vec3d", "Rigid3d").
const char* kindName(StateKind kind);

/// Checks one hand's keyframes: at least one, as many poses as times, finite
/// and strictly increasing times, unit quaternions (norm within 1e-3, as
/// the scene parser accepts; users normalise). Returns ""
/// when they are fine, else what is wrong, naming the offending keyframe.
std::string keyframeProblem(const Keyframes& k);

} // namespace flexgraph
