#include "components/fem/element/ElementSet.h"

#include <cmath>

#include "components/fem/element/CorotatedElement.h"
#include "components/fem/element/IsoparametricElement.h"
#include "components/fem/element/LinearPrismShape.h"
#include "components/fem/element/LinearPyramidShape.h"
#include "components/fem/element/LinearTetrahedronShape.h"
#include "components/fem/element/TrilinearHexahedronShape.h"
#include "components/topology/SolidCells.h"
#include "framework/core/Error.h"
#include "framework/core/Text.h"
#include "framework/mechanics/ForceField.h"
#include "framework/mechanics/IndexCheck.h"
#include "framework/mechanics/OrderedElementLoop.h"

namespace flexgraph::fem::element {

namespace {

template <class Shape>
using Cell = std::array<Index, Shape::nodes>;

template <class Shape>
const std::vector<Cell<Shape>>& cellsOf(const Topology& t) {
    if constexpr (Shape::nodes == 4)
        return t.tetrahedra();
    else if constexpr (Shape::nodes == 5)
        return pyramidsOf(t);
    else if constexpr (Shape::nodes == 6)
        return prismsOf(t);
    else
        return t.hexahedra();
}

template <std::size_t N>
std::string describe(const char* kind, std::size_t e, const std::array<Index, N>& nodes) {
    std::string s = std::string(kind) + " " + std::to_string(e) + " (nodes";
    for (Index n : nodes)
        s += " " + std::to_string(n);
    return s + ")";
}

template <class Shape>
class ElementSetOf final : public ElementSet {
public:
    static constexpr int N = Shape::nodes;
    using Iso = IsoparametricElement<Shape>;
    using Model = CorotatedElement<N>;
    using Nodes = typename Model::Nodes;
    /// One element's contribution to energyAndForce.
    struct EnergyAndGradient {
        double energy;
        typename Model::Vec gradient;
    };

    ElementSetOf(const Topology& topology, const MechanicalState& state, const ElementMaterial& material,
                 RotationFit fit)
        : state_(&state)
        , fit_(fit) {
        const std::vector<Cell<Shape>>& cells = cellsOf<Shape>(topology);
        if (cells.empty())
            throw ComponentError(topology.path() + " has no " + Shape::plural);
        const std::vector<Vec3> rest = state.restCenters();
        elements_.reserve(cells.size());
        for (std::size_t e = 0; e < cells.size(); ++e)
            elements_.push_back(build(e, cells[e], rest, material, fit));
    }

    std::size_t size() const override { return elements_.size(); }
    double volume() const override { return volume_; }

    // Elements are evaluated on the worker threads and summed here in
    // element order: the same numbers for any thread count (OrderedElementLoop.h).

    double energy(const Configuration& q) const override {
        double e = 0;
        forEachElementInOrder<double>(
            elements_.size(), [&](std::size_t k, double& w) { w = elements_[k].model.energy(nodes(q, elements_[k])); },
            [&](std::size_t, double w) { e += w; });
        return std::isnan(e) ? ForceField::invalidEnergy : e;
    }

    double energyAndForce(const Configuration& q, DofVector& f) const override {
        double e = 0;
        forEachElementInOrder<EnergyAndGradient>(
            elements_.size(),
            [&](std::size_t k, EnergyAndGradient& r) {
                r.energy = elements_[k].model.energyAndGradient(nodes(q, elements_[k]), r.gradient);
            },
            [&](std::size_t k, const EnergyAndGradient& r) {
                e += r.energy;
                if (!std::isfinite(e))
                    return; // the configuration is rejected: f no longer matters
                for (int a = 0; a < N; ++a)
                    f.segment<3>(dof(elements_[k].cell[a])) -= r.gradient.template segment<3>(3 * a);
            });
        return std::isfinite(e) ? e : ForceField::invalidEnergy;
    }

    void addStiffness(const Configuration& q, MatrixAccumulator& K, double scale) const override {
        forEachElementInOrder<typename Model::Mat>(
            elements_.size(),
            [&](std::size_t k, typename Model::Mat& h) { elements_[k].model.hessian(nodes(q, elements_[k]), h); },
            [&](std::size_t k, const typename Model::Mat& h) {
                const Element& el = elements_[k];
                for (int a = 0; a < N; ++a)
                    for (int b = 0; b < N; ++b)
                        K.addBlock(dof(el.cell[a]), dof(el.cell[b]), scale * h.template block<3, 3>(3 * a, 3 * b));
            });
    }

    std::string explainInvalid(const Configuration& q) const override {
        for (std::size_t e = 0; e < elements_.size(); ++e) {
            const Nodes x = nodes(q, elements_[e]);
            if (!elements_[e].model.defined(x))
                return describe(Shape::name, e, elements_[e].cell) +
                       (fit_ == RotationFit::Edges
                            ? std::string(" has no edge frame: its frame's edges are parallel or zero")
                            : " has no polar rotation: its fit matrix H has det " +
                                  text::formatDouble(elements_[e].model.fitMatrix(x).determinant()) +
                                  " <= 0 (inverted or flattened)");
        }
        return {};
    }

private:
    struct Element {
        Cell<Shape> cell;
        Model model;
    };

    Element build(std::size_t e, const Cell<Shape>& cell, const std::vector<Vec3>& rest,
                  const ElementMaterial& material, RotationFit fit) {
        Nodes x;
        for (int a = 0; a < N; ++a) {
            if (!indexBelow(cell[a], rest.size()))
                throw ComponentError(describe(Shape::name, e, cell) + " uses point " + std::to_string(cell[a]) +
                                     ", but " + state_->path() + " has " + std::to_string(rest.size()));
            x.col(a) = rest[cell[a]];
        }
        if (const auto problem = Iso::invalidity(x))
            throw ComponentError(describe(Shape::name, e, cell) + " in the rest shape: " + *problem);
        const Iso iso(x);
        volume_ += iso.volume();
        const typename Model::Mat k = iso.stiffness(material.youngModulus(e), material.poissonRatio(e));
        const ElementRotation rotation = fit == RotationFit::None    ? ElementRotation::Identity
                                         : fit == RotationFit::Edges ? ElementRotation::Edges
                                                                     : ElementRotation::Polar;
        const Model model(rotation, x, fitWeights(fit, x), k);
        if (!model.defined(x))
            throw ComponentError(describe(Shape::name, e, cell) + " in the rest shape: its rotation is undefined");
        return {cell, model};
    }

    static typename Model::FitWeights fitWeights(RotationFit fit, const Nodes& rest) {
        if (fit == RotationFit::Affine)
            return Model::affineFit(rest);
        if (fit != RotationFit::Edges)
            return Model::rigidFit(rest);
        if constexpr (N == 8)
            return hex::edgeWeights();
        else if constexpr (N == 4)
            return Model::firstEdges();
        throw ComponentError(std::string("no edge frame is defined for ") + Shape::plural);
    }

    int dof(Index node) const { return dofIndex<Vec3Types>(state_->layout(), node); }

    Nodes nodes(const Configuration& q, const Element& el) const {
        Nodes x;
        for (int a = 0; a < N; ++a)
            x.col(a) = q.point(state_->layout(), el.cell[a]);
        return x;
    }

    const MechanicalState* state_;
    RotationFit fit_;
    std::vector<Element> elements_;
    double volume_ = 0;
};

} // namespace

const char* kindPlural(ElementKind kind) {
    switch (kind) {
    case ElementKind::Tetrahedron:
        return LinearTetrahedronShape::plural;
    case ElementKind::Pyramid:
        return LinearPyramidShape::plural;
    case ElementKind::Prism:
        return LinearPrismShape::plural;
    case ElementKind::Hexahedron:
        return TrilinearHexahedronShape::plural;
    }
    return "";
}

const char* kindName(ElementKind kind) {
    switch (kind) {
    case ElementKind::Tetrahedron:
        return LinearTetrahedronShape::name;
    case ElementKind::Pyramid:
        return LinearPyramidShape::name;
    case ElementKind::Prism:
        return LinearPrismShape::name;
    case ElementKind::Hexahedron:
        return TrilinearHexahedronShape::name;
    }
    return "";
}

std::size_t elementCount(ElementKind kind, const Topology& topology) {
    switch (kind) {
    case ElementKind::Tetrahedron:
        return topology.tetrahedra().size();
    case ElementKind::Pyramid:
        return pyramidsOf(topology).size();
    case ElementKind::Prism:
        return prismsOf(topology).size();
    case ElementKind::Hexahedron:
        return topology.hexahedra().size();
    }
    return 0;
}

std::unique_ptr<ElementSet> makeElementSet(ElementKind kind, const Topology& topology, const MechanicalState& state,
                                           const ElementMaterial& material, RotationFit fit) {
    switch (kind) {
    case ElementKind::Tetrahedron:
        return std::make_unique<ElementSetOf<LinearTetrahedronShape>>(topology, state, material, fit);
    case ElementKind::Pyramid:
        return std::make_unique<ElementSetOf<LinearPyramidShape>>(topology, state, material, fit);
    case ElementKind::Prism:
        return std::make_unique<ElementSetOf<LinearPrismShape>>(topology, state, material, fit);
    case ElementKind::Hexahedron:
        return std::make_unique<ElementSetOf<TrilinearHexahedronShape>>(topology, state, material, fit);
    }
    return nullptr;
}

} // namespace flexgraph::fem::element
