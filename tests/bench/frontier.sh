#!/bin/sh
# Speed against accuracy (README "Speed against accuracy", issue 14): every method's quality knob
# swept on a subset of the real corpus, each point's whole-process time (median of RUNS runs, all
# the points of one map and method run round-robin, ours and the peers' alternating, so load drift
# hits them alike) and its error against an exact reference, written as a CSV of every point and
# error(log)-against-time(log) charts (SVG, matplotlib), with each peer comparison as a ratio.
#   tests/bench/frontier.sh BUILD_DIR [OUT_DIR]      (OUT_DIR: BUILD_DIR/frontier)
# Errors are the relative RMS of the accuracy figures (lib/prefilter/chain_error.h: solid-angle
# weighted, over R, G and B), computed by BUILD_DIR/tests/bench/frontier_measure:
#   convert      against the exact footprint mean (Resample with exactAbove = 0)
#   sh           against the exact projection of the texel-constant map (Gauss–Legendre in each texel)
#   prefilter    against the exact convolution of the exact 128² level 0 at each tool's own roughness or
#                exponent per level (for ours the same sums as `prefilter --reference`), on a grid of
#                ~32² texels a face; a chain's point is its worst level
#   irradiance   against the exact cosine convolution of a 128² exact cube
#   probes       against a converged bake (ours at 262,144 rays, checked by Cycles at 256 samples a
#                pixel): RMS over coefficients relative to L_0, RMS over four probes of the example room
#   capture      against a converged capture (ours at 4096 samples a texel, checked by Cycles at 256
#                samples a pixel): the relative RMS over the 64² cube
# Every tool reads the same input: the map with negatives clamped, through Radiance RGBE (cmft reads
# .hdr) and back to a float EXR, so no tool is handed more precision than another.
# Environment:
#   FRONTIER_MODE=tiny   one small map, two points per curve, no peers (the ctest; seconds)
#   FRONTIER_RUNS=N      runs per point (default 3; tiny 1)
#   FRONTIER_CYCLES_RUNS=N  runs per Cycles point (default 1)
#   FRONTIER_SECTIONS="maps probes capture stability"  the parts to run (default all four): the map
#                        methods (convert, sh, prefilter, irradiance), probes against Cycles, capture
#                        against Cycles, stability; or "prefilter": the GGX chains alone (ours and
#                        cmgen's) on the maps, a part of "maps"
#   FRONTIER_MAPS="a b"  lat-long EXRs instead of the default subset (courtyard, sunset, studio,
#                        forest and sun30k, the courtyard with a one-texel 30,000-nit sun)
#   OLD_PROBEBAKE=PATH   another build's probebake as a baseline curve (e.g. /work/main/build/probebake)
#   CMGEN=PATH           Filament's cmgen (Debian: libfilament-tools); found on PATH if unset
#   CMFT=PATH            cmft's cmftRelease binary (dariomanesku/cmft, built by hand)
#   GOOGLE_SH=PATH       a driver built by hand against google/spherical-harmonics: `PATH IN COEFFS GRID`
#                        reads IN (frontier_measure raw: "W H\n", then W·H·3 floats, rows top
#                        first), projects it with ProjectEnvironment at order 1, 2 or 3 for COEFFS
#                        4, 9 or 16, prints "kernel_seconds=S" (the projection alone) and writes
#                        GRID: "128 64\n", then "r g b" per texel of a 128×64 lat-long, rows top
#                        first, its reconstruction (EvalSHSum) at ImageXToPhi/ImageYToTheta of each
#   BLENDER=PATH         Blender with Cycles (Debian: blender 3.4), the peer of `probes` and `capture`;
#                        found on PATH if unset; tests/bench/cycles_probe.py sets the scene up as
#                        probebake bakes it, tests/bench/cycles_capture.py renders it into a cube
# A peer that is not found is skipped with a message naming its variable.
set -eu
here=$(cd "$(dirname "$0")/../.." && pwd)
build=$(cd "${1:?usage: frontier.sh BUILD_DIR [OUT_DIR]}" && pwd)
out=${2:-$build/frontier}
mode=${FRONTIER_MODE:-full}
pb=$build/probebake
fm=$build/tests/bench/frontier_measure
[ -x "$pb" ] && [ -x "$fm" ] || { echo "frontier.sh: $pb or $fm is missing: build the project first" >&2; exit 1; }
if [ "$mode" = tiny ]; then runs=${FRONTIER_RUNS:-1}; else runs=${FRONTIER_RUNS:-3}; fi
sections=${FRONTIER_SECTIONS:-maps probes capture stability}
want() { case " $sections " in *" $1 "*) return 0 ;; esac; return 1; }
mkdir -p "$out"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
. "$here/tests/bench/timing.sh"
csv=$out/frontier.csv
echo "method,tool,setting,map,level,parameter,seconds,kernel_seconds,error" > "$csv"

# --- peers -------------------------------------------------------------------------------------
old=${OLD_PROBEBAKE:-}
cmgen=${CMGEN:-$(command -v cmgen || true)}
cmft=${CMFT:-}
gsh=${GOOGLE_SH:-}
blender=${BLENDER:-$(command -v blender || true)}
if [ "$mode" = tiny ]; then old=; cmgen=; cmft=; gsh=; blender=; fi
for peer in "cmgen:$cmgen:CMGEN=/path/to/cmgen (Debian package libfilament-tools)" \
            "cmft:$cmft:CMFT=/path/to/cmftRelease (dariomanesku/cmft, built by hand)" \
            "google-sh:$gsh:GOOGLE_SH=/path/to/driver (a driver of google/spherical-harmonics, see this script's header)" \
            "cycles:$blender:BLENDER=/path/to/blender (Debian package blender, 3.4)"; do
  name=${peer%%:*}; rest=${peer#*:}; path=${rest%%:*}; how=${rest#*:}
  if [ -z "$path" ] || [ ! -x "$path" ]; then
    [ "$mode" = tiny ] || echo "frontier.sh: $name not found, skipped: set $how" >&2
  fi
done
[ -n "$cmgen" ] && [ ! -x "$cmgen" ] && cmgen=
[ -n "$cmft" ] && [ ! -x "$cmft" ] && cmft=
[ -n "$gsh" ] && [ ! -x "$gsh" ] && gsh=
[ -n "$blender" ] && [ ! -x "$blender" ] && blender=

# --- inputs ------------------------------------------------------------------------------------
corpus=$build/corpus/hdri
shared=${PROBEBAKE_SHARED_DIR:-$here/../shared/data}
if [ "$mode" = tiny ]; then
  maps=${FRONTIER_MAPS:-$corpus/studio.exr}
else
  maps=${FRONTIER_MAPS:-"$here/examples/courtyard.exr $shared/sunset.exr $corpus/studio.exr $corpus/forest.exr"}
fi
# prep NAME SOURCE: $work/NAME.exr (float, clamped, through RGBE) and $work/NAME.hdr
prep() {
  if [ "$mode" = tiny ]; then
    "$pb" convert "$2" --negative zero --size 32 -o "$work/$1.raw.hdr" -q
  else
    "$pb" convert "$2" --negative zero -o "$work/$1.raw.hdr" -q
  fi
  "$pb" convert "$work/$1.raw.hdr" --format float -o "$work/$1.exr" -q
  "$pb" convert "$work/$1.exr" -o "$work/$1.hdr" -q
}
names=
want_maps() { want maps || want prefilter; }  # the map loop: every map method, or the GGX chains alone
want_maps || maps=
for m in $maps; do
  [ -f "$m" ] || { echo "frontier.sh: $m not found, skipped" >&2; continue; }
  n=$(basename "$m" .exr)
  case " $names " in *" $n "*) n=$n-$(echo "$m" | cksum | cut -c1-4) ;; esac
  prep "$n" "$m"
  names="$names $n"
done
if want_maps && [ "$mode" != tiny ] && [ -z "${FRONTIER_MAPS:-}" ]; then  # sun30k: the corpus's one-texel 30,000-nit sun
  "$fm" with-sun "$here/examples/courtyard.exr" 700 140 30000 "$work/sun30k.src.exr"
  prep sun30k "$work/sun30k.src.exr"
  names="$names sun30k"
fi
[ -n "$names" ] || ! want_maps || { echo "frontier.sh: no input map found" >&2; exit 1; }

# --- jobs --------------------------------------------------------------------------------------
# A job is one line of $work/jobs, fields separated by the unit separator (037): METHOD TOOL SETTING PARAMETERS COMMAND MEASURE [RUNS]. COMMAND is timed
# (sh -c); MEASURE prints "LEVEL ERROR" lines; PARAMETERS is a comma list, one value per level
# (roughness, α or exponent), or empty. A COMMAND that prints "kernel_seconds=S" reports a kernel time.
# RUNS, when given and below the script's, caps that job's runs (it takes part in the first RUNS rounds).
sep=$(printf '\037')  # not whitespace: empty fields stay fields
job() { printf "%s$sep%s$sep%s$sep%s$sep%s$sep%s$sep%s\n" "$1" "$2" "$3" "$4" "$5" "$6" "${7:-}" >> "$work/jobs"; }

# run_jobs MAP: every job RUNS times, round-robin, then its errors, into the CSV.
run_jobs() {
  map=$1
  rep=0
  while [ $rep -lt "$runs" ]; do
    k=0
    while IFS=$sep read -r method tool setting params cmd measure jruns; do
      k=$((k + 1))
      [ -n "$jruns" ] && [ "$rep" -ge "$jruns" ] && continue
      s=$(date +%s.%N)
      if ! sh -c "$cmd" < /dev/null > "$work/job$k.out" 2> "$work/job$k.err"; then
        echo "frontier.sh: $tool $method $setting failed on $map: $(head -c 300 "$work/job$k.err")" >&2
        echo fail >> "$work/job$k.times"
        continue
      fi
      e=$(date +%s.%N)
      awk "BEGIN { print $e - $s }" >> "$work/job$k.times"
      sed -n 's/.*kernel_seconds=\([0-9.e+-]*\).*/\1/p' "$work/job$k.out" >> "$work/job$k.kernel"
    done < "$work/jobs"
    rep=$((rep + 1))
  done
  k=0
  while IFS=$sep read -r method tool setting params cmd measure jruns; do
    k=$((k + 1))
    if grep -q fail "$work/job$k.times"; then rm -f "$work/job$k".*; continue; fi
    t=$(median < "$work/job$k.times")
    kt=
    [ -s "$work/job$k.kernel" ] && kt=$(median < "$work/job$k.kernel")
    if sh -c "$measure" < /dev/null > "$work/job$k.errors" 2> "$work/job$k.err"; then
      while read -r level error; do
        p=$(echo "$params" | cut -d, -f$((level + 1)))
        echo "$method,$tool,$setting,$map,$level,$p,$t,$kt,$error" >> "$csv"
      done < "$work/job$k.errors"
    else
      echo "frontier.sh: measuring $tool $method $setting on $map failed: $(head -c 300 "$work/job$k.err")" >&2
    fi
    rm -f "$work/job$k".*
  done < "$work/jobs"
  : > "$work/jobs"
}

# Our chains' per-level roughness r_k = k/(N − 1) (CONVENTIONS.md), N = levels down to 4² faces.
our_roughness() {  # SIZE
  n=0; s=$1; while [ "$s" -ge 4 ]; do n=$((n + 1)); s=$((s / 2)); done
  awk -v n=$n 'BEGIN { for (k = 0; k < n; ++k) printf "%s%.6g", (k ? "," : ""), (n > 1 ? k / (n - 1) : 0) }'
}

# chain: level 0's face edge; irr: the irradiance map's; irrbase: the cube its reference convolves
# (the irradiance jobs' level 0, from which ours takes its SH or its 64² brute-force base)
if [ "$mode" = tiny ]; then chain=16; irr=8; irrbase=16; else chain=128; irr=32; irrbase=128; fi
: > "$work/jobs"
for n in $names; do
  in=$work/$n.exr
  w=$work/$n
  size=$("$pb" info "$in" --json | sed -n 's/.*"height": *\([0-9]*\).*/\1/p' | head -1)
  cube=$((size / 2))  # the default size: the input's texel count
  # Each peer is handed the map in its own lat-long frame, so that it sees every texel in our
  # direction (whole columns moved: exact). cmgen (mirroring on, its default) turns the map a
  # quarter turn about +Y against CONVENTIONS.md; cmft mirrors it (NOTES.md: centre +Z, u = 0.25
  # is −X). Checked by the error of each one's plain conversion (convert-cube rows).
  if [ -n "$cmgen" ]; then "$fm" reframe "$in" "$w.cmgen.exr" $((size / 2)); fi
  if [ -n "$cmft" ]; then
    "$fm" reframe "$in" "$w.cmft.exr" $((size / 2)) mirror
    "$pb" convert "$w.cmft.exr" -o "$w.cmft.hdr" -q
  fi
  [ -n "$gsh" ] && "$fm" raw "$in" "$w.raw"

  if want maps; then
  # convert: lat-long → cube, cube → lat-long, → mirror ball
  job convert-cube probebake rgba32f "" "'$pb' convert '$in' -o '$w.cube32.ktx2' --format rgba32f -q" "'$fm' resample '$w.cube32.ktx2' '$in'"
  job convert-cube probebake rgba16f "" "'$pb' convert '$in' -o '$w.cube16.ktx2' -q" "'$fm' resample '$w.cube16.ktx2' '$in'"
  job convert-cube probebake "fast rgba32f" "" "'$pb' convert '$in' -o '$w.cubefast.ktx2' --format rgba32f --quality fast -q" "'$fm' resample '$w.cubefast.ktx2' '$in'"
  # the same from an uncompressed float DDS lat-long (what cmft reads costs it far less to decode
  # than our ZIP float EXR: from the same kind of file the reading costs compare alike)
  "$pb" convert "$in" --to latlong --format rgba32f -o "$w.ll.dds" -q
  job convert-cube probebake "fast rgba32f dds" "" "'$pb' convert '$w.ll.dds' -o '$w.cubefastd.ktx2' --format rgba32f --quality fast -q" "'$fm' resample '$w.cubefastd.ktx2' '$in'"
  [ -n "$old" ] && job convert-cube probebake-old rgba32f "" "'$old' convert '$in' -o '$w.cubeold.ktx2' --format rgba32f -q" "'$fm' resample '$w.cubeold.ktx2' '$in'"
  [ -n "$cmgen" ] && job convert-cube cmgen extract "" "'$cmgen' --size=$cube --extract='$w.cmgen_x' -f exr -q '$w.cmgen.exr'" \
    "cd '$w.cmgen_x/$n.cmgen' && for f in px nx py ny pz nz; do ln -sf \$f.exr face_\$f.exr; done && '$fm' resample face_px.exr '$in'"
  [ -n "$cmft" ] && job convert-cube cmft none "" "'$cmft' --input '$w.cmft.hdr' --filter none --dstFaceSize $cube --outputNum 1 --output0 '$w.cmft_cube' --output0params dds,rgba32f,cubemap --silent" \
    "'$fm' resample '$w.cmft_cube.dds' '$in'"
  job convert-latlong probebake float "" "'$pb' convert '$w.cube32.ktx2' --to latlong --size $size --format float -o '$w.back.exr' -q" "'$fm' resample '$w.back.exr' '$w.cube32.ktx2'"
  job convert-latlong probebake "fast float" "" "'$pb' convert '$w.cube32.ktx2' --to latlong --size $size --format float --quality fast -o '$w.backfast.exr' -q" "'$fm' resample '$w.backfast.exr' '$w.cube32.ktx2'"
  # the same writing an uncompressed float DDS (our float EXR is ZIP-compressed: deflate is most of
  # the fast job's time; cmft's .hdr is run-length coded)
  job convert-latlong probebake "fast rgba32f dds" "" "'$pb' convert '$w.cube32.ktx2' --to latlong --size $size --format rgba32f --quality fast -o '$w.backfast.dds' -q" "'$fm' resample '$w.backfast.dds' '$w.cube32.ktx2'"
  # cmft's cube -> lat-long from the same exact cube (as a DX10 DDS, which it reads), its lat-long
  # (4 faces × 2 faces, cmft's frame) mirrored back into ours; neither peer writes a mirror ball
  if [ -n "$cmft" ]; then
    "$pb" convert "$in" -o "$w.cube32.dds" --format rgba32f -q
    job convert-latlong cmft none "" "'$cmft' --input '$w.cube32.dds' --filter none --outputNum 1 --output0 '$w.cmft_ll' --output0params hdr,rgbe,latlong --silent" \
      "'$pb' convert '$w.cmft_ll.hdr' --format float -o '$w.cmft_ll.exr' -q && '$fm' reframe '$w.cmft_ll.exr' '$w.cmft_llours.exr' $((size / 2)) mirror && '$fm' resample '$w.cmft_llours.exr' '$w.cube32.ktx2'"
  fi
  job convert-mirrorball probebake float "" "'$pb' convert '$in' --to mirrorball --size $cube --format float -o '$w.ball.exr' -q" "'$fm' resample '$w.ball.exr' '$in' mirrorball"
  run_jobs "$n"

  # sh: 9 and 16 coefficients against the exact projection
  for c in 9 16; do
    "$fm" sh-exact "$in" $c > "$w.shref$c"
    job sh$c probebake default "" "'$pb' sh '$in' --coeffs $c --json -o '$w.sh$c.json' -q" "'$fm' sh-error '$w.sh$c.json' '$w.shref$c'"
    [ -n "$gsh" ] && job sh$c google-sh default "" "'$gsh' '$w.raw' $c '$w.gsh$c.grid'" "'$fm' sh-grid-error '$w.gsh$c.grid' '$w.shref$c'"
    # cmft's shcoeffs: always 25 coefficients in its own basis, reconstructed from the first 9 or 16
    [ -n "$cmft" ] && job sh$c cmft shcoeffs "" "'$cmft' --input '$w.cmft.hdr' --filter shcoeffs --outputNum 1 --output0 '$w.cmft_sh$c' --silent" \
      "'$fm' cmft-sh-grid '$w.cmft_sh$c.c' $c '$w.cmft_sh$c.grid' && '$fm' sh-grid-error '$w.cmft_sh$c.grid' '$w.shref$c'"
  done
  # cmgen: 9 coefficients in Filament's stored form (--sh-shader), projected from a cube of --size
  if [ -n "$cmgen" ]; then
    for s in 64 $cube; do
      job sh9 cmgen "size $s" "" "'$cmgen' --size=$s --sh=3 --sh-shader --sh-window=no --sh-output='$w.cmgen_sh$s.txt' -q '$w.cmgen.exr'" \
        "sed 's/[(),;]/ /g; s|//.*||' '$w.cmgen_sh$s.txt' > '$w.cmgen_sh$s.rgb' && '$fm' sh-error-filament '$w.cmgen_sh$s.rgb' '$w.shref9'"
    done
  fi
  run_jobs "$n"

  fi

  # prefilter: GGX and Phong chains, the convolution's tolerance (down to 1, about cmgen's error at
  # its fewest samples) and the sampler's samples
  if [ "$mode" = tiny ]; then
    settings="default|--samples 32"
  else
    settings="--tolerance 1|--tolerance 0.3|--tolerance 0.1|--tolerance 0.05|--tolerance 0.02|default|--tolerance 0.001|--samples 16|--samples 64|--samples 256"
  fi
  models="ggx phong"; want maps || models=ggx
  for model in $models; do
    # the reference, once per map and lobe: frontier_measure's exact convolution, the same sums as
    # `prefilter --reference` (bit-identical; frontier_check.sh asserts it) on a grid of ~32² texels
    # a face (the exact reference at 128² takes minutes for Phong)
    r=$(our_roughness $chain)
    alphas=$(echo "$r" | tr ',' '\n' | awk '{ printf "%s%.9g", (NR > 1 ? "," : ""), $1 * $1 }')
    "$fm" lobe-ref $model $alphas "$in" $chain "$w.ref_$model"
    echo "$settings" | tr '|' '\n' > "$work/settings"
    i=0
    while read -r s; do
      i=$((i + 1))
      flags=$s; [ "$s" = default ] && flags=
      job prefilter-$model probebake "$s" "$r" "'$pb' prefilter '$in' --model $model --size $chain --format rgba32f $flags -o '$w.$model$i.ktx2' -q" \
        "'$fm' lobe-error '$w.ref_$model' '$w.$model$i.ktx2'"
    done < "$work/settings"
    # cmgen's GGX chain (levels down to 16², lod k/(L − 1) → perceptual roughness 1 − √(1 − lod),
    # α = its square), at its sample counts
    if [ "$model" = ggx ] && [ -n "$cmgen" ]; then
      levels=0; s=$chain; while [ "$s" -ge 16 ]; do levels=$((levels + 1)); s=$((s / 2)); done
      alphas=$(awk -v n=$levels 'BEGIN { for (k = 0; k < n; ++k) { r = 1 - sqrt(1 - k / (n - 1)); printf "%s%.9g", (k ? "," : ""), r * r } }')
      "$fm" lobe-ref ggx $alphas "$in" $chain "$w.ref_cmgen"
      files=; k=0; while [ $k -lt $levels ]; do files="$files '$w.cmgen_ldN/$n.cmgen/m${k}_px.exr'"; k=$((k + 1)); done
      for N in 64 256 1024; do
        job prefilter-ggx cmgen "--ibl-samples $N" "$alphas" "'$cmgen' --size=$chain --ibl-ld='$w.cmgen_ld$N' --ibl-samples=$N -f exr -q '$w.cmgen.exr'" \
          "'$fm' lobe-error '$w.ref_cmgen' $(echo "$files" | sed "s/cmgen_ldN/cmgen_ld$N/g")"
      done
    fi
    # cmft's Phong chain (--excludeBase: level 0 is its resampled input; mip m has the exponent
    # 2^(10 (1 − m/(M − 1)) + 1), its defaults' scale and bias), from a source of 128² or 64² faces
    if [ "$model" = phong ] && [ -n "$cmft" ]; then
      mips=$(echo "$r" | tr ',' '\n' | wc -l)
      alphas=$(awk -v n=$mips 'BEGIN { for (m = 0; m < n; ++m) { s = 2 ^ (10 * (1 - m / (n - 1 - 1e-7)) + 1); printf "%s%.9g", (m ? "," : ""), (m ? sqrt(2 / (s + 2)) : 0) } }')
      "$fm" lobe-ref phong $alphas "$in" $chain "$w.ref_cmft"
      for src in $chain $((chain / 2)); do
        job prefilter-phong cmft "srcFaceSize $src" "$alphas" "'$cmft' --input '$w.cmft.hdr' --filter radiance --srcFaceSize $src --dstFaceSize $chain --excludeBase true --mipCount $mips --glossScale 10 --glossBias 1 --lightingModel phong --edgeFixup none --numCpuProcessingThreads 3 --useOpenCL false --outputNum 1 --output0 '$w.cmft_rad$src' --output0params dds,rgba32f,cubemap --silent" \
          "'$fm' lobe-error '$w.ref_cmft' '$w.cmft_rad$src.dds'"
      done
    fi
    run_jobs "$n"
  done

  # irradiance E/π: 9 SH coefficients and brute force, against the exact cosine convolution
  want maps || { rm -rf "$w".*; continue; }
  "$fm" lobe-ref phong 0.816496580927726 "$in" $irr "$w.ref_irr" $irrbase
  for method in sh brute; do
    job irradiance probebake $method "" "'$pb' prefilter '$in' --size $irrbase --levels 1 --format rgba32f -o '$w.irrchain.ktx2' --irradiance '$w.irr_$method.ktx2' --irradiance-size $irr --irradiance-method $method -q" \
      "'$fm' lobe-error '$w.ref_irr' '$w.irr_$method.ktx2'"
  done
  [ -n "$cmft" ] && job irradiance cmft sh "" "'$cmft' --input '$w.cmft.hdr' --filter irradiance --dstFaceSize $irr --outputNum 1 --output0 '$w.cmft_irr' --output0params dds,rgba32f,cubemap --silent" \
    "'$fm' lobe-error '$w.ref_irr' '$w.cmft_irr.dds'"
  [ -n "$cmgen" ] && job irradiance cmgen "ibl-irradiance" "" "'$cmgen' --size=$irr --ibl-irradiance='$w.cmgen_irr' -f exr -q '$w.cmgen.exr'" \
    "'$fm' lobe-error '$w.ref_irr' '$w.cmgen_irr/$n.cmgen/i_px.exr'"
  run_jobs "$n"
  rm -rf "$w".* "$w".*
done

# --- probes against Cycles: the example room ----------------------------------------------------
# Four probes of examples/room.gltf under the courtyard (negatives clamped, float EXR: both tools
# read the same map), 2 bounces, the spot light left out of both (Cycles' spot cone edge is a
# smoothstep, not glTF's; cycles_probe.py deletes it, our bake excludes its node). The reference
# is our bake at $probe_ref rays, checked against Cycles' most converged point (its error is the
# last Cycles row's). Ours: rays per probe; Cycles (BLENDER, tests/bench/cycles_probe.py): a
# panorama per probe of W×W/2 pixels at S samples, projected by `probebake sh` (not timed). The
# error is the README's probe measure (frontier_measure probe-error: RMS over coefficients relative
# to L_0, RMS over the probes).
if want probes; then
  room=$here/examples/room.gltf
  points="0,1.5,0;-1.2,1.0,1.6;1.3,2.3,-1.5;0.9,0.6,1.9"
  "$pb" convert "$here/examples/courtyard.exr" --negative zero --format float -o "$work/room_sky.exr" -q
  if [ "$mode" = tiny ]; then probe_rays="64 256"; probe_ref=4096; else probe_rays="64 256 1024 4096 16384 65536"; probe_ref=262144; fi
  bake_probes() {  # RAYS OUT: the command, which prints the bake's own time (-v) as its kernel time
    printf "%s\n" "'$pb' probes '$room' --sky '$work/room_sky.exr' --exclude spot --points '$points' --bounces 2 --coeffs 9 --seed 1 --rays $1 -o '$2' -v 2> '$2.log' && sed -n 's/.* rays in \([0-9.e+-]*\) s,.*/kernel_seconds=\1/p' '$2.log'"
  }
  sh -c "$(bake_probes $probe_ref "$work/probes_ref.json")" > /dev/null
  for n in $probe_rays; do
    job probes probebake "rays $n" "" "$(bake_probes "$n" "$work/probes$n.json")" "'$fm' probe-error '$work/probes_ref.bin' 9 '$work/probes$n.bin'"
  done
  if [ -n "$blender" ]; then
    probe_count=$(echo "$points" | tr ';' '\n' | wc -l)
    # W×spp; the last, the most converged, is the check of the reference. Cycles' points run
    # FRONTIER_CYCLES_RUNS times (default 1: each takes a minute or more on a busy machine, and the
    # ratios are tens), in the first of the rounds that alternate them with ours
    for ws in 32x1 64x1 64x4 64x16 64x64 64x256; do
      pw=${ws%x*}; spp=${ws#*x}
      jsons=; i=0; while [ $i -lt "$probe_count" ]; do jsons="$jsons '$work/cyc$ws.$i.json'"; i=$((i + 1)); done
      job probes cycles "${pw}x$((pw / 2)) $spp spp" "" \
        "'$blender' -b --factory-startup --python-exit-code 1 --python '$here/tests/bench/cycles_probe.py' -- --gltf '$room' --sky '$work/room_sky.exr' --no-lights --bounces 2 --at '$points' --width $pw --samples $spp --seed 1 --threads 2 --out '$work/cyc$ws.'" \
        "i=0; while [ \$i -lt $probe_count ]; do '$pb' sh '$work/cyc$ws.'\$i.exr --coeffs 9 --json -o '$work/cyc$ws.'\$i.json -q || exit 1; i=\$((i + 1)); done; '$fm' probe-error '$work/probes_ref.bin' 9 $jsons" \
        "${FRONTIER_CYCLES_RUNS:-1}"
    done
  fi
  run_jobs room
fi

# --- capture against Cycles: a reflection probe of the example room ------------------------------
# One reflection probe at the room's centre (0, 1.5, 0) under the same sky as the probes (negatives
# clamped, float EXR), 2 bounces, the spot light left out of both (as above), a cube of 64² faces.
# Ours: `capture --samples N` (N rays over each texel at multi-jittered points); Cycles (BLENDER,
# tests/bench/cycles_capture.py): six 90° perspective renders in CONVENTIONS.md's face orientation
# at S samples a pixel, a box filter of one pixel (a pixel is a face texel, averaged over the face
# coordinates as ours is). The reference is our capture at 4096 samples under another seed (the
# same seed would trace the same paths as the first samples of every point); the error is
# frontier_measure levels (relative RMS over the cube, solid-angle weighted) against it. Kernel
# times: ours the capture job's own time (`-v`: the scene's load, the capture and the write),
# Cycles' its six renders alone. Cycles' most converged point is the check of the reference.
if want capture; then
  room=$here/examples/room.gltf
  csky=$work/capture_sky.exr
  "$pb" convert "$here/examples/courtyard.exr" --negative zero --format float -o "$csky" -q
  if [ "$mode" = tiny ]; then
    csize=8; capture_samples="1 16"; capture_ref=256
  else
    csize=64; capture_samples="1 4 16 64 256 1024"; capture_ref=4096
  fi
  capture() {  # SAMPLES PREFIX [SEED]: the command, which prints the job's own time (-v) as its kernel time
    printf "%s\n" "'$pb' capture '$room' --sky '$csky' --exclude spot --at 0,1.5,0 --bounces 2 --seed ${3:-1} --size $csize --samples $1 --to faces -o '$2.exr' -v 2> '$2.log' && sed -n 's/^probebake capture: \([0-9.e+-]*\) s.*/kernel_seconds=\1/p' '$2.log'"
  }
  sh -c "$(capture $capture_ref "$work/capture_ref" 2)" > /dev/null
  # ours and Cycles' points interleaved, so that each round alternates them; Cycles: samples a
  # pixel, the last (the most converged) the check of the reference, one run each
  # (FRONTIER_CYCLES_RUNS); our 1024 samples take as long as all our other points together: one run
  cycles_spp="1 4 16 64 256"
  [ -n "$blender" ] || cycles_spp=
  for n in $capture_samples; do
    r=; [ "$n" -ge 1024 ] && r=1
    job capture probebake "samples $n" "" "$(capture "$n" "$work/capture$n")" "'$fm' levels '$work/capture${n}_px.exr' '$work/capture_ref_px.exr'" "$r"
    case " $cycles_spp " in *" $n "*) ;; *) continue ;; esac
    job capture cycles "$n spp" "" \
      "'$blender' -b --factory-startup --python-exit-code 1 --python '$here/tests/bench/cycles_capture.py' -- --gltf '$room' --sky '$csky' --no-lights --bounces 2 --at 0,1.5,0 --width $csize --samples $n --seed 1 --threads 2 --out '$work/cyccap$n'" \
      "'$fm' levels '$work/cyccap${n}_px.exr' '$work/capture_ref_px.exr'" "${FRONTIER_CYCLES_RUNS:-1}"
  done
  run_jobs room-capture
  # time to the same error, ours interpolated on our curve at each Cycles point's error
  if [ -n "$cycles_spp" ]; then "${PYTHON:-/usr/bin/python3}" "$here/tests/bench/capture_ratios.py" "$csv" > "$out/capture_ratios.md"; fi
fi

# --- stability: inputs where methods fail (README "Speed against accuracy") ---------------------
# stability-ringing: the most negative radiance of the SH reconstruction as a fraction of its peak
# (sh --json "minimum" / "peak", on 100,000 directions), per window, for a pure sun (5° disc of
# 1000 nits over 1) and a grazing sun (0.5° disc of 1e5 nits 1° above the horizon over 1).
# stability-fireflies: the brightest texel of a GGX chain relative to the exact convolution
# (frontier_measure lobe-peak), per level, for the 0.5° 1e5-nit sun 30° up: the default
# convolution, the filtered sampler and the plain (unfiltered) importance sampler.
if want stability; then
  if [ "$mode" = tiny ]; then sun=32; fchain=16; else sun=256; fchain=64; fi
  "$fm" sun-map "$work/puresun.exr" $sun 30 5 1000 1
  "$fm" sun-map "$work/grazing.exr" $sun 1 0.5 100000 1
  "$fm" sun-map "$work/firefly.exr" $sun 30 0.5 100000 1
  ratio="python3 -c 'import json, sys; j = json.loads(open(sys.argv[1]).readline()); print(0, max(0.0, -j[\"minimum\"] / j[\"peak\"]))'"
  for case in puresun grazing; do
    for c in 9 16; do
      for win in none hann auto; do
        job stability-ringing-$case probebake "$c coeffs window $win" "" "'$pb' sh '$work/$case.exr' --coeffs $c --window $win --json -o '$work/$case$c$win.json' -q" \
          "$ratio '$work/$case$c$win.json'"
      done
    done
    run_jobs $case
  done
  r=$(our_roughness $fchain)
  alphas=$(echo "$r" | tr ',' '\n' | awk '{ printf "%s%.9g", (NR > 1 ? "," : ""), $1 * $1 }')
  "$fm" lobe-ref ggx $alphas "$work/firefly.exr" $fchain "$work/firefly.ref"
  i=0
  for s in default "--samples 64" "--samples 64 --unfiltered"; do
    i=$((i + 1))
    flags=$s; [ "$s" = default ] && flags=
    job stability-fireflies probebake "$s" "$r" "'$pb' prefilter '$work/firefly.exr' --size $fchain --format rgba32f $flags -o '$work/firefly$i.ktx2' -q" \
      "'$fm' lobe-peak '$work/firefly.ref' '$work/firefly$i.ktx2'"
  done
  run_jobs firefly
fi

echo "frontier.sh: $(($(wc -l < "$csv") - 1)) points in $csv"
py=${PYTHON:-/usr/bin/python3}  # Debian's, with python3-matplotlib
if "$py" -c 'import matplotlib' 2>/dev/null; then
  "$py" "$here/tests/bench/frontier_plot.py" "$csv" "$out"
else
  echo "frontier.sh: no matplotlib (Debian: python3-matplotlib): charts skipped" >&2
fi
