#pragma once
/// Prisms and pyramids, the cells SOFA's element-FEM API adds to tetrahedra
/// and hexahedra (SOFA's BaseMeshTopology lists them; flexgraph's Topology
/// interface does not, so that adding them did not touch every topology).
/// A topology that can hold them (MeshTopology) implements SolidCells too;
/// users ask through prismsOf / pyramidsOf, which give an empty list for
/// any other topology.
///
/// Corner orders are SOFA's: a prism is the triangle 0 1 2 and the triangle
/// 3 4 5 above it (3 above 0, ...); a pyramid is the quadrilateral base
/// 0 1 2 3 and the apex 4.

#include <array>
#include <limits>
#include <string>
#include <string_view>
#include <vector>

#include "framework/core/ValueTraits.h"
#include "framework/topology/Topology.h"

namespace flexgraph {

using Prism = std::array<Index, 6>;
using Pyramid = std::array<Index, 5>;

namespace detail {
// Their names in field types and messages ("list of Prism"): ValueTraits.h
// names index tuples by size for the sizes Topology.h uses (2, 3, 4, 8);
// these two are named here, where the only fields of these types are
// declared (every user of them includes this header), so that the widely
// included header did not change.
template <std::size_t N>
struct NamedIndexTuple {
    static constexpr int size = static_cast<int>(N);
    static void set(std::array<Index, N>& t, int i, std::string_view tok) {
        t[i] = static_cast<Index>(parseIntegerToken(tok, 0, std::numeric_limits<Index>::max() - 1));
    }
    static void print(const std::array<Index, N>& t, std::string& out) {
        for (std::size_t i = 0; i < N; ++i)
            out += (i ? " " : "") + std::to_string(t[i]);
    }
    static void finish(std::array<Index, N>&) {}
};
template <>
struct Tuple<Prism> : NamedIndexTuple<6> {
    static constexpr const char* name = "Prism";
};
template <>
struct Tuple<Pyramid> : NamedIndexTuple<5> {
    static constexpr const char* name = "Pyramid";
};
} // namespace detail

class SolidCells {
public:
    virtual ~SolidCells() = default;
    virtual const std::vector<Prism>& prisms() const = 0;
    virtual const std::vector<Pyramid>& pyramids() const = 0;
};

inline const std::vector<Prism>& prismsOf(const Topology& topology) {
    static const std::vector<Prism> none;
    const auto* cells = dynamic_cast<const SolidCells*>(&topology);
    return cells != nullptr ? cells->prisms() : none;
}

inline const std::vector<Pyramid>& pyramidsOf(const Topology& topology) {
    static const std::vector<Pyramid> none;
    const auto* cells = dynamic_cast<const SolidCells*>(&topology);
    return cells != nullptr ? cells->pyramids() : none;
}

} // namespace flexgraph
