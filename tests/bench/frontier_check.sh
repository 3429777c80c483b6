#!/bin/sh
# The ctest of tests/bench/frontier.sh (so the script cannot rot): runs it in its tiny mode (one
# small map, two points per curve, the example room's probes at two ray counts, no peers) and checks the CSV: every method's rows are there,
# every error is finite, ours are within the project's own bounds, and frontier_measure's exact
# convolution (what peers are measured against) agrees with `prefilter --reference`.
#   tests/bench/frontier_check.sh BUILD_DIR
set -eu
here=$(cd "$(dirname "$0")/../.." && pwd)
build=$(cd "$1" && pwd)
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
FRONTIER_MODE=tiny sh "$here/tests/bench/frontier.sh" "$build" "$work/out" > "$work/log" 2>&1 || { cat "$work/log"; exit 1; }
csv=$work/out/frontier.csv
fail() { echo "frontier_check: $*" >&2; cat "$csv" >&2; exit 1; }
# method setting rows: a chain of 16² has 3 levels (16, 8, 4)
for want in "convert-cube rgba32f 1" "convert-cube rgba16f 1" "convert-cube fast rgba32f 1" "convert-cube fast rgba32f dds 1" "convert-latlong float 1" "convert-latlong fast float 1" \
            "convert-latlong fast rgba32f dds 1" "convert-mirrorball float 1" \
            "sh9 default 1" "sh16 default 1" "prefilter-ggx default 3" "prefilter-ggx --samples 32 3" \
            "prefilter-phong default 3" "prefilter-phong --samples 32 3" "irradiance sh 1" "irradiance brute 1" \
            "stability-ringing-puresun 9 coeffs window none 1" "stability-ringing-grazing 16 coeffs window auto 1" \
            "stability-fireflies default 3" "stability-fireflies --samples 64 --unfiltered 3" \
            "probes rays 64 1" "probes rays 256 1"; do
  set -- $want
  method=$1; rows=$(eval echo \${$#}); setting=$(echo "$want" | cut -d' ' -f2- | sed 's/ [0-9]*$//')
  got=$(awk -F, -v m="$method" -v s="$setting" '$1 == m && $2 == "probebake" && $3 == s' "$csv" | wc -l)
  [ "$got" -eq "$rows" ] || fail "$method '$setting': $got rows, expected $rows"
done
# every error and time finite and non-negative
awk -F, 'NR > 1 && !($9 + 0 >= 0 && $9 + 0 < 1e30 && $7 + 0 > 0) { print; bad = 1 } END { exit bad }' "$csv" || fail "an error or time is not finite"
# ours within the project's bounds: the exact conversions to float rounding, sh to 5e-3 (on this
# 64×32 map its Euler–Maclaurin weights, meant for point-sampled smooth maps, differ from the
# texel-constant exact projection by 2e-3 at 9 coefficients, 3.5e-3 at 16; O(h²)), the
# default chain's levels within 1% (README "Roughness mip chains"), brute irradiance within 1% (here
# its 64² base is magnified from the tiny 16² level 0, so it is not exact)
bound() {  # method setting bound
  awk -F, -v m="$1" -v s="$2" -v b="$3" '$1 == m && $3 == s && $9 + 0 > b { print; bad = 1 } END { exit bad }' "$csv" || fail "$1 $2 above $3"
}
bound convert-cube rgba32f 1e-5
bound convert-cube rgba16f 1e-3
bound convert-cube "fast rgba32f" 0.25  # taps, not exact: 1–14% on the frontier's maps
bound convert-cube "fast rgba32f dds" 0.25
bound sh9 default 5e-3
bound sh16 default 5e-3
bound prefilter-ggx default 0.01
bound prefilter-phong default 0.01
bound irradiance brute 0.01
# the samplers are less accurate than the default convolution on the roughest level
awk -F, '$1 == "prefilter-ggx" && $5 == 2 { e[$3] = $9 } END { exit !(e["--samples 32"] > e["default"]) }' "$csv" ||
  fail "the sampler's error is not above the default convolution's"
# probes: the error against the 4096-ray reference falls with the rays, and the bake reports its time
awk -F, '$1 == "probes" { e[$3] = $9; k[$3] = $8 } END { exit !(e["rays 256"] < e["rays 64"] && e["rays 64"] < 1 && k["rays 64"] > 0) }' "$csv" ||
  fail "probes: the error at 256 rays is not below the error at 64, or no kernel time"
# capture: the error against the 256-sample reference falls with the samples, and the job reports its time
awk -F, '$1 == "capture" { e[$3] = $9; k[$3] = $8 } END { exit !(e["samples 16"] < e["samples 1"] && e["samples 1"] < 2 && k["samples 1"] > 0) }' "$csv" ||
  fail "capture: the error at 16 samples is not below the error at 1, or no kernel time"
# the failure cases fail where the README says, and the defaults hold: unwindowed SH rings below
# zero, the auto window does not; the unfiltered sampler's brightest texel is above the filtered
# one's, and the default convolution keeps every texel within 5% of the exact one (no speckles)
awk -F, '$1 ~ /^stability-ringing/ && $3 ~ /window none/ && !($9 > 0.01) { bad = 1 } $1 ~ /^stability-ringing/ && $3 ~ /window auto/ && $9 != 0 { bad = 1 } END { exit bad }' "$csv" ||
  fail "SH ringing: window none should ring below zero, auto not at all"
awk -F, '$1 == "stability-fireflies" { p[$3 "/" $5] = $9 } END { for (l = 1; l <= 2; ++l) if (!(p["--samples 64 --unfiltered/" l] > p["--samples 64/" l] && p["default/" l] < 1.05)) exit 1 }' "$csv" ||
  fail "fireflies: unfiltered above filtered, and the default within 5%"
# frontier_measure lobe at our roughness (α = r²: 0, 0.25, 1) against `prefilter --reference`
"$build/probebake" convert "$build/corpus/hdri/studio.exr" --negative zero --size 32 --format float -o "$work/in.exr" -q
"$build/probebake" prefilter "$work/in.exr" --size 16 --reference --format rgba32f -o "$work/ref.ktx2" -q
"$build/tests/bench/frontier_measure" lobe ggx 0,0.25,1 "$work/in.exr" "$work/ref.ktx2" > "$work/lobe"
awk '{ if (!($2 + 0 < 1e-5)) bad = 1 } END { exit bad || NR != 3 }' "$work/lobe" || { cat "$work/lobe"; fail "frontier_measure lobe differs from prefilter --reference"; }
echo "frontier_check: $(($(wc -l < "$csv") - 1)) rows, all checks passed"
