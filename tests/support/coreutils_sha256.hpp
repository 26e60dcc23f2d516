// The SHA-256 of a file as coreutils' sha256sum computes it: an implementation of the digest
// independent of the one ctrlbench links, to check the digests its outputs record.
#pragma once

#include <filesystem>
#include <string>

namespace ctrlbench::test {

/// The 64 hex digits sha256sum prints for `file` ("" when it cannot be run).
std::string coreutils_sha256(const std::filesystem::path& file);

}  // namespace ctrlbench::test
