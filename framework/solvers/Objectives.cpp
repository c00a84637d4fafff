#include "framework/solvers/Objectives.h"

#include <algorithm>
#include <cmath>

#include "framework/core/Text.h"

namespace flexgraph {

std::string explainForces(const MechanicalSystem& system, const Configuration& q, int dof, double loadFactor) {
    std::vector<std::pair<double, std::string>> parts;
    DofVector f(system.dofCount());
    for (const ForceField* ff : system.forceFields) {
        f.setZero();
        ff->addForce(q, f);
        const double scale = ff->loadKind() == ForceField::LoadKind::External ? loadFactor : 1.0;
        if (f[dof] != 0)
            parts.emplace_back(scale * f[dof], ff->path());
    }
    std::sort(parts.begin(), parts.end(),
              [](const auto& a, const auto& b) { return std::abs(a.first) > std::abs(b.first); });
    std::string text = "force there from";
    if (parts.empty())
        return text + " no force field";
    for (std::size_t i = 0; i < parts.size() && i < 4; ++i)
        text += (i ? ", " : " ") + parts[i].second + " " + text::formatDouble(parts[i].first);
    return text;
}

namespace {

/// Forwards each entry to two accumulators, the second scaled: one element
/// pass that writes K to the Hessian and beta K to the damping matrix.
class TeeAccumulator final : public MatrixAccumulator {
public:
    TeeAccumulator(MatrixAccumulator& first, MatrixAccumulator& second, double secondScale)
        : first_(first)
        , second_(second)
        , secondScale_(secondScale) {}
    void add(int row, int col, double value) override {
        first_.add(row, col, value);
        second_.add(row, col, secondScale_ * value);
    }
    void addBlock(int row, int col, const Mat3& block) override {
        first_.addBlock(row, col, block);
        second_.addBlock(row, col, secondScale_ * block);
    }

private:
    MatrixAccumulator& first_;
    MatrixAccumulator& second_;
    double secondScale_;
};

} // namespace

double StaticObjective::value(const Configuration& q) {
    return system_.potentialEnergy(q, loadFactor_);
}

void StaticObjective::gradient(const Configuration& q, DofVector& g) {
    g.setZero(system_.dofCount());
    system_.addForce(q, g, loadFactor_);
    g = -g;
}

void StaticObjective::hessian(const Configuration& q, SparseAssembler& H) {
    system_.addStiffness(q, H, 1.0, loadFactor_);
}

std::string StaticObjective::explainResidual(const Configuration& q, int dof) {
    return explainForces(system_, q, dof, loadFactor_);
}

void IncrementalPotential::beginStep(const Configuration& q0, const DofVector& v0, double h, Damping damping) {
    q0_.q = q0.q;
    v0_ = v0;
    h_ = h;
    damping_ = damping;
    if (firstOrder_) {
        // 1/(2h) |d|_M^2 = 1/(2h^2) |d - h 0|_(hM)^2: no velocity, no damping.
        v0_.setZero();
        damping_ = {};
    }
    system_.beginStep(q0_, h); // lagged terms (friction) anchor at the step start
    const int n = system_.dofCount();
    // The mass and damping operators keep fixed DOFs (no mask): the
    // solver zeroes those components of the gradient.
    noneFixed_.assign(n, 0);
    mass_.configure(n, noneFixed_);
    mass_.begin();
    system_.addMassMatrix(q0_, mass_, firstOrder_ ? h : 1.0);
    mass_.finish();

    // C = alpha M + C', with C' = beta K(q0) + the force fields' damping:
    // the alpha M part goes through the products by M. C' is assembled on
    // first use: when that is the Hessian at q0 itself, K(q0) comes from
    // the same element pass (linearizeAtStart).
    hasDampingMatrix_ = !firstOrder_ && (damping_.rayleighStiffness != 0 || system_.hasDamping());
    dampingPending_ = hasDampingMatrix_;
    inertialForce_.setZero(n);
    if (!firstOrder_)
        system_.addInertialForce(q0_, v0_, inertialForce_);
    mass_.multiply(v0_, mv0_);
    massScale_ = 1.0 / (h * h) + damping_.rayleighMass / h;
}

void IncrementalPotential::assembleDampingMatrix() {
    if (!dampingPending_)
        return;
    damping_matrix_.configure(system_.dofCount(), noneFixed_);
    damping_matrix_.begin();
    if (damping_.rayleighStiffness != 0)
        system_.addStiffness(q0_, damping_matrix_, damping_.rayleighStiffness);
    system_.addDamping(q0_, damping_matrix_, 1.0);
    damping_matrix_.finish();
    dampingPending_ = false;
}

void IncrementalPotential::updateDifference(const Configuration& q) {
    assembleDampingMatrix();
    system_.difference(q, q0_, d_, &jacobians_);
    y_ = d_ - h_ * v0_;
    // One product by M: M y = M d - h M v0, and C d = alpha M d + C' d.
    mass_.multiply(d_, md_);
    my_ = md_ - h_ * mv0_;
    cd_ = damping_.rayleighMass * md_;
    if (hasDampingMatrix_) {
        damping_matrix_.multiply(d_, product_);
        cd_ += product_;
    }
}

double IncrementalPotential::stepEnergy() const {
    return 0.5 / (h_ * h_) * y_.dot(my_) - d_.dot(inertialForce_) + 0.5 / h_ * d_.dot(cd_);
}

void IncrementalPotential::velocity(const Configuration& q, DofVector& v) {
    system_.difference(q, q0_, v);
    v /= h_;
    system_.zeroFixed(v);
}

double IncrementalPotential::value(const Configuration& q) {
    const double potential = system_.potentialEnergy(q);
    if (!std::isfinite(potential))
        return potential;
    updateDifference(q);
    return stepEnergy() + potential;
}

void IncrementalPotential::stepGradient() {
    a_ = my_ / (h_ * h_) - inertialForce_ + cd_ / h_;
    // Chain rule through d = q (-) q0: identity on points and translations,
    // the inverse left Jacobian on rotation vectors.
    std::size_t k = 0;
    for (const MechanicalState* s : system_.states) {
        if (s->kind() != StateKind::Rigid3)
            continue;
        for (int i = 0; i < s->size(); ++i, ++k) {
            const int r = s->layout().dofOffset + 6 * i + 3;
            a_.segment<3>(r) = jacobians_[k].transpose() * a_.segment<3>(r);
        }
    }
}

void IncrementalPotential::gradient(const Configuration& q, DofVector& g) {
    updateDifference(q);
    stepGradient();
    forces_.setZero(a_.size());
    system_.addForce(q, forces_);
    g = a_ - forces_;
}

double IncrementalPotential::valueAndGradient(const Configuration& q, DofVector& g) {
    forces_.setZero(system_.dofCount());
    return addStepTerms(q, system_.energyAndForce(q, forces_), g);
}

double IncrementalPotential::addStepTerms(const Configuration& q, double potential, DofVector& g) {
    if (!std::isfinite(potential))
        return potential;
    updateDifference(q);
    const double phi = stepEnergy() + potential;
    stepGradient();
    g = a_ - forces_;
    return phi;
}

void IncrementalPotential::addStepMatrix(SparseAssembler& H) {
    // M / h^2 + C / h, frozen at q0
    assembleDampingMatrix();
    H.addLowerTriangle(mass_, massScale_);
    if (hasDampingMatrix_)
        H.addLowerTriangle(damping_matrix_, 1.0 / h_);
}

void IncrementalPotential::hessian(const Configuration& q, SparseAssembler& H) {
    addStepMatrix(H);
    system_.addStiffness(q, H, 1.0);
}

void IncrementalPotential::gradientAndHessian(const Configuration& q, DofVector& g, SparseAssembler& H) {
    updateDifference(q);
    stepGradient();
    addStepMatrix(H);
    forces_.setZero(a_.size());
    system_.addForceAndStiffness(q, forces_, H, 1.0);
    g = a_ - forces_;
}

double IncrementalPotential::valueGradientAndHessian(const Configuration& q, DofVector& g, SparseAssembler& H) {
    forces_.setZero(system_.dofCount());
    double potential;
    if (dampingPending_ && damping_.rayleighStiffness != 0 && q.q == q0_.q) {
        potential = linearizeAtStart(q, H);
    } else {
        addStepMatrix(H);
        potential = system_.energyForceAndStiffness(q, forces_, H, 1.0);
    }
    return addStepTerms(q, potential, g);
}

double IncrementalPotential::linearizeAtStart(const Configuration& q, SparseAssembler& H) {
    // The same matrices, sums and order as assembleDampingMatrix and
    // addStepMatrix, with K(q0) evaluated once for both.
    H.addLowerTriangle(mass_, massScale_);
    damping_matrix_.configure(system_.dofCount(), noneFixed_);
    damping_matrix_.begin();
    TeeAccumulator both(H, damping_matrix_, damping_.rayleighStiffness);
    const double potential = system_.energyForceAndStiffness(q, forces_, both, 1.0);
    system_.addDamping(q0_, damping_matrix_, 1.0);
    damping_matrix_.finish();
    dampingPending_ = false;
    H.addLowerTriangle(damping_matrix_, 1.0 / h_);
    return potential;
}

std::string IncrementalPotential::explainResidual(const Configuration& q, int dof) {
    updateDifference(q);
    return (firstOrder_ ? "capacity " : "inertia ") + text::formatDouble(my_[dof] / (h_ * h_)) + "; " +
           explainForces(system_, q, dof, 1.0);
}

} // namespace flexgraph
