probebake-merge(1)

# NAME

probebake merge - join the part files of a job split over processes

# SYNOPSIS

*probebake merge* _part_... [*-o* _out_] [*--missing*]

*probebake merge* _part_... *-o* _name.json_

# DESCRIPTION

A batch too big for one machine is split with *--shard* _K/N_: each of _N_ processes, started by
GNU parallel, xargs, a Slurm job array or a Kubernetes Indexed Job, runs shard _K_ and writes a
part file. *merge* checks the parts and writes what one process would have written, byte for byte,
in input order. The parts may be given in any order.

It refuses, naming the file: a file that is not a part; a part of another batch (other settings
or another input list: each part carries a hash of both); two parts of the same shard; a missing
shard (all of them are listed); a part that lacks an item because an input failed or the run was
cut short (the message names the shard to rerun). Nothing is written then.

Commands that write parts: *probebake sh --shard* (see *probebake-sh*(1)), whose parts merge to
the NDJSON or text one process prints, and *probebake probes --shard* (see *probebake-probes*(1)),
whose parts merge to a probe file: *-o* _name.json_ is then required. Merge puts every shard's
probes in the bake's order, fills the probes inside geometry from their valid neighbours (which
other shards baked), and writes _name.json_ and _name.bin_, and the *--ktx2* textures and the
*--preview* image if the shards were given them, all byte for byte what the one-process bake
writes, renamed into place together. Its warnings (probes inside geometry, black probes, a missed
noise target) are the bake's.

# PART FILES

One JSON object per line. The first is the header:

```
{"probebake_part":1,"command":"sh","batch":"<16 hex digits>","shard":K,"shards":N,"items":T}
```

_T_ is the number of items (inputs, or probes) of the whole batch, over every shard. Then one line
per item of the shard, in increasing _index_ (_K_, _K_+_N_, ...). For *sh*:

```
{"index":I,"file":"maps/a.exr","text":"<what the one-process run prints for item I>"}
```

For *probes* the header also holds *"bake"*: what the probe file needs beside the probes, the same
in every part of a batch:

```
{"scene":"room.gltf","settings":"<the probe file's settings object, as JSON text>","coeffs":9,
 "convention":"raw","noise_target":0,"ktx2":false,"preview":"",
 "sets":[{"name":"room","grid":{"min":[x,y,z],"max":[x,y,z],"counts":[nx,ny,nz]}},
         {"name":"","points":[[x,y,z],...]}]}
```

and each item line is probe _I_ of the bake (sets in order, each in its own order) as baked,
before filling:

```
{"index":I,"valid":true,"relocated":false,"rays":R,"cast":C,"position":"X","requested":"X",
 "backface":"D","noise":"D","sh":"S"}
```

_R_ the rays it was baked with, _C_ the rays traced for it (relocation tests and shadow rays
included); every double is written as its IEEE 754 bit pattern in 16 lower-case hex digits, so
that merge sees exactly what the shard computed: _D_ one double, _X_ three (x, y, z: the
position after relocation and the one asked for), _S_ the coefficients, coefficient-major then
RGB (4, 9 or 16 times 3 doubles), after the *--window*, before the *--convention* preset.

# OPTIONS

*-o, --output* _out_
	Write the merged output to _out_ (atomically: written to a temporary and renamed into place)
	instead of stdout.

*--missing*
	Only list, one per line on stdout, the shard numbers not among the parts, and exit 0: the
	shards still to run (for example to resubmit them).

# EXAMPLES

```
# GNU parallel on one machine, 8 shards:
parallel probebake sh @maps.txt --json --shard {}/8 -o parts/{}.part ::: $(seq 0 7)
probebake merge parts/*.part -o sh.jsonl

# A probe bake in 8 shards, merged to room.json + room.bin:
parallel probebake probes room.gltf --bake room_bake.json -j1 --shard {}/8 -o parts/{}.part ::: $(seq 0 7)
probebake merge parts/*.part -o room.json

# Rerun what a failed farm run left out:
probebake merge --missing parts/*.part | parallel --will-cite probebake sh @maps.txt --json --shard {}/8 -o parts/{}.part
```

See *examples/distributed/* for GNU parallel scripts, Slurm array scripts and Kubernetes Indexed
Jobs, for *sh* and *probes*.

# EXIT STATUS

*0* merged (or, with *--missing*, listed); *1* a part is missing, repeated, foreign, short or
unreadable; *2* a usage error.

# SEE ALSO

*probebake*(1), *probebake-sh*(1), *probebake-probes*(1), *probebake-probes*(5)
