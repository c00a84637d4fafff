// libFuzzer target: the input bytes are a trajectory file, read as JSON when
// they start with '{' (after white space), else as CSV. A TrajectoryFileError
// is the expected answer to a bad file; any other exception or a crash is a
// bug. What is read must write back and read again to the same keyframes.

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>

#include "components/trajectory/TrajectoryFile.h"

using namespace flexgraph;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    const std::string text(reinterpret_cast<const char*>(data), size);
    const std::size_t first = text.find_first_not_of(" \t\r\n");
    const bool json = first != std::string::npos && text[first] == '{';
    std::vector<Keyframes> hands;
    try {
        hands = json ? parseTrajectoryJson(text, "fuzz.json") : parseTrajectoryCsv(text, "fuzz.csv");
    } catch (const TrajectoryFileError&) {
        return 0; // expected
    }
    bool sameTemplate = true;
    for (const Keyframes& k : hands)
        sameTemplate = sameTemplate && k.kind == hands.front().kind;
    const std::string again = json || !sameTemplate ? formatTrajectoryJson(hands) : formatTrajectoryCsv(hands);
    const std::vector<Keyframes> back =
        json || !sameTemplate ? parseTrajectoryJson(again, "again.json") : parseTrajectoryCsv(again, "again.csv");
    if (back != hands) {
        std::fprintf(stderr, "fuzz_trajectory_file: keyframes changed on a write-read round trip\n");
        std::abort();
    }
    return 0;
}
