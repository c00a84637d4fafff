#include "components/visual/ShrunkElements.h"

#include <algorithm>
#include <set>
#include <span>

#include "components/topology/SolidCells.h"
#include "framework/core/Error.h"

namespace flexgraph {

namespace {

/// A face: up to four local corners (a triangle's fourth is -1).
using Face = std::array<int, 4>;

constexpr std::array<Face, 4> tetrahedronFaces{{{0, 1, 2, -1}, {0, 1, 3, -1}, {0, 2, 3, -1}, {1, 2, 3, -1}}};
// SOFA's hexahedron: bottom 0 1 2 3, top 4 5 6 7 above them.
constexpr std::array<Face, 6> hexahedronFaces{
    {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}}};
// SOFA's pyramid: base 0 1 2 3, apex 4; prism: triangle 0 1 2, triangle 3 4 5 above it.
constexpr std::array<Face, 5> pyramidFaces{{{0, 3, 2, 1}, {0, 1, 4, -1}, {1, 2, 4, -1}, {2, 3, 4, -1}, {3, 0, 4, -1}}};
constexpr std::array<Face, 5> prismFaces{{{0, 2, 1, -1}, {3, 4, 5, -1}, {0, 1, 4, 3}, {1, 2, 5, 4}, {2, 0, 3, 5}}};
constexpr std::array<Face, 1> triangleFace{{{0, 1, 2, -1}}};
constexpr std::array<Face, 1> quadFace{{{0, 1, 2, 3}}};

int cornerCount(ShrunkElements::Kind kind) {
    switch (kind) {
    case ShrunkElements::Kind::Tetrahedron:
    case ShrunkElements::Kind::Quad:
        return 4;
    case ShrunkElements::Kind::Pyramid:
        return 5;
    case ShrunkElements::Kind::Prism:
        return 6;
    case ShrunkElements::Kind::Hexahedron:
        return 8;
    case ShrunkElements::Kind::Triangle:
        return 3;
    case ShrunkElements::Kind::Edge:
        return 2;
    }
    return 0;
}

std::span<const Face> facesOf(ShrunkElements::Kind kind) {
    switch (kind) {
    case ShrunkElements::Kind::Tetrahedron:
        return tetrahedronFaces;
    case ShrunkElements::Kind::Pyramid:
        return pyramidFaces;
    case ShrunkElements::Kind::Prism:
        return prismFaces;
    case ShrunkElements::Kind::Hexahedron:
        return hexahedronFaces;
    case ShrunkElements::Kind::Triangle:
        return triangleFace;
    case ShrunkElements::Kind::Quad:
        return quadFace;
    case ShrunkElements::Kind::Edge:
        break;
    }
    return {};
}

/// Each kind's colour when no values colour the vertices (linear RGB).
RenderColor kindColor(ShrunkElements::Kind kind) {
    switch (kind) {
    case ShrunkElements::Kind::Tetrahedron:
        return {0.2f, 0.45f, 0.85f};
    case ShrunkElements::Kind::Pyramid:
        return {0.55f, 0.35f, 0.8f};
    case ShrunkElements::Kind::Prism:
        return {0.15f, 0.6f, 0.65f};
    case ShrunkElements::Kind::Hexahedron:
        return {0.25f, 0.65f, 0.35f};
    case ShrunkElements::Kind::Triangle:
        return {0.85f, 0.5f, 0.15f};
    case ShrunkElements::Kind::Quad:
        return {0.7f, 0.3f, 0.55f};
    case ShrunkElements::Kind::Edge:
        break;
    }
    return {0.3f, 0.3f, 0.3f};
}

bool isVolume(ShrunkElements::Kind kind) {
    using K = ShrunkElements::Kind;
    return kind == K::Tetrahedron || kind == K::Pyramid || kind == K::Prism || kind == K::Hexahedron;
}

Triangle sorted(Triangle t) {
    std::sort(t.begin(), t.end());
    return t;
}

/// Every triangle of three corners of a quad (either diagonal's halves), sorted.
std::set<Triangle> quadHalves(const std::vector<Quad>& quads) {
    std::set<Triangle> halves;
    for (const Quad& q : quads)
        for (int skip = 0; skip < 4; ++skip) {
            Triangle t{};
            for (int i = 0, k = 0; i < 4; ++i)
                if (i != skip)
                    t[k++] = q[i];
            halves.insert(sorted(t));
        }
    return halves;
}

} // namespace

void ShrunkElements::add(Kind kind, const Index* corners, int count) {
    Element e{kind, {}};
    std::copy(corners, corners + count, e.corners.begin());
    for (int i = 0; i < count; ++i)
        vertexCountNeeded_ = std::max(vertexCountNeeded_, static_cast<std::size_t>(corners[i]) + 1);
    elements_.push_back(e);
}

void ShrunkElements::build(const Topology& topology) {
    elements_.clear();
    vertexCountNeeded_ = 0;
    const std::vector<Pyramid>& pyramids = pyramidsOf(topology);
    const std::vector<Prism>& prisms = prismsOf(topology);
    if (!topology.tetrahedra().empty() || !pyramids.empty() || !prisms.empty() || !topology.hexahedra().empty()) {
        for (const Tetrahedron& t : topology.tetrahedra())
            add(Kind::Tetrahedron, t.data(), 4);
        for (const Pyramid& p : pyramids)
            add(Kind::Pyramid, p.data(), 5);
        for (const Prism& p : prisms)
            add(Kind::Prism, p.data(), 6);
        for (const Hexahedron& h : topology.hexahedra())
            add(Kind::Hexahedron, h.data(), 8);
        drawn_ = "volume elements";
    } else if (!topology.triangles().empty() || !topology.quads().empty()) {
        // A grid lists its quads and their halves as triangles: draw each surface once.
        const std::set<Triangle> halves = quadHalves(topology.quads());
        for (const Triangle& t : topology.triangles())
            if (!halves.contains(sorted(t)))
                add(Kind::Triangle, t.data(), 3);
        for (const Quad& q : topology.quads())
            add(Kind::Quad, q.data(), 4);
        drawn_ = "triangles and quads";
    } else {
        for (const Edge& e : topology.edges())
            add(Kind::Edge, e.data(), 2);
        drawn_ = "edges";
    }
    if (elements_.empty())
        throw ComponentError(
            "the topology '" + topology.path() +
            "' has no elements to draw (tetrahedra, pyramids, prisms, hexahedra, triangles, quads or edges)");
}

void ShrunkElements::drawFaces(const Element& e, const std::vector<Vec3>& points, double space,
                               const std::vector<RenderColor>& vertexColors, SurfaceMesh& mesh) const {
    const int n = cornerCount(e.kind);
    Vec3 centre = Vec3::Zero();
    for (int i = 0; i < n; ++i)
        centre += points[e.corners[i]];
    centre /= n;
    const RenderColor own = kindColor(e.kind);
    for (const Face& face : facesOf(e.kind)) {
        const int m = face[3] < 0 ? 3 : 4;
        std::array<Vec3, 4> p;
        for (int k = 0; k < m; ++k)
            p[k] = centre + (1.0 - space) * (points[e.corners[face[k]]] - centre);
        // A volume's face turns away from the element's centre.
        const Vec3 normal = (p[1] - p[0]).cross(p[2] - p[0]);
        const bool flip = isVolume(e.kind) && normal.dot(p[0] - centre) < 0;
        std::array<std::uint32_t, 4> v{};
        for (int k = 0; k < m; ++k) {
            const Index corner = e.corners[face[k]];
            v[k] = mesh.addVertex(p[k], Vec3::UnitZ(), vertexColors.empty() ? own : vertexColors[corner]);
        }
        for (int k = 1; k + 1 < m; ++k) { // a fan: 0 1 2, 0 2 3
            if (flip)
                mesh.addTriangle(v[0], v[k + 1], v[k]);
            else
                mesh.addTriangle(v[0], v[k], v[k + 1]);
        }
    }
}

void ShrunkElements::draw(const std::vector<Vec3>& points, double space, const std::vector<RenderColor>& vertexColors,
                          bool lit, RenderScene& scene) const {
    if (elements_.front().kind == Kind::Edge) {
        Eigen::AlignedBox3d box;
        for (const Vec3& p : points)
            box.extend(p);
        const double radius = std::max(0.002 * box.diagonal().norm(), 1e-9);
        for (const Element& e : elements_) {
            const Vec3 a = points[e.corners[0]], b = points[e.corners[1]], c = 0.5 * (a + b);
            const RenderColor color = vertexColors.empty() ? kindColor(Kind::Edge) : vertexColors[e.corners[0]];
            scene.addLine(c + (1.0 - space) * (a - c), c + (1.0 - space) * (b - c), radius, color);
        }
        return;
    }
    SurfaceMesh& mesh = scene.addMesh();
    mesh.lit = lit;
    for (const Element& e : elements_)
        drawFaces(e, points, space, vertexColors, mesh);
    mesh.computeNormals();
}

} // namespace flexgraph
