#pragma once
// Deterministic random numbers: every probe and every ray gets its own stream, derived from the
// bake's seed and its own index, so results do not depend on which thread ran what.
#include <cstdint>

namespace probebake {

// SplitMix64's finaliser: a bijective 64-bit mix, good for deriving stream seeds.
inline uint64_t MixBits(uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}
// StreamSeed(seed, a, b) for many b: the part that depends on (seed, a) mixed once (a probe's
// paths each take a stream).
class StreamSeeds {
 public:
  StreamSeeds(uint64_t seed, uint64_t a) : base_(MixBits(MixBits(seed) ^ a)) {}
  uint64_t operator()(uint64_t b) const { return MixBits(base_ ^ b); }

 private:
  uint64_t base_;
};
inline uint64_t StreamSeed(uint64_t seed, uint64_t a, uint64_t b = 0) { return StreamSeeds(seed, a)(b); }

// PCG32 (O'Neill 2014): small state, good statistics, 2^64 period per stream.
class Rng {
 public:
  explicit Rng(uint64_t seed) : state_(0), inc_((seed << 1u) | 1u) {
    Next();
    state_ += MixBits(seed);
    Next();
  }
  uint32_t Next() {
    const uint64_t old = state_;
    state_ = old * 6364136223846793005ull + inc_;
    const uint32_t xorshifted = uint32_t(((old >> 18u) ^ old) >> 27u);
    const uint32_t rot = uint32_t(old >> 59u);
    return (xorshifted >> rot) | (xorshifted << ((32 - rot) & 31));
  }
  // Uniform in [0, 1) on a grid of 2^-32: finer than any sample position needs, and one step of
  // the generator, not two (the bake draws about ten per path vertex).
  double Uniform() { return Next() * 0x1.0p-32; }

 private:
  uint64_t state_, inc_;
};

}  // namespace probebake
