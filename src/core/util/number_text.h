#pragma once

#include <charconv>
#include <string_view>
#include <system_error>

namespace lookout {

// Parses all of `text` as a number (std::from_chars: no locale, no leading spaces); false when
// the text is empty or anything is left over.
template <typename T>
bool ParseWhole(std::string_view text, T* value) {
  if (text.empty()) return false;
  const char* end = text.data() + text.size();
  const auto [ptr, ec] = std::from_chars(text.data(), end, *value);
  return ec == std::errc() && ptr == end;
}

// A line without its Windows line end, for text files edited on any system.
inline std::string_view StripCarriageReturn(std::string_view line) {
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  return line;
}

}  // namespace lookout
