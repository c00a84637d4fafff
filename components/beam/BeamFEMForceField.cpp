#include "components/beam/BeamFEMForceField.h"

#include <cmath>
#include <map>
#include <set>

#include "framework/core/Node.h"
#include "framework/core/ObjectFactory.h"
#include "framework/mechanics/IndexCheck.h"
#include "framework/mechanics/StateComponent.h"
#include "framework/mechanics/SystemBuilder.h"

namespace flexgraph {

void BeamFEMForceField::checkSection() const {
    if (!d_youngModulus.isSet())
        throw ComponentError("youngModulus is not set: give the material's Young's modulus (Pa)");
    if (!d_radius.isSet())
        throw ComponentError("radius is not set: give the section's outer radius (m)");
    if (!(d_radiusInner.value() < d_radius.value()))
        throw ComponentError("radiusInner (" + printValue(d_radiusInner.value()) + ") must be smaller than radius (" +
                             printValue(d_radius.value()) + ")");
}

void BeamFEMForceField::checkSectionProperties() const {
    // r^4 underflows to 0 (or a denormal) for r below about 1e-77 m, and
    // overflows above about 1e77 m: the section must be computable.
    const struct {
        const char* what;
        double value;
        const char* unit;
    } properties[] = {{"area pi (r^2 - ri^2)", section_.area(), "m^2"},
                      {"second moment of area pi (r^4 - ri^4) / 4", section_.secondMoment(), "m^4"}};
    for (const auto& p : properties)
        if (!std::isnormal(p.value) || p.value < 0)
            throw ComponentError("radius " + printValue(d_radius.value()) + " m and radiusInner " +
                                 printValue(d_radiusInner.value()) + " m give a section " + p.what + " of " +
                                 printValue(p.value) + " " + p.unit +
                                 ", which is not a positive normal double: the section is too " +
                                 (p.value > 1 ? "large" : "small") + " to compute with");
}

std::vector<Edge> BeamFEMForceField::selectedLines(const Topology& topology) const {
    const std::vector<Edge>& lines = topology.edges();
    if (lines.empty())
        throw ComponentError("the topology " + topology.path() + " has no lines: a beam needs lines=\"a b ...\"");
    if (d_listSegment.value().empty())
        return lines; // SOFA: no segment listed means the whole topology
    std::vector<Edge> selected;
    std::set<Index> seen;
    for (Index k : d_listSegment.value()) {
        if (k >= lines.size())
            throw ComponentError("listSegment names line " + std::to_string(k) + " but " + topology.path() + " has " +
                                 std::to_string(lines.size()) + " lines");
        if (!seen.insert(k).second)
            throw ComponentError("listSegment names line " + std::to_string(k) + " twice");
        selected.push_back(lines[k]);
    }
    return selected;
}

void BeamFEMForceField::init(InitContext& ctx) {
    state_ = &resolveState<Rigid3Types>(ctx, *this, l_state);
    const Topology& topology = resolveDependency(ctx, *this, l_topology, "topology");
    checkSection();
    if (d_useSymmetricAssembly.isSet())
        ctx.diagnostics().notice(location(), path(),
                                 "useSymmetricAssembly has no effect: the stiffness is always the symmetric Hessian");
    section_ = {d_youngModulus.value(), d_poissonRatio.value(), d_radius.value(), d_radiusInner.value(),
                d_shear.value()};
    checkSectionProperties();

    std::vector<double> coords(state_->coordCount());
    state_->writeRestPositions(coords.data());
    const auto frame = [&](Index i) {
        return Rigid3Types::read(coords.data() + Rigid3Types::coordSize * i);
    };
    elements_.clear();
    const std::vector<Edge> lines = selectedLines(topology);
    std::map<std::pair<Index, Index>, std::size_t> seen; // a repeated line would double a beam's stiffness
    for (std::size_t k = 0; k < lines.size(); ++k) {
        const auto [a, b] = lines[k];
        for (Index i : {a, b})
            if (!indexBelow(i, pointCountOf(*state_)))
                throw ComponentError("line " + std::to_string(k) + " of " + topology.path() + " uses frame " +
                                     std::to_string(i) + " but " + state_->path() + " has " +
                                     std::to_string(state_->size()) + " frames");
        if (a == b)
            throw ComponentError("line " + std::to_string(k) + " joins frame " + std::to_string(a) + " to itself");
        if (const auto [it, fresh] = seen.try_emplace({std::min(a, b), std::max(a, b)}, k); !fresh)
            throw ComponentError("line " + std::to_string(k) + " repeats line " + std::to_string(it->second) +
                                 " (frames " + std::to_string(a) + " and " + std::to_string(b) + ")");
        elements_.push_back(beam::makeElement(a, b, frame(a), frame(b), section_));
    }
    d_elementEnergyDensity.setValue(std::vector<double>(elements_.size(), 0.0));
}

void BeamFEMForceField::compileInto(SystemBuilder& builder) {
    ForceField::compileInto(builder);
    builder.addPublishListener(*this); // elementEnergyDensity follows the solved positions
}

void BeamFEMForceField::published(const Configuration& q) {
    std::vector<double>& out = d_elementEnergyDensity.edit(); // sized in init: no allocation
    const StateLayout& l = state_->layout();
    for (std::size_t k = 0; k < elements_.size(); ++k) {
        const beam::Element& el = elements_[k];
        out[k] = beam::energy(el, q.frame(l, el.a), q.frame(l, el.b)) / el.restLength;
    }
}

double BeamFEMForceField::energy(const Configuration& q) const {
    const StateLayout& l = state_->layout();
    double e = 0;
    for (const beam::Element& el : elements_)
        e += beam::energy(el, q.frame(l, el.a), q.frame(l, el.b));
    return e;
}

void BeamFEMForceField::addForce(const Configuration& q, DofVector& f) const {
    const StateLayout& l = state_->layout();
    beam::Vec12 g;
    for (const beam::Element& el : elements_) {
        beam::evaluate(el, q.frame(l, el.a), q.frame(l, el.b), g, nullptr);
        f.segment<6>(dofIndex<Rigid3Types>(l, el.a)) -= g.head<6>();
        f.segment<6>(dofIndex<Rigid3Types>(l, el.b)) -= g.tail<6>();
    }
}

double BeamFEMForceField::energyAndForce(const Configuration& q, DofVector& f) const {
    const StateLayout& l = state_->layout();
    beam::Vec12 g;
    double e = 0;
    for (const beam::Element& el : elements_) {
        e += beam::evaluate(el, q.frame(l, el.a), q.frame(l, el.b), g, nullptr);
        f.segment<6>(dofIndex<Rigid3Types>(l, el.a)) -= g.head<6>();
        f.segment<6>(dofIndex<Rigid3Types>(l, el.b)) -= g.tail<6>();
    }
    return e;
}

void BeamFEMForceField::addElementHessian(const beam::Element& el, const beam::Hessian& h, MatrixAccumulator& K,
                                          double scale) const {
    const StateLayout& l = state_->layout();
    const int xa = dofIndex<Rigid3Types>(l, el.a), ra = xa + 3, xb = dofIndex<Rigid3Types>(l, el.b), rb = xb + 3;
    const Mat3 xx = scale * h.xx, ax = scale * h.ax, bx = scale * h.bx;
    K.addPairBlock(xa, xb, xx);
    K.addBlock(ra, xb, ax);
    K.addBlock(xb, ra, ax.transpose());
    K.addBlock(ra, xa, -ax);
    K.addBlock(xa, ra, -ax.transpose());
    K.addBlock(rb, xb, bx);
    K.addBlock(xb, rb, bx.transpose());
    K.addBlock(rb, xa, -bx);
    K.addBlock(xa, rb, -bx.transpose());
    K.addBlock(ra, ra, scale * h.aa);
    K.addBlock(rb, rb, scale * h.bb);
    K.addBlock(ra, rb, scale * h.ab);
    K.addBlock(rb, ra, scale * h.ab.transpose());
}

void BeamFEMForceField::addStiffness(const Configuration& q, MatrixAccumulator& K, double scale) const {
    const StateLayout& l = state_->layout();
    beam::Vec12 g;
    beam::Hessian h;
    for (const beam::Element& el : elements_) {
        beam::evaluate(el, q.frame(l, el.a), q.frame(l, el.b), g, &h);
        addElementHessian(el, h, K, scale);
    }
}

void BeamFEMForceField::addForceAndStiffness(const Configuration& q, DofVector& f, MatrixAccumulator& K,
                                             double scale) const {
    const StateLayout& l = state_->layout();
    beam::Vec12 g;
    beam::Hessian h;
    for (const beam::Element& el : elements_) {
        beam::evaluate(el, q.frame(l, el.a), q.frame(l, el.b), g, &h);
        f.segment<6>(dofIndex<Rigid3Types>(l, el.a)) -= g.head<6>();
        f.segment<6>(dofIndex<Rigid3Types>(l, el.b)) -= g.tail<6>();
        addElementHessian(el, h, K, scale);
    }
}

namespace {
const bool registered = registerComponent<BeamFEMForceField>(
    {.tag = "BeamFEMForceField",
     .description = "Corotational 3D beams (Euler-Bernoulli or Timoshenko) on the lines of a topology",
     .templateName = "Rigid3d"});
} // namespace

} // namespace flexgraph
