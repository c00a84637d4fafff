#include "components/mechanicalload/ConstantForceField.h"

#include "framework/core/Node.h"
#include "framework/core/ObjectFactory.h"
#include "framework/mechanics/IndexCheck.h"
#include "framework/mechanics/StateComponent.h"

namespace flexgraph {

template <class Types>
void ConstantForceField<Types>::init(InitContext& ctx) {
    state_ = &resolveState<Types>(ctx, *this, l_state);
    const int n = state_->size();
    points_ = d_indices.value();
    if (points_.empty())
        for (int i = 0; i < n; ++i)
            points_.push_back(static_cast<Index>(i));
    for (Index& i : points_) {
        requireIndexIn(i, *state_);
        if (d_indexFromEnd.value())
            i = static_cast<Index>(n - 1 - static_cast<int>(i));
    }
    readForces();
}

template <class Types>
bool ConstantForceField<Types>::applyFieldChange(const BaseData& field) {
    if (&field != &d_forces && &field != &d_force && &field != &d_totalForce)
        return false;
    readForces();
    return true;
}

template <class Types>
void ConstantForceField<Types>::readForces() {
    const int given = d_forces.isSet() + d_force.isSet() + d_totalForce.isSet();
    if (given != 1)
        throw ComponentError(given == 0 ? "no force given: set forces, force or totalForce"
                                        : "give only one of forces, force and totalForce");
    std::vector<Deriv> perPoint;
    if (d_forces.isSet()) {
        perPoint = d_forces.value();
        if (perPoint.size() != points_.size())
            throw ComponentError(std::to_string(perPoint.size()) + " forces for " + std::to_string(points_.size()) +
                                 " indices");
    } else if (d_force.isSet()) {
        perPoint.assign(points_.size(), d_force.value());
    } else {
        perPoint.assign(points_.size(), d_totalForce.value() / static_cast<double>(points_.size()));
    }
    forces_.clear();
    for (const Deriv& f : perPoint) {
        if constexpr (Types::kind == StateKind::Rigid3)
            if (f.template tail<3>().squaredNorm() != 0)
                throw ComponentError("a constant torque is not supported: it has no potential energy on "
                                     "rotations; give forces with zero torque");
        forces_.push_back(VecTypes<loadSize>::center(f.template head<loadSize>()));
    }
}

namespace {
/// What a load does work on: a point's 3-D position, a planar frame's x y theta.
template <class Types>
Vec3 workConjugate(const typename Types::Coord& c) {
    if constexpr (Types::kind == StateKind::Rigid2)
        return Vec3(c.center.x(), c.center.y(), c.angle);
    else
        return Types::center(c);
}
} // namespace

template <class Types>
double ConstantForceField<Types>::energy(const Configuration& q) const {
    double e = 0;
    for (std::size_t k = 0; k < points_.size(); ++k)
        e -= forces_[k].dot(workConjugate<Types>(q.get<Types>(state_->layout(), points_[k])));
    return e;
}

template <class Types>
void ConstantForceField<Types>::addForce(const Configuration&, DofVector& f) const {
    for (std::size_t k = 0; k < points_.size(); ++k)
        f.segment<loadSize>(dofIndex<Types>(state_->layout(), points_[k])) += forces_[k].template head<loadSize>();
}

template class ConstantForceField<Vec3Types>;
template class ConstantForceField<Rigid3Types>;
template class ConstantForceField<Vec1Types>;
template class ConstantForceField<Vec2Types>;
template class ConstantForceField<Rigid2Types>;

namespace {
const ComponentInfo info{.tag = "ConstantForceField",
                         .description = "Constant force on chosen points (an external load)"};
const bool registered =
    registerForAllStateTypes<ConstantForceField>(info) && registerPlanarFrameVariant<ConstantForceField>(info);
} // namespace

} // namespace flexgraph
