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

} // namespace

Base* findObject(const Node& from, std::string_view path, std::string& why) {
    if (path.empty()) {
        why = "empty link path";
        return nullptr;
    }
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

BaseData* findField(const Node& from, std::string_view path, std::string& why) {
    const std::size_t slash = path.rfind('/');
    const std::size_t dot = path.rfind('.');
    const bool hasField = dot != std::string_view::npos && (slash == std::string_view::npos || dot > slash) &&
                          dot + 1 < path.size() && path.substr(slash == std::string_view::npos ? 0 : slash + 1) != "..";
    if (!hasField || dot == 0 || path[dot - 1] == '/') {
        why = "a link to a value is written '@object.field' (e.g. '@box.indices')";
        return nullptr;
    }
    Base* owner = findObject(from, path.substr(0, dot), why);
    if (owner == nullptr)
        return nullptr;
    const std::string_view fieldName = path.substr(dot + 1);
    BaseData* field = owner->findField(fieldName);
    if (field == nullptr) {
        std::vector<std::string> names;
        for (const BaseData* f : owner->fields())
            names.push_back(f->name());
        why = owner->path() + " has no field " + text::quoted(fieldName) + text::suggestion(fieldName, names);
    }
    return field;
}

} // namespace flexgraph::paths
