#include "probebake/transport/invalid_fill.h"

#include <limits>

#include <glm/geometric.hpp>

namespace probebake {

void FillInvalidProbes(std::vector<BakedProbe>& probes, const ProbeNeighbours& neighbours, const ProbeCandidates& candidates) {
  bool changed = true;
  while (changed && neighbours) {
    changed = false;
    for (size_t k = 0; k < probes.size(); ++k) {
      if (probes[k].valid || probes[k].filled) continue;
      ShCoeffs sum;
      sum.count = probes[k].sh.count;
      int used = 0;
      neighbours(k, [&](const BakedProbe& q) {
        if (!q.valid && !q.filled) return;
        for (int i = 0; i < sum.count; ++i)
          for (int c = 0; c < 3; ++c) sum.c[i][c] += q.sh.c[i][c];
        ++used;
      });
      if (used == 0) continue;
      for (int i = 0; i < sum.count; ++i)
        for (double& v : sum.c[i]) v /= used;
      probes[k].sh = sum;
      probes[k].filled = changed = true;
    }
  }
  for (BakedProbe& p : probes) {
    if (p.valid || p.filled) continue;
    double best = std::numeric_limits<double>::infinity();
    candidates([&](const BakedProbe& q) {
      if (q.valid && glm::length(q.position - p.position) < best) {
        best = glm::length(q.position - p.position);
        p.sh = q.sh;
        p.filled = true;
      }
    });
  }
}

}  // namespace probebake
