#pragma once
// 64-bit FNV-1a (Fowler, Noll, Vo; offset basis 14695981039346656037, prime 1099511628211; the
// test checks the published test vectors). Enough to tell two inputs apart and to notice a
// damaged file, not a cryptographic signature.
#include <cstddef>
#include <cstdint>
#include <string>

namespace ccvfh::io {

inline constexpr std::uint64_t kFnv1a64Basis = 14695981039346656037ull;
inline constexpr std::uint64_t kFnv1a64Prime = 1099511628211ull;

std::uint64_t fnv1a64(const void* data, std::size_t size, std::uint64_t h = kFnv1a64Basis);

// Sixteen lower-case hex digits, zero-padded.
std::string hex64(std::uint64_t v);

}  // namespace ccvfh::io
