#pragma once
// Pieces of a user's input shown in an error message.
#include <string>
#include <string_view>

namespace landsite {

// `text` in single quotes, on one line and printable whatever its bytes: a control or non-ASCII
// byte shows as \xHH, and past 40 bytes it is cut with "...". Messages quote input through it so
// that a hostile file can neither break their one line nor drive the terminal.
std::string quotedInput(std::string_view text);

// C's whitespace, as std::isspace has it in the "C" locale.
inline constexpr std::string_view kWhitespace = " \t\n\v\f\r";

// `text` without the characters of `blanks` at either end. A view into `text`: keep it no longer
// than `text`.
std::string_view trimmed(std::string_view text, std::string_view blanks = kWhitespace);

}  // namespace landsite
