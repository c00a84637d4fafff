#include "components/trajectory/TrajectoryFile.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <optional>
#include <set>
#include <sstream>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "framework/core/Text.h"
#include "framework/io/AtomicFile.h"
#include "framework/io/InputFile.h"

namespace flexgraph {

namespace {

using Json = nlohmann::json;

constexpr const char* formatTag = "flexgraph-trajectory";
constexpr int formatVersion = 1;
const std::string csvHeaderVec3 = "hand,time,x,y,z";
const std::string csvHeaderRigid3 = "hand,time,x,y,z,qx,qy,qz,qw";

std::string extensionOf(const std::string& path) {
    return text::toLower(std::filesystem::path(path).extension().string());
}

/// True when `s` is well-formed UTF-8, as JSON strings must be (the JSON
/// library's own check, so that the writer cannot fail on a name the reader took).
bool validUtf8(std::string_view s) {
    try {
        (void)Json(std::string(s)).dump();
        return true;
    } catch (const Json::type_error&) {
        return false;
    }
}

/// What is wrong with a hand's name, or "" (the writer could not write it back).
std::string handNameProblem(std::string_view name) {
    if (name.empty())
        return "the hand name is empty";
    if (name.find_first_of(",\"\n\r") != std::string_view::npos || text::trim(name) != name)
        return "the hand name '" + std::string(name) + "' has a comma, a quote, a line break or surrounding spaces";
    if (!validUtf8(name))
        return "the hand name '" + std::string(name) + "' is not valid UTF-8";
    return {};
}

/// Checks names and keyframes of hands about to be written or just read; "" when fine.
std::string handsProblem(const std::vector<Keyframes>& hands) {
    std::set<std::string> names;
    for (std::size_t h = 0; h < hands.size(); ++h) {
        const Keyframes& k = hands[h];
        if (const std::string p = handNameProblem(k.hand); !p.empty())
            return "hand " + std::to_string(h) + ": " + p;
        if (!names.insert(k.hand).second)
            return "two hands are named '" + k.hand + "'";
        if (const std::string p = keyframeProblem(k); !p.empty())
            return "hand '" + k.hand + "': " + p;
    }
    return {};
}

// ---- JSON -------------------------------------------------------------------

[[noreturn]] void jsonFail(const std::string& name, const std::string& pointer, const std::string& what) {
    throw TrajectoryFileError(name + ": " + (pointer.empty() ? "/" : pointer) + ": " + what);
}

/// Line and column of a byte offset, for syntax errors.
std::string lineColumn(const std::string& content, std::size_t byte) {
    int line = 1, column = 1;
    for (std::size_t i = 0; i + 1 < byte && i < content.size(); ++i, ++column)
        if (content[i] == '\n')
            line++, column = 0;
    return std::to_string(line) + ":" + std::to_string(column);
}

const Json& member(const Json& object, const char* key, const std::string& name, const std::string& at) {
    const auto it = object.find(key);
    if (it == object.end())
        jsonFail(name, at, std::string("missing \"") + key + "\"");
    return *it;
}

void rejectUnknownKeys(const Json& object, const std::set<std::string>& known, const std::string& name,
                       const std::string& at) {
    for (const auto& [key, value] : object.items())
        if (!known.count(key)) {
            const std::vector<std::string> candidates(known.begin(), known.end());
            jsonFail(name, at + "/" + key, "unknown key \"" + key + "\"" + text::suggestion(key, candidates));
        }
}

double number(const Json& value, const std::string& name, const std::string& at) {
    if (!value.is_number())
        jsonFail(name, at, "expected a number, got " + std::string(value.type_name()));
    return value.get<double>();
}

Rigid3 jsonPose(const Json& value, StateKind kind, const std::string& name, const std::string& at) {
    const std::size_t n = kind == StateKind::Vec3 ? 3 : 7;
    if (!value.is_array() || value.size() != n)
        jsonFail(name, at,
                 std::string("expected ") + (n == 3 ? "[x, y, z]" : "[x, y, z, qx, qy, qz, qw]") + " for a " +
                     kindName(kind) + " hand");
    Rigid3 pose;
    for (std::size_t i = 0; i < 3; ++i)
        pose.center[static_cast<int>(i)] = number(value[i], name, at + "/" + std::to_string(i));
    if (n == 7) {
        for (std::size_t i = 0; i < 4; ++i)
            pose.orientation.coeffs()[static_cast<int>(i)] =
                number(value[3 + i], name, at + "/" + std::to_string(3 + i));
        if (std::abs(pose.orientation.norm() - 1.0) > 1e-3)
            jsonFail(name, at,
                     "quaternion has norm " + text::formatDouble(pose.orientation.norm()) +
                         "; an orientation must be a unit quaternion");
    }
    return pose;
}

Keyframes jsonHand(const Json& hand, const std::string& name, const std::string& at) {
    if (!hand.is_object())
        jsonFail(name, at, "expected an object {\"name\", \"template\", \"times\", \"positions\"}");
    rejectUnknownKeys(hand, {"name", "template", "times", "positions"}, name, at);
    Keyframes k;
    const Json& handName = member(hand, "name", name, at);
    if (!handName.is_string())
        jsonFail(name, at + "/name", "expected a string");
    k.hand = handName.get<std::string>();
    if (const std::string p = handNameProblem(k.hand); !p.empty())
        jsonFail(name, at + "/name", p);
    const Json& tmpl = member(hand, "template", name, at);
    if (tmpl != Vec3Types::name && tmpl != Rigid3Types::name)
        jsonFail(name, at + "/template", "expected \"Vec3d\" or \"Rigid3d\", got " + tmpl.dump());
    k.kind = tmpl == Vec3Types::name ? StateKind::Vec3 : StateKind::Rigid3;
    const Json& times = member(hand, "times", name, at);
    const Json& positions = member(hand, "positions", name, at);
    if (!times.is_array() || !positions.is_array())
        jsonFail(name, at + (times.is_array() ? "/positions" : "/times"), "expected an array");
    if (times.size() != positions.size())
        jsonFail(name, at,
                 std::to_string(times.size()) + " times but " + std::to_string(positions.size()) +
                     " positions; give one position per time");
    for (std::size_t i = 0; i < times.size(); ++i) {
        const std::string ti = at + "/times/" + std::to_string(i);
        k.times.push_back(number(times[i], name, ti));
        if (i > 0 && !(k.times[i] > k.times[i - 1]))
            jsonFail(name, ti,
                     "times must increase: " + text::formatDouble(k.times[i]) + " follows " +
                         text::formatDouble(k.times[i - 1]));
        k.poses.push_back(jsonPose(positions[i], k.kind, name, at + "/positions/" + std::to_string(i)));
    }
    if (const std::string p = keyframeProblem(k); !p.empty())
        jsonFail(name, at, p);
    return k;
}

void appendJsonNumbers(std::string& out, const double* v, int n) {
    out += '[';
    for (int i = 0; i < n; ++i) {
        if (i)
            out += ", ";
        text::appendDouble(out, v[i]);
    }
    out += ']';
}

// ---- CSV --------------------------------------------------------------------

[[noreturn]] void csvFail(const std::string& name, int line, const std::string& what) {
    throw TrajectoryFileError(name + ":" + std::to_string(line) + ": " + what);
}

std::vector<std::string_view> splitCommas(std::string_view row) {
    std::vector<std::string_view> cells;
    std::size_t start = 0;
    for (std::size_t i = 0; i <= row.size(); ++i)
        if (i == row.size() || row[i] == ',') {
            cells.push_back(text::trim(row.substr(start, i - start)));
            start = i + 1;
        }
    return cells;
}

/// Adds one data row to its hand (hands keep the order of their first row).
void csvRow(std::vector<Keyframes>& hands, StateKind kind, std::string_view row, const std::string& name, int line) {
    const std::vector<std::string_view> cells = splitCommas(row);
    const std::size_t expected = kind == StateKind::Vec3 ? 5 : 9;
    if (cells.size() != expected)
        csvFail(name, line,
                std::to_string(cells.size()) + " columns, expected " + std::to_string(expected) + " (" +
                    (kind == StateKind::Vec3 ? csvHeaderVec3 : csvHeaderRigid3) + ")");
    if (const std::string p = handNameProblem(cells[0]); !p.empty())
        csvFail(name, line, p);
    double v[8];
    for (std::size_t c = 1; c < cells.size(); ++c) {
        const auto x = text::parseDouble(cells[c]);
        if (!x)
            csvFail(name, line,
                    "column " + std::to_string(c + 1) + ": '" + std::string(cells[c]) + "' is not a finite number");
        v[c - 1] = *x;
    }
    auto it = std::find_if(hands.begin(), hands.end(), [&](const Keyframes& k) { return k.hand == cells[0]; });
    if (it == hands.end())
        it = hands.insert(hands.end(), Keyframes{std::string(cells[0]), kind, {}, {}});
    if (!it->times.empty() && !(v[0] > it->times.back()))
        csvFail(name, line,
                "times of hand '" + it->hand + "' must increase: " + text::formatDouble(v[0]) + " follows " +
                    text::formatDouble(it->times.back()));
    Rigid3 pose;
    pose.center = Vec3(v[1], v[2], v[3]);
    if (kind == StateKind::Rigid3) {
        pose.orientation.coeffs() << v[4], v[5], v[6], v[7];
        if (std::abs(pose.orientation.norm() - 1.0) > 1e-3)
            csvFail(name, line,
                    "quaternion has norm " + text::formatDouble(pose.orientation.norm()) +
                        "; an orientation must be a unit quaternion");
    }
    it->times.push_back(v[0]);
    it->poses.push_back(pose);
}

} // namespace

std::vector<Keyframes> parseTrajectoryJson(const std::string& content, const std::string& name) {
    Json doc;
    try {
        doc = Json::parse(content);
    } catch (const Json::parse_error& e) {
        std::string what = e.what();
        if (const std::size_t colon = what.find(": "); colon != std::string::npos)
            what.erase(0, colon + 2); // drop "[json.exception.parse_error.101] parse error at line L, column C"
        throw TrajectoryFileError(name + ":" + lineColumn(content, e.byte) + ": invalid JSON: " + what);
    } catch (const Json::exception& e) { // a number too large for a double
        std::string what = e.what();
        what.erase(0, what.find("] ") == std::string::npos ? 0 : what.find("] ") + 2);
        throw TrajectoryFileError(name + ": invalid JSON: " + what);
    }
    if (!doc.is_object())
        jsonFail(name, "", "expected an object {\"format\", \"version\", \"hands\"}");
    rejectUnknownKeys(doc, {"format", "version", "hands"}, name, "");
    if (member(doc, "format", name, "") != formatTag)
        jsonFail(name, "/format", std::string("expected \"") + formatTag + "\"");
    if (member(doc, "version", name, "") != formatVersion)
        jsonFail(name, "/version",
                 "unsupported version " + doc["version"].dump() + "; this build reads version " +
                     std::to_string(formatVersion));
    const Json& list = member(doc, "hands", name, "");
    if (!list.is_array() || list.empty())
        jsonFail(name, "/hands", "expected a non-empty array of hands");
    std::vector<Keyframes> hands;
    std::set<std::string> names;
    for (std::size_t h = 0; h < list.size(); ++h) {
        const std::string at = "/hands/" + std::to_string(h);
        hands.push_back(jsonHand(list[h], name, at));
        if (!names.insert(hands.back().hand).second)
            jsonFail(name, at + "/name", "another hand is named '" + hands.back().hand + "'");
    }
    return hands;
}

std::vector<Keyframes> parseTrajectoryCsv(const std::string& content, const std::string& name) {
    std::istringstream in(content);
    std::string row;
    std::vector<Keyframes> hands;
    std::optional<StateKind> kind;
    for (int line = 1; std::getline(in, row); ++line) {
        if (!row.empty() && row.back() == '\r')
            row.pop_back();
        const std::string_view r = text::trim(row);
        if (r.empty() || r.front() == '#')
            continue;
        if (kind) {
            csvRow(hands, *kind, r, name, line);
            continue;
        }
        std::string header(r);
        std::erase(header, ' ');
        if (header != csvHeaderVec3 && header != csvHeaderRigid3)
            csvFail(name, line,
                    "expected the header '" + csvHeaderVec3 + "' (Vec3d hands) or '" + csvHeaderRigid3 +
                        "' (Rigid3d hands), got '" + std::string(r) + "'");
        kind = header == csvHeaderVec3 ? StateKind::Vec3 : StateKind::Rigid3;
    }
    if (!kind)
        csvFail(name, 1, "no header: the file is empty");
    if (hands.empty())
        csvFail(name, 1, "no keyframes after the header");
    return hands;
}

std::vector<Keyframes> readTrajectoryFile(const std::string& path) {
    const std::string ext = extensionOf(path);
    if (ext != ".json" && ext != ".csv")
        throw TrajectoryFileError(path + ": unknown trajectory file type '" + ext + "'; use .json or .csv");
    try {
        requireRegularFile(path, "trajectory file");
    } catch (const std::runtime_error& e) {
        throw TrajectoryFileError(e.what());
    }
    std::ifstream in(path, std::ios::binary);
    if (!in)
        throw TrajectoryFileError(path + ": cannot open the trajectory file (not readable)");
    std::ostringstream buffer;
    buffer << in.rdbuf();
    return ext == ".json" ? parseTrajectoryJson(buffer.str(), path) : parseTrajectoryCsv(buffer.str(), path);
}

std::string formatTrajectoryJson(const std::vector<Keyframes>& hands) {
    if (const std::string p = handsProblem(hands); !p.empty())
        throw std::invalid_argument(p);
    std::string out = std::string("{\n  \"format\": \"") + formatTag +
                      "\",\n  \"version\": " + std::to_string(formatVersion) + ",\n  \"hands\": [";
    for (std::size_t h = 0; h < hands.size(); ++h) {
        const Keyframes& k = hands[h];
        out += (h ? ",\n" : "\n") + std::string("    {\n      \"name\": ") + Json(k.hand).dump() +
               ",\n      \"template\": \"" + kindName(k.kind) + "\",\n      \"times\": ";
        appendJsonNumbers(out, k.times.data(), static_cast<int>(k.times.size()));
        out += ",\n      \"positions\": [";
        for (std::size_t i = 0; i < k.poses.size(); ++i) {
            double q[7];
            Rigid3Types::write(k.poses[i], q);
            out += (i ? ",\n        " : "\n        ");
            appendJsonNumbers(out, q, k.kind == StateKind::Vec3 ? 3 : 7);
        }
        out += "\n      ]\n    }";
    }
    return out + "\n  ]\n}\n";
}

std::string formatTrajectoryCsv(const std::vector<Keyframes>& hands) {
    if (const std::string p = handsProblem(hands); !p.empty())
        throw std::invalid_argument(p);
    if (hands.empty())
        throw std::invalid_argument("no hands to write");
    const StateKind kind = hands.front().kind;
    std::string out = std::string("# ") + formatTag + " " + std::to_string(formatVersion) + "\n" +
                      (kind == StateKind::Vec3 ? csvHeaderVec3 : csvHeaderRigid3) + "\n";
    for (const Keyframes& k : hands) {
        if (k.kind != kind)
            throw std::invalid_argument("a CSV trajectory file holds hands of one template; '" + k.hand + "' is " +
                                        kindName(k.kind) + ", '" + hands.front().hand + "' is " + kindName(kind));
        for (std::size_t i = 0; i < k.times.size(); ++i) {
            double q[7];
            Rigid3Types::write(k.poses[i], q);
            out += k.hand + ",";
            text::appendDouble(out, k.times[i]);
            for (int c = 0; c < (kind == StateKind::Vec3 ? 3 : 7); ++c) {
                out += ',';
                text::appendDouble(out, q[c]);
            }
            out += '\n';
        }
    }
    return out;
}

void checkTrajectoryFileName(const std::string& path) {
    const std::string ext = extensionOf(path);
    if (ext != ".json" && ext != ".csv")
        throw std::invalid_argument(path + ": unknown trajectory file type '" + ext + "'; use .json or .csv");
}

void writeTrajectoryFile(const std::string& path, const std::vector<Keyframes>& hands) {
    checkTrajectoryFileName(path);
    const std::string ext = extensionOf(path);
    writeFileAtomically(path, ext == ".json" ? formatTrajectoryJson(hands) : formatTrajectoryCsv(hands));
}

} // namespace flexgraph
