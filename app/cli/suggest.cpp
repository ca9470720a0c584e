#include "app/cli/suggest.h"

#include <algorithm>
#include <limits>
#include <numeric>

namespace cli {

std::size_t editDistance(const std::string& a, const std::string& b) {
    // One row of the distance table at a time: row[j] is the distance of a's prefix so far
    // to b's first j characters.
    std::vector<std::size_t> row(b.size() + 1);
    std::iota(row.begin(), row.end(), std::size_t{0});
    for (std::size_t i = 1; i <= a.size(); ++i) {
        std::size_t diagonal = row[0];  // the distance of a[0..i-1) to b[0..j-1)
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const std::size_t substituted = diagonal + (a[i - 1] == b[j - 1] ? 0 : 1);
            diagonal = row[j];
            row[j] = std::min({substituted, row[j] + 1, row[j - 1] + 1});
        }
    }
    return row[b.size()];
}

std::string closestName(const std::string& typed, const std::vector<std::string>& candidates) {
    const std::size_t allowed = std::min<std::size_t>(2, typed.size() / 2);
    std::string best;
    std::size_t bestDistance = std::numeric_limits<std::size_t>::max();
    for (const std::string& candidate : candidates) {
        const std::size_t distance = editDistance(typed, candidate);
        const bool prefix = !typed.empty() && candidate.rfind(typed, 0) == 0;
        if ((distance <= allowed || prefix) && distance < bestDistance) {
            best = candidate;
            bestDistance = distance;
        }
    }
    return best;
}

std::string didYouMean(const std::string& typed, const std::vector<std::string>& candidates,
                       const std::string& prefix) {
    const std::string closest = closestName(typed, candidates);
    return closest.empty() ? "" : "; did you mean '" + prefix + closest + "'?";
}

}  // namespace cli
