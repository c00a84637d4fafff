#pragma once
/// Checked indices. Every index a scene gives (a point, a frame, a spring's
/// end, a line of a topology) is compared with the size of what it indexes
/// here, and nowhere else: unsigned against unsigned, because a cast of an
/// index to int turns 2^31 and above negative and lets them pass a `>=` test.

#include <cstddef>
#include <string_view>

#include "framework/math/Types.h"

namespace flexgraph {

class MechanicalState;

/// True when `i` names one of `count` entries.
constexpr bool indexBelow(Index i, std::size_t count) {
    return static_cast<std::size_t>(i) < count;
}

/// Throws ComponentError("WHAT I is out of range: OWNER has COUNT NOUN") unless i < count,
/// e.g. "index 7 is out of range: /root/dofs has 3 points".
void requireIndexBelow(Index i, std::size_t count, std::string_view owner, std::string_view what = "index",
                       std::string_view noun = "points");

/// The same against the points (or frames) of a state, named by its path.
void requireIndexIn(Index i, const MechanicalState& state, std::string_view what = "index",
                    std::string_view noun = "points");

/// Every index of a list (or of a list of elements) against a state.
template <class Indices>
void requireIndicesIn(const Indices& indices, const MechanicalState& state, std::string_view what = "index",
                      std::string_view noun = "points") {
    for (const auto& i : indices)
        requireIndexIn(i, state, what, noun);
}

/// The number of points of a state, as the unsigned size that indices are compared with.
std::size_t pointCountOf(const MechanicalState& state);

/// Throws ComponentError("ELEMENT K of TOPOLOGY uses point I, which is out of range: STATE has N points").
[[noreturn]] void throwElementIndexError(std::string_view element, std::size_t k, std::string_view topology, Index i,
                                         const MechanicalState& state);

/// Every vertex of every element (edges, triangles, ...) of `topology` against a state.
template <class Elements>
void requireElementsIn(const Elements& elements, std::string_view element, std::string_view topology,
                       const MechanicalState& state) {
    const std::size_t n = pointCountOf(state);
    for (std::size_t k = 0; k < elements.size(); ++k)
        for (Index i : elements[k])
            if (!indexBelow(i, n))
                throwElementIndexError(element, k, topology, i, state);
}

} // namespace flexgraph
