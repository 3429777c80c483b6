#!/usr/bin/env python3
"""How many coarse cells any placement on the adaptive lattice must refine at the frontier's points.

Reads the per-point lines adaptive_frontier prints with ADAPTIVE_DUMP=1 (its stderr) from a run
with the uniform 0.6 m grid (the adaptive bakes' coarse grid) and finer grids, e.g.

  ADAPTIVE_DUMP=1 ADAPTIVE_UNIFORM=0.6,0.2 ADAPTIVE_RUNS=none \\
    build/tests/bench/adaptive_frontier 200 16384 4096 0.05 0.15 room 2> room.dump >/dev/null
  python3 tests/bench/adaptive_cells_needed.py room.dump room [TARGET_GRID]

Target T = the 95th percentile of the TARGET_GRID m grid (default 0.2). For the set's 95th
percentile to reach T, all but (N - 1 - round(0.95 (N - 1))) points must be within T. A point the
coarse grid misses by more than T needs its coarse cell refined, and is counted as fixable when
the finer grid is within T there (the level-1 lattice is about as fine). The cells holding the
fixable points, less those whose points the misses allowed can absorb (fewest points first), must
refine: each adds at least 26 probes (a cell inside a refined region) and 56 alone. A bound at
these points only: the points are fewer than the cells, so the whole volume needs more.
"""
import collections
import sys

BOXES = {"room": ((-1.8, 0.2, -2.3), (1.8, 2.8, 2.3), (6, 5, 8), 378), "flat": ((0.3, 0.2, 0.3), (6.7, 2.6, 4.7), (11, 4, 8), 540)}


def main():
    dump, scene = sys.argv[1], sys.argv[2]
    target_grid = float(sys.argv[3]) if len(sys.argv) > 3 else 0.2
    lo, hi, cells, coarse_probes = BOXES[scene]
    errors = collections.defaultdict(dict)
    current = None  # the scene whose lines follow ("SCENE: N of M points kept, ...")
    for line in open(dump):
        if " points kept" in line:
            current = line.split(":")[0]
        elif line.startswith("point,") and current == scene:
            f = line.strip().split(",")
            errors[(f[1], float(f[2]))][(float(f[3]), float(f[4]), float(f[5]))] = float(f[7])
    coarse = errors[("uniform", 0.6)]
    ordered = sorted(errors[("uniform", target_grid)].values())
    n = len(ordered)
    target = ordered[min(n - 1, int(0.95 * (n - 1) + 0.5))]
    allowed = n - 1 - int(0.95 * (n - 1) + 0.5)

    def cell(p):
        return tuple(min(int((p[a] - lo[a]) / (hi[a] - lo[a]) * cells[a]), cells[a] - 1) for a in range(3))

    for (placement, spacing), finer in sorted(errors.items()):
        if placement != "uniform" or spacing >= 0.6:
            continue
        bad = [p for p in coarse if coarse[p] > target]
        unfixable = [p for p in bad if finer[p] > target]
        per_cell = collections.Counter(cell(p) for p in bad if finer[p] <= target)
        budget, need = allowed - len(unfixable), len(per_cell)
        for count in sorted(per_cell.values()):
            if count > budget:
                break
            budget -= count
            need -= 1
        reachable = allowed >= len(unfixable)
        print(f"{scene}: T = {target:.4f} (the {target_grid} m grid's 95th percentile over {n} points, {allowed} may stay above it); "
              f"the 0.6 m grid misses {len(bad)} points, {len(unfixable)} of them also missed by the {spacing} m grid; "
              f"the others lie in {len(per_cell)} cells, at least {need} must refine: "
              f"probes >= {coarse_probes} + 26 x {need} = {coarse_probes + 26 * need} (alone: {coarse_probes + 56 * need})"
              + ("" if reachable else "; not reachable on that lattice"))


main()
