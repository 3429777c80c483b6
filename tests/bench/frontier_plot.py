#!/usr/bin/env python3
"""Charts and ratios of tests/bench/frontier.sh's CSV (README "Speed against accuracy").

    python3 tests/bench/frontier_plot.py frontier.csv OUT_DIR

For each method, one SVG: error (log) against whole-process time (log), one curve per tool, a
point per setting at its median over the maps (error: a chain's worst level). Then
OUT_DIR/comparisons.csv: for every peer point on every map, the fastest of our points on that map
whose error is at most the peer's, and the time ratio peer / ours (empty where none of ours
reaches the peer's error), and a summary per method printed on stdout.
"""
import csv
import math
import statistics
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

OURS = "probebake"
FLOOR = 1e-9  # an error of 0 (bit-identical to the reference) is drawn here, so log axes can show it


def points(rows):
    """{(method, tool, setting, map): (seconds, error)}; a chain's error is its worst level."""
    by = defaultdict(list)
    for r in rows:
        by[(r["method"], r["tool"], r["setting"], r["map"])].append(r)
    out = {}
    for key, rs in by.items():
        out[key] = (float(rs[0]["seconds"]), max(float(r["error"]) for r in rs))
    return out


def stability(rows, out_dir):
    """One bar chart per stability case: the failure measure per setting (and level)."""
    cases = sorted({r["method"] for r in rows if r["method"].startswith("stability")})
    for case in cases:
        rs = [r for r in rows if r["method"] == case]
        labels = [r["setting"] + (f", level {r['level']}" if r["parameter"] else "") for r in rs]
        values = [float(r["error"]) for r in rs]
        fig, ax = plt.subplots(figsize=(6.4, 0.3 * len(rs) + 1.2))
        ax.barh(range(len(rs)), values)
        ax.set_yticks(range(len(rs)), labels, fontsize=7)
        if case.endswith("fireflies"):
            ax.set_xscale("log")
            ax.set_xlabel("brightest texel / exact convolution")
        else:
            ax.set_xlabel("most negative radiance / peak of the reconstruction")
        ax.set_title(case)
        fig.tight_layout()
        fig.savefig(f"{out_dir}/frontier_{case}.svg")
        plt.close(fig)


def main():
    src, out_dir = sys.argv[1], sys.argv[2]
    with open(src) as f:
        rows = list(csv.DictReader(f))
    pts = points(rows)
    methods = sorted({k[0] for k in pts if not k[0].startswith("stability")})
    stability(rows, out_dir)
    for method in methods:
        fig, ax = plt.subplots(figsize=(6.4, 4.4))
        tools = sorted({k[1] for k in pts if k[0] == method}, key=lambda t: (t != OURS, t))
        for tool in tools:
            settings = sorted({k[2] for k in pts if k[0] == method and k[1] == tool})
            curve = []
            for s in settings:
                vals = [v for k, v in pts.items() if k[:3] == (method, tool, s)]
                t = statistics.median(v[0] for v in vals)
                e = statistics.median(v[1] for v in vals)
                if math.isfinite(e):
                    curve.append((t, max(e, FLOOR), s if e > 0 else s + " (error 0)"))
            curve.sort()
            if not curve:
                continue
            ax.plot([c[0] for c in curve], [c[1] for c in curve], "o-" if tool == OURS else "s--", label=tool)
            for t, e, s in curve:
                ax.annotate(s, (t, e), fontsize=6, xytext=(3, 3), textcoords="offset points")
        ax.set_xscale("log")
        ax.set_yscale("log")
        ax.set_xlabel("whole process, seconds (median over maps)")
        ax.set_ylabel("relative RMS error (median over maps)")
        ax.set_title(method)
        ax.grid(True, which="both", alpha=0.3)
        ax.legend(fontsize=8)
        fig.tight_layout()
        fig.savefig(f"{out_dir}/frontier_{method}.svg")
        plt.close(fig)

    # Each peer point against our fastest point on the same map at an error at most the peer's.
    comparisons = []
    for (method, tool, setting, m), (t, e) in sorted(pts.items()):
        if tool.startswith(OURS):
            continue
        ours = [(ot, oe, os) for (om, otool, os, omap), (ot, oe) in pts.items()
                if om == method and otool == OURS and omap == m and oe <= e]
        best = min(ours) if ours else None
        comparisons.append({
            "method": method, "map": m, "peer": tool, "peer_setting": setting,
            "peer_seconds": f"{t:.4g}", "peer_error": f"{e:.3g}",
            "ours_setting": best[2] if best else "", "ours_seconds": f"{best[0]:.4g}" if best else "",
            "ours_error": f"{best[1]:.3g}" if best else "", "ratio": f"{t / best[0]:.3g}" if best else "",
        })
    with open(f"{out_dir}/comparisons.csv", "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(comparisons[0].keys()) if comparisons else ["method"])
        w.writeheader()
        w.writerows(comparisons)
    for method in methods:
        cs = [c for c in comparisons if c["method"] == method]
        for peer in sorted({c["peer"] for c in cs}):
            pc = [c for c in cs if c["peer"] == peer]
            ratios = [float(c["ratio"]) for c in pc if c["ratio"]]
            unmatched = len(pc) - len(ratios)
            if ratios:
                print(f"{method} vs {peer}: {len(pc)} points; its time / the time of our fastest point at <= its error: "
                      f"median {statistics.median(ratios):.3g} (min {min(ratios):.3g}, max {max(ratios):.3g})"
                      + (f", {unmatched} points where none of ours reaches its error" if unmatched else ""))
            else:
                print(f"{method} vs {peer}: none of our points reaches its error on any map")
    print(f"frontier_plot: charts and comparisons.csv in {out_dir}")


if __name__ == "__main__":
    main()
