#include "framework/core/Node.h"

#include <algorithm>
#include <filesystem>

#include "framework/core/DataSearchPath.h"
#include "framework/core/NameRule.h"

namespace flexgraph {

Node::Node(std::string name) {
    setName(std::move(name));
}

Node& Node::root() {
    Node* n = this;
    while (n->parent_ != nullptr)
        n = n->parent_;
    return *n;
}

const Node& Node::root() const {
    const Node* n = this;
    while (n->parent_ != nullptr)
        n = n->parent_;
    return *n;
}

void Node::checkNameFree(const std::string& name) const {
    if (const auto problem = nameProblem(name))
        throw ComponentError("the name '" + printableName(name) + "' " + *problem);
    if (child(name) != nullptr)
        throw ComponentError("the name '" + name + "' is already used by a child node of " + path());
    if (component(name) != nullptr)
        throw ComponentError("the name '" + name + "' is already used by a component of " + path());
}

Node& Node::addChild(std::unique_ptr<Node> c) {
    checkNameFree(c->name());
    c->parent_ = this;
    childByName_.emplace(c->name(), c.get());
    children_.push_back(std::move(c));
    return *children_.back();
}

Component& Node::addComponent(std::unique_ptr<Component> c) {
    if (c->name().empty()) {
        // SOFA names an unnamed object after its class; add a number if taken.
        std::string base = c->tag().empty() ? std::string("component") : c->tag();
        // Start numbering after the components of the same tag, so that naming
        // n unnamed components costs O(n) lookups in all, not O(n^2).
        int k = 1 + componentsPerTag_[c->tag()];
        std::string candidate = k == 1 ? base : base + std::to_string(k);
        while (child(candidate) != nullptr || component(candidate) != nullptr)
            candidate = base + std::to_string(++k);
        c->setName(candidate);
    } else {
        checkNameFree(c->name());
    }
    c->node_ = this;
    ++componentsPerTag_[c->tag()];
    componentByName_.emplace(c->name(), c.get());
    components_.push_back(std::move(c));
    return *components_.back();
}

std::unique_ptr<Node> Node::removeChild(const Node& c) {
    const auto it = std::find_if(children_.begin(), children_.end(), [&](const auto& n) { return n.get() == &c; });
    if (it == children_.end())
        return nullptr;
    std::unique_ptr<Node> removed = std::move(*it);
    children_.erase(it);
    childByName_.erase(removed->name());
    removed->parent_ = nullptr;
    return removed;
}

std::unique_ptr<Component> Node::removeComponent(const Component& c) {
    const auto it = std::find_if(components_.begin(), components_.end(), [&](const auto& k) { return k.get() == &c; });
    if (it == components_.end())
        return nullptr;
    std::unique_ptr<Component> removed = std::move(*it);
    components_.erase(it);
    componentByName_.erase(removed->name());
    removed->node_ = nullptr;
    return removed;
}

Node* Node::child(std::string_view n) const {
    const auto it = childByName_.find(n);
    return it == childByName_.end() ? nullptr : it->second;
}

Component* Node::component(std::string_view n) const {
    const auto it = componentByName_.find(n);
    return it == componentByName_.end() ? nullptr : it->second;
}

std::string Node::path() const {
    if (parent_ == nullptr)
        return "/" + name();
    return parent_->path() + "/" + name();
}

double Node::dt() const {
    for (const Node* n = this; n != nullptr; n = n->parent_)
        if (n->d_dt.isSet())
            return n->d_dt.value();
    return d_dt.defaultValue();
}

Vec3 Node::gravity() const {
    for (const Node* n = this; n != nullptr; n = n->parent_)
        if (n->d_gravity.isSet())
            return n->d_gravity.value();
    return d_gravity.defaultValue();
}

bool Node::isActive() const {
    for (const Node* n = this; n != nullptr; n = n->parent_)
        if (!n->d_activated.value())
            return false;
    return true;
}

std::string Component::path() const {
    if (node_ == nullptr)
        return name();
    return node_->path() + "/" + name();
}

std::string Component::resolveFile(const FilePath& file) const {
    if (!location().known())
        return std::filesystem::path(file.text).lexically_normal().string();
    return datapath::resolve(file.text, location().file);
}

} // namespace flexgraph
