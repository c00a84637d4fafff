#include "components/mass/ElementMassMatrices.h"

#include "components/fem/HexahedronMass.h"
#include "components/fem/RestTetrahedron.h"
#include "components/shell/BilinearQuad.h"
#include "framework/core/Error.h"
#include "framework/core/Text.h"
#include "framework/mechanics/IndexCheck.h"

namespace flexgraph::mass {

namespace {

template <class Element>
void checkIndices(const Element& element, std::size_t e, const char* kind, std::size_t points,
                  const std::string& statePath) {
    for (Index v : element)
        if (!indexBelow(v, points))
            throw ComponentError(std::string(kind) + " " + std::to_string(e) + " uses point " + std::to_string(v) +
                                 ", but " + statePath + " has " + std::to_string(points));
}

/// Appends a linear simplex of measure V (its matrix: ElementMassMatrices::entry).
template <class Element>
void addSimplex(ElementMassMatrices& out, const Element& element, double measure, std::size_t e) {
    if (!(measure > 0))
        throw ComponentError(std::string(out.kind) + " " + std::to_string(e) + " has no " +
                             (out.nodesPerElement == 2 ? "length" : "area") + " (" + text::formatDouble(measure) + ")");
    out.nodes.insert(out.nodes.end(), element.begin(), element.end());
    out.measures.push_back(measure);
}

void addHexahedra(ElementMassMatrices& out, const std::vector<Hexahedron>& hexahedra, const std::vector<Vec3>& x,
                  const std::string& statePath) {
    for (std::size_t e = 0; e < hexahedra.size(); ++e) {
        checkIndices(hexahedra[e], e, "hexahedron", x.size(), statePath);
        fem::hex::Nodes corners;
        for (int a = 0; a < 8; ++a)
            corners.col(a) = x[hexahedra[e][a]];
        if (!(fem::hex::smallestJacobian(corners) > 0))
            throw ComponentError("hexahedron " + std::to_string(e) +
                                 " is inverted or flat in the rest shape: reorder its vertices");
        const fem::hex::Mat8 m = fem::hex::consistentMass(corners, 1.0);
        out.nodes.insert(out.nodes.end(), hexahedra[e].begin(), hexahedra[e].end());
        for (int a = 0; a < 8; ++a)
            for (int b = 0; b < 8; ++b)
                out.fullMatrices.push_back(m(a, b));
        out.measures.push_back(m.sum());
    }
}

void addQuads(ElementMassMatrices& out, const std::vector<Quad>& quads, const std::vector<Vec3>& x,
              const std::string& statePath) {
    for (std::size_t e = 0; e < quads.size(); ++e) {
        shell::quad::makeRestQuad(quads[e], e, x, statePath); // refuses a degenerate or folded quad
        std::array<Vec3, 4> corners;
        for (int a = 0; a < 4; ++a)
            corners[a] = x[quads[e][a]];
        const shell::quad::Mat4 m = shell::quad::consistentMass(corners);
        out.nodes.insert(out.nodes.end(), quads[e].begin(), quads[e].end());
        for (int a = 0; a < 4; ++a)
            for (int b = 0; b < 4; ++b)
                out.fullMatrices.push_back(m(a, b));
        out.measures.push_back(m.sum());
    }
}

} // namespace

ElementMassMatrices elementMassMatrices(const Topology& topology, const std::vector<Vec3>& x,
                                        const std::string& statePath) {
    ElementMassMatrices out;
    if (!topology.tetrahedra().empty()) {
        out.kind = "tetrahedron";
        out.nodesPerElement = 4;
        const auto& tets = topology.tetrahedra();
        for (std::size_t e = 0; e < tets.size(); ++e)
            addSimplex(out, tets[e], fem::restEdges(tets[e], e, x, statePath).determinant() / 6, e);
    } else if (!topology.hexahedra().empty()) {
        out.kind = "hexahedron";
        out.nodesPerElement = 8;
        addHexahedra(out, topology.hexahedra(), x, statePath);
    } else if (!topology.triangles().empty()) {
        out.kind = "triangle";
        out.nodesPerElement = 3;
        const auto& tris = topology.triangles();
        for (std::size_t e = 0; e < tris.size(); ++e) {
            checkIndices(tris[e], e, "triangle", x.size(), statePath);
            const Triangle& t = tris[e];
            addSimplex(out, t, 0.5 * (x[t[1]] - x[t[0]]).cross(x[t[2]] - x[t[0]]).norm(), e);
        }
    } else if (!topology.quads().empty()) {
        out.kind = "quad";
        out.nodesPerElement = 4;
        addQuads(out, topology.quads(), x, statePath);
    } else if (!topology.edges().empty()) {
        out.kind = "edge";
        out.nodesPerElement = 2;
        const auto& edges = topology.edges();
        for (std::size_t e = 0; e < edges.size(); ++e) {
            checkIndices(edges[e], e, "edge", x.size(), statePath);
            addSimplex(out, edges[e], (x[edges[e][1]] - x[edges[e][0]]).norm(), e);
        }
    } else {
        throw ComponentError(topology.path() + " has no tetrahedra, hexahedra, triangles, quads or edges to weigh");
    }
    return out;
}

} // namespace flexgraph::mass
