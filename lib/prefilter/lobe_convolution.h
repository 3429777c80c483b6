#pragma once
// The convolution of a cube map with a lobe symmetric about the output direction n, computed
// deterministically over a hierarchy of the cube's texels, to a stated accuracy against the exact
// sum over every texel T (PrefilterChainReference):
//   L(n) = Σ_T L_T w(n·d_T) Ω_T / Σ_T w(n·d_T) Ω_T.
//
// The hierarchy splits each face into quadrants down to single texels; a node holds its exact
// solid angle Ω, Σ L Ω over its texels, their Ω-weighted mean direction d, an angular radius ρ
// about d that encloses the node, and D = Σ_T max_c |L_T,c − L̄_c| Ω_T, a bound on how far its
// radiance is from uniform. A node may stand for its texels as the single term w(n·d) Σ L Ω (and
// w(n·d) Ω below the line). Over the node the weight lies between w(θ + ρ) and w(θ − ρ) (every
// lobe here falls monotonically with the angle θ from n), so that term is off by about
//   e = (w(θ − ρ) − w(θ + ρ)) D                    the radiance's variation inside the node
//     + |w(θ − ρ) + w(θ + ρ) − 2 w(θ)| Ω L̄map      the weight's curvature over it (the midpoint rule)
// and the node is kept whole when e ≤ τ W L̄map, W = ∫ w dω the lobe's total weight and L̄map the
// map's mean radiance: each kept node moves the result by about τ of the map's mean. The same
// weights go into numerator and denominator, so a uniform map stays exactly uniform. Near n, where
// the lobe is steep, this reaches single texels (the exact sum); far from n it keeps large nodes,
// and a bright source (large D) is opened down to its own texels, so a sun's halo is exact, never
// a speckle.
//
// The set of nodes kept (the cut) is found once per block of 4×4 output texels, for all of them:
// the test above runs at the block's centre with ρ widened by the block's own angular radius, so
// it holds at every texel of the block. Each texel then sums the same cut with its own weights,
// the block's 16 texels as four SSE vectors of floats, in runs of 64 nodes summed in double. The work per output texel is bounded by
// the lobe's shape, not by the base's texel count.
#include <vector>

#include "probebake/prefilter/lobes.h"
#include "probebake/sphere/env_map.h"

namespace probebake {

class CubeTexelTree {
 public:
  explicit CubeTexelTree(const EnvMap& cube);

  // The lobe of (model, alpha) convolved with the cube at every texel centre of a size² cube.
  // `tolerance` is τ above.
  EnvMap Convolve(LobeModel model, double alpha, int size, double tolerance) const;

 private:
  struct Node {
    float direction[3];          // unit: the Ω-weighted mean of its texels' directions (a texel: its centre)
    float cosRadius, sinRadius;  // of the angle about `direction` that encloses the node
    float omega;                 // exact solid angle
    float radianceOmega[3];      // Σ L Ω
    float deviation;             // D above
    int32_t firstChild;          // children are contiguous
    int32_t childCount;          // 0: a texel
  };
  void Build(const EnvMap& cube, const SolidAngleTable& omega, int face, int i0, int i1, int j0, int j1, int self);
  template <LobeModel kModel>
  EnvMap ConvolveWith(double alpha, int size, double tolerance) const;

  std::vector<Node> nodes_;  // 0–5: the faces
  double meanRadiance_ = 0;  // L̄map, the mean of |R|, |G|, |B| over the sphere
};

}  // namespace probebake
