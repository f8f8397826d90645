// Strings in hand-written JSON text (the batch writers' error records, names): what nlohmann's
// dump() writes for a valid UTF-8 string — '"' and '\' escaped, \b \f \n \r \t, other control
// characters as \u00xx, everything else as it is — and, where the text is not valid UTF-8 (a
// message quoting a broken input line), U+FFFD for each ill-formed sequence, so that the output is
// always valid JSON in UTF-8. Numbers are json_number.hpp's.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace ssl {

/// Where the first ill-formed UTF-8 sequence of `text` starts (RFC 3629: no overlong forms, no
/// surrogates, nothing above U+10FFFF); std::string_view::npos when `text` is valid UTF-8.
std::size_t firstInvalidUtf8(std::string_view text);

/// Appends `text` to `out` as a JSON string, quotes included.
void appendJsonString(std::string& out, std::string_view text);

}  // namespace ssl
