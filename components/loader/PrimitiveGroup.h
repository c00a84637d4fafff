#pragma once
/// A named run of elements in a mesh file, as SOFA's PrimitiveGroup: the
/// OBJ group and material its elements were declared under, and the run's
/// first element and count. Printed as SOFA prints it: "group material
/// materialId first count" per group.

#include <string>
#include <vector>

#include "framework/core/ValueTraits.h"

namespace flexgraph {

struct PrimitiveGroup {
    std::string groupName;
    std::string materialName;
    int materialId = -1; ///< index of the material in the file's material list, -1 when none
    std::size_t first = 0;
    std::size_t count = 0;
    bool operator==(const PrimitiveGroup&) const = default;
};

template <>
struct ValueTraits<std::vector<PrimitiveGroup>> {
    static std::string typeName() { return "list of groups (group material materialId first count)"; }
    static void print(const std::vector<PrimitiveGroup>& groups, std::string& out);
    static std::vector<PrimitiveGroup> parse(std::string_view s);
};

} // namespace flexgraph
