#pragma once
// `probes --coeffs auto`: how many SH coefficients a probe set needs (4, 9 or 16) for an error
// target, from its probes baked with 16. Band l's share of a probe's radiance is the RMS over the
// sphere of its terms relative to the mean radiance, e_l = sqrt(Σ_m L_lm²) / L_00 (luminance;
// Parseval, the mean radiance being L_00 Y_00). Its noise is about σ sqrt(2l + 1), σ the probe's
// own estimate of L_00's relative noise (each coefficient of a Monte Carlo estimate carries about
// the same variance). A band is needed when the 95th percentile over the set's valid probes of
// e_l − 3σ sqrt(2l + 1) (what the band adds beyond its noise) exceeds the target; the count is the
// one holding the highest band needed, and at least 4 (bands 0 and 1).
#include <vector>

#include "probebake/transport/probe_bake.h"

namespace probebake {

struct CoefficientChoice {
  int coeffs = 4;
  double band2 = 0, band3 = 0;  // the 95th percentiles of e_l − 3σ sqrt(2l + 1), l = 2, 3
  double noise = 0;             // the median σ
};

// `probes` baked with 16 coefficients; invalid ones are left out (all invalid: 4).
CoefficientChoice ChooseCoefficients(const std::vector<BakedProbe>& probes, double error);

}  // namespace probebake
