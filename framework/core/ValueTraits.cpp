#include "framework/core/ValueTraits.h"

namespace flexgraph {

namespace parsenotes {

namespace {
struct QuaternionNotes {
    int count = 0;
    double farthest = 1.0;
};
thread_local QuaternionNotes quaternions;
} // namespace

void quaternionNormalised(double norm) {
    if (quaternions.count++ == 0 || std::abs(norm - 1.0) > std::abs(quaternions.farthest - 1.0))
        quaternions.farthest = norm;
}

std::vector<std::string> take() {
    std::vector<std::string> notes;
    if (quaternions.count > 0)
        notes.push_back((quaternions.count == 1 ? std::string("a quaternion of norm ")
                                                : std::to_string(quaternions.count) + " quaternions, norm up to ") +
                        text::formatDouble(quaternions.farthest) +
                        ", normalised to unit norm (flexgraph accepts orientations within 1e-2 of unit norm)");
    quaternions = {};
    return notes;
}

} // namespace parsenotes

namespace detail {

std::string quoteToken(std::string_view token) {
    return text::quoted(token);
}

double parseNumber(std::string_view token) {
    if (const auto v = text::parseDouble(token))
        return *v;
    throw ParseError("bad number " + quoteToken(token));
}

std::int64_t parseIntegerToken(std::string_view token, std::int64_t lo, std::int64_t hi) {
    if (const auto v = text::parseInteger(token, lo, hi))
        return *v;
    throw ParseError("bad integer " + quoteToken(token) + " (expected " + std::to_string(lo) + " to " +
                     std::to_string(hi) + ")");
}

void Tuple<Vec2>::print(const Vec2& t, std::string& out) {
    text::appendDouble(out, t[0]);
    out += ' ';
    text::appendDouble(out, t[1]);
}

void Tuple<Vec3>::print(const Vec3& t, std::string& out) {
    for (int i = 0; i < 3; ++i) {
        if (i)
            out += ' ';
        text::appendDouble(out, t[i]);
    }
}

void Tuple<Vec6>::print(const Vec6& t, std::string& out) {
    for (int i = 0; i < 6; ++i) {
        if (i)
            out += ' ';
        text::appendDouble(out, t[i]);
    }
}

void Tuple<Rigid3>::set(Rigid3& t, int i, std::string_view tok) {
    const double v = parseNumber(tok);
    if (i < 3)
        t.center[i] = v;
    else
        t.orientation.coeffs()[i - 3] = v; // Eigen stores (x, y, z, w), as SOFA writes
}

void Tuple<Rigid3>::print(const Rigid3& t, std::string& out) {
    for (int i = 0; i < 3; ++i) {
        if (i)
            out += ' ';
        text::appendDouble(out, t.center[i]);
    }
    for (int i = 0; i < 4; ++i) {
        out += ' ';
        text::appendDouble(out, t.orientation.coeffs()[i]);
    }
}

void Tuple<Rigid3>::finish(Rigid3& t) {
    const double n = t.orientation.norm();
    if (!(std::abs(n - 1.0) <= maxQuaternionNormError))
        throw ParseError("quaternion (qx qy qz qw) has norm " + text::formatDouble(n) +
                         "; a Rigid3 orientation must be a unit quaternion (within 1e-2: those are normalised)");
    // A unit quaternion printed with 10 or more significant digits is off by
    // at most ~1e-10 (the paper's scenes: 4e-12); anything more is worth a notice.
    if (std::abs(n - 1.0) > 1e-9)
        parsenotes::quaternionNormalised(n);
    t.orientation.normalize();
}

void Tuple<Rigid2>::print(const Rigid2& t, std::string& out) {
    text::appendDouble(out, t.center.x());
    out += ' ';
    text::appendDouble(out, t.center.y());
    out += ' ';
    text::appendDouble(out, t.angle);
}

} // namespace detail

double ValueTraits<double>::parse(std::string_view s) {
    const auto toks = text::tokens(s);
    if (toks.size() != 1)
        throw ParseError("expected one number, got " + std::to_string(toks.size()) + " values");
    return detail::parseNumber(toks[0]);
}

int ValueTraits<int>::parse(std::string_view s) {
    const auto toks = text::tokens(s);
    if (toks.size() != 1)
        throw ParseError("expected one integer, got " + std::to_string(toks.size()) + " values");
    return static_cast<int>(
        detail::parseIntegerToken(toks[0], std::numeric_limits<int>::min(), std::numeric_limits<int>::max()));
}

unsigned ValueTraits<unsigned>::parse(std::string_view s) {
    const auto toks = text::tokens(s);
    if (toks.size() != 1)
        throw ParseError("expected one integer, got " + std::to_string(toks.size()) + " values");
    return static_cast<unsigned>(detail::parseIntegerToken(toks[0], 0, std::numeric_limits<unsigned>::max()));
}

bool ValueTraits<bool>::parse(std::string_view s) {
    const std::string_view t = text::trim(s);
    if (const auto v = text::parseBool(t))
        return *v;
    throw ParseError("bad boolean " + detail::quoteToken(t) + " (expected 0/1 or true/false)");
}

FilePath ValueTraits<FilePath>::parse(std::string_view s) {
    const std::string_view t = text::trim(s);
    if (t.empty())
        throw ParseError("empty file path");
    return FilePath{std::string(t)};
}

void ValueTraits<RigidMass>::print(const RigidMass& v, std::string& out) {
    text::appendDouble(out, v.mass);
    out += " 1 ["; // volume, kept for SOFA's format
    for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) {
            if (r + c > 0)
                out += c == 0 ? ',' : ' ';
            text::appendDouble(out, v.inertia(r, c));
        }
    out += ']';
}

RigidMass ValueTraits<RigidMass>::parse(std::string_view s) {
    // SOFA's Rigid3dMass text is "mass volume [I00 I01 I02,I10 ...]" (row
    // major); the inertia is per unit mass there, as here: the tensor is mass * I.
    std::string plain(s);
    for (char& c : plain)
        if (c == '[' || c == ']')
            c = ' ';
    const auto toks = text::tokens(plain);
    RigidMass m;
    if (toks.size() == 1) {
        m.mass = detail::parseNumber(toks[0]);
    } else if (toks.size() == 11) {
        m.mass = detail::parseNumber(toks[0]);
        detail::parseNumber(toks[1]); // volume: validated, not used by the dynamics
        for (int k = 0; k < 9; ++k)
            m.inertia(k / 3, k % 3) = detail::parseNumber(toks[2 + k]);
        if (!m.inertia.isApprox(m.inertia.transpose(), 1e-9))
            throw ParseError("the inertia matrix of a RigidMass must be symmetric");
    } else {
        throw ParseError("expected 'mass' or 'mass volume I00 I01 I02 I10 I11 I12 I20 I21 I22', got " +
                         std::to_string(toks.size()) + " values");
    }
    if (!(m.mass > 0))
        throw ParseError("a rigid mass must be positive");
    return m;
}

void ValueTraits<std::vector<std::string>>::print(const std::vector<std::string>& v, std::string& out) {
    for (std::size_t i = 0; i < v.size(); ++i) {
        if (i)
            out += ' ';
        out += v[i];
    }
}

std::vector<std::string> ValueTraits<std::vector<std::string>>::parse(std::string_view s) {
    std::vector<std::string> out;
    for (const std::string_view t : text::tokens(s))
        out.emplace_back(t);
    return out;
}

void ValueTraits<std::vector<Index>>::print(const std::vector<Index>& v, std::string& out) {
    for (std::size_t i = 0; i < v.size(); ++i) {
        if (i)
            out += ' ';
        out += std::to_string(v[i]);
    }
}

namespace {

thread_local IndexRangeBudget* currentBudget = nullptr;

constexpr std::int64_t maxIndex = std::numeric_limits<Index>::max() - 1;
// Ranges let a few characters stand for many indices: one list holds at most this many.
constexpr std::size_t maxIndexCount = 10'000'000;

/// Appends SOFA's range "A-B" (A..B inclusive) or "A-B-step"; `dash` is the first separator.
void appendRange(std::string_view t, std::size_t dash, std::vector<Index>& out) {
    const std::size_t dash2 = t.find('-', dash + 2);
    std::int64_t a = 0, b = 0, step = 1;
    try {
        a = detail::parseIntegerToken(t.substr(0, dash), 0, maxIndex);
        const std::size_t bEnd = dash2 == std::string_view::npos ? t.size() : dash2;
        b = detail::parseIntegerToken(t.substr(dash + 1, bEnd - dash - 1), 0, maxIndex);
        if (dash2 != std::string_view::npos)
            step = detail::parseIntegerToken(t.substr(dash2 + 1), -maxIndex, maxIndex);
    } catch (const ParseError& e) {
        throw ParseError("bad index range " + detail::quoteToken(t) + " (expected A-B or A-B-step): " + e.what());
    }
    if (step == 0)
        throw ParseError("index range " + detail::quoteToken(t) + " has a zero step");
    step = (b >= a) == (step > 0) ? step : -step;
    const auto count = static_cast<std::size_t>((b > a ? b - a : a - b) / (step > 0 ? step : -step)) + 1;
    if (count > maxIndexCount - out.size())
        throw ParseError("index range " + detail::quoteToken(t) + " makes the list longer than " +
                         std::to_string(maxIndexCount) + " indices");
    IndexRangeBudget::spend(count, t);
    for (std::int64_t i = a; step > 0 ? i <= b : i >= b; i += step)
        out.push_back(static_cast<Index>(i));
}

} // namespace

IndexRangeBudget::IndexRangeBudget(std::size_t total)
    : left_(total)
    , total_(total)
    , previous_(currentBudget) {
    currentBudget = this;
}

IndexRangeBudget::~IndexRangeBudget() {
    currentBudget = previous_;
}

void IndexRangeBudget::spend(std::size_t n, std::string_view range) {
    IndexRangeBudget* b = currentBudget;
    if (b == nullptr)
        return;
    if (n > b->left_)
        throw ParseError("index range " + detail::quoteToken(range) +
                         ": the ranges of this scene expand to more than " + std::to_string(b->total_) +
                         " indices in all");
    b->left_ -= n;
}

std::vector<Index> ValueTraits<std::vector<Index>>::parse(std::string_view s) {
    // SOFA also reads ranges: "A-B" is A..B inclusive, "A-B-step" with a step.
    std::vector<Index> out;
    for (const std::string_view t : text::tokens(s)) {
        const std::size_t dash = t.find('-', 1);
        if (dash != std::string_view::npos)
            appendRange(t, dash, out);
        else if (out.size() < maxIndexCount)
            out.push_back(static_cast<Index>(detail::parseIntegerToken(t, 0, maxIndex)));
        else
            throw ParseError("more than " + std::to_string(maxIndexCount) + " indices in one list");
    }
    return out;
}

void ValueTraits<Rigid2Mass>::print(const Rigid2Mass& v, std::string& out) {
    text::appendDouble(out, v.mass);
    out += " 1 "; // volume, kept for SOFA's format
    text::appendDouble(out, v.inertia);
}

Rigid2Mass ValueTraits<Rigid2Mass>::parse(std::string_view s) {
    // SOFA's Rigid2dMass text is "mass volume inertia", the inertia per unit mass.
    const auto toks = text::tokens(s);
    Rigid2Mass m;
    if (toks.size() == 1) {
        m.mass = detail::parseNumber(toks[0]);
    } else if (toks.size() == 3) {
        m.mass = detail::parseNumber(toks[0]);
        detail::parseNumber(toks[1]); // volume: validated, not used by the dynamics
        m.inertia = detail::parseNumber(toks[2]);
        if (!(m.inertia > 0))
            throw ParseError("the inertia of a Rigid2Mass must be positive");
    } else {
        throw ParseError("expected 'mass' or 'mass volume inertia', got " + std::to_string(toks.size()) + " values");
    }
    if (!(m.mass > 0))
        throw ParseError("a rigid mass must be positive");
    return m;
}

} // namespace flexgraph
