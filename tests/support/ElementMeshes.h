#pragma once
/// Meshes of each element kind of SOFA's element-FEM API cut from a (possibly
/// distorted) hexahedral box (HexBox.h): hexahedra as they are; prisms by
/// SOFA's Hexa2Prism split; tetrahedra by SOFA's Hexa2Tetra split; pyramids,
/// six per cell around a node added at the cell's centroid, one on each face
/// (bases in either orientation, as SOFA's own pyramid scene has them).
/// Scene text for a MeshTopology of them.

#include <array>
#include <string>
#include <vector>

#include "components/topology/HexahedronSplit.h"

#include "support/HexBox.h"

namespace flexgraph::test {

struct ElementMesh {
    std::string kind;  ///< SOFA's element template name: Tetrahedron, Pyramid, Prism, Hexahedron
    std::string field; ///< MeshTopology's field: tetrahedra, pyramids, prisms, hexahedra
    std::vector<Vec3> points;
    std::vector<std::vector<int>> cells;

    std::string cellsText() const {
        std::string s;
        for (const auto& c : cells) {
            for (int n : c)
                s += std::to_string(n) + " ";
            s += " ";
        }
        return s;
    }
    std::string topologyText() const {
        HexBox positions;
        positions.points = points;
        return "<MeshTopology name=\"mesh\" position=\"" + positions.positionText() + "\" " + field + "=\"" +
               cellsText() + "\"/>";
    }
};

inline ElementMesh elementMesh(const std::string& kind, const HexBox& box) {
    ElementMesh m{kind, "", box.points, {}};
    for (const auto& c : box.hexahedra) {
        if (kind == "Hexahedron") {
            m.field = "hexahedra";
            m.cells.push_back({c.begin(), c.end()});
        } else if (kind == "Prism") {
            m.field = "prisms";
            m.cells.push_back({c[0], c[5], c[1], c[3], c[6], c[2]});
            m.cells.push_back({c[0], c[4], c[5], c[3], c[7], c[6]});
        } else if (kind == "Tetrahedron") {
            m.field = "tetrahedra";
            Hexahedron h;
            for (int a = 0; a < 8; ++a)
                h[a] = static_cast<Index>(c[a]);
            for (const Tetrahedron& t : hexsplit::split(h, {false, false, false}))
                m.cells.push_back(
                    {static_cast<int>(t[0]), static_cast<int>(t[1]), static_cast<int>(t[2]), static_cast<int>(t[3])});
        } else {
            m.field = "pyramids";
            Vec3 centre = Vec3::Zero();
            for (int n : c)
                centre += box.points[static_cast<std::size_t>(n)] / 8;
            const int apex = static_cast<int>(m.points.size());
            m.points.push_back(centre);
            const int faces[6][4] = {{0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6},
                                     {3, 0, 4, 7}, {0, 3, 2, 1}, {4, 5, 6, 7}};
            for (const auto& f : faces)
                m.cells.push_back({c[f[0]], c[f[1]], c[f[2]], c[f[3]], apex});
        }
    }
    return m;
}

} // namespace flexgraph::test
