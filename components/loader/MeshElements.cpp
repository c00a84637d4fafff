#include "components/loader/MeshElements.h"

#include <algorithm>
#include <set>

namespace flexgraph {

namespace {

/// Appends the elements of `candidates` whose vertex set `list` does not have yet.
template <class Element>
class UniqueAppender {
public:
    explicit UniqueAppender(std::vector<Element>& list)
        : list_(list) {
        for (const Element& e : list)
            seen_.insert(sorted(e));
    }
    void add(const Element& e) {
        if (seen_.insert(sorted(e)).second)
            list_.push_back(e);
    }

private:
    static Element sorted(Element e) {
        std::sort(e.begin(), e.end());
        return e;
    }
    std::vector<Element>& list_;
    std::set<Element> seen_;
};

} // namespace

void triangulateQuads(LoadedMesh& mesh) {
    for (const Quad& q : mesh.quads) {
        mesh.triangles.push_back({q[0], q[1], q[2]});
        mesh.triangles.push_back({q[0], q[2], q[3]});
    }
    mesh.quads.clear();
    mesh.quadGroups.clear();
}

void createSubelements(LoadedMesh& mesh) {
    if (!mesh.hexahedra.empty()) {
        UniqueAppender<Quad> quads(mesh.quads);
        for (const Hexahedron& h : mesh.hexahedra) {
            quads.add({h[0], h[3], h[2], h[1]});
            quads.add({h[4], h[5], h[6], h[7]});
            quads.add({h[0], h[1], h[5], h[4]});
            quads.add({h[1], h[2], h[6], h[5]});
            quads.add({h[2], h[3], h[7], h[6]});
            quads.add({h[3], h[0], h[4], h[7]});
        }
    }
    if (!mesh.tetrahedra.empty()) {
        UniqueAppender<Triangle> triangles(mesh.triangles);
        for (const Tetrahedron& t : mesh.tetrahedra) {
            triangles.add({t[0], t[2], t[1]});
            triangles.add({t[0], t[1], t[3]});
            triangles.add({t[0], t[3], t[2]});
            triangles.add({t[1], t[2], t[3]});
        }
    }
    if (mesh.quads.empty() && mesh.triangles.empty())
        return;
    UniqueAppender<Edge> edges(mesh.edges);
    for (const Quad& q : mesh.quads)
        for (std::size_t j = 0; j < 4; ++j)
            edges.add({q[(j + 1) % 4], q[(j + 2) % 4]});
    for (const Triangle& t : mesh.triangles)
        for (std::size_t j = 0; j < 3; ++j)
            edges.add({t[(j + 1) % 3], t[(j + 2) % 3]});
}

void flipElements(LoadedMesh& mesh) {
    for (Triangle& t : mesh.triangles)
        std::reverse(t.begin(), t.end());
    for (Quad& q : mesh.quads)
        std::reverse(q.begin(), q.end());
}

} // namespace flexgraph
