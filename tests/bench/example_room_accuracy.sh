#!/bin/sh
# The example room's default bake (examples/room_bake.json: 120 probes, 2 bounces, the courtyard
# sky) against a 65,536-ray bake of the same build (seed 1000): over SEEDS seeds, the median and
# mean over probes of the RMS coefficient error relative to |L_0| (the README's measure), and the
# RMS relative error of L_0 against the RMS of the probes' own noise estimates (relocated probes
# left out: their positions may differ from the reference's). Extra arguments go
# to `probes` (e.g. --cache-rays 16, --noise-target 0.03).
#   tests/bench/example_room_accuracy.sh BUILD_DIR [RAYS [SEEDS [FLAGS...]]]
set -eu
here=$(cd "$(dirname "$0")" && pwd)
build=$1 rays=${2:-1024} seeds=${3:-4}
shift; [ $# -gt 0 ] && shift; [ $# -gt 0 ] && shift
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
scene="$here/../../examples/room.gltf" bake="$here/../../examples/room_bake.json"
"$build/probebake" probes "$scene" --bake "$bake" --rays 65536 --seed 1000 -o "$work/reference.json" -q
s=1
while [ $s -le "$seeds" ]; do
  "$build/probebake" probes "$scene" --bake "$bake" --rays "$rays" --seed $s "$@" -o "$work/bake-$s.json" -q
  s=$((s + 1))
done
python3 - "$work" "$seeds" "$rays" <<'PY'
import json, math, struct, sys
work, seeds, rays = sys.argv[1], int(sys.argv[2]), sys.argv[3]
def load(path):
    data = open(path, 'rb').read()
    return struct.unpack('<%df' % (len(data) // 4), data)
def luminance(c):
    return 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2]
reference = load(work + '/reference.bin')
reference_relocated = json.load(open(work + '/reference.json'))['probes']['relocated']
count = len(reference) // 27
errors, l0, noise = [], [], []
for s in range(1, seeds + 1):
    got = load('%s/bake-%d.bin' % (work, s))
    probes = json.load(open('%s/bake-%d.json' % (work, s)))['probes']
    estimates, relocated = probes['noise'], probes['relocated']
    for p in range(count):
        if relocated[p] or reference_relocated[p]:
            continue  # its position may differ from the reference's
        r, g = reference[27 * p:27 * (p + 1)], got[27 * p:27 * (p + 1)]
        if luminance(r) <= 0:
            continue
        errors.append(math.sqrt(sum((a - b) ** 2 for a, b in zip(g, r)) / 27) / abs(luminance(r)))
        l0.append(luminance(g) / luminance(r) - 1)
        noise.append(estimates[p])
errors.sort()
rms = lambda v: math.sqrt(sum(e * e for e in v) / len(v))
print('%s rays, %d probe bakes: median %.4f, mean %.4f of |L_0|; L_0 RMS %.4f, noise estimate RMS %.4f (%.2fx)' %
      (rays, len(errors), errors[len(errors) // 2], sum(errors) / len(errors), rms(l0), rms(noise), rms(noise) / rms(l0)))
PY
