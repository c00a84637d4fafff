#include "components/shell/MembraneForceField.h"

#include <cmath>

#include "components/shell/CorotatedMembrane.h"
#include "components/shell/LinearMembrane.h"
#include "framework/mechanics/Configuration.h"
#include "framework/mechanics/MechanicalState.h"

namespace flexgraph::shell {

void MembraneForceField::build(const MechanicalState& state, const std::vector<Triangle>& triangles,
                               const std::vector<Vec3>& rest, const std::vector<double>& young,
                               const std::vector<double>& poisson, double thickness, bool planeStrain,
                               MembraneMethod method) {
    state_ = &state;
    method_ = method;
    elements_.clear();
    if (triangles.empty())
        throw ComponentError("the topology has no triangles");
    for (const auto* values : {&young, &poisson})
        if (values->size() != 1 && values->size() != triangles.size())
            throw ComponentError(std::string(values == &young ? "youngModulus" : "poissonRatio") + " has " +
                                 std::to_string(values->size()) + " values: give one, or one per triangle (" +
                                 std::to_string(triangles.size()) + ")");
    if (!(thickness > 0) || !std::isfinite(thickness))
        throw ComponentError("thickness must be > 0 m, not " + text::formatDouble(thickness));
    elements_.reserve(triangles.size());
    for (std::size_t i = 0; i < triangles.size(); ++i) {
        MembraneElement el;
        el.rest = makeRestTriangle(triangles[i], i, rest, state.path());
        const std::string where = young.size() > 1 || poisson.size() > 1 ? "triangle " + std::to_string(i) : "";
        el.elasticity = PlaneElasticity::fromYoungPoisson(young[young.size() > 1 ? i : 0],
                                                          poisson[poisson.size() > 1 ? i : 0], planeStrain, where);
        el.volume = el.rest.area * thickness;
        if (method == MembraneMethod::Small)
            el.smallTangent = linearTangent(el.elasticity, el.rest.frame);
        elements_.push_back(el);
    }
}

int MembraneForceField::dof(Index node) const {
    return dofIndex<Vec3Types>(state_->layout(), node);
}

Mat32 MembraneForceField::deformation(const Configuration& q, const MembraneElement& el) const {
    const StateLayout& l = state_->layout();
    return deformationGradient(el.rest, q.point(l, el.rest.nodes[0]), q.point(l, el.rest.nodes[1]),
                               q.point(l, el.rest.nodes[2]));
}

bool MembraneForceField::evaluate(const MembraneElement& el, const Mat32& F, double* w, Mat32* P, Mat6* tangent) const {
    if (method_ == MembraneMethod::Small) {
        if (w)
            *w = linearEnergy(el.elasticity, el.rest.frame, F);
        if (P)
            *P = linearStress(el.elasticity, el.rest.frame, F);
        if (tangent)
            *tangent = el.smallTangent;
        return true;
    }
    const std::optional<PolarFactors> polar = polarFactors(F);
    if (!polar)
        return false;
    if (w)
        *w = corotatedEnergy(el.elasticity, *polar);
    if (P)
        *P = corotatedStress(el.elasticity, *polar);
    if (tangent)
        *tangent = corotatedTangent(el.elasticity, *polar);
    return true;
}

void MembraneForceField::scatterForce(const MembraneElement& el, const Mat32& P, DofVector& f) const {
    for (int a = 0; a < 3; ++a)
        f.segment<3>(dof(el.rest.nodes[a])) -= el.volume * (P * el.rest.shapeGradient(a));
}

void MembraneForceField::scatterStiffness(const MembraneElement& el, const Mat6& A, MatrixAccumulator& K,
                                          double scale) const {
    const Mat9 k = elementStiffness(el.rest, A, el.volume);
    for (int a = 0; a < 3; ++a)
        for (int c = 0; c < 3; ++c)
            K.addBlock(dof(el.rest.nodes[a]), dof(el.rest.nodes[c]), scale * k.block<3, 3>(3 * a, 3 * c));
}

double MembraneForceField::energy(const Configuration& q) const {
    double e = 0;
    for (const MembraneElement& el : elements_) {
        double w = 0;
        if (!evaluate(el, deformation(q, el), &w, nullptr, nullptr))
            return invalidEnergy;
        e += el.volume * w;
    }
    return std::isfinite(e) ? e : invalidEnergy;
}

void MembraneForceField::addForce(const Configuration& q, DofVector& f) const {
    for (const MembraneElement& el : elements_) {
        Mat32 P;
        if (evaluate(el, deformation(q, el), nullptr, &P, nullptr))
            scatterForce(el, P, f);
    }
}

void MembraneForceField::addStiffness(const Configuration& q, MatrixAccumulator& K, double scale) const {
    for (const MembraneElement& el : elements_) {
        Mat6 A;
        if (evaluate(el, deformation(q, el), nullptr, nullptr, &A))
            scatterStiffness(el, A, K, scale);
    }
}

double MembraneForceField::energyAndForce(const Configuration& q, DofVector& f) const {
    double e = 0;
    bool valid = true;
    for (const MembraneElement& el : elements_) {
        double w = 0;
        Mat32 P;
        if (!evaluate(el, deformation(q, el), &w, &P, nullptr)) {
            valid = false;
            continue;
        }
        e += el.volume * w;
        scatterForce(el, P, f);
    }
    return valid && std::isfinite(e) ? e : invalidEnergy;
}

void MembraneForceField::addForceAndStiffness(const Configuration& q, DofVector& f, MatrixAccumulator& K,
                                              double scale) const {
    for (const MembraneElement& el : elements_) {
        Mat32 P;
        Mat6 A;
        if (!evaluate(el, deformation(q, el), nullptr, &P, &A))
            continue;
        scatterForce(el, P, f);
        scatterStiffness(el, A, K, scale);
    }
}

std::string MembraneForceField::explainInvalid(const Configuration& q) const {
    for (std::size_t e = 0; e < elements_.size(); ++e) {
        const MembraneElement& el = elements_[e];
        const Mat32 F = deformation(q, el);
        if (method_ == MembraneMethod::Large && !polarFactors(F))
            return "triangle " + std::to_string(e) + " (nodes " + std::to_string(el.rest.nodes[0]) + " " +
                   std::to_string(el.rest.nodes[1]) + " " + std::to_string(el.rest.nodes[2]) +
                   ") is flat: its corners are collinear, so it has no rotation";
        if (!F.allFinite())
            return "triangle " + std::to_string(e) + " has a position that is not finite";
    }
    return {};
}

} // namespace flexgraph::shell
