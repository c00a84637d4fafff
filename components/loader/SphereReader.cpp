#include "components/loader/SphereReader.h"

#include <optional>

#include "components/loader/TextLines.h"
#include "framework/core/Text.h"

namespace flexgraph {

LoadedSpheres readSpheres(const std::string& file) {
    TextLines in(file, '#');
    if (!in.next() || in.words().empty() || in.words()[0] != "sph")
        in.fail("not a sphere file: the first line must be 'sph 1.0'");
    LoadedSpheres spheres;
    std::optional<long> declared;
    int declaredAt = 0;
    while (in.next()) {
        const auto& w = in.words();
        if (w.empty())
            continue;
        if (w[0] == "nums") {
            const auto n = w.size() == 2 ? text::parseInteger(w[1], 0, 2'000'000'000L) : std::nullopt;
            if (!n)
                in.fail("expected 'nums COUNT'");
            declared = static_cast<long>(*n);
            declaredAt = in.lineNumber();
        } else if (w[0] == "sphe") {
            if (w.size() != 6)
                in.fail("expected 'sphe INDEX X Y Z RADIUS', got " + std::to_string(w.size() - 1) + " values");
            if (!text::parseInteger(w[1], 0, 2'000'000'000L))
                in.fail("sphere index " + text::quoted(w[1]) + " is not a whole number");
            const double radius = in.number(w[5]);
            if (!(radius > 0))
                in.fail("sphere radius " + text::quoted(w[5]) + " must be > 0");
            spheres.centers.emplace_back(in.number(w[2]), in.number(w[3]), in.number(w[4]));
            spheres.radii.push_back(radius);
        } else
            in.fail("unknown sphere file statement " + text::quoted(w[0]) + " (sphe and nums are read)");
    }
    if (declared && *declared != static_cast<long>(spheres.centers.size()))
        in.failAt(declaredAt, "nums declares " + std::to_string(*declared) + " spheres but the file has " +
                                  std::to_string(spheres.centers.size()));
    return spheres;
}

} // namespace flexgraph
