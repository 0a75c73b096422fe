#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace lookout {

// Text from outside (a URL, a line from the network) as a message may quote it: control
// characters as \xNN (UTF-8 is kept), cut to `max_length` characters with "...".
std::string PrintableText(std::string_view text, size_t max_length = 120);

// The position of the first control character (below 0x20, or 0x7F) in `text`, or npos. No
// URL, device path or pipeline holds one (RFC 3986); a NUL would also cut the text short for
// the C functions it is handed to.
size_t FirstControlCharacter(std::string_view text);

}  // namespace lookout
