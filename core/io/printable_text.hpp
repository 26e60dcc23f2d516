// Text from a file, made safe to print: a hand-edited report or suite can hold newlines, ESC
// sequences or NULs in an id or a label, which would otherwise cut a message short, forge table
// rows or drive the terminal.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>

namespace ctrlbench {

/// \brief `text` with every byte that is not printable replaced by an escape: "\n", "\r", "\t"
/// for those three, "\xNN" for the other C0 controls, NUL and DEL, "\u00NN" for the C1 controls
/// (U+0080 to U+009F, which some terminals obey), and "\xNN" for each byte of invalid UTF-8.
/// Valid UTF-8 and backslashes are kept as they are.
std::string printable(std::string_view text);

/// printable(text), cut after `max_bytes` bytes of `text` with the count of the bytes left out:
/// for values echoed in messages (a 100 000-character id is not printed whole).
std::string printable_excerpt(std::string_view text, std::size_t max_bytes = 64);

}  // namespace ctrlbench
