#include "components/state/MechanicalObject.h"

#include <numbers>

#include "components/topology/TopologyChoice.h"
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

template <class Types>
typename Types::Coord identityCoord() {
    if constexpr (isPointKind(Types::kind))
        return Types::Coord::Zero();
    else
        return typename Types::Coord{};
}

/// A 3-D position as a point of `Types`: a Vec1 or Vec2 point keeps its
/// first 1 or 2 coordinates (SOFA's DataTypes::set); a frame has no rotation.
template <class Types>
typename Types::Coord fromSpace(const Vec3& p) {
    if constexpr (isPointKind(Types::kind))
        return p.head<Types::spatialSize>();
    else if constexpr (Types::kind == StateKind::Rigid2)
        return Rigid2{p.head<2>(), 0.0};
    else
        return Rigid3{p, Quat::Identity()};
}

template <class Deriv>
Deriv zeroDeriv() {
    return Deriv::Zero();
}

} // namespace

template <class Types>
typename MechanicalObject<Types>::Placement MechanicalObject<Types>::placement() const {
    // Either the fields or SOFA's old names of their parts, never both.
    const auto pick = [](const Data<Vec3>& field, std::initializer_list<const Data<double>*> parts,
                         double unset) -> Vec3 {
        bool old = false;
        for (const Data<double>* p : parts)
            old = old || p->isSet();
        if (!old)
            return field.value();
        if (field.isSet())
            throw ComponentError("write either '" + field.name() + "' or SOFA's old names of its parts (" +
                                 (*parts.begin())->name() + (parts.size() > 1 ? "..." : "") + "), not both");
        Vec3 v = Vec3::Constant(unset);
        int i = 0;
        for (const Data<double>* p : parts) {
            if (parts.size() == 1)
                v = Vec3::Constant(p->value());
            else if (p->isSet())
                v[i] = p->value();
            ++i;
        }
        return v;
    };
    return {pick(d_translation, {&d_dx, &d_dy, &d_dz}, 0.0), pick(d_rotation, {&d_rx, &d_ry, &d_rz}, 0.0),
            pick(d_scale, {&d_uniformScale}, 1.0)};
}

template <class Types>
void MechanicalObject<Types>::transform(std::vector<Coord>& coords, const Vec3& scale, const Vec3& rotationDegrees,
                                        const Vec3& translation) {
    if (scale == Vec3::Ones() && translation == Vec3::Zero() && rotationDegrees == Vec3::Zero())
        return;
    const Quat r = eulerDegrees(rotationDegrees);
    if constexpr (Types::kind == StateKind::Rigid2)
        if (rotationDegrees.x() != 0 || rotationDegrees.y() != 0)
            throw ComponentError("a Rigid2d frame turns in the plane z = 0: only a rotation about z (the third "
                                 "angle) can place it");
    for (Coord& c : coords) {
        if constexpr (isPointKind(Types::kind)) {
            // A Vec1 or Vec2 point is placed as (x, 0, 0) or (x, y, 0), then cut back.
            c = fromSpace<Types>(place(Types::center(c), scale, r, translation));
        } else if constexpr (Types::kind == StateKind::Rigid2) {
            c.center = place(Types::center(c), scale, r, translation).template head<2>();
            c.angle += rotationDegrees.z() * (std::numbers::pi / 180.0);
        } else {
            c.center = place(c.center, scale, r, translation);
            c.orientation = (r * c.orientation).normalized();
        }
    }
}

template <class Types>
void MechanicalObject<Types>::applyPlacement(std::vector<Coord>& coords) const {
    const Placement p = placement();
    transform(coords, p.scale, p.rotation, p.translation);
}

template <class Types>
void MechanicalObject<Types>::initialPositions(InitContext& ctx) {
    std::vector<Coord> positions = d_position.value();
    const int sizeField = d_size.value();
    if (positions.empty()) {
        Topology* topology = l_topology.get();
        if (topology == nullptr) // several in the node: they must agree on the points (TopologyChoice.h)
            topology = pointTopologyOfNode(ctx, *node());
        if (topology != nullptr && topology->node() == node()) {
            ctx.require(*topology);
            for (const Vec3& p : topology->points())
                positions.push_back(fromSpace<Types>(p));
        }
        if (positions.empty() && sizeField > 0)
            positions.assign(static_cast<std::size_t>(sizeField), identityCoord<Types>());
        if (positions.empty() && !d_size.isSet())
            positions = positionsFromMapping(ctx);
        if (positions.empty() && !d_size.isSet() && mappingInto(*node(), *this) == nullptr) {
            // SOFA's MechanicalObject holds one point (frame) until told otherwise.
            positions.assign(1, identityCoord<Types>());
            ctx.diagnostics().notice(location(), path(),
                                     "no positions, size or topology given: one point at the origin, SOFA's default");
        }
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
void MechanicalObject<Types>::checkSofaStepVectors(InitContext& ctx) const {
    const std::size_t n = d_position.value().size();
    std::string ignored;
    const auto check = [&](const BaseData& field, std::size_t size) {
        if (!field.isSet())
            return;
        // One value stands for every point, as for velocity (SOFA's scenes write force="0 0 0").
        if (size != 0 && size != 1 && size != n)
            throw ComponentError(field.name() + " has " + std::to_string(size) + " values but position has " +
                                 std::to_string(n) + " (give none, one for every point, or one per point)");
        ignored += (ignored.empty() ? "'" : ", '") + field.name() + "'";
    };
    check(d_force, d_force.value().size());
    check(d_derivX, d_derivX.value().size());
    check(d_freePosition, d_freePosition.value().size());
    check(d_freeVelocity, d_freeVelocity.value().size());
    check(d_externalForce, d_externalForce.value().size());
    for (std::size_t i = 0; i < d_externalForce.value().size(); ++i)
        if (d_externalForce.value()[i] != zeroDeriv<Deriv>())
            throw ComponentError("externalForce " + std::to_string(i) +
                                 " is not zero: flexgraph's states take no external force (SOFA adds it to the "
                                 "forces at every step); apply it with a force field, e.g. ConstantForceField");
    if (!ignored.empty())
        ctx.diagnostics().notice(location(), path(),
                                 ignored + ": SOFA's per-step vectors (recomputed at every step); the values "
                                           "written are ignored");
}

template <class Types>
void MechanicalObject<Types>::init(InitContext& ctx) {
    initialPositions(ctx);
    checkSofaStepVectors(ctx);
    const std::size_t n = d_position.value().size();
    if (!d_restPosition.isSet()) {
        d_restPosition.setValue(d_position.value());
    } else if (d_restPosition.value().size() != n) {
        throw ComponentError("rest_position has " + std::to_string(d_restPosition.value().size()) +
                             " values but position has " + std::to_string(n));
    }
    // SOFA's second placement moves the current positions only: the body starts away from its rest shape.
    if (d_rotation2.value() != Vec3::Zero() || d_translation2.value() != Vec3::Zero()) {
        std::vector<Coord> moved = d_position.value();
        transform(moved, Vec3::Ones(), d_rotation2.value(), d_translation2.value());
        d_position.setValue(std::move(moved));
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
    initialSize_ = n;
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
bool MechanicalObject<Types>::applyFieldChange(const BaseData& field) {
    if (&field != &d_position && &field != &d_velocity)
        return false;
    const std::size_t written = &field == &d_position ? d_position.value().size() : d_velocity.value().size();
    if (written != initialSize_)
        throw ComponentError("'" + field.name() + "' has " + std::to_string(written) +
                             " values; during a run it keeps the state's " + std::to_string(initialSize_));
    return true;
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
template class MechanicalObject<Vec1Types>;
template class MechanicalObject<Vec2Types>;
template class MechanicalObject<Rigid2Types>;

namespace {
const ComponentInfo info{.tag = "MechanicalObject",
                         .description = "Positions and velocities of points (Vec3d, the default; Vec1d, Vec2d: "
                                        "1-D and 2-D points) or rigid frames (Rigid3d; Rigid2d: planar frames)",
                         .templateFromContext = false};
const bool registered =
    registerForAllStateTypes<MechanicalObject>(info) && registerPlanarFrameVariant<MechanicalObject>(info);
} // namespace

} // namespace flexgraph
