#pragma once
/// Helpers for components templated on the state type (Vec3Types, Rigid3Types,
/// Vec1Types, Vec2Types, Rigid2Types).

#include <string>

#include "framework/core/Node.h"
#include "framework/core/ObjectFactory.h"
#include "framework/mechanics/MechanicalState.h"

namespace flexgraph {

/// The component's state: the linked one, else the one in its node or an
/// ancestor; it must be of the component's template (throws ComponentError).
template <class Types>
MechanicalState& resolveState(InitContext& ctx, const Component& self, const Link<MechanicalState>& link) {
    MechanicalState& state = resolveDependency(ctx, self, link, "mechanical state");
    if (state.kind() != Types::kind)
        throw ComponentError("template " + std::string(Types::name) + " does not match the state " + state.path() +
                             " (" + state.templateName() + ")");
    return state;
}

/// Registers the Vec3d and Rigid3d variants of a component template in one statement.
template <template <class> class C>
bool registerForStateTypes(ComponentInfo info) {
    ComponentInfo rigid = info;
    info.templateName = Vec3Types::name;
    rigid.templateName = Rigid3Types::name;
    const bool vec3 = registerComponent<C<Vec3Types>>(std::move(info));
    return registerComponent<C<Rigid3Types>>(std::move(rigid)) && vec3;
}

/// Registers the Vec3d, Rigid3d, Vec1d and Vec2d variants (SOFA's templates of
/// masses, springs, loads and constraints that work on points of any dimension).
template <template <class> class C>
bool registerForAllStateTypes(ComponentInfo info) {
    ComponentInfo vec1 = info, vec2 = info;
    vec1.templateName = Vec1Types::name;
    vec2.templateName = Vec2Types::name;
    const bool main = registerForStateTypes<C>(std::move(info));
    const bool one = registerComponent<C<Vec1Types>>(std::move(vec1));
    return registerComponent<C<Vec2Types>>(std::move(vec2)) && one && main;
}

/// Registers the Rigid2d variant (SOFA's planar frames), for the components
/// that have one: states, masses, loads and fixed constraints.
template <template <class> class C>
bool registerPlanarFrameVariant(ComponentInfo info) {
    info.templateName = Rigid2Types::name;
    return registerComponent<C<Rigid2Types>>(std::move(info));
}

} // namespace flexgraph
