#include "framework/mechanics/Mapping.h"

#include <algorithm>

#include "framework/core/Node.h"
#include "framework/core/PathResolver.h"
#include "framework/mechanics/SystemBuilder.h"

namespace flexgraph {

namespace {

/// The one object of type T in `node`; nullptr if none; an error naming them if several.
template <class T>
T* onlyIn(const Node& node, std::string_view what, const std::string& linkName) {
    T* found = nullptr;
    std::string names;
    int count = 0;
    for (const auto& c : node.components())
        if (auto* t = dynamic_cast<T*>(c.get())) {
            found = count++ == 0 ? t : found;
            names += (names.empty() ? "" : ", ") + c->name();
        }
    if (count > 1)
        throw ComponentError("node " + node.path() + " holds several " + std::string(what) + " (" + names +
                             "); name one with " + linkName + "=\"@...\"");
    return found;
}

/// A link's target, or, for a node, the one object of type T in it.
template <class T>
T* targetOf(Base* target, std::string_view what, const std::string& linkName) {
    if (auto* t = dynamic_cast<T*>(target))
        return t;
    if (const auto* node = dynamic_cast<const Node*>(target))
        return onlyIn<T>(*node, what, linkName);
    return nullptr;
}

} // namespace

MechanicalState* Mapping::inputForSizing(InitContext& ctx) const {
    const std::vector<MechanicalState*> inputs = inputsForSizing(ctx);
    return inputs.empty() ? nullptr : inputs.front();
}

std::vector<MechanicalState*> Mapping::inputsForSizing(InitContext& ctx) const {
    std::vector<MechanicalState*> inputs;
    const std::vector<std::string> paths = l_input.empty() ? std::vector<std::string>{".."} : l_input.targetPaths();
    for (const std::string& path : paths) {
        std::string why;
        Base* target = paths::findObject(*node(), path, why);
        MechanicalState* in = target ? targetOf<MechanicalState>(target, "mechanical states", "input") : nullptr;
        if (in == nullptr)
            return {};
        ctx.require(*in);
        inputs.push_back(in);
    }
    return inputs;
}

MechanicalState& Mapping::resolveInput(InitContext& ctx, Base* target, const std::string& path) {
    MechanicalState* in = targetOf<MechanicalState>(target, "mechanical states", "input");
    if (in == nullptr)
        throw ComponentError("input=\"@" + path + "\" names no mechanical state");
    ctx.require(*in);
    return *in;
}

void Mapping::resolveInputs(InitContext& ctx) {
    inputs_.clear();
    if (l_input.empty()) {
        if (node()->parent() == nullptr)
            throw ComponentError("a mapping in the root node has no parent state: set input=\"@...\"");
        MechanicalState* in = onlyIn<MechanicalState>(*node()->parent(), "mechanical states", "input");
        if (in == nullptr)
            throw ComponentError("no mechanical state in the parent node " + node()->parent()->path() +
                                 " to map from; set input=\"@...\"");
        ctx.require(*in);
        inputs_.push_back(in);
        return;
    }
    const std::vector<std::string> paths = l_input.targetPaths();
    if (paths.size() > 1 && !takesSeveralInputs())
        throw ComponentError("input names " + std::to_string(paths.size()) +
                             " states; this mapping reads one (SubsetMultiMapping reads several)");
    const std::vector<Base*>& targets = l_input.targets();
    for (std::size_t i = 0; i < targets.size(); ++i) {
        MechanicalState& in = resolveInput(ctx, targets[i], paths[i]);
        if (std::find(inputs_.begin(), inputs_.end(), &in) != inputs_.end())
            throw ComponentError("input names " + in.path() + " twice");
        if (!inputs_.empty() && in.kind() != inputs_.front()->kind())
            throw ComponentError("inputs " + inputs_.front()->path() + " (" +
                                 stateTemplateName(inputs_.front()->kind()) + ") and " + in.path() + " (" +
                                 stateTemplateName(in.kind()) + ") are of different kinds");
        inputs_.push_back(&in);
    }
}

void Mapping::resolveOutput(InitContext& ctx) {
    Base* target = l_output.empty() ? static_cast<Base*>(node()) : l_output.get();
    outputState_ = targetOf<MechanicalState>(target, "mechanical states", "output");
    output_ = outputState_;
    if (output_ == nullptr)
        output_ = targetOf<MappingOutput>(target, "visual models", "output");
    if (output_ == nullptr)
        throw ComponentError(l_output.empty() ? "no mechanical state or visual model in this node to map to; set "
                                                "output=\"@...\""
                                              : "output=\"@" + l_output.path() +
                                                    "\" names neither a mechanical state nor a visual model");
    auto& component = const_cast<Component&>(output_->mappedComponent());
    if (component.node() != node())
        throw ComponentError("output " + component.path() + " must be in this mapping's node " + node()->path());
    for (const MechanicalState* in : inputs_)
        if (&component == static_cast<const Component*>(in))
            throw ComponentError("input and output are the same state " + component.path());
    ctx.require(component);
}

void Mapping::init(InitContext& ctx) {
    resolveInputs(ctx);
    resolveOutput(ctx);
    const MechanicalState& in = *inputs_.front();
    if (!supports(in.kind(), output_->mappedKind()))
        throw ComponentError("maps " + in.path() + " (" + stateTemplateName(in.kind()) + ") to " +
                             output_->mappedComponent().path() + " (" + stateTemplateName(output_->mappedKind()) +
                             "); this mapping maps " + supportedTemplates());
    initMapping(ctx);
}

bool Mapping::initialOutput(InitContext& ctx, StateKind kind, std::vector<double>& coords) {
    (void)ctx, (void)kind, (void)coords;
    return false;
}

bool Mapping::writesInto(const Base& out) const {
    Base* target = node();
    if (!l_output.empty()) {
        std::string why;
        target = paths::findObject(*node(), l_output.path(), why);
    }
    if (target == &out)
        return true;
    const auto* holder = dynamic_cast<const Node*>(target);
    if (holder == nullptr)
        return false;
    // A node stands for its mechanical state, else its visual model.
    for (const auto& c : holder->components())
        if (dynamic_cast<const MechanicalState*>(c.get()) != nullptr)
            return c.get() == &out;
    for (const auto& c : holder->components())
        if (dynamic_cast<const MappingOutput*>(c.get()) != nullptr)
            return c.get() == &out;
    return false;
}

std::vector<double> Mapping::outputRest() const {
    std::vector<double> rest(static_cast<std::size_t>(output_->mappedSize() * coordSize(output_->mappedKind())));
    output_->writeMappedRest(rest.data());
    return rest;
}

std::vector<double> Mapping::inputRest() const {
    std::vector<double> rest(static_cast<std::size_t>(input().coordCount()));
    input().writeRestPositions(rest.data());
    return rest;
}

void Mapping::compileInto(SystemBuilder& builder) {
    builder.addMapping(*this);
}

Mapping* mappingInto(const Node& node, const Base& out) {
    for (const auto& c : node.components())
        if (auto* m = dynamic_cast<Mapping*>(c.get()); m != nullptr && m->writesInto(out))
            return m;
    return nullptr;
}

} // namespace flexgraph
