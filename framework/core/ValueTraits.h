#pragma once
/// Text form of every Data field type. Each type has a name for `flexgraph doc`,
/// a printer and a strict parser; the parser throws ParseError with a message
/// that says what was expected. Lists are SOFA's flat, white-space separated
/// numbers: a list of Vec3 is "x0 y0 z0 x1 y1 z1 ...".

#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

#include "framework/core/Text.h"
#include "framework/math/Types.h"

namespace flexgraph {

/// A bad value in a scene: what was wrong, without the location (added by the caller).
class ParseError : public std::invalid_argument {
public:
    using std::invalid_argument::invalid_argument;
};

/// What parsing accepted by repairing it, for the loader's notices: Rigid3
/// orientations within 1e-2 of unit norm are normalised (SOFA normalises any
/// silently; farther ones are errors). Per thread; the loader takes the notes
/// after each field it parses.
namespace parsenotes {
/// Records that a quaternion of norm `norm` was normalised.
void quaternionNormalised(double norm);
/// The notes since the last call, as messages (e.g. "2 quaternions normalised
/// (norm 0.995 the farthest from 1)"), and forgets them.
std::vector<std::string> take();
} // namespace parsenotes

/// A path to a file, as written; components resolve it against the scene file's folder.
struct FilePath {
    std::string text;
    bool operator==(const FilePath&) const = default;
};

template <class T>
struct ValueTraits; // specialised below for each field type

/// While one exists (the loader makes one per scene), index ranges such as
/// "0-9999999" may expand to at most `total` indices in all, so that a few
/// bytes of scene cannot demand gigabytes. Not thread-shared: one per thread.
class IndexRangeBudget {
public:
    explicit IndexRangeBudget(std::size_t total);
    ~IndexRangeBudget();
    IndexRangeBudget(const IndexRangeBudget&) = delete;
    IndexRangeBudget& operator=(const IndexRangeBudget&) = delete;
    /// Takes n indices from the current budget, if any; throws ParseError when it runs out.
    static void spend(std::size_t n, std::string_view range);

private:
    std::size_t left_;
    std::size_t total_;
    IndexRangeBudget* previous_;
};

namespace detail {

double parseNumber(std::string_view token);
std::int64_t parseIntegerToken(std::string_view token, std::int64_t lo, std::int64_t hi);
std::string quoteToken(std::string_view token);

/// Fixed-size numeric tuples (Vec3, Edge, Rigid3, ...) are read as N numbers.
template <class T>
struct Tuple;

template <>
struct Tuple<double> {
    static constexpr int size = 1;
    static constexpr const char* name = "scalar";
    static void set(double& t, int, std::string_view tok) { t = parseNumber(tok); }
    static void print(const double& t, std::string& out) { text::appendDouble(out, t); }
    static void finish(double&) {}
};

template <>
struct Tuple<Vec1> {
    static constexpr int size = 1;
    static constexpr const char* name = "Vec1";
    static void set(Vec1& t, int, std::string_view tok) { t[0] = parseNumber(tok); }
    static void print(const Vec1& t, std::string& out) { text::appendDouble(out, t[0]); }
    static void finish(Vec1&) {}
};

template <>
struct Tuple<Vec2> {
    static constexpr int size = 2;
    static constexpr const char* name = "Vec2";
    static void set(Vec2& t, int i, std::string_view tok) { t[i] = parseNumber(tok); }
    static void print(const Vec2& t, std::string& out);
    static void finish(Vec2&) {}
};

template <>
struct Tuple<Vec3> {
    static constexpr int size = 3;
    static constexpr const char* name = "Vec3";
    static void set(Vec3& t, int i, std::string_view tok) { t[i] = parseNumber(tok); }
    static void print(const Vec3& t, std::string& out);
    static void finish(Vec3&) {}
};

template <>
struct Tuple<Vec6> {
    static constexpr int size = 6;
    static constexpr const char* name = "Vec6";
    static void set(Vec6& t, int i, std::string_view tok) { t[i] = parseNumber(tok); }
    static void print(const Vec6& t, std::string& out);
    static void finish(Vec6&) {}
};

template <>
struct Tuple<Rigid3> {
    static constexpr int size = 7;
    static constexpr const char* name = "Rigid3";
    static void set(Rigid3& t, int i, std::string_view tok);
    static void print(const Rigid3& t, std::string& out);
    /// How far from 1 a quaternion's norm may be: closer ones are normalised
    /// (with a note, parsenotes), farther ones are refused.
    static constexpr double maxQuaternionNormError = 1e-2;
    /// Normalises a quaternion written to a few digits; rejects one that is far from unit.
    static void finish(Rigid3& t);
};

template <>
struct Tuple<Rigid2> {
    static constexpr int size = 3;
    static constexpr const char* name = "Rigid2";
    static void set(Rigid2& t, int i, std::string_view tok) {
        const double v = parseNumber(tok);
        if (i < 2)
            t.center[i] = v;
        else
            t.angle = v;
    }
    static void print(const Rigid2& t, std::string& out);
    static void finish(Rigid2&) {}
};

template <std::size_t N>
struct Tuple<std::array<Index, N>> {
    static constexpr int size = static_cast<int>(N);
    static constexpr const char* name = N == 2 ? "Edge" : N == 3 ? "Triangle" : N == 4 ? "Quad/Tetra" : "Hexa";
    static void set(std::array<Index, N>& t, int i, std::string_view tok) {
        t[i] = static_cast<Index>(parseIntegerToken(tok, 0, std::numeric_limits<Index>::max() - 1));
    }
    static void print(const std::array<Index, N>& t, std::string& out) {
        for (std::size_t i = 0; i < N; ++i) {
            if (i)
                out += ' ';
            out += std::to_string(t[i]);
        }
    }
    static void finish(std::array<Index, N>&) {}
};

template <std::size_t N>
struct Tuple<std::array<double, N>> {
    static constexpr int size = static_cast<int>(N);
    static constexpr const char* name = "numbers";
    static void set(std::array<double, N>& t, int i, std::string_view tok) { t[i] = parseNumber(tok); }
    static void print(const std::array<double, N>& t, std::string& out) {
        for (std::size_t i = 0; i < N; ++i) {
            if (i)
                out += ' ';
            text::appendDouble(out, t[i]);
        }
    }
    static void finish(std::array<double, N>&) {}
};

template <class T, class = void>
struct IsTuple : std::false_type {};
template <class T>
struct IsTuple<T, std::void_t<decltype(Tuple<T>::size)>> : std::true_type {};

template <class T>
T parseTuple(std::string_view s) {
    const auto toks = text::tokens(s);
    if (static_cast<int>(toks.size()) != Tuple<T>::size)
        throw ParseError("expected " + std::to_string(Tuple<T>::size) + " numbers (" + Tuple<T>::name + "), got " +
                         std::to_string(toks.size()));
    T t{};
    for (int i = 0; i < Tuple<T>::size; ++i)
        Tuple<T>::set(t, i, toks[i]);
    Tuple<T>::finish(t);
    return t;
}

} // namespace detail

template <>
struct ValueTraits<double> {
    static std::string typeName() { return "double"; }
    static void print(double v, std::string& out) { text::appendDouble(out, v); }
    static double parse(std::string_view s);
};

template <>
struct ValueTraits<int> {
    static std::string typeName() { return "int"; }
    static void print(int v, std::string& out) { out += std::to_string(v); }
    static int parse(std::string_view s);
};

template <>
struct ValueTraits<unsigned> {
    static std::string typeName() { return "unsigned"; }
    static void print(unsigned v, std::string& out) { out += std::to_string(v); }
    static unsigned parse(std::string_view s);
};

template <>
struct ValueTraits<bool> {
    static std::string typeName() { return "bool"; }
    static void print(bool v, std::string& out) { out += v ? "1" : "0"; }
    static bool parse(std::string_view s);
};

template <>
struct ValueTraits<std::string> {
    static std::string typeName() { return "string"; }
    static void print(const std::string& v, std::string& out) { out += v; }
    static std::string parse(std::string_view s) { return std::string(s); }
};

template <>
struct ValueTraits<FilePath> {
    static std::string typeName() { return "file path"; }
    static void print(const FilePath& v, std::string& out) { out += v.text; }
    static FilePath parse(std::string_view s);
};

template <>
struct ValueTraits<RigidMass> {
    static std::string typeName() { return "RigidMass (mass volume I00 I01 ... I22, or mass)"; }
    static void print(const RigidMass& v, std::string& out);
    static RigidMass parse(std::string_view s);
};

template <>
struct ValueTraits<Rigid2Mass> {
    static std::string typeName() { return "Rigid2Mass (mass volume inertia, or mass)"; }
    static void print(const Rigid2Mass& v, std::string& out);
    static Rigid2Mass parse(std::string_view s);
};

template <>
struct ValueTraits<std::vector<std::string>> {
    static std::string typeName() { return "list of words"; }
    static void print(const std::vector<std::string>& v, std::string& out);
    static std::vector<std::string> parse(std::string_view s);
};

template <>
struct ValueTraits<std::vector<Index>> {
    static std::string typeName() { return "list of indices"; }
    static void print(const std::vector<Index>& v, std::string& out);
    static std::vector<Index> parse(std::string_view s);
};

/// Single tuples: Vec3, Rigid3, Edge, ...
template <class T>
requires detail::IsTuple<T>::value &&(!std::is_same_v<T, double>)struct ValueTraits<T> {
    static std::string typeName() { return detail::Tuple<T>::name; }
    static void print(const T& v, std::string& out) { detail::Tuple<T>::print(v, out); }
    static T parse(std::string_view s) { return detail::parseTuple<T>(s); }
};

/// Lists of tuples: "x0 y0 z0 x1 y1 z1 ..." for std::vector<Vec3>.
template <class T>
requires detail::IsTuple<T>::value struct ValueTraits<std::vector<T>> {
    static std::string typeName() { return std::string("list of ") + detail::Tuple<T>::name; }
    static void print(const std::vector<T>& v, std::string& out) {
        for (std::size_t i = 0; i < v.size(); ++i) {
            if (i)
                out += ' ';
            detail::Tuple<T>::print(v[i], out);
        }
    }
    static std::vector<T> parse(std::string_view s) {
        const auto toks = text::tokens(s);
        constexpr std::size_t n = detail::Tuple<T>::size;
        if (toks.size() % n != 0)
            throw ParseError("expected a multiple of " + std::to_string(n) + " numbers (list of " +
                             detail::Tuple<T>::name + "), got " + std::to_string(toks.size()));
        std::vector<T> out(toks.size() / n);
        for (std::size_t k = 0; k < out.size(); ++k) {
            for (std::size_t i = 0; i < n; ++i) {
                try {
                    detail::Tuple<T>::set(out[k], static_cast<int>(i), toks[k * n + i]);
                } catch (const ParseError& e) {
                    throw ParseError(std::string(e.what()) + " (item " + std::to_string(k) + ")");
                }
            }
            detail::Tuple<T>::finish(out[k]);
        }
        return out;
    }
};

template <class T>
std::string printValue(const T& v) {
    std::string s;
    ValueTraits<T>::print(v, s);
    return s;
}

} // namespace flexgraph
