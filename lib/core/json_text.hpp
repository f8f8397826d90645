// Parsing a JSON text, bounded: the one parse of every JSON reader of the library (parameter and
// field files, opponent profiles, world states, JSON Lines lines), so that each refuses the same
// way. Before nlohmann parses (its parser and its values recurse once a level of nesting), the text's
// nesting of arrays and objects is checked against kMaxJsonDepth (core/bounds.hpp): a text of
// 100,000 `[` is refused, not a stack overflow. Messages never print the value; nlohmann's own
// message (which quotes the last token read) is shown through shownJsonError (core/error.hpp).
#pragma once

#include <cstddef>
#include <string_view>

#include <nlohmann/json.hpp>

namespace ssl {

/// Refuses a text whose arrays and objects nest deeper than kMaxJsonDepth (strings are skipped; the
/// rest of the syntax is the parser's). @throws InputError "{prefix}JSON nested deeper than 64
/// levels (line 1, column 65)". `prefix` names the input, e.g. "--params p.json: ", "line 3: ".
void checkJsonDepth(std::string_view text, std::string_view prefix);

/// checkJsonDepth, then the parsed value.
/// @throws InputError "{prefix}not valid JSON: <nlohmann's message, shown>" on a syntax error, and
///         "{prefix}not a finite number: ..." for a number too large for a double (1e999).
nlohmann::json parseJsonText(std::string_view text, std::string_view prefix);

}  // namespace ssl
