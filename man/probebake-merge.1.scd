probebake-merge(1)

# NAME

probebake merge - join the part files of a job split over processes

# SYNOPSIS

*probebake merge* _part_... [*-o* _out_] [*--missing*]

# DESCRIPTION

A batch too big for one machine is split with *--shard* _K/N_: each of _N_ processes, started by
GNU parallel, xargs, a Slurm job array or a Kubernetes Indexed Job, runs shard _K_ and writes a
part file. *merge* checks the parts and writes what one process would have written, byte for byte,
in input order. The parts may be given in any order.

It refuses, naming the file: a file that is not a part; a part of another batch (other settings
or another input list: each part carries a hash of both); two parts of the same shard; a missing
shard (all of them are listed); a part that lacks an item because an input failed or the run was
cut short (the message names the shard to rerun). Nothing is written then.

Commands that write parts: *probebake sh --shard* (see *probebake-sh*(1)).

# PART FILES

One JSON object per line. The first is the header:

```
{"probebake_part":1,"command":"sh","batch":"<16 hex digits>","shard":K,"shards":N,"items":T}
```

_T_ is the number of items (inputs) of the whole batch, over every shard. Then one line per item of
the shard, in increasing _index_ (_K_, _K_+_N_, ...):

```
{"index":I,"file":"maps/a.exr","text":"<what the one-process run prints for item I>"}
```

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

# Rerun what a failed farm run left out:
probebake merge --missing parts/*.part | parallel --will-cite probebake sh @maps.txt --json --shard {}/8 -o parts/{}.part
```

See *examples/distributed/* for a Slurm array script and a Kubernetes Indexed Job.

# EXIT STATUS

*0* merged (or, with *--missing*, listed); *1* a part is missing, repeated, foreign, short or
unreadable; *2* a usage error.

# SEE ALSO

*probebake*(1), *probebake-sh*(1)
