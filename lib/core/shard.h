#pragma once
// A share of a job split over processes (`--shard K/N`): shard K of N takes items K, K + N,
// K + 2N, ... Interleaved rather than in blocks, so that neighbouring items, which tend to cost
// alike (maps of one folder, probes of one room), spread over every shard.
#include <cstddef>
#include <cstdint>
#include <string_view>

namespace probebake {

struct Shard {
  int index = 0;  // K, 0 <= K < N
  int count = 1;  // N; 1 = the whole job
  bool Whole() const { return count == 1; }
  bool Holds(size_t item) const { return item % size_t(count) == size_t(index); }
};

// FNV-1a, 64 bits: the identity of a batch (its settings and inputs) that a part file carries so
// that merge can refuse parts of another batch. Not cryptographic: it catches mistakes.
inline uint64_t Fnv1a64(std::string_view bytes, uint64_t hash = 0xcbf29ce484222325ull) {
  for (unsigned char c : bytes) {
    hash ^= c;
    hash *= 0x100000001b3ull;
  }
  return hash;
}

}  // namespace probebake
