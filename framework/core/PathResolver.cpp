#include "framework/core/PathResolver.h"

#include <vector>

#include "framework/core/Node.h"
#include "framework/core/Text.h"

namespace flexgraph::paths {

namespace {

std::vector<std::string_view> splitSegments(std::string_view path) {
    std::vector<std::string_view> segments;
    std::size_t start = 0;
    while (start <= path.size()) {
        const std::size_t slash = path.find('/', start);
        const std::size_t end = slash == std::string_view::npos ? path.size() : slash;
        if (end > start)
            segments.push_back(path.substr(start, end - start));
        if (slash == std::string_view::npos)
            break;
        start = slash + 1;
    }
    return segments;
}

Base* childObject(const Node& node, std::string_view name) {
    if (Component* c = node.component(name))
        return c;
    return node.child(name);
}

std::vector<std::string> namesIn(const Node& node) {
    std::vector<std::string> names;
    for (const auto& c : node.components())
        names.push_back(c->name());
    for (const auto& c : node.children())
        names.push_back(c->name());
    return names;
}

/// Walks `segments` from `node`; the last one may name a component.
Base* walk(const Node* node, const std::vector<std::string_view>& segments, std::size_t first, std::string& why) {
    Base* current = const_cast<Node*>(node);
    for (std::size_t i = first; i < segments.size(); ++i) {
        const std::string_view s = segments[i];
        if (node == nullptr) {
            why = text::quoted(segments[i - 1]) + " is a component, not a node";
            return nullptr;
        }
        if (s == ".")
            continue;
        if (s == "..") {
            if (node->parent() == nullptr) {
                why = "'..' goes above the root node";
                return nullptr;
            }
            node = node->parent();
            current = const_cast<Node*>(node);
            continue;
        }
        Base* next = childObject(*node, s);
        if (next == nullptr) {
            const auto names = namesIn(*node);
            why = "node " + node->path() + " has no child or component named " + text::quoted(s) +
                  text::suggestion(s, names);
            return nullptr;
        }
        current = next;
        node = dynamic_cast<const Node*>(next);
    }
    return current;
}

/// SOFA's "[-k]": the k-th object before `owner` in its node's declaration order.
Base* indexedObject(const Node& from, std::string_view path, std::string& why, const Base* owner) {
    if (path.size() < 3 || path.back() != ']') {
        why = "an index path is written '[-1]' (the object before this one in its node)";
        return nullptr;
    }
    const auto offset = text::parseInteger(path.substr(1, path.size() - 2), -1'000'000'000, 1'000'000'000);
    if (!offset) {
        why = "bad index in " + text::quoted(path) + ": write '[-1]', '[-2]', ...";
        return nullptr;
    }
    if (*offset >= 0) {
        why = "SOFA's index paths count back from the link's owner: '[-1]' is the object just before it, so " +
              text::quoted(path) + " names " + (*offset == 0 ? "the owner itself" : "nothing");
        return nullptr;
    }
    const auto& components = from.components();
    std::size_t at = components.size();
    for (std::size_t i = 0; i < components.size(); ++i)
        if (components[i].get() == owner)
            at = i;
    if (at == components.size()) {
        why = "an index path (" + std::string(path) +
              ") names an object by its place before the link's owner, "
              "so only a component's link can use one";
        return nullptr;
    }
    const auto back = static_cast<std::size_t>(-*offset);
    if (back > at) {
        why = text::quoted(path) + " goes before the first object of node " + from.path() + " (" + std::to_string(at) +
              " object" + (at == 1 ? "" : "s") + " precede this one)";
        return nullptr;
    }
    return components[at - back].get();
}

} // namespace

Base* findObject(const Node& from, std::string_view path, std::string& why, const Base* owner) {
    if (path.empty()) {
        why = "empty link path";
        return nullptr;
    }
    if (path.front() == '[')
        return indexedObject(from, path, why, owner);
    const auto segments = splitSegments(path);
    if (path.front() == '/') {
        const Node& root = from.root();
        if (segments.empty())
            return const_cast<Node*>(&root);
        // "/root/x" also names "/x" when the root holds nothing called "root".
        const bool namesRoot = segments[0] == root.name() && childObject(root, segments[0]) == nullptr;
        return walk(&root, segments, namesRoot ? 1 : 0, why);
    }
    if (segments.size() == 1 && segments[0] != "." && segments[0] != "..") {
        for (const Node* n = &from; n != nullptr; n = n->parent())
            if (Base* b = childObject(*n, segments[0]))
                return b;
        why = "no component or node named " + text::quoted(segments[0]) + " in " + from.path() + " or its ancestors" +
              text::suggestion(segments[0], namesIn(from));
        return nullptr;
    }
    return walk(&from, segments, 0, why);
}

BaseData* findField(const Node& from, std::string_view path, std::string& why, const Base* owner) {
    const std::size_t slash = path.rfind('/');
    const std::size_t dot = path.rfind('.');
    const bool hasField = dot != std::string_view::npos && (slash == std::string_view::npos || dot > slash) &&
                          dot + 1 < path.size() && path.substr(slash == std::string_view::npos ? 0 : slash + 1) != "..";
    if (!hasField || dot == 0 || path[dot - 1] == '/') {
        why = "a link to a value is written '@object.field' (e.g. '@box.indices')";
        return nullptr;
    }
    Base* target = findObject(from, path.substr(0, dot), why, owner);
    if (target == nullptr)
        return nullptr;
    const std::string_view fieldName = path.substr(dot + 1);
    BaseData* field = target->findField(fieldName);
    if (field == nullptr) {
        std::vector<std::string> names;
        for (const BaseData* f : target->fields())
            names.push_back(f->name());
        why = target->path() + " has no field " + text::quoted(fieldName) + text::suggestion(fieldName, names);
    }
    return field;
}

} // namespace flexgraph::paths
