#include "framework/mechanics/IndexCheck.h"

#include <string>

#include "framework/core/Error.h"
#include "framework/mechanics/MechanicalState.h"

namespace flexgraph {

void requireIndexBelow(Index i, std::size_t count, std::string_view owner, std::string_view what,
                       std::string_view noun) {
    if (indexBelow(i, count))
        return;
    throw ComponentError(std::string(what) + " " + std::to_string(i) + " is out of range: " + std::string(owner) +
                         " has " + std::to_string(count) + " " + std::string(noun));
}

std::size_t pointCountOf(const MechanicalState& state) {
    const int n = state.size();
    return n > 0 ? static_cast<std::size_t>(n) : 0;
}

void throwElementIndexError(std::string_view element, std::size_t k, std::string_view topology, Index i,
                            const MechanicalState& state) {
    throw ComponentError(std::string(element) + " " + std::to_string(k) + " of " + std::string(topology) +
                         " uses point " + std::to_string(i) + ", which is out of range: " + state.path() + " has " +
                         std::to_string(pointCountOf(state)) + " points");
}

void requireIndexIn(Index i, const MechanicalState& state, std::string_view what, std::string_view noun) {
    requireIndexBelow(i, pointCountOf(state), state.path(), what, noun);
}

} // namespace flexgraph
