#include "core/support/printable_text.hpp"

#include <cstdint>

#include <fmt/format.h>

namespace ctrlbench {
namespace {

/// The length of the valid UTF-8 sequence at `text[at]` (a lead byte >= 0x80), or 0: overlong
/// forms, surrogates and code points beyond U+10FFFF are invalid (RFC 3629).
std::size_t utf8_sequence_length(std::string_view text, std::size_t at) {
  const auto byte = [&](std::size_t k) { return static_cast<std::uint8_t>(text[at + k]); };
  const std::uint8_t lead = byte(0);
  std::size_t length = 0;
  std::uint8_t low = 0x80, high = 0xbf;  // the range of the second byte
  if (lead >= 0xc2 && lead <= 0xdf) {
    length = 2;
  } else if (lead >= 0xe0 && lead <= 0xef) {
    length = 3;
    if (lead == 0xe0) low = 0xa0;
    if (lead == 0xed) high = 0x9f;
  } else if (lead >= 0xf0 && lead <= 0xf4) {
    length = 4;
    if (lead == 0xf0) low = 0x90;
    if (lead == 0xf4) high = 0x8f;
  } else {
    return 0;
  }
  if (at + length > text.size()) return 0;
  if (byte(1) < low || byte(1) > high) return 0;
  for (std::size_t k = 2; k < length; ++k) {
    if (byte(k) < 0x80 || byte(k) > 0xbf) return 0;
  }
  return length;
}

}  // namespace

std::optional<std::size_t> first_invalid_utf8(std::string_view text) {
  for (std::size_t at = 0; at < text.size();) {
    if (static_cast<std::uint8_t>(text[at]) < 0x80) {
      ++at;
    } else if (const std::size_t length = utf8_sequence_length(text, at); length > 0) {
      at += length;
    } else {
      return at;
    }
  }
  return std::nullopt;
}

std::string printable(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  for (std::size_t at = 0; at < text.size();) {
    const auto byte = static_cast<std::uint8_t>(text[at]);
    if (byte >= 0x20 && byte < 0x7f) {
      out += text[at++];
    } else if (byte == '\n') {
      out += "\\n";
      ++at;
    } else if (byte == '\r') {
      out += "\\r";
      ++at;
    } else if (byte == '\t') {
      out += "\\t";
      ++at;
    } else if (byte < 0x80) {
      out += fmt::format("\\x{:02x}", byte);  // the other C0 controls, NUL and DEL
      ++at;
    } else if (const std::size_t length = utf8_sequence_length(text, at); length == 0) {
      out += fmt::format("\\x{:02x}", byte);
      ++at;
    } else if (length == 2 && byte == 0xc2 && static_cast<std::uint8_t>(text[at + 1]) < 0xa0) {
      out += fmt::format("\\u{:04x}", static_cast<std::uint8_t>(text[at + 1]));  // C1 control
      at += 2;
    } else {
      out.append(text.substr(at, length));
      at += length;
    }
  }
  return out;
}

std::string printable_excerpt(std::string_view text, std::size_t max_bytes) {
  if (text.size() <= max_bytes) return printable(text);
  // Cut on a character boundary, never inside a UTF-8 sequence.
  std::size_t cut = max_bytes;
  while (cut > 0 && (static_cast<std::uint8_t>(text[cut]) & 0xc0) == 0x80) --cut;
  return fmt::format("{}... ({} more bytes)", printable(text.substr(0, cut)), text.size() - cut);
}

}  // namespace ctrlbench
