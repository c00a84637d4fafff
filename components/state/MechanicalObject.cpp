#include "components/state/MechanicalObject.h"

#include <numbers>

#include "framework/core/Node.h"
#include "framework/core/ObjectFactory.h"
#include "framework/mechanics/Mapping.h"
#include "framework/mechanics/StateComponent.h"
#include "framework/mechanics/StateTypes.h"

namespace flexgraph {

namespace {

/// SOFA's Euler convention: rotate about fixed x, then y, then z (degrees).
Quat eulerDegrees(const Vec3& angles) {
    const Vec3 r = angles * (std::numbers::pi / 180.0);
    return Quat(Eigen::AngleAxisd(r.z(), Vec3::UnitZ()) * Eigen::AngleAxisd(r.y(), Vec3::UnitY()) *
                Eigen::AngleAxisd(r.x(), Vec3::UnitX()));
}

Vec3 place(const Vec3& p, const Vec3& scale, const Quat& rotation, const Vec3& translation) {
    return rotation * p.cwiseProduct(scale) + translation;
}

template <class Coord>
Coord identityCoord() {
    if constexpr (std::is_same_v<Coord, Vec3>)
        return Vec3::Zero();
    else
        return Rigid3{};
}

template <class Deriv>
Deriv zeroDeriv() {
    return Deriv::Zero();
}

} // namespace

template <class Types>
void MechanicalObject<Types>::applyPlacement(std::vector<Coord>& coords) const {
    const Vec3 s = d_scale.value(), t = d_translation.value();
    if (s == Vec3::Ones() && t == Vec3::Zero() && d_rotation.value() == Vec3::Zero())
        return;
    const Quat r = eulerDegrees(d_rotation.value());
    for (Coord& c : coords) {
        if constexpr (Types::kind == StateKind::Vec3) {
            c = place(c, s, r, t);
        } else {
            c.center = place(c.center, s, r, t);
            c.orientation = (r * c.orientation).normalized();
        }
    }
}

template <class Types>
void MechanicalObject<Types>::initialPositions(InitContext& ctx) {
    std::vector<Coord> positions = d_position.value();
    const int sizeField = d_size.value();
    if (positions.empty()) {
        Topology* topology = l_topology.get();
        if (topology == nullptr)
            topology = findInContext<Topology>(*node(), "topology");
        if (topology != nullptr && topology->node() == node()) {
            ctx.require(*topology);
            if constexpr (Types::kind == StateKind::Vec3)
                positions = topology->points();
            else if (!topology->points().empty())
                for (const Vec3& p : topology->points())
                    positions.push_back(Rigid3{p, Quat::Identity()});
        }
        if (positions.empty() && sizeField > 0)
            positions.assign(static_cast<std::size_t>(sizeField), identityCoord<Coord>());
        if (positions.empty() && !d_size.isSet())
            positions = positionsFromMapping(ctx);
    }
    if (d_size.isSet() && static_cast<int>(positions.size()) != sizeField)
        throw ComponentError("size=" + std::to_string(sizeField) + " but " + std::to_string(positions.size()) +
                             " positions are given");
    applyPlacement(positions);
    d_position.setValue(std::move(positions));
}

/// An empty mapped state takes its points from its mapping (SOFA's
/// IdentityMapping resizes its output): the mapped input's rest positions.
template <class Types>
std::vector<typename Types::Coord> MechanicalObject<Types>::positionsFromMapping(InitContext& ctx) const {
    std::vector<Coord> positions;
    Mapping* mapping = mappingInto(*node(), *this);
    std::vector<double> coords;
    if (mapping == nullptr || !mapping->initialOutput(ctx, Types::kind, coords))
        return positions;
    positions.resize(coords.size() / Types::coordSize);
    for (std::size_t i = 0; i < positions.size(); ++i)
        positions[i] = Types::read(coords.data() + Types::coordSize * i);
    return positions;
}

template <class Types>
void MechanicalObject<Types>::init(InitContext& ctx) {
    initialPositions(ctx);
    const std::size_t n = d_position.value().size();
    if (!d_restPosition.isSet()) {
        d_restPosition.setValue(d_position.value());
    } else if (d_restPosition.value().size() != n) {
        throw ComponentError("rest_position has " + std::to_string(d_restPosition.value().size()) +
                             " values but position has " + std::to_string(n));
    }
    std::vector<Deriv> velocity = d_velocity.value();
    if (velocity.empty())
        velocity.assign(n, zeroDeriv<Deriv>());
    else if (velocity.size() == 1 && n != 1)
        velocity.assign(n, velocity.front());
    else if (velocity.size() != n)
        throw ComponentError("velocity has " + std::to_string(velocity.size()) + " values but position has " +
                             std::to_string(n));
    d_velocity.setValue(std::move(velocity));
}

template <class Types>
void MechanicalObject<Types>::writePositions(double* q) const {
    const auto& x = d_position.value();
    for (std::size_t i = 0; i < x.size(); ++i)
        Types::write(x[i], q + Types::coordSize * i);
}

template <class Types>
void MechanicalObject<Types>::readPositions(const double* q) {
    auto& x = d_position.edit();
    for (std::size_t i = 0; i < x.size(); ++i)
        x[i] = Types::read(q + Types::coordSize * i);
}

template <class Types>
void MechanicalObject<Types>::writeRestPositions(double* q) const {
    const auto& x = d_restPosition.value();
    for (std::size_t i = 0; i < x.size(); ++i)
        Types::write(x[i], q + Types::coordSize * i);
}

template <class Types>
void MechanicalObject<Types>::writeVelocities(double* v) const {
    const auto& vel = d_velocity.value();
    for (std::size_t i = 0; i < vel.size(); ++i)
        for (int k = 0; k < Types::dofSize; ++k)
            v[Types::dofSize * i + k] = vel[i][k];
}

template <class Types>
void MechanicalObject<Types>::readVelocities(const double* v) {
    auto& vel = d_velocity.edit();
    for (std::size_t i = 0; i < vel.size(); ++i)
        for (int k = 0; k < Types::dofSize; ++k)
            vel[i][k] = v[Types::dofSize * i + k];
}

template <class Types>
std::vector<Vec3> MechanicalObject<Types>::centers() const {
    std::vector<Vec3> out;
    out.reserve(d_position.value().size());
    for (const Coord& c : d_position.value())
        out.push_back(Types::center(c));
    return out;
}

template <class Types>
std::vector<Vec3> MechanicalObject<Types>::restCenters() const {
    std::vector<Vec3> out;
    out.reserve(d_restPosition.value().size());
    for (const Coord& c : d_restPosition.value())
        out.push_back(Types::center(c));
    return out;
}

template class MechanicalObject<Vec3Types>;
template class MechanicalObject<Rigid3Types>;

namespace {
const bool registered = registerForStateTypes<MechanicalObject>(
    {.tag = "MechanicalObject",
     .description = "Positions and velocities of points (Vec3d, the default) or rigid frames (Rigid3d)",
     .templateFromContext = false});
} // namespace

} // namespace flexgraph
