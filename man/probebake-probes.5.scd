probebake-probes(5)

# NAME

probebake-probes - the probe file probebake probes writes

# DESCRIPTION

Two files: _NAME.json_ describes the bake and every probe; _NAME.bin_ holds the coefficients.
Neither depends on time or thread count: the same inputs and seed give the same bytes.

# NAME.bin

float32, little-endian, no header. Probe-major: the probes of each set in order, each set in its
own order (a grid: i fastest, then j, then k), then coefficient i = l(l+1) + m, then R, G, B. Its
size is probe_count x coeffs x 3 x 4 bytes. The coefficients are in the file's *convention* (raw:
the radiance projection L_i of probebake's conventions, radiance in nits).

# NAME.json

*format* ("probebake-probes"), *format_version* (1), *generator*
	What wrote it.

*coeffs*, *convention*, *basis*, *frame*, *units*
	How to read the coefficients: 4, 9 or 16, the preset, the SH basis (real, orthonormal, no
	Condon-Shortley phase, polar axis +Z), the glTF frame (+Y up), metres and nits.

*probe_count*
	Probes in all sets.

*sets*
	Per set: *name*, *kind* (*grid*, *points* or *adaptive*), *first* and *count* (its probes' range in the
	binary), and for a grid *min*, *max*, *counts*, *spacing* and *order*, for a list *points*.
	Between grid probes, interpolate the coefficients trilinearly.

*sets* (adaptive, from *probes --adaptive*)
	*kind* is *adaptive*: *min*, *max* (the box), *cells* ([nx, ny, nz], the indirection grid),
	*cell_size*, *max_level*, *cell_level* and *cell_first* (per cell, i fastest, then j, then k:
	its level L and the offset of its block's first probe from the set's *first*), and
	*placement*: *error_target*, *error_measure*, *worst_test_error* (the largest error of a test
	of a cell that stopped above the finest level), *cells_at_level*, *untested_at_max_level*,
	*probes_baked*, *test_probes* (baked to decide, not stored) and *rays_cast*. The set's
	probes are the cells' blocks, cell after cell: a cell at level L holds (3^L + 1)^3 probes
	over the cell, spacing cell_size / 3^L, corners included, i fastest, then j, then k (a
	level-1 block is a 4 x 4 x 4 brick; probes on a face two cells share are stored in both).
	To sample at p: clamp p into the box, find its cell (the one indirection fetch: level and
	first), and blend the 8 probes of the block around p trilinearly, giving invalid probes
	weight 0 and renormalising the others (unless all 8 are invalid). The runtime library's
	*ProbeFile::Sample* does this.

*probes*
	Arrays with one entry per probe, in binary order: *position* (final: after relocation),
	*valid* (false: inside geometry), *relocated*, *filled* (invalid, coefficients taken from
	neighbours), *backface_fraction*, *noise* (the relative standard error of L_0's luminance,
	from four interleaved groups of rays), *rays* (how many it was baked with).

*settings*
	The bake's settings as used: scene, rays, bounces, coeffs, window, seed, backface_threshold,
	relocate, environment, ambient.

*coeffs_auto* (with *--coeffs auto*)
	*error_target*, *measure*, *coeffs* (the count kept, the largest any set needs) and per set
	*coeffs*, *band2_p95*, *band3_p95* (what bands 2 and 3 add beyond their noise, 95th
	percentile over the valid probes) and *noise_median*.

*rays_cast*
	Rays traced in all.

*noise_target_missed*
	Under a noise target: how many valid probes still had a noise above it at the most rays
	allowed (0 without a target).

*binary*
	*file* (NAME.bin), *type*, *endianness*, *layout*, *shape* ([probes, coeffs, 3]), *bytes*.

*maps* (with *--store*)
	*file* (NAME_maps.exr), *layout* (cube or octahedral), *size*, *arrangement*: octahedral maps
	on a near-square grid of tiles, probe p at column p % columns, row p / columns; cubes one
	probe per row, faces +X -X +Y -Y +Z -Z left to right. Radiance in nits, half floats.

*textures* (with *--ktx2*)
	Per file: *set*, *coefficient*, *file*, *format*.

# NAME_SET_shI.ktx2 (with --ktx2)

For each grid set (named by its *name*, else its index) and coefficient I: a 3D KTX2 texture,
RGBA16F, nx x ny x nz texels, KTXorientation "rdi"; texel (i, j, k) holds probe (i, j, k)'s
coefficient I as RGB (in the file's convention) and A = 1 if the probe is valid, 0 if it is
invalid (inside geometry; its RGB is what the bake filled it with, from its neighbours). A shader
reads coefficient I at point p with one trilinear fetch at ((p - min)/(max - min)(n - 1) + 0.5)/n,
or, to weight invalid probes out as *probebake-runtime*(3) does, fetches the 8 texels around p and
divides by the sum of their weights times A (the installed GLSL, _share/probebake/shaders/_, does
that).

# SEE ALSO

*probebake-probes*(1), *probebake-bake*(5)
