#!/usr/bin/env python3
"""Charts and ratios of tests/bench/frontier.sh's CSV (README "Speed against accuracy").

    python3 tests/bench/frontier_plot.py frontier.csv OUT_DIR

For each method, one SVG: error (log) against whole-process time (log), one curve per tool, a
point per setting at its median over the maps (error: a chain's worst level above 0; a tool's
settings of different knobs, such as our convolution's tolerance and our sampler's samples, are
separate curves). Then
OUT_DIR/comparisons.csv: for every peer point on every map, the fastest of our points on that map
whose error is at most the peer's, and the time ratio peer / ours (empty where none of ours
reaches the peer's error); where both report a kernel time (the work without process start and
I/O: Cycles' renders, our bake's own time), the same for kernels; and a summary per method
printed on stdout.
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


def knob(setting):
    """The curve a setting belongs to: the sampler's sample counts apart from the rest."""
    return "--samples" if setting.startswith("--samples") else ""


def points(rows):
    """{(method, tool, setting, map): (seconds, error, kernel seconds or None)}; a chain's error is
    its worst filtered level (level > 0: level 0 is the plain conversion, measured on its own as
    convert-cube)."""
    by = defaultdict(list)
    for r in rows:
        by[(r["method"], r["tool"], r["setting"], r["map"])].append(r)
    out = {}
    for key, rs in by.items():
        levels = [r for r in rs if int(r["level"]) > 0] or rs
        kernel = float(rs[0]["kernel_seconds"]) if rs[0]["kernel_seconds"] else None
        out[key] = (float(rs[0]["seconds"]), max(float(r["error"]) for r in levels), kernel)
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


def chart(pts, method, x, path, xlabel):
    """Error (log) against time (log) of one method: point index x is the whole process (0) or the
    kernel (2); one curve per tool and knob, a point per setting at its median over the maps."""
    fig, ax = plt.subplots(figsize=(6.4, 4.4))
    curves = sorted({(tool, knob(s)) for (m, tool, s, _) in pts if m == method}, key=lambda c: (c[0] != OURS, c))
    for tool, family in curves:
        settings = sorted({k[2] for k in pts if k[0] == method and k[1] == tool and knob(k[2]) == family})
        curve = []
        for s in settings:
            vals = [v for k, v in pts.items() if k[:3] == (method, tool, s)]
            t = statistics.median(v[x] for v in vals)
            e = statistics.median(v[1] for v in vals)
            if math.isfinite(e):
                curve.append((t, max(e, FLOOR), s if e > 0 else s + " (error 0)"))
        curve.sort()
        if not curve:
            continue
        ax.plot([c[0] for c in curve], [c[1] for c in curve], "o-" if tool == OURS else "s--",
                label=tool + (f" {family}" if family else ""))
        for t, e, s in curve:
            ax.annotate(s, (t, e), fontsize=6, xytext=(3, 3), textcoords="offset points")
    ax.set_xscale("log")
    ax.set_yscale("log")
    ax.set_xlabel(xlabel)
    ax.set_ylabel("relative RMS error (median over maps)")
    ax.set_title(method)
    ax.grid(True, which="both", alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path)
    plt.close(fig)


def main():
    src, out_dir = sys.argv[1], sys.argv[2]
    with open(src) as f:
        rows = list(csv.DictReader(f))
    pts = points(rows)
    methods = sorted({k[0] for k in pts if not k[0].startswith("stability")})
    stability(rows, out_dir)
    for method in methods:
        chart(pts, method, 0, f"{out_dir}/frontier_{method}.svg", "whole process, seconds (median over maps)")
        if all(v[2] is not None for k, v in pts.items() if k[0] == method):  # probes: Cycles' renders, our bake
            chart(pts, method, 2, f"{out_dir}/frontier_{method}-kernel.svg", "kernel alone, seconds (median over maps)")

    # Each peer point against our fastest point on the same map at an error at most the peer's.
    comparisons = []
    for (method, tool, setting, m), (t, e, k) in sorted(pts.items()):
        if tool.startswith(OURS):
            continue
        ours = [(ot, oe, os, ok) for (om, otool, os, omap), (ot, oe, ok) in pts.items()
                if om == method and otool == OURS and omap == m and oe <= e]
        best = min(ours) if ours else None
        kernels = [(ok, os) for ot, oe, os, ok in ours if ok is not None]
        best_kernel = min(kernels) if kernels and k is not None else None
        comparisons.append({
            "method": method, "map": m, "peer": tool, "peer_setting": setting,
            "peer_seconds": f"{t:.4g}", "peer_error": f"{e:.3g}",
            "ours_setting": best[2] if best else "", "ours_seconds": f"{best[0]:.4g}" if best else "",
            "ours_error": f"{best[1]:.3g}" if best else "", "ratio": f"{t / best[0]:.3g}" if best else "",
            "peer_kernel_seconds": f"{k:.4g}" if k is not None else "",
            "ours_kernel_setting": best_kernel[1] if best_kernel else "",
            "ours_kernel_seconds": f"{best_kernel[0]:.4g}" if best_kernel else "",
            "kernel_ratio": f"{k / best_kernel[0]:.3g}" if best_kernel else "",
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
            kernel_ratios = [float(c["kernel_ratio"]) for c in pc if c["kernel_ratio"]]
            kernel = (f"; kernels: median {statistics.median(kernel_ratios):.3g} (min {min(kernel_ratios):.3g}, max {max(kernel_ratios):.3g})"
                      if kernel_ratios else "")
            if ratios:
                print(f"{method} vs {peer}: {len(pc)} points; its time / the time of our fastest point at <= its error: "
                      f"median {statistics.median(ratios):.3g} (min {min(ratios):.3g}, max {max(ratios):.3g})"
                      + (f", {unmatched} points where none of ours reaches its error" if unmatched else "") + kernel)
            else:
                print(f"{method} vs {peer}: none of our points reaches its error on any map")
    # The README's tables: per method, every tool and setting's median time and error over the
    # maps, and per peer setting the ratio to our fastest point at an error at most its own.
    with open(f"{out_dir}/summary.md", "w") as f:
        for method in methods:
            f.write(f"\n{method}\n\n| tool | setting | maps | time (median) | kernel (median) | error (median, worst) |\n|---|---|---|---|---|---|\n")
            keys = sorted({k[1:3] for k in pts if k[0] == method}, key=lambda k: (not k[0].startswith(OURS), k))
            for tool, setting in keys:
                vals = [v for k, v in pts.items() if k[:3] == (method, tool, setting)]
                kernels = [v[2] for v in vals if v[2] is not None]
                kernel = f"{statistics.median(kernels):.3g} s" if kernels else ""
                f.write(f"| {tool} | {setting} | {len(vals)} | {statistics.median(v[0] for v in vals):.3g} s | {kernel} | "
                        f"{statistics.median(v[1] for v in vals):.2g}, {max(v[1] for v in vals):.2g} |\n")
            cs = [c for c in comparisons if c["method"] == method]
            if not cs:
                continue
            f.write("\n| peer, setting | maps | ours at <= its error, on each map | peer time / ours: median (min-max) | kernels: peer / ours |\n|---|---|---|---|---|\n")
            for peer, setting in sorted({(c["peer"], c["peer_setting"]) for c in cs}):
                pc = [c for c in cs if (c["peer"], c["peer_setting"]) == (peer, setting)]
                ratios = [float(c["ratio"]) for c in pc if c["ratio"]]
                ours = ", ".join(sorted({c["ours_setting"] for c in pc if c["ours_setting"]})) or "none"
                r = f"{statistics.median(ratios):.2g} ({min(ratios):.2g}-{max(ratios):.2g})" if ratios else "no point of ours reaches its error"
                miss = len(pc) - len(ratios)
                kr = [float(c["kernel_ratio"]) for c in pc if c["kernel_ratio"]]
                kernel = f"{statistics.median(kr):.2g} ({min(kr):.2g}-{max(kr):.2g})" if kr else ""
                f.write(f"| {peer} {setting} | {len(pc)} | {ours} | {r}{f'; none on {miss} maps' if ratios and miss else ''} | {kernel} |\n")
    print(f"frontier_plot: charts, comparisons.csv and summary.md in {out_dir}")


if __name__ == "__main__":
    main()
