#pragma once
/// Values quoted in error messages. An offending value can be a whole array, a megabyte
/// string or a mistyped key pasted from elsewhere: the message quotes its start, enough to
/// recognise it, and stays one readable line.
#include <cstddef>
#include <string>
#include <vector>

namespace forkbench {

/// Longest quoted value, in bytes, ellipsis included.
inline constexpr std::size_t kQuotedValueLimit = 80;

/// `text` itself when it fits kQuotedValueLimit, else its start and "..." within that limit,
/// never cutting a UTF-8 character in two.
std::string clipForMessage(const std::string& text);

/// The clipped text in double quotes: "value".
std::string quoteForMessage(const std::string& text);

/// A message as one CSV cell: its commas and line breaks become ';'.
std::string asCsvCell(std::string text);

/// The names separated by ", " (a list in a message: "FL_ax, FL_az, RL_az").
std::string joinForMessage(const std::vector<std::string>& names);

}  // namespace forkbench
