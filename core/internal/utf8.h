#pragma once
// UTF-8 validation of names that come from files (joint, node and clip names): everything
// Skinspect writes (glTF JSON, .skeleton, reports) must be valid UTF-8 whatever the input
// held. Internal to core.

#include <cstddef>
#include <string>
#include <string_view>

#include "core/report.h"

namespace core::internal {

// Byte offset of the first byte that does not start a well-formed UTF-8 sequence (RFC 3629:
// no overlong forms, no surrogates, nothing above U+10FFFF), or npos when `text` is valid.
std::size_t firstInvalidUtf8(std::string_view text);

// `text` with every ill-formed sequence replaced by U+FFFD (one per maximal ill-formed
// subpart, as Unicode's "substitution of maximal subparts" recommends).
std::string replaceInvalidUtf8(std::string_view text);

// Replaces ill-formed sequences in `name` in place; when there were any, one warning names
// `what` ("joint 3", "clip 'walk'") and the byte offset of the first. True when unchanged.
bool sanitizeName(std::string& name, const std::string& what, Report& report,
                  const std::string& file);

}  // namespace core::internal
