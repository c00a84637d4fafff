#include "PlaneForceField.h"

#include <string>

#include "framework/core/ObjectFactory.h"
#include "framework/mechanics/Configuration.h"
#include "framework/mechanics/StateComponent.h"

namespace flexgraph_example {

using flexgraph::ComponentError;
using flexgraph::Vec3Types;

void PlaneForceField::init(flexgraph::InitContext& ctx) {
    state_ = &flexgraph::resolveState<Vec3Types>(ctx, *this, l_state);
    const double length = d_normal.value().norm();
    if (!(length > 0))
        throw ComponentError("normal is the zero vector: give the plane's direction, e.g. normal=\"0 1 0\"");
    normal_ = d_normal.value() / length;
    offset_ = d_d.value();
    k_ = d_stiffness.value();
    const int n = state_->size();
    points_ = d_indices.value();
    if (!d_indices.isSet())
        for (int i = 0; i < n; ++i)
            points_.push_back(static_cast<Index>(i));
    for (Index i : points_)
        if (static_cast<int>(i) >= n)
            throw ComponentError("index " + std::to_string(i) + " is out of range: " + state_->path() + " has " +
                                 std::to_string(n) + " points");
}

double PlaneForceField::penetration(const Configuration& q, std::size_t k) const {
    const double g = offset_ - normal_.dot(q.point(state_->layout(), points_[k]));
    return g > 0 ? g : 0.0;
}

double PlaneForceField::energy(const Configuration& q) const {
    double e = 0;
    for (std::size_t k = 0; k < points_.size(); ++k) {
        const double g = penetration(q, k);
        e += 0.5 * k_ * g * g;
    }
    return e;
}

void PlaneForceField::addForce(const Configuration& q, DofVector& f) const {
    for (std::size_t k = 0; k < points_.size(); ++k)
        if (const double g = penetration(q, k); g > 0)
            f.segment<3>(flexgraph::dofIndex<Vec3Types>(state_->layout(), points_[k])) += k_ * g * normal_;
}

void PlaneForceField::addStiffness(const Configuration& q, MatrixAccumulator& K, double scale) const {
    const flexgraph::Mat3 block = scale * k_ * normal_ * normal_.transpose();
    for (std::size_t k = 0; k < points_.size(); ++k)
        if (penetration(q, k) > 0) {
            const int d = flexgraph::dofIndex<Vec3Types>(state_->layout(), points_[k]);
            K.addBlock(d, d, block);
        }
}

nlohmann::ordered_json PlaneForceField::result() const {
    std::vector<double> x(static_cast<std::size_t>(state_->coordCount()));
    state_->writePositions(x.data());
    int contacts = 0;
    double force = 0;
    for (Index i : points_) {
        const double g = offset_ - normal_.dot(Vec3(x[3 * i], x[3 * i + 1], x[3 * i + 2]));
        if (g > 0) {
            ++contacts;
            force += k_ * g;
        }
    }
    return {{"contacts", contacts}, {"normalForce", force}};
}

namespace {
// The same one-statement registration as a built-in component.
const bool registered =
    flexgraph::registerComponent<PlaneForceField>({.tag = "ExamplePlaneForceField",
                                                   .description = "Rigid plane with penalty contact (example plugin)",
                                                   .templateName = "Vec3d"});
} // namespace

} // namespace flexgraph_example
