// Text from files and the command line, made safe to echo in a one-line message.
//
//   std::cerr << "bad name " << printable(name);   // "\x1b[2J" stays 7 harmless characters
//   if (!isValidUtf8(s)) refuse(...);
//   closestName("zooom", {"zoom", "mode"})        // "zoom" (or "" when nothing is close)
//   out += "," + csvCell(columnName);             // "a,b" -> "\"a,b\""
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace stripview {

// Bytes a terminal would act on (C0 and C1 controls, DEL, NUL) and bytes that are not valid
// UTF-8 become \xNN; a backslash becomes "\\". Valid printable UTF-8 passes unchanged. At most
// maxBytes of the input are shown, then "...".
std::string printable(std::string_view s, size_t maxBytes = 200);

// Well-formed UTF-8 (no overlong forms, no surrogates, nothing past U+10FFFF).
bool isValidUtf8(std::string_view s);

// The name in `names` nearest to `word` by edit distance, if it is near enough to be a typo
// (at most a third of the longer one's length, and at most 3 edits); otherwise "".
std::string closestName(std::string_view word, const std::vector<std::string>& names);

// One CSV cell per RFC 4180: as it is, or in double quotes (each quote doubled) when it holds
// a comma, a quote or a line break, so that a header of such names still has its columns.
std::string csvCell(std::string_view s);

// True when path ends in ".<ext>", any case (ext without the dot, lower case).
bool hasExtension(const std::string& path, const std::string& ext);

}  // namespace stripview
