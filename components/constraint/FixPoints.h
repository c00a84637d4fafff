#pragma once
/// What FixedProjectiveConstraint and PartialFixedProjectiveConstraint share:
/// marking DOFs of chosen points (or all points) fixed in the DOF map.

#include <array>
#include <span>
#include <vector>

#include "framework/mechanics/DofMap.h"
#include "framework/mechanics/MechanicalState.h"

namespace flexgraph {

/// Fixes DOF offsets `offsets` (within a point: 0..2 translation, 3..5
/// rotation) of the points `indices`, or of every point when `all`. Throws
/// (from DofMap::fix) when a grasp already made one of them a slave.
template <class Types>
void fixPoints(DofMap& map, const MechanicalState& state, const std::vector<Index>& indices, bool all,
               std::span<const int> offsets) {
    const auto fix = [&](Index i) {
        const int d = dofIndex<Types>(state.layout(), i);
        for (int k : offsets)
            if (map.role(d + k) != DofMap::Role::Fixed)
                map.fix(d + k);
    };
    if (all) {
        for (int i = 0; i < state.size(); ++i)
            fix(static_cast<Index>(i));
        return;
    }
    for (Index i : indices)
        fix(i);
}

/// Fixes every DOF of the points `indices` (or of every point when `all`):
/// translations and, for frames, rotations.
template <class Types>
void fixWholePoints(DofMap& map, const MechanicalState& state, const std::vector<Index>& indices, bool all) {
    static constexpr auto offsets = [] {
        std::array<int, Types::dofSize> o{};
        for (int k = 0; k < Types::dofSize; ++k)
            o[k] = k;
        return o;
    }();
    fixPoints<Types>(map, state, indices, all, offsets);
}

} // namespace flexgraph
