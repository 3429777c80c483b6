#!/bin/sh
# The convert and sh rows of "Speed against accuracy" (issue 14) on their own, quicker than the
# whole frontier.sh: lat-long → cube at the default size (`--quality exact` and `fast`) against
# cmft `--filter none` and cmgen `--extract` (and, since cmft reads no EXR, ours and cmft's from
# the same kind of file, an uncompressed float DDS: the "dds" rows), cube → lat-long at the map's
# size (exact and fast) against cmft, and `sh` 9 and 16 against cmgen `--sh=3` (64² cube)
# and google/spherical-harmonics, on frontier.sh's maps, prepared as it prepares them (negatives
# clamped, through RGBE, float EXR; each peer in its own lat-long frame) and measured by the same
# frontier_measure commands (errors: relative RMS against the exact footprint mean, or against
# the exact projection).
#   tests/bench/convert_sh_peers.sh BUILD_DIR [RUNS]        (RUNS: default 7)
# Every job of one map runs RUNS times round-robin (ours and the peers' alternating). Per job it
# prints the median wall time, the median CPU time (user + system, GNU time: what a loaded
# machine disturbs least) and the error; per peer job, the ratio of its time to the time of our
# fastest job on that map whose error is at most the peer's (> 1: ours is faster), wall and CPU.
# Peers as in frontier.sh: CMFT=, CMGEN= (or cmgen on PATH), GOOGLE_SH=; a missing one is skipped.
# FRONTIER_MAPS="a.exr b.exr" replaces the maps (sun30k is then left out).
set -eu
here=$(cd "$(dirname "$0")/../.." && pwd)
build=$(cd "${1:?usage: convert_sh_peers.sh BUILD_DIR [RUNS]}" && pwd)
runs=${2:-7}
pb=$build/probebake
fm=$build/tests/bench/frontier_measure
[ -x "$pb" ] && [ -x "$fm" ] || { echo "convert_sh_peers.sh: build the project first" >&2; exit 1; }
[ -x /usr/bin/time ] || { echo "convert_sh_peers.sh: needs GNU time (/usr/bin/time)" >&2; exit 1; }
cmgen=${CMGEN:-$(command -v cmgen || true)}
cmft=${CMFT:-}
gsh=${GOOGLE_SH:-}
[ -n "$cmgen" ] && [ -x "$cmgen" ] || { cmgen=; echo "convert_sh_peers.sh: cmgen not found, skipped (CMGEN=)" >&2; }
[ -n "$cmft" ] && [ -x "$cmft" ] || { cmft=; echo "convert_sh_peers.sh: cmft not found, skipped (CMFT=)" >&2; }
[ -n "$gsh" ] && [ -x "$gsh" ] || { gsh=; echo "convert_sh_peers.sh: google SH driver not found, skipped (GOOGLE_SH=)" >&2; }
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
. "$here/tests/bench/timing.sh"

maps=${FRONTIER_MAPS:-"$here/examples/courtyard.exr ${PROBEBAKE_SHARED_DIR:-$here/../shared/data}/sunset.exr $build/corpus/hdri/studio.exr $build/corpus/hdri/forest.exr"}
if [ -z "${FRONTIER_MAPS:-}" ]; then
  "$fm" with-sun "$here/examples/courtyard.exr" 700 140 30000 "$work/sun30k.exr"
  maps="$maps $work/sun30k.exr"
fi
sep=$(printf '\037')
job() { printf "%s$sep%s$sep%s$sep%s\n" "$1" "$2" "$3" "$4" >> "$work/jobs"; }  # METHOD TOOL COMMAND MEASURE

printf '%-8s %-12s %-26s %9s %9s %12s\n' map method "tool setting" wall_s cpu_s error
for m in $maps; do
  [ -f "$m" ] || { echo "convert_sh_peers.sh: $m not found, skipped" >&2; continue; }
  n=$(basename "$m" .exr)
  w=$work/$n
  "$pb" convert "$m" --negative zero -o "$w.raw.hdr" -q
  "$pb" convert "$w.raw.hdr" --format float -o "$w.exr" -q
  in=$w.exr
  size=$("$pb" info "$in" --json | sed -n 's/.*"height": *\([0-9]*\).*/\1/p' | head -1)
  cube=$((size / 2))
  [ -n "$cmgen" ] && "$fm" reframe "$in" "$w.cmgen.exr" "$cube"
  if [ -n "$cmft" ]; then "$fm" reframe "$in" "$w.cmft.exr" "$cube" mirror; "$pb" convert "$w.cmft.exr" -o "$w.cmft.hdr" -q; fi
  [ -n "$gsh" ] && "$fm" raw "$in" "$w.raw"
  for c in 9 16; do "$fm" sh-exact "$in" $c > "$w.shref$c"; done
  : > "$work/jobs"
  job convert-cube "probebake exact" "'$pb' convert '$in' -o '$w.e.ktx2' --format rgba32f -q" "'$fm' resample '$w.e.ktx2' '$in'"
  job convert-cube "probebake fast" "'$pb' convert '$in' -o '$w.f.ktx2' --format rgba32f --quality fast -q" "'$fm' resample '$w.f.ktx2' '$in'"
  job convert-cube "probebake fast rgba16f" "'$pb' convert '$in' -o '$w.h.ktx2' --quality fast -q" "'$fm' resample '$w.h.ktx2' '$in'"
  [ -n "$cmft" ] && job convert-cube "cmft none" "'$cmft' --input '$w.cmft.hdr' --filter none --dstFaceSize $cube --outputNum 1 --output0 '$w.cmft_cube' --output0params dds,rgba32f,cubemap --silent" \
    "'$fm' resample '$w.cmft_cube.dds' '$in'"
  # The same job from an uncompressed float DDS lat-long, which both read (cmft reads no EXR, and
  # its .hdr is cheaper to decode than our ZIP float EXR): the reading costs then compare alike.
  "$pb" convert "$in" --to latlong --format rgba32f -o "$w.ll.dds" -q
  job convert-cube "probebake fast dds" "'$pb' convert '$w.ll.dds' -o '$w.fd.ktx2' --format rgba32f --quality fast -q" "'$fm' resample '$w.fd.ktx2' '$in'"
  if [ -n "$cmft" ]; then
    "$pb" convert "$w.cmft.exr" --to latlong --format rgba32f -o "$w.cmft.dds" -q
    job convert-cube "cmft none dds" "'$cmft' --input '$w.cmft.dds' --filter none --dstFaceSize $cube --outputNum 1 --output0 '$w.cmftd_cube' --output0params dds,rgba32f,cubemap --silent" \
      "'$fm' resample '$w.cmftd_cube.dds' '$in'"
  fi
  [ -n "$cmgen" ] && job convert-cube "cmgen extract" "rm -rf '$w.x' && '$cmgen' --size=$cube --extract='$w.x' -f exr -q '$w.cmgen.exr'" \
    "cd '$w.x/$n.cmgen' && for f in px nx py ny pz nz; do ln -sf \$f.exr face_\$f.exr; done && '$fm' resample face_px.exr '$in'"
  # cube → lat-long at the map's size from the same exact cube (a DX10 DDS, which cmft reads; its
  # lat-long mirrored back into our frame, as frontier.sh does), against the exact mean
  "$pb" convert "$in" -o "$w.cube.dds" --format rgba32f -q
  job convert-latlong "probebake exact" "'$pb' convert '$w.cube.dds' --to latlong --size $size --format float -o '$w.back.exr' -q" "'$fm' resample '$w.back.exr' '$w.cube.dds'"
  job convert-latlong "probebake fast" "'$pb' convert '$w.cube.dds' --to latlong --size $size --format float --quality fast -o '$w.backf.exr' -q" \
    "'$fm' resample '$w.backf.exr' '$w.cube.dds'"
  [ -n "$cmft" ] && job convert-latlong "cmft none" "'$cmft' --input '$w.cube.dds' --filter none --outputNum 1 --output0 '$w.cmft_ll' --output0params hdr,rgbe,latlong --silent" \
    "'$pb' convert '$w.cmft_ll.hdr' --format float -o '$w.cmft_ll.exr' -q && '$fm' reframe '$w.cmft_ll.exr' '$w.cmft_llours.exr' $cube mirror && '$fm' resample '$w.cmft_llours.exr' '$w.cube.dds'"
  # The same, both writing an uncompressed float DDS lat-long (our float EXR is ZIP-compressed, most of
  # the fast job's time; cmft's .hdr is run-length coded): the "dds" rows
  job convert-latlong "probebake fast dds" "'$pb' convert '$w.cube.dds' --to latlong --size $size --format rgba32f --quality fast -o '$w.backf.dds' -q" \
    "'$fm' resample '$w.backf.dds' '$w.cube.dds'"
  [ -n "$cmft" ] && job convert-latlong "cmft none dds" "'$cmft' --input '$w.cube.dds' --filter none --outputNum 1 --output0 '$w.cmftd_ll' --output0params dds,rgba32f,latlong --silent" \
    "'$pb' convert '$w.cmftd_ll.dds' --format float -o '$w.cmftd_ll.exr' -q && '$fm' reframe '$w.cmftd_ll.exr' '$w.cmftd_llours.exr' $cube mirror && '$fm' resample '$w.cmftd_llours.exr' '$w.cube.dds'"
  for c in 9 16; do
    job sh$c "probebake" "'$pb' sh '$in' --coeffs $c --json -o '$w.sh$c.json' -q" "'$fm' sh-error '$w.sh$c.json' '$w.shref$c'"
    [ -n "$gsh" ] && job sh$c "google-sh" "'$gsh' '$w.raw' $c '$w.gsh$c.grid'" "'$fm' sh-grid-error '$w.gsh$c.grid' '$w.shref$c'"
  done
  [ -n "$cmgen" ] && job sh9 "cmgen size 64" "'$cmgen' --size=64 --sh=3 --sh-shader --sh-window=no --sh-output='$w.cmgen_sh.txt' -q '$w.cmgen.exr'" \
    "sed 's/[(),;]/ /g; s|//.*||' '$w.cmgen_sh.txt' > '$w.cmgen_sh.rgb' && '$fm' sh-error-filament '$w.cmgen_sh.rgb' '$w.shref9'"
  rep=0
  while [ $rep -lt "$runs" ]; do
    k=0
    while IFS=$sep read -r method tool cmd measure; do
      k=$((k + 1))
      s=$(date +%s.%N)
      /usr/bin/time -f '%U %S' -o "$work/cpu" sh -c "$cmd" < /dev/null > /dev/null 2>&1 || { echo "convert_sh_peers.sh: $tool $method failed on $n" >&2; exit 1; }
      e=$(date +%s.%N)
      awk "BEGIN { print $e - $s }" >> "$work/wall$k"
      awk '{ print $1 + $2 }' "$work/cpu" >> "$work/cpu$k"
    done < "$work/jobs"
    rep=$((rep + 1))
  done
  k=0
  : > "$work/rows"
  while IFS=$sep read -r method tool cmd measure; do
    k=$((k + 1))
    err=$(sh -c "$measure" < /dev/null | awk '{ if ($2 > e) e = $2 } END { print e + 0 }')
    wall=$(median < "$work/wall$k"); cpu=$(median < "$work/cpu$k")
    rm -f "$work/wall$k" "$work/cpu$k"
    printf '%-8s %-12s %-26s %9.4f %9.4f %12.4g\n' "$n" "$method" "$tool" "$wall" "$cpu" "$err"
    echo "$method|$tool|$wall|$cpu|$err" >> "$work/rows"
  done < "$work/jobs"
  # Each peer against our fastest job of the same method at an error at most its own.
  awk -F'|' -v map="$n" '
    { method[NR] = $1; tool[NR] = $2; wall[NR] = $3; cpu[NR] = $4; err[NR] = $5 }
    END {
      for (p = 1; p <= NR; ++p) {
        if (tool[p] ~ /^probebake/) continue
        bw = -1; bc = -1
        for (o = 1; o <= NR; ++o) {
          if (method[o] != method[p] || tool[o] !~ /^probebake/ || err[o] > err[p]) continue
          if (bw < 0 || wall[o] < bw) { bw = wall[o]; bwt = tool[o] }
          if (bc < 0 || cpu[o] < bc) bc = cpu[o]
        }
        if (bw < 0) printf "%-8s %-12s %-26s no point of ours at its error\n", map, method[p], tool[p]
        else printf "%-8s %-12s %-26s ratio (its time / ours, %s): wall %.2f, cpu %.2f\n", map, method[p], tool[p], bwt, wall[p] / bw, cpu[p] / bc
      }
    }' "$work/rows"
done
