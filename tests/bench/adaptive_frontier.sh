#!/bin/sh
# Interpolation error against probe count, uniform grids against adaptive placement, on the example
# room and the windowed flat (tests/bench/adaptive_frontier.cpp says what is measured). Writes
# tests/bench/results/adaptive_frontier.csv and one chart per scene,
# tests/bench/results/adaptive_frontier_SCENE.svg (worst and 95th-percentile error against the
# probes baked, test probes counted, log-log), drawn by plain python3 (no plotting library).
# The probes at RAYS rays (4,096), the reference at REFERENCE_RAYS (16,384), the points nearer than
# EXCLUDE (0.05 m) to a surface left out, the "clear" columns for those CLEARANCE (0.15 m) away.
# the "resolved" columns for those where the densest uniform grid is within RESOLVED (0.15) itself.
# ADAPTIVE_UNIFORM and ADAPTIVE_RUNS in the environment change the grids (adaptive_frontier.cpp).
#   tests/bench/adaptive_frontier.sh [BUILD_DIR] [POINTS] [REFERENCE_RAYS] [RAYS] [EXCLUDE] [CLEARANCE] [SCENES] [RESOLVED]
set -eu
here=$(cd "$(dirname "$0")" && pwd)
build=${1:-build}
out="$here/results"
mkdir -p "$out"
"$build/tests/bench/adaptive_frontier" "${2:-150}" "${3:-16384}" "${4:-4096}" "${5:-0.05}" "${6:-0.15}" "${7:-room,flat}" "${8:-0.15}" | tee "$out/adaptive_frontier.csv"
python3 - "$out" <<'PY'
import csv, math, sys
out = sys.argv[1]
rows = list(csv.DictReader(open(out + "/adaptive_frontier.csv")))
for scene in sorted({r["scene"] for r in rows}):
    rs = [r for r in rows if r["scene"] == scene]
    W, H, L, B, T, R = 940, 460, 70, 50, 30, 20
    xs = [float(r["probes_baked"]) for r in rs]
    ys = [float(r[k]) for r in rs for k in ("worst_error", "p95_error")]
    x0, x1 = math.log10(min(xs)) - 0.1, math.log10(max(xs)) + 0.1
    y0, y1 = math.log10(max(min(ys), 1e-3)) - 0.1, math.log10(max(ys)) + 0.1
    px = lambda x: L + (math.log10(x) - x0) / (x1 - x0) * (W - L - R)
    py = lambda y: T + (y1 - math.log10(max(y, 1e-3))) / (y1 - y0) * (H - T - B)
    svg = [f'<svg xmlns="http://www.w3.org/2000/svg" width="{W}" height="{H}" font-family="sans-serif" font-size="12">',
           f'<rect width="{W}" height="{H}" fill="white"/>',
           f'<text x="{W/2}" y="18" text-anchor="middle">{scene}: irradiance interpolation error against probes baked (tests counted)</text>',
           f'<line x1="{L}" y1="{H-B}" x2="{W-R}" y2="{H-B}" stroke="black"/><line x1="{L}" y1="{T}" x2="{L}" y2="{H-B}" stroke="black"/>',
           f'<text x="{W/2}" y="{H-12}" text-anchor="middle">probes baked (log)</text>',
           f'<text x="16" y="{H/2}" transform="rotate(-90 16 {H/2})" text-anchor="middle">relative error (log)</text>']
    for e in range(math.floor(x0), math.ceil(x1) + 1):
        for m in (1, 2, 5):
            v = m * 10 ** e
            if x0 <= math.log10(v) <= x1:
                svg.append(f'<line x1="{px(v):.1f}" y1="{H-B}" x2="{px(v):.1f}" y2="{H-B+4}" stroke="black"/><text x="{px(v):.1f}" y="{H-B+16}" text-anchor="middle">{v:g}</text>')
    for e in range(math.floor(y0), math.ceil(y1) + 1):
        for m in (1, 2, 5):
            v = m * 10 ** e
            if y0 <= math.log10(v) <= y1:
                svg.append(f'<line x1="{L-4}" y1="{py(v):.1f}" x2="{L}" y2="{py(v):.1f}" stroke="black"/><text x="{L-6}" y="{py(v)+4:.1f}" text-anchor="end">{v:g}</text>')
    palette = ["#1f77b4", "#d62728", "#2ca02c", "#9467bd", "#ff7f0e"]
    placements = sorted({r["placement"] for r in rs}, key=lambda p: (p != "uniform", p))
    styles = []
    for i, p in enumerate(placements):
        styles += [(p, "worst_error", palette[i % 5], ""), (p, "p95_error", palette[i % 5], "4 3")]
    for n, (placement, key, colour, dash) in enumerate(styles):
        pts = sorted((float(r["probes_baked"]), float(r[key])) for r in rs if r["placement"] == placement)
        if not pts:
            continue
        path = " ".join(f"{px(x):.1f},{py(y):.1f}" for x, y in pts)
        svg.append(f'<polyline points="{path}" fill="none" stroke="{colour}" stroke-width="2" stroke-dasharray="{dash}"/>')
        svg += [f'<circle cx="{px(x):.1f}" cy="{py(y):.1f}" r="3" fill="{colour}"/>' for x, y in pts]
        ly = T + 14 + 16 * n
        svg.append(f'<line x1="{W-440}" y1="{ly}" x2="{W-410}" y2="{ly}" stroke="{colour}" stroke-width="2" stroke-dasharray="{dash}"/><text x="{W-405}" y="{ly+4}">{placement}, {key.replace("_error", "")}</text>')
    svg.append("</svg>")
    open(f"{out}/adaptive_frontier_{scene}.svg", "w").write("\n".join(svg) + "\n")
PY
