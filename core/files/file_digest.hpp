// SHA-256 of bytes, as lowercase hex (matches `sha256sum`).
#pragma once

#include <string>
#include <string_view>

namespace ctrlbench {

std::string sha256_hex(std::string_view bytes);

}  // namespace ctrlbench
