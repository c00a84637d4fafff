#include "components/mechanicalload/PressureSelection.h"

#include <set>

#include "framework/core/Error.h"
#include "framework/mechanics/IndexCheck.h"

namespace flexgraph::pressure {

std::vector<Index> checkedElementList(const std::vector<Index>& list, std::size_t count, const std::string& topology,
                                      const std::string& field, const std::string& noun) {
    std::set<Index> seen;
    for (Index k : list) {
        requireIndexBelow(k, count, topology, field + " index", noun);
        if (!seen.insert(k).second) // a repeated element would double its load
            throw ComponentError(field + " names element " + std::to_string(k) + " twice");
    }
    return list;
}

void requireNonZeroArea(const std::vector<Vec3>& rest, const std::vector<Index>& corners, std::size_t k,
                        const std::string& what, const std::string& topology) {
    Vec3 area = Vec3::Zero(); // fan from the first corner: the area vector of a polygon
    for (std::size_t c = 1; c + 1 < corners.size(); ++c)
        area += doubleAreaVector(rest[corners[0]], rest[corners[c]], rest[corners[c + 1]]);
    if (area.norm() == 0) {
        std::string nodes;
        for (Index i : corners)
            nodes += (nodes.empty() ? "" : " ") + std::to_string(i);
        throw ComponentError(what + " " + std::to_string(k) + " of " + topology + " (nodes " + nodes +
                             ") has zero area at rest: it has no normal to press along");
    }
}

} // namespace flexgraph::pressure
