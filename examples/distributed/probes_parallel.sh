#!/bin/sh
# A probe bake split over the cores of one machine (or over machines with parallel -S, the scene,
# description and sky on a shared folder) with GNU parallel: each shard bakes every Nth probe on
# one thread, then merge fills the probes inside geometry and writes NAME.json + NAME.bin, the
# same bytes as one process (and NAME's --ktx2 textures, if given among the bake flags).
# Usage: probes_parallel.sh SCENE.gltf BAKE.json OUT.json SHARDS [MORE PROBES FLAGS...]
set -eu
scene=$1 bake=$2 out=$3 shards=$4
shift 4
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
seq 0 $((shards - 1)) | parallel --will-cite --quote --halt now,fail=1 \
  probebake probes "$scene" --bake "$bake" "$@" -q -j1 --shard {}/"$shards" -o "$work/{}.part"
probebake merge "$work"/*.part -o "$out"
