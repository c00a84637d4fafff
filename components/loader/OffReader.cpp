#include "components/loader/OffReader.h"

#include "components/loader/TextLines.h"
#include "framework/core/Text.h"

namespace flexgraph {

namespace {

/// The next non-blank line's words.
const std::vector<std::string_view>& nextRecord(TextLines& in, const std::string& what) {
    while (in.next())
        if (!in.words().empty())
            return in.words();
    in.fail("unexpected end of file: expected " + what);
}

long whole(const TextLines& in, std::string_view word, long lo, long hi, const std::string& what) {
    const auto v = text::parseInteger(word, lo, hi);
    if (!v)
        in.fail(what + " " + text::quoted(word) + " is not a whole number in [" + std::to_string(lo) + ", " +
                std::to_string(hi) + "]");
    return static_cast<long>(*v);
}

void readFace(const TextLines& in, const std::vector<std::string_view>& w, long points, LoadedMesh& mesh) {
    const long n = whole(in, w[0], 3, 4, "the vertex count of a face (triangles and quads are read)");
    if (w.size() < static_cast<std::size_t>(n) + 1)
        in.fail("a face of " + std::to_string(n) + " vertices lists " + std::to_string(w.size() - 1));
    Index v[4];
    for (long k = 0; k < n; ++k)
        v[k] = static_cast<Index>(whole(in, w[static_cast<std::size_t>(k) + 1], 0, points - 1, "vertex index"));
    for (std::size_t k = static_cast<std::size_t>(n) + 1; k < w.size(); ++k)
        in.number(w[k]); // a colour
    if (n == 3)
        mesh.triangles.push_back({v[0], v[1], v[2]});
    else
        mesh.quads.push_back({v[0], v[1], v[2], v[3]});
}

} // namespace

LoadedMesh readOff(const std::string& file) {
    TextLines in(file, '#');
    const auto& header = nextRecord(in, "'OFF'");
    if (header.size() != 1 || header[0] != "OFF")
        in.fail("not an OFF file: the first line must be 'OFF'");
    const auto& counts = nextRecord(in, "'vertices faces edges'");
    if (counts.size() != 3)
        in.fail("expected 'vertices faces edges'");
    const long points = whole(in, counts[0], 0, 2'000'000'000L, "the vertex count");
    const long faces = whole(in, counts[1], 0, 2'000'000'000L, "the face count");
    whole(in, counts[2], 0, 2'000'000'000L, "the edge count");
    LoadedMesh mesh;
    for (long i = 0; i < points; ++i) { // grows as read: the count is not allocated up front
        const auto& w = nextRecord(in, "'x y z' of vertex " + std::to_string(i));
        if (w.size() != 3)
            in.fail("expected 'x y z', got " + std::to_string(w.size()) + " values");
        mesh.points.emplace_back(in.number(w[0]), in.number(w[1]), in.number(w[2]));
    }
    for (long f = 0; f < faces; ++f)
        readFace(in, nextRecord(in, "face " + std::to_string(f)), points, mesh);
    while (in.next())
        if (!in.words().empty())
            in.fail("unexpected text after the " + std::to_string(faces) + " faces");
    return mesh;
}

} // namespace flexgraph
