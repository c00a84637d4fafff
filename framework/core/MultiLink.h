#pragma once
/// A link to several objects of one type, written as a list of paths:
/// obstacles="@/cylinder @/table". Each path is resolved like a Link's (see
/// PathResolver.h); an unresolved path or a target of the wrong type is an
/// error naming that path.

#include <string>
#include <vector>

#include "framework/core/Link.h"
#include "framework/core/Text.h"

namespace flexgraph {

template <class T>
class MultiLink final : public BaseLink {
public:
    MultiLink(Base* owner, std::string name, std::string help, std::string targetTypeName)
        : BaseLink(owner, std::move(name), std::move(help), "one or more " + targetTypeName)
        , targetTypeName_(std::move(targetTypeName)) {}

    /// The linked objects, in the order written; empty when the link was not written.
    const std::vector<T*>& targets() const { return targets_; }

    std::vector<std::string> targetPaths() const override { return paths_; }
    std::string text() const override {
        std::string s;
        for (const std::string& p : paths_)
            s += (s.empty() ? "@" : " @") + p;
        return s;
    }

    void parse(std::string_view textIn) override {
        std::vector<std::string> paths;
        std::string_view rest = text::trim(textIn);
        while (!rest.empty()) {
            const std::size_t end = rest.find_first_of(" \t\r\n");
            const std::string_view token = rest.substr(0, end);
            if (token.size() < 2 || token.front() != '@')
                throw ParseError("a link list is written '@path1 @path2 ...', got '" + std::string(token) + "'");
            paths.emplace_back(token.substr(1));
            rest = end == std::string_view::npos ? std::string_view() : text::trim(rest.substr(end));
        }
        if (paths.empty())
            throw ParseError("a link list needs at least one '@path'");
        BaseLink::parse("@" + paths.front()); // marks the field written
        paths_ = std::move(paths);
        targets_.clear();
    }

    bool accepts(const Base* target) const override { return dynamic_cast<const T*>(target) != nullptr; }

    /// Called once per path, in order.
    void bind(Base* target) override {
        auto* typed = dynamic_cast<T*>(target);
        if (typed == nullptr)
            throw ComponentError("link '" + name() + "=" + text() + "' names an object (" + target->name() +
                                 ") that is not of type " + targetTypeName_);
        if (targets_.size() >= paths_.size())
            targets_.clear(); // bound again (a second init)
        targets_.push_back(typed);
        bound_ = target;
    }

private:
    std::string targetTypeName_;
    std::vector<std::string> paths_;
    std::vector<T*> targets_;
};

} // namespace flexgraph
