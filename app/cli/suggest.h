#pragma once
// "Did you mean": the known name closest to a mistyped one, for unknown commands and options.

#include <string>
#include <vector>

namespace cli {

// The edit distance of `a` and `b`: the fewest single-character insertions, deletions and
// substitutions that turn one into the other (Levenshtein).
std::size_t editDistance(const std::string& a, const std::string& b);

// The candidate closest to `typed`: one at an edit distance of at most 2 (at most 1 for a
// word of 2 or 3 characters, none for 1: "x" is not a typo of "a"), or one that `typed` is a
// prefix of ("comp" for "compare"). The smallest distance wins, the first listed on a tie.
// Empty when none is close.
std::string closestName(const std::string& typed, const std::vector<std::string>& candidates);

// "; did you mean 'X'?", X being closestName() with `prefix` before it ("--" for an
// option), to append to an error; empty when none is close.
std::string didYouMean(const std::string& typed, const std::vector<std::string>& candidates,
                       const std::string& prefix = "");

}  // namespace cli
