#include "components/loader/TrianReader.h"

#include "components/loader/TextLines.h"
#include "framework/core/Text.h"

namespace flexgraph {

namespace {

/// The next non-blank line's words, which must be `count` of them.
const std::vector<std::string_view>& record(TextLines& in, std::size_t count, const std::string& form) {
    while (in.next())
        if (!in.words().empty()) {
            if (in.words().size() != count)
                in.fail("expected '" + form + "', got " + std::to_string(in.words().size()) + " values");
            return in.words();
        }
    in.fail("unexpected end of file: expected '" + form + "'");
}

long whole(TextLines& in, std::string_view word, long lo, long hi, const std::string& what) {
    const auto v = text::parseInteger(word, lo, hi);
    if (!v)
        in.fail(what + " " + text::quoted(word) + " is not a whole number in [" + std::to_string(lo) + ", " +
                std::to_string(hi) + "]");
    return static_cast<long>(*v);
}

} // namespace

LoadedTrian readTrian(const std::string& file) {
    TextLines in(file);
    LoadedTrian out;
    const long points = whole(in, record(in, 1, "POINT_COUNT")[0], 0, 2'000'000'000L, "the point count");
    for (long i = 0; i < points; ++i) { // grows as read: the count is not allocated up front
        const auto& w = record(in, 3, "x y z");
        out.mesh.points.emplace_back(in.number(w[0]), in.number(w[1]), in.number(w[2]));
    }
    const long triangles = whole(in, record(in, 1, "TRIANGLE_COUNT")[0], 0, 2'000'000'000L, "the triangle count");
    for (long t = 0; t < triangles; ++t) {
        const auto& w = record(in, 6, "a b c n0 n1 n2");
        Triangle v;
        long across[3];
        for (std::size_t k = 0; k < 3; ++k) {
            v[k] = static_cast<Index>(whole(in, w[k], 0, points - 1, "point index"));
            across[k] = whole(in, w[k + 3], -1, triangles - 1, "neighbour triangle");
        }
        out.mesh.triangles.push_back(v);
        const Edge opposite[3] = {{v[1], v[2]}, {v[2], v[0]}, {v[0], v[1]}};
        bool border = false;
        for (std::size_t k = 0; k < 3; ++k)
            if (across[k] == -1) {
                out.borderEdges.push_back(opposite[k]);
                border = true;
            }
        if (border)
            out.borderTriangles.push_back(static_cast<Index>(t));
    }
    while (in.next())
        if (!in.words().empty())
            in.fail("unexpected text after the " + std::to_string(triangles) + " triangles");
    return out;
}

} // namespace flexgraph
