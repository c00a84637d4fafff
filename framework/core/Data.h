#pragma once
/// Typed Data field (see BaseData). Declare one as a member and it registers
/// itself with its owner:
///
///     Data<double> d_totalMass{this, "totalMass", 0.0, "mass of the whole object (kg)",
///                              rules::positive<double>()};

#include <functional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "framework/core/BaseData.h"
#include "framework/core/Error.h"
#include "framework/core/ValueTraits.h"

namespace flexgraph {

/// A check on a field's value, with the description shown by `flexgraph doc`.
template <class T>
struct Rule {
    std::string description;
    /// Returns an empty string when the value is acceptable, else what is wrong.
    std::function<std::string(const T&)> violation;
};

template <class T>
class Data final : public BaseData {
public:
    Data(Base* owner, std::string name, T defaultValue, std::string help, Rule<T> rule = {}, Kind kind = Kind::Input)
        : BaseData(owner, std::move(name), std::move(help), kind)
        , value_(defaultValue)
        , default_(std::move(defaultValue))
        , rule_(std::move(rule)) {}

    /// The value, refreshed from the linked source if there is one.
    const T& value() const {
        pullFromSource();
        return value_;
    }

    /// Sets the value (checked against the rule; throws ComponentError). A
    /// linked field stops following its source: the value is now its own.
    void setValue(T v) {
        check(v);
        value_ = std::move(v);
        detachFromSource();
        markWritten();
    }

    /// In-place write access for large values (a state's positions). The caller
    /// keeps the value valid; the version is bumped now.
    T& edit() {
        pullFromSource();
        detachFromSource();
        markWritten();
        return value_;
    }

    const T& defaultValue() const { return default_; }

    std::string typeName() const override { return ValueTraits<T>::typeName(); }
    std::string text() const override {
        std::string s;
        ValueTraits<T>::print(value(), s);
        return s;
    }
    std::string defaultText() const override {
        std::string s;
        ValueTraits<T>::print(default_, s);
        return s;
    }
    std::string ruleText() const override { return rule_.description; }

    void parse(std::string_view text) override {
        T v = ValueTraits<T>::parse(text);
        if (rule_.violation) {
            if (std::string why = rule_.violation(v); !why.empty())
                throw ParseError(why);
        }
        value_ = std::move(v);
        markWritten();
    }

private:
    void check(const T& v) const {
        if (rule_.violation) {
            if (std::string why = rule_.violation(v); !why.empty())
                throw ComponentError("field '" + name() + "': " + why);
        }
    }

    void copyFrom(const BaseData& source) const override {
        if (!convertFrom(source)) {
            const auto* same = dynamic_cast<const Data<T>*>(&source);
            if (same == nullptr)
                throw ComponentError("field '" + name() + "' (" + typeName() + ") cannot follow '" + source.name() +
                                     "' (" + source.typeName() + "): the types differ");
            value_ = same->value();
        }
        if (rule_.violation) {
            if (std::string why = rule_.violation(value_); !why.empty())
                throw ComponentError("field '" + name() + "' linked to '" + source.name() + "': " + why);
        }
    }

    /// The one conversion a src link makes, SOFA's: frames that follow
    /// points (a Rigid3d state's src="@loader") sit there, unrotated; planar
    /// frames (Rigid2d) take the points' x and y.
    bool convertFrom(const BaseData& source) const {
        if constexpr (std::is_same_v<T, std::vector<Rigid3>>) {
            if (const auto* points = dynamic_cast<const Data<std::vector<Vec3>>*>(&source)) {
                value_.assign(points->value().size(), Rigid3{});
                for (std::size_t i = 0; i < value_.size(); ++i)
                    value_[i].center = points->value()[i];
                return true;
            }
        }
        if constexpr (std::is_same_v<T, std::vector<Rigid2>>) {
            if (const auto* points = dynamic_cast<const Data<std::vector<Vec3>>*>(&source)) {
                value_.assign(points->value().size(), Rigid2{});
                for (std::size_t i = 0; i < value_.size(); ++i)
                    value_[i].center = points->value()[i].head<2>();
                return true;
            }
        }
        (void)source;
        return false;
    }

    mutable T value_;
    T default_;
    Rule<T> rule_;
};

/// Common rules.
namespace rules {

template <class T>
Rule<T> positive() {
    return {"> 0", [](const T& v) {
                return v > T(0) ? std::string() : std::string("must be > 0");
            }};
}

template <class T>
Rule<T> nonNegative() {
    return {">= 0", [](const T& v) {
                return v >= T(0) ? std::string() : std::string("must be >= 0");
            }};
}

/// v >= lo; `why` (may be empty) is added to the message.
template <class T>
Rule<T> atLeast(T lo, std::string why = {}) {
    const std::string d = ">= " + printValue(lo);
    return {d, [lo, d, why](const T& v) {
                return v >= lo ? std::string()
                               : "must be " + d + ", not " + printValue(v) + (why.empty() ? "" : ": " + why);
            }};
}

template <class T>
Rule<T> inRange(T lo, T hi) {
    const std::string d = "in [" + printValue(lo) + ", " + printValue(hi) + "]";
    return {d, [lo, hi, d](const T& v) {
                return v >= lo && v <= hi ? std::string() : "must be " + d;
            }};
}

/// Every element of a list is >= 0.
template <class T>
Rule<std::vector<T>> allNonNegative() {
    return {"each >= 0", [](const std::vector<T>& v) {
                for (const T& x : v)
                    if (!(x >= T(0)))
                        return std::string("every value must be >= 0");
                return std::string();
            }};
}

Rule<std::string> oneOf(std::vector<std::string> choices);

} // namespace rules

} // namespace flexgraph
