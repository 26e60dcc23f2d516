// Text from a file, made safe to print: a hand-edited report or suite can hold newlines, ESC
// sequences or NULs in an id or a label, which would otherwise cut a message short, forge table
// rows or drive the terminal.
#pragma once

#include <cstddef>
#include <optional>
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

/// The offset of the first byte of `text` that is not part of valid UTF-8 (RFC 3629), or
/// nothing when all of it is valid. XML parsers trust the encoding: TinyXML, under urdfdom,
/// skips a whole multi-byte sequence on its lead byte and reads past the end of a text that
/// ends inside one, so a model file is checked before it is parsed.
std::optional<std::size_t> first_invalid_utf8(std::string_view text);

}  // namespace ctrlbench
