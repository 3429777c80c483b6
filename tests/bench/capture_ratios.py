#!/usr/bin/env python3
"""Time to the same error, `capture` against Cycles (README "Speed against accuracy", issue 14).

    python3 tests/bench/capture_ratios.py frontier.csv

Reads frontier.sh's capture rows and prints a Markdown table: for each Cycles point, our time at
its error, interpolated on our curve (log time against log error, between the two of our points
that bracket its error; our sweep steps 4x in samples, so the nearest point of ours at or below
its error, as comparisons.csv takes it, can cost up to 4x the time the same error needs), and the
ratio Cycles' time / ours, for the whole process and for the kernels (Cycles' six renders, our
capture job's own time); then the median and range of the ratios over the Cycles points that our
curve brackets.
"""
import csv
import math
import statistics
import sys


def at_error(curve, e):
    """Our time at error e on `curve` [(error, seconds)], or None outside it."""
    curve = sorted(curve, reverse=True)  # error falling
    for (e0, t0), (e1, t1) in zip(curve, curve[1:]):
        if e1 <= e <= e0:
            w = (math.log(e) - math.log(e0)) / (math.log(e1) - math.log(e0)) if e0 != e1 else 0.0
            return math.exp(math.log(t0) + w * (math.log(t1) - math.log(t0)))
    return None


def main():
    with open(sys.argv[1]) as f:
        rows = [r for r in csv.DictReader(f) if r["method"] == "capture"]
    ours = [r for r in rows if r["tool"] == "probebake"]
    peers = [r for r in rows if r["tool"] == "cycles"]
    whole = [(float(r["error"]), float(r["seconds"])) for r in ours]
    kernel = [(float(r["error"]), float(r["kernel_seconds"])) for r in ours]
    print("| Cycles | error | whole process | renders | ours at that error: whole process | kernel | ratio, whole process | ratio, kernels |")
    print("|---|---|---|---|---|---|---|---|")
    ratios, kernel_ratios = [], []
    for r in sorted(peers, key=lambda r: -float(r["error"])):
        e, t, k = float(r["error"]), float(r["seconds"]), float(r["kernel_seconds"])
        tw, tk = at_error(whole, e), at_error(kernel, e)
        if tw is None or tk is None:
            print(f"| {r['setting']} | {e:.3g} | {t:.3g} s | {k:.3g} s | outside our curve | | | |")
            continue
        ratios.append(t / tw)
        kernel_ratios.append(k / tk)
        print(f"| {r['setting']} | {e:.3g} | {t:.3g} s | {k:.3g} s | {tw:.3g} s | {tk:.3g} s | {t / tw:.3g} | {k / tk:.3g} |")
    if ratios:
        print(f"\nratio, whole process: median {statistics.median(ratios):.3g} ({min(ratios):.3g}-{max(ratios):.3g}); "
              f"kernels: median {statistics.median(kernel_ratios):.3g} ({min(kernel_ratios):.3g}-{max(kernel_ratios):.3g})")


if __name__ == "__main__":
    main()
