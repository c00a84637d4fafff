#include "components/fem/element/ConsistentMass.h"

#include "components/fem/element/IsoparametricElement.h"
#include "components/fem/element/LinearPrismShape.h"
#include "components/fem/element/LinearPyramidShape.h"
#include "components/fem/element/LinearTetrahedronShape.h"
#include "components/fem/element/TrilinearHexahedronShape.h"
#include "components/topology/SolidCells.h"
#include "framework/core/Error.h"
#include "framework/mechanics/IndexCheck.h"

namespace flexgraph::fem::element {

namespace {

template <class Shape, class Cells>
void addElements(const Cells& cells, const std::vector<Vec3>& rest, const std::vector<double>& density,
                 const std::string& statePath, ConsistentMass& out) {
    constexpr int N = Shape::nodes;
    using Iso = IsoparametricElement<Shape>;
    out.nodesPerElement = N;
    out.rowSums.assign(rest.size(), 0.0);
    for (std::size_t e = 0; e < cells.size(); ++e) {
        const std::string name = std::string(Shape::name) + " " + std::to_string(e);
        typename Iso::Nodes x;
        Eigen::Matrix<double, N, 1> rho;
        for (int a = 0; a < N; ++a) {
            const Index v = cells[e][a];
            if (!indexBelow(v, rest.size()))
                throw ComponentError(name + " uses point " + std::to_string(v) + ", but " + statePath + " has " +
                                     std::to_string(rest.size()));
            x.col(a) = rest[v];
            rho[a] = density[v];
            out.nodes.push_back(v);
        }
        if (const auto problem = Iso::invalidity(x))
            throw ComponentError(name + " in the rest shape: " + *problem);
        const typename Iso::Mass m = Iso(x).mass(rho);
        for (int a = 0; a < N; ++a) {
            for (int b = 0; b < N; ++b)
                out.entries.push_back(m(a, b));
            out.rowSums[cells[e][a]] += m.row(a).sum();
        }
    }
}

} // namespace

double ConsistentMass::total() const {
    double sum = 0;
    for (double m : rowSums)
        sum += m;
    return sum;
}

double ConsistentMass::kineticEnergy(const StateLayout& l, const DofVector& v) const {
    const int n = nodesPerElement;
    double twice = 0;
    for (std::size_t e = 0; e < elementCount(); ++e)
        for (int a = 0; a < n; ++a) {
            const auto va = v.segment<3>(dofIndex<Vec3Types>(l, nodes[e * n + a]));
            for (int b = 0; b < n; ++b)
                twice += entries[(e * n + a) * n + b] * va.dot(v.segment<3>(dofIndex<Vec3Types>(l, nodes[e * n + b])));
        }
    return 0.5 * twice;
}

void ConsistentMass::addMassMatrix(const StateLayout& l, MatrixAccumulator& M, double scale) const {
    const int n = nodesPerElement;
    for (std::size_t e = 0; e < elementCount(); ++e)
        for (int a = 0; a < n; ++a)
            for (int b = 0; b < n; ++b)
                M.addBlock(dofIndex<Vec3Types>(l, nodes[e * n + a]), dofIndex<Vec3Types>(l, nodes[e * n + b]),
                           scale * entries[(e * n + a) * n + b] * Mat3::Identity());
}

ConsistentMass consistentMass(ElementKind kind, const Topology& topology, const std::vector<Vec3>& rest,
                              const std::vector<double>& density, const std::string& statePath) {
    ConsistentMass out;
    switch (kind) {
    case ElementKind::Tetrahedron:
        addElements<LinearTetrahedronShape>(topology.tetrahedra(), rest, density, statePath, out);
        break;
    case ElementKind::Pyramid:
        addElements<LinearPyramidShape>(pyramidsOf(topology), rest, density, statePath, out);
        break;
    case ElementKind::Prism:
        addElements<LinearPrismShape>(prismsOf(topology), rest, density, statePath, out);
        break;
    case ElementKind::Hexahedron:
        addElements<TrilinearHexahedronShape>(topology.hexahedra(), rest, density, statePath, out);
        break;
    }
    return out;
}

} // namespace flexgraph::fem::element
