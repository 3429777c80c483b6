#include "probebake/sh/window.h"

#include <cstdio>
#include <functional>

namespace probebake {
namespace {

using Factors = std::array<double, 4>;

Factors HannFactors(double width) {
  Factors f{1, 1, 1, 1};
  for (int l = 1; l < 4; ++l) f[l] = l < width ? 0.5 * (1.0 + std::cos(kPi * l / width)) : 0.0;
  return f;
}
Factors LanczosFactors(double width) {
  Factors f{1, 1, 1, 1};
  for (int l = 1; l < 4; ++l) {
    const double x = kPi * l / width;
    f[l] = l < width ? std::sin(x) / x : 0.0;
  }
  return f;
}
Factors Sinc4Factors(double cutoff) {  // Filament cmgen's window
  Factors f = LanczosFactors(cutoff);
  for (int l = 1; l < 4; ++l) f[l] = std::pow(f[l], 4);
  return f;
}
Factors HeatFactors(double t) {
  Factors f{1, 1, 1, 1};
  for (int l = 1; l < 4; ++l) f[l] = std::exp(-t * l * (l + 1));
  return f;
}

struct Family {
  const char* name;
  std::function<Factors(double)> factors;
  const char* parameter;
  double lightest, heaviest;  // the parameter at the least and the most smoothing searched
};

}  // namespace

std::optional<ShWindow> ParseShWindow(const std::string& name) {
  for (ShWindow w : {ShWindow::None, ShWindow::Hann, ShWindow::Lanczos, ShWindow::Auto})
    if (name == ShWindowName(w)) return w;
  return std::nullopt;
}

const char* ShWindowName(ShWindow window) {
  switch (window) {
    case ShWindow::None: return "none";
    case ShWindow::Hann: return "hann";
    case ShWindow::Lanczos: return "lanczos";
    case ShWindow::Auto: return "auto";
  }
  return "?";
}

WindowedSh ApplyShWindow(const ShCoeffs& sh, ShWindow window) {
  WindowedSh out;
  out.before = FindShExtrema(sh);
  const double bands = ShBandCount(sh.count);
  auto finish = [&](const Factors& f, std::string chosen) {
    out.bandFactor = f;
    out.sh = ScaleBands(sh, f.data());
    out.after = FindShExtrema(out.sh);
    out.peakKept = out.before.peak != 0.0 ? out.after.peak / out.before.peak : 1.0;
    out.chosen = std::move(chosen);
    return out;
  };
  switch (window) {
    case ShWindow::None: return finish({1, 1, 1, 1}, "none");
    case ShWindow::Hann: return finish(HannFactors(bands), "hann");
    case ShWindow::Lanczos: return finish(LanczosFactors(bands), "lanczos");
    case ShWindow::Auto: break;
  }
  if (out.before.minimum >= 0.0) return finish({1, 1, 1, 1}, "none");

  struct Candidate {
    Factors factors;
    std::string name;
    double peak;
  };
  std::optional<Candidate> best;
  // The extremum search finds the minimum to ~1e-7 of the peak (tests/sh/window_test.cpp checks
  // it against 100,000 directions), so auto asks for a margin above that.
  const double margin = 1e-5 * std::abs(out.before.peak);
  auto consider = [&](const Factors& f, const std::string& name) {
    const ShExtrema e = FindShExtrema(ScaleBands(sh, f.data()));
    if (e.minimum < margin) return false;
    if (!best || e.peak > best->peak) best = Candidate{f, name, e.peak};
    return true;
  };
  consider(HannFactors(bands), "hann");
  consider(LanczosFactors(bands), "lanczos");
  const Family families[] = {
      {"hann", HannFactors, "W", 64.0, 1.0},
      {"lanczos", LanczosFactors, "W", 64.0, 1.0},
      {"sinc4", Sinc4Factors, "W", 64.0, 1.0},
      {"heat", HeatFactors, "t", 0.0, 4.0},
  };
  for (const Family& fam : families) {
    // Bisect between a feasible heavy end and an infeasible light end (the unwindowed series is
    // negative, and each family's lightest end is within 1e-3 of it).
    double heavy = fam.heaviest, light = fam.lightest;
    if (!consider(fam.factors(heavy), fam.name)) continue;  // not even the mean is non-negative
    for (int it = 0; it < 24; ++it) {
      const double mid = 0.5 * (heavy + light);
      char name[64];
      std::snprintf(name, sizeof name, "%s %s=%.4g", fam.name, fam.parameter, mid);
      if (consider(fam.factors(mid), name)) heavy = mid;
      else light = mid;
    }
  }
  if (!best) return finish({1, 0, 0, 0}, "mean only (the map's mean is negative)");
  return finish(best->factors, "auto: " + best->name);
}

}  // namespace probebake
