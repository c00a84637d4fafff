#pragma once
/// Anything with Data fields and a place in a scene: a Node or a Component.

#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "framework/core/Data.h"
#include "framework/core/Error.h"

namespace flexgraph {

class Base {
public:
    Base();
    Base(const Base&) = delete;
    Base& operator=(const Base&) = delete;
    virtual ~Base() = default;

    const std::string& name() const { return d_name.value(); }
    void setName(std::string n) { d_name.setValue(std::move(n)); }

    /// "/root/beam" for a node, "/root/beam/mass" for a component.
    virtual std::string path() const = 0;

    const SourceLocation& location() const { return location_; }
    void setLocation(SourceLocation where) { location_ = std::move(where); }

    const std::vector<BaseData*>& fields() const { return fields_; }
    /// A field by name or alias; nullptr if there is none.
    BaseData* findField(std::string_view nameOrAlias) const;
    /// Every accepted attribute name (fields and aliases), for suggestions.
    std::vector<std::string> fieldNames() const;
    const std::vector<std::pair<std::string, BaseData*>>& aliases() const { return aliases_; }

    /// Called by BaseData's constructor.
    void registerField(BaseData& field) { fields_.push_back(&field); }

protected:
    /// Lets a field also be written under another name (SOFA's addAlias).
    void addAlias(BaseData& field, std::string alias) { aliases_.emplace_back(std::move(alias), &field); }

private:
    // Declared before d_name: d_name registers itself in fields_.
    std::vector<BaseData*> fields_;
    std::vector<std::pair<std::string, BaseData*>> aliases_;
    SourceLocation location_;

public:
    Data<std::string> d_name{this, "name", "", "name of the object, unique within its node"};
};

} // namespace flexgraph
