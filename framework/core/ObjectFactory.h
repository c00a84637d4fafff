#pragma once
/// The registry of component types, keyed by XML tag and template. A component
/// registers with one statement in its .cpp:
///
///     const bool registered = registerComponent<UniformMass<Vec3Types>>(
///         {.tag = "UniformMass", .description = "...", .templateName = "Vec3d"});

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "framework/core/Component.h"

namespace flexgraph {

struct ComponentInfo {
    std::string tag{};
    std::string description{};
    /// The variant's template, e.g. "Vec3d" or "Rigid3d"; empty when not templated.
    std::string templateName{};
    /// Other tags that create the same component (SOFA's older names).
    std::vector<std::string> aliases{};
    /// Other template spellings accepted for this variant.
    std::vector<std::string> templateAliases{};
    /// When a scene writes no template: whether the loader picks the variant
    /// matching the nearest state in context (SOFA's deduction for masses,
    /// force fields, constraints), or else the first variant (states: SOFA's
    /// MechanicalObject is Vec3d unless told, also under a Rigid3d parent).
    bool templateFromContext = true;
    /// Who registered it: "flexgraph" or a plugin name.
    std::string origin = "flexgraph";
};

class ObjectFactory {
public:
    using Creator = std::function<std::unique_ptr<Component>()>;

    struct Entry {
        ComponentInfo info;
        Creator create;
        bool acceptsTemplate(std::string_view templateName) const;
    };

    static ObjectFactory& instance();

    /// Registers a variant. A second registration of the same tag and template
    /// is refused and recorded in registrationErrors().
    bool add(ComponentInfo info, Creator create);

    /// The variants registered under a tag or alias, in registration order.
    std::vector<const Entry*> variants(std::string_view tag) const;
    /// Every tag (not aliases), sorted, for listings and suggestions.
    std::vector<std::string> tags() const;
    /// Tags and aliases, for suggestions.
    std::vector<std::string> tagsAndAliases() const;

    /// Creates a component of a variant and stamps it with its tag and template.
    std::unique_ptr<Component> create(const Entry& entry) const;

    const std::vector<std::string>& registrationErrors() const { return registrationErrors_; }
    /// Origin to stamp on entries registered from now on (used while a plugin loads).
    void setCurrentOrigin(std::string origin) { currentOrigin_ = std::move(origin); }

    /// For the plugin loader: how many entries exist, so that the ones a plugin
    /// registers can be relabelled with its declared name, listed, or withdrawn
    /// when its load fails (the registry is then as before the load).
    std::size_t entryCount() const { return entries_.size(); }
    const Entry& entry(std::size_t i) const { return *entries_[i]; }
    void relabel(std::size_t firstEntry, const std::string& origin);
    void rollback(std::size_t entryCount, std::size_t errorCount);

private:
    std::vector<std::unique_ptr<Entry>> entries_;
    std::vector<std::string> registrationErrors_;
    std::string currentOrigin_ = "flexgraph";
};

template <class T>
bool registerComponent(ComponentInfo info) {
    return ObjectFactory::instance().add(std::move(info), [] { return std::make_unique<T>(); });
}

/// SOFA writes state templates several ways; this gives the canonical name
/// ("Vec3" -> "Vec3d", "Rigid" -> "Rigid3d"; "Vec3,Vec3" -> "Vec3d,Vec3d" for
/// two-sided components), or the input unchanged.
std::string canonicalTemplate(std::string_view templateName);

/// Whether every side of `templateName` is one of flexgraph's states (Vec1d, Vec2d, Vec3d, Rigid2d, Rigid3d).
bool isStateTemplate(std::string_view templateName);

/// When a side of `templateName` is a SOFA state kind flexgraph does not
/// have (Vec6d, single-precision Vec1f, Rigid2f..., in SOFA's spellings), the message
/// saying so; else nothing.
std::optional<std::string> missingStateKindProblem(std::string_view templateName);

} // namespace flexgraph
