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

// XXH3-64 (xxHash 0.8, seed 0): for checks of megabytes on every run, where FNV-1a's byte-serial
// multiply (some 4 cycles a byte) had been a third of ccvfh-eval classify's CPU on a frame (13.9 ->
// 9.4 ms, docs/results/reproduction.md); XXH3 reads gigabytes a second. The files whose format
// names FNV-1a keep it.
std::uint64_t xxh3_64(const void* data, std::size_t size);

// Sixteen lower-case hex digits, zero-padded.
std::string hex64(std::uint64_t v);

}  // namespace ccvfh::io
