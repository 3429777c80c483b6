#!/bin/sh
# An SH batch split over the cores of one machine (or over machines with parallel -S) with GNU
# parallel: every map of a folder to 9 coefficients, one JSON line per map, in the order of the list.
# Usage: sh_parallel.sh MAPS_FOLDER OUT.jsonl [SHARDS]
set -eu
maps=$1 out=$2 shards=${3:-8}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
find "$maps" -name '*.exr' -o -name '*.hdr' | sort > "$work/maps.txt"   # one list, the same for every shard
seq 0 $((shards - 1)) | parallel --will-cite --halt now,fail=1 \
  probebake sh @"$work/maps.txt" --json -q -j1 --shard {}/"$shards" -o "$work/{}.part"
probebake merge "$work"/*.part -o "$out"
