/// BarycentricMapping: output points embedded in the input's mesh (SOFA's
/// tag): x_k = sum_j w_kj x_in(n_kj), with the element and weights of each
/// output point found at rest (BarycentricLocator.h): in a grid's own
/// geometry (RegularGridTopology, SparseGridTopology), as SOFA, so that the
/// state's dx, dy, dz carries the points; in a mesh, at the input's rest
/// positions. The mesh is the
/// topology in the input state's context: its hexahedra (a RegularGridTopology
/// gives its cells), else its tetrahedra, else its quads and triangles.
/// Linear in the input, so J is the weights and there is no geometric
/// stiffness; a linear displacement field is reproduced exactly (the patch
/// test in tests/verification/test_mappings.cpp).

#include "components/mapping/BarycentricLocator.h"
#include "components/mapping/SofaMappingFlags.h"
#include "components/topology/RegularGridTopology.h"
#include "components/topology/SparseGridTopology.h"
#include "framework/core/Node.h"
#include "framework/core/ObjectFactory.h"
#include "framework/mechanics/IndexCheck.h"
#include "framework/mechanics/Mapping.h"
#include "framework/topology/Topology.h"

namespace flexgraph {

namespace {

template <class Elements>
std::vector<Index> flatten(const Elements& elements) {
    std::vector<Index> out;
    for (const auto& e : elements)
        out.insert(out.end(), e.begin(), e.end());
    return out;
}

class BarycentricMapping final : public Mapping {
public:
    Link<Topology> l_topology{this, "topology", "the input's mesh; default: the topology in the input state's context",
                              "Topology"};

    bool supports(StateKind in, StateKind out) const override {
        return in == StateKind::Vec3 && out == StateKind::Vec3;
    }
    std::string supportedTemplates() const override { return "Vec3d,Vec3d"; }
    bool pointwiseLinear() const override { return true; }

    void apply(Configuration& q) const override {
        const StateLayout& in = input().layout();
        const StateLayout& out = outputLayout();
        for (std::size_t k = 0; k < weights_.size(); ++k) {
            const BarycentricWeights& w = weights_[k];
            Vec3 x = Vec3::Zero();
            for (int j = 0; j < w.count; ++j)
                x += w.weights[static_cast<std::size_t>(j)] * q.point(in, w.nodes[static_cast<std::size_t>(j)]);
            q.set<Vec3Types>(out, static_cast<Index>(k), x);
        }
    }

    void jacobianPattern(std::vector<int>& rowBegin, std::vector<int>& inputDof) const override {
        rowBegin.clear();
        inputDof.clear();
        for (const BarycentricWeights& w : weights_)
            for (int c = 0; c < 3; ++c) {
                rowBegin.push_back(static_cast<int>(inputDof.size()));
                for (int j = 0; j < w.count; ++j)
                    inputDof.push_back(3 * static_cast<int>(w.nodes[static_cast<std::size_t>(j)]) + c);
            }
        rowBegin.push_back(static_cast<int>(inputDof.size()));
    }

    void jacobianValues(const Configuration&, double* values) const override {
        for (const BarycentricWeights& w : weights_)
            for (int c = 0; c < 3; ++c)
                values = std::copy(w.weights.begin(), w.weights.begin() + w.count, values);
    }

protected:
    void initMapping(InitContext& ctx) override {
        flags_.check(*this);
        Topology* topology = l_topology.get();
        if (topology == nullptr)
            topology = findInContext<Topology>(*input().node(), "topology");
        if (topology == nullptr)
            throw ComponentError("no topology in the context of the input " + input().path() +
                                 " to embed the output in; add one or set topology=\"@...\"");
        ctx.require(*topology);
        // SOFA embeds the output in a grid's own geometry, so that a
        // MechanicalObject's dx, dy, dz moves the embedded points with the
        // grid; in a mesh, at the input's rest positions.
        const bool grid = dynamic_cast<const RegularGridTopology*>(topology) != nullptr ||
                          dynamic_cast<const SparseGridTopology*>(topology) != nullptr;
        const std::vector<Vec3> rest = grid && topology->points().size() == static_cast<std::size_t>(input().size())
                                           ? topology->points()
                                           : input().restCenters();
        const BarycentricLocator locator = makeLocator(*topology, rest);
        const std::vector<double> out = outputRest();
        weights_.resize(out.size() / 3);
        for (std::size_t k = 0; k < weights_.size(); ++k)
            weights_[k] = locator.locate(Vec3(out[3 * k], out[3 * k + 1], out[3 * k + 2]));
        if (!weights_.empty() && weights_.front().count == 0)
            throw ComponentError("the topology " + topology->path() + " has no element that can hold a point");
    }

private:
    BarycentricLocator makeLocator(const Topology& t, const std::vector<Vec3>& rest) const {
        using Kind = BarycentricLocator::ElementKind;
        const auto check = [&](const std::vector<Index>& nodes, const char* what) {
            if (nodes.empty())
                return false;
            for (Index i : nodes)
                requireIndexIn(i, input(), what);
            return true;
        };
        if (std::vector<Index> n = flatten(t.hexahedra()); check(n, "hexahedron vertex"))
            return BarycentricLocator(rest, Kind::Hexahedron, std::move(n));
        if (std::vector<Index> n = flatten(t.tetrahedra()); check(n, "tetrahedron vertex"))
            return BarycentricLocator(rest, Kind::Tetrahedron, std::move(n));
        // Surfaces: quads become two triangles so that one locator holds both.
        std::vector<Index> n = flatten(t.triangles());
        if (!t.quads().empty() && n.empty())
            if (std::vector<Index> quads = flatten(t.quads()); check(quads, "quad vertex"))
                return BarycentricLocator(rest, Kind::Quad, std::move(quads));
        for (const Quad& q : t.quads())
            n.insert(n.end(), {q[0], q[1], q[2], q[0], q[2], q[3]});
        if (!check(n, "triangle vertex"))
            throw ComponentError("the topology " + t.path() +
                                 " has no hexahedra, tetrahedra, quads or triangles to embed the output in");
        return BarycentricLocator(rest, Kind::Triangle, std::move(n));
    }

    SofaMappingFlags flags_{this};
    std::vector<BarycentricWeights> weights_;
};

const bool registered = registerComponent<BarycentricMapping>(
    {.tag = "BarycentricMapping",
     .description = "Maps points embedded in the input's mesh (tetrahedra, hexahedra, triangles or quads) "
                    "with fixed barycentric weights",
     .templateName = "Vec3d,Vec3d",
     .templateAliases = {"Vec3,Vec3"}});

} // namespace
} // namespace flexgraph
