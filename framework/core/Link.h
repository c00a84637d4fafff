#pragma once
/// A reference from one component to another object, written "@path" in a
/// scene (e.g. newtonSolver="@newton"). Resolved at init; an unresolved link is
/// an error. See PathResolver for the path forms.

#include <string>
#include <typeinfo>
#include <vector>

#include "framework/core/BaseData.h"
#include "framework/core/Error.h"
#include "framework/core/ValueTraits.h"

namespace flexgraph {

class BaseLink : public BaseData {
public:
    /// A `Source` link (SOFA's src="@loader") makes every same-named, unset
    /// field of its owner follow the target's field.
    enum class Role { Object, Source };

    BaseLink(Base* owner, std::string name, std::string help, std::string targetTypeName, Role role = Role::Object)
        : BaseData(owner, std::move(name), std::move(help), Kind::Input)
        , targetTypeName_(std::move(targetTypeName))
        , role_(role) {}

    BaseLink* asLink() override { return this; }
    const BaseLink* asLink() const override { return this; }
    Role role() const { return role_; }
    /// The path as written, without the '@'.
    const std::string& path() const { return path_; }
    /// Every path written: one for a Link, several for a MultiLink (MultiLink.h).
    virtual std::vector<std::string> targetPaths() const { return {path_}; }
    bool empty() const { return path_.empty(); }

    std::string typeName() const override { return "link to " + targetTypeName_; }
    std::string text() const override { return path_.empty() ? std::string() : "@" + path_; }
    std::string defaultText() const override { return {}; }
    void parse(std::string_view text) override;

    /// Binds the link to the object its path names; throws ComponentError if it
    /// is not of the expected type.
    virtual void bind(Base* target) = 0;
    /// Whether `target` is of the type this link takes.
    virtual bool accepts(const Base* target) const = 0;
    Base* boundObject() const { return bound_; }

protected:
    void copyFrom(const BaseData&) const override {}
    Base* bound_ = nullptr;

private:
    std::string targetTypeName_;
    Role role_;
    std::string path_;
};

template <class T>
class Link final : public BaseLink {
public:
    Link(Base* owner, std::string name, std::string help, std::string targetTypeName, Role role = Role::Object)
        : BaseLink(owner, std::move(name), std::move(help), std::move(targetTypeName), role) {}

    /// The linked object; nullptr when the link was not written.
    T* get() const { return target_; }

    bool accepts(const Base* target) const override { return dynamic_cast<const T*>(target) != nullptr; }

    void bind(Base* target) override {
        auto* typed = dynamic_cast<T*>(target);
        if (typed == nullptr)
            throw ComponentError("link '" + name() + "=" + text() + "' names an object that is not a " +
                                 typeName().substr(8));
        target_ = typed;
        bound_ = target;
    }

private:
    T* target_ = nullptr;
};

} // namespace flexgraph
