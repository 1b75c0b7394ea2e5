#include "tracer/cli/suggestion.hpp"

#include <algorithm>

namespace celray::cli {

std::size_t editDistance(const std::string& a, const std::string& b) {
    // Optimal string alignment: Levenshtein plus adjacent transpositions ("--smaples"), which are
    // the commonest typo and would otherwise cost two.
    const std::size_t n = a.size(), m = b.size();
    std::vector<std::vector<std::size_t>> d(n + 1, std::vector<std::size_t>(m + 1, 0));
    for (std::size_t i = 0; i <= n; ++i) d[i][0] = i;
    for (std::size_t j = 0; j <= m; ++j) d[0][j] = j;
    for (std::size_t i = 1; i <= n; ++i) {
        for (std::size_t j = 1; j <= m; ++j) {
            const std::size_t cost = a[i - 1] == b[j - 1] ? 0 : 1;
            d[i][j] = std::min({d[i - 1][j] + 1, d[i][j - 1] + 1, d[i - 1][j - 1] + cost});
            if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) d[i][j] = std::min(d[i][j], d[i - 2][j - 2] + 1);
        }
    }
    return d[n][m];
}

std::string nearestName(const std::string& typed, const std::vector<std::string>& candidates) {
    // The dashes of an option carry no information about which option was meant.
    const std::size_t letters = typed.size() - std::min(typed.find_first_not_of('-'), typed.size());
    // One letter ("-0") is one edit from every short option: no guess is better than a wrong one.
    if (letters <= 1) return "";
    const std::size_t allowed = letters <= 4 ? 1 : letters <= 8 ? 2 : 3;
    std::string best;
    std::size_t bestDistance = allowed + 1;
    for (const std::string& c : candidates) {
        const std::size_t d = editDistance(typed, c);
        if (d < bestDistance) {
            best = c;
            bestDistance = d;
        }
    }
    if (!best.empty()) return best;
    // An abbreviation ("--shad", "comp") names the one candidate it starts.
    std::string prefixOf;
    for (const std::string& c : candidates) {
        if (letters >= 2 && c.size() > typed.size() && c.compare(0, typed.size(), typed) == 0) {
            if (!prefixOf.empty()) return "";
            prefixOf = c;
        }
    }
    return prefixOf;
}

}  // namespace celray::cli
