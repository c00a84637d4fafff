#pragma once
/// A named, typed, self-describing attribute of a node or component: SOFA's
/// Data. It knows its help text and default, reads and prints itself as text,
/// and can take its value from another field through a link ("@box.indices").

#include <cstdint>
#include <string>
#include <string_view>

namespace flexgraph {

class Base;
class BaseLink;

class BaseData {
public:
    /// How a field may be written.
    enum class Kind {
        Input, ///< set from the scene, or linked
        Output ///< computed by its component (e.g. BoxROI.indices); readable through links only
    };

    BaseData(Base* owner, std::string name, std::string help, Kind kind);
    BaseData(const BaseData&) = delete;
    BaseData& operator=(const BaseData&) = delete;
    virtual ~BaseData() = default;

    const std::string& name() const { return name_; }
    const std::string& help() const { return help_; }
    Base* owner() const { return owner_; }
    Kind kind() const { return kind_; }

    virtual std::string typeName() const = 0;
    /// The current value in its text form.
    virtual std::string text() const = 0;
    virtual std::string defaultText() const = 0;
    /// A description of the values accepted, e.g. "> 0" or "one of: amd, natural".
    virtual std::string ruleText() const { return {}; }

    /// Reads a value from text (throws ParseError) and marks the field as set.
    virtual void parse(std::string_view text) = 0;

    /// True once the scene (or code) gave the field a value of its own.
    bool isSet() const { return isSet_; }
    /// Bumped on every write, so that linked fields know when to copy. A linked
    /// field reports its source's version, so chains of links propagate.
    std::uint64_t version() const { return source_ ? source_->version() : version_; }

    /// The link path written in the scene ("@box.indices"), kept until init resolves it.
    void setLinkText(std::string path);
    const std::string& linkText() const { return linkText_; }
    bool hasLink() const { return !linkText_.empty(); }

    /// Non-null when this field is a link to an object rather than a value.
    virtual BaseLink* asLink() { return nullptr; }
    virtual const BaseLink* asLink() const { return nullptr; }

    /// Makes this field follow `source`; throws ComponentError if its value cannot be read here.
    void linkTo(const BaseData& source);
    const BaseData* source() const { return source_; }

    /// How many field values (Data::value, edit, text) this thread has read.
    /// Force fields read none while they evaluate (ForceField.h); the tests
    /// check that with this count.
    static std::uint64_t readsOnThisThread();

protected:
    /// Copies the source's value when it changed since the last copy.
    void pullFromSource() const;
    virtual void copyFrom(const BaseData& source) const = 0;
    void detachFromSource() { source_ = nullptr; }
    void markWritten() {
        isSet_ = true;
        ++version_;
    }

private:
    Base* owner_;
    std::string name_;
    std::string help_;
    Kind kind_;
    bool isSet_ = false;
    std::uint64_t version_ = 1;
    std::string linkText_;
    const BaseData* source_ = nullptr;
    mutable std::uint64_t sourceVersionSeen_ = 0;
};

} // namespace flexgraph
