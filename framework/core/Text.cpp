#include "framework/core/Text.h"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <limits>

namespace flexgraph::text {

std::vector<std::string_view> tokens(std::string_view s) {
    std::vector<std::string_view> out;
    std::size_t i = 0;
    const auto isSeparator = [](char c) {
        return c == ' ' || c == '\t' || c == '\n' || c == '\r' || c == ',';
    };
    while (i < s.size()) {
        while (i < s.size() && isSeparator(s[i]))
            ++i;
        const std::size_t start = i;
        while (i < s.size() && !isSeparator(s[i]))
            ++i;
        if (i > start)
            out.push_back(s.substr(start, i - start));
    }
    return out;
}

std::optional<double> parseDouble(std::string_view token) {
    if (token.empty())
        return std::nullopt;
    // from_chars rejects a leading '+', which people do write.
    if (token.front() == '+')
        token.remove_prefix(1);
    double value = 0;
    const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
    if (ec != std::errc() || end != token.data() + token.size() || !std::isfinite(value))
        return std::nullopt;
    return value;
}

std::optional<std::int64_t> parseInteger(std::string_view token, std::int64_t lo, std::int64_t hi) {
    if (!token.empty() && token.front() == '+')
        token.remove_prefix(1);
    std::int64_t value = 0;
    const auto [end, ec] = std::from_chars(token.data(), token.data() + token.size(), value);
    if (ec != std::errc() || end != token.data() + token.size() || value < lo || value > hi)
        return std::nullopt;
    return value;
}

std::optional<bool> parseBool(std::string_view token) {
    const std::string t = toLower(token);
    if (t == "1" || t == "true" || t == "yes" || t == "on")
        return true;
    if (t == "0" || t == "false" || t == "no" || t == "off")
        return false;
    return std::nullopt;
}

void appendDouble(std::string& out, double v) {
    char buffer[32];
    const auto [end, ec] = std::to_chars(buffer, buffer + sizeof buffer, v);
    out.append(buffer, ec == std::errc() ? end : buffer);
}

std::string formatDouble(double v) {
    std::string s;
    appendDouble(s, v);
    return s;
}

std::string_view trim(std::string_view s) {
    const auto first = s.find_first_not_of(" \t\r\n");
    if (first == std::string_view::npos)
        return {};
    const auto last = s.find_last_not_of(" \t\r\n");
    return s.substr(first, last - first + 1);
}

std::string toLower(std::string_view s) {
    std::string out(s);
    std::transform(out.begin(), out.end(), out.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    return out;
}

std::string abbreviated(std::string_view token) {
    if (token.size() <= maxEchoedLength)
        return std::string(token);
    // Cut on a UTF-8 character boundary: continuation bytes are 10xxxxxx.
    std::size_t cut = maxEchoedLength;
    while (cut > 0 && (static_cast<unsigned char>(token[cut]) & 0xC0) == 0x80)
        --cut;
    return std::string(token.substr(0, cut)) + "...(" + std::to_string(token.size()) + " bytes)";
}

std::string quoted(std::string_view token) {
    return "'" + abbreviated(token) + "'";
}

int editDistance(std::string_view a, std::string_view b) {
    const std::string x = toLower(a), y = toLower(b);
    std::vector<int> row(y.size() + 1);
    for (std::size_t j = 0; j <= y.size(); ++j)
        row[j] = static_cast<int>(j);
    for (std::size_t i = 1; i <= x.size(); ++i) {
        int diagonal = row[0];
        row[0] = static_cast<int>(i);
        for (std::size_t j = 1; j <= y.size(); ++j) {
            const int above = row[j];
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (x[i - 1] != y[j - 1])});
            diagonal = above;
        }
    }
    return row[y.size()];
}

std::optional<std::string> closestName(std::string_view word, std::span<const std::string> candidates) {
    // Accept up to a third of the word's length in edits (at least 2), so that
    // "totalMas" finds "totalMass" but "x" does not find "dt".
    if (word.size() > maxSuggestedLength)
        return std::nullopt;
    const int budget = std::max<int>(2, static_cast<int>(word.size()) / 3);
    int best = std::numeric_limits<int>::max();
    const std::string* bestName = nullptr;
    for (const std::string& c : candidates) {
        // The distance is at least the difference in length: skip hopeless candidates.
        const auto lengthGap =
            static_cast<std::size_t>(std::abs(static_cast<long>(c.size()) - static_cast<long>(word.size())));
        if (lengthGap > static_cast<std::size_t>(budget))
            continue;
        const int d = editDistance(word, c);
        if (d < best) {
            best = d;
            bestName = &c;
        }
    }
    if (bestName == nullptr || best > budget)
        return std::nullopt;
    return *bestName;
}

std::string suggestion(std::string_view word, std::span<const std::string> candidates) {
    const auto best = closestName(word, candidates);
    return best ? "; did you mean '" + *best + "'?" : std::string();
}

} // namespace flexgraph::text
