#pragma once
/// Text helpers shared by Data parsing and the loader: strict number parsing,
/// shortest round-trip number printing, tokenising and closest-name suggestions.

#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

namespace flexgraph::text {

/// Splits on white space and commas (SOFA writes white space; commas are
/// tolerated because people type them).
std::vector<std::string_view> tokens(std::string_view s);

/// Parses a whole token as a finite double; nullopt on trailing junk, nan or inf.
std::optional<double> parseDouble(std::string_view token);
/// Parses a whole token as an integer within [lo, hi].
std::optional<std::int64_t> parseInteger(std::string_view token, std::int64_t lo, std::int64_t hi);
/// Accepts 1/0, true/false, yes/no, on/off (case-insensitive).
std::optional<bool> parseBool(std::string_view token);

/// Shortest text that reads back to the same double (std::to_chars), so that
/// printed values are deterministic and lossless.
std::string formatDouble(double v);
void appendDouble(std::string& out, double v);

std::string_view trim(std::string_view s);
std::string toLower(std::string_view s);

/// Longest token echoed whole in a message; a longer one is cut (see quoted).
inline constexpr std::size_t maxEchoedLength = 64;
/// Longest word for which a closest name is looked for: names of fields and
/// components are far shorter, and the search costs time in the word's length.
inline constexpr std::size_t maxSuggestedLength = 64;

/// `token` in single quotes, cut to its first maxEchoedLength bytes with "..."
/// and its full length when longer, so that a hostile token cannot flood a message.
std::string quoted(std::string_view token);
/// As quoted, without the quotes (for tags written as <TAG>).
std::string abbreviated(std::string_view token);

/// Damerau-free Levenshtein distance, case-insensitive.
int editDistance(std::string_view a, std::string_view b);

/// The candidate closest to `word`, or nothing when none is plausibly meant
/// (always nothing for a word longer than maxSuggestedLength).
std::optional<std::string> closestName(std::string_view word, std::span<const std::string> candidates);

/// "; did you mean 'x'?" or "".
std::string suggestion(std::string_view word, std::span<const std::string> candidates);

} // namespace flexgraph::text
