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
	*kind* is *adaptive*: a sparse tree of bricks over the coarse cells of a box. *min*, *max*
	(the box), *cells* ([nx, ny, nz], the coarse cells), *cell_size* (a coarse cell's edges),
	*max_level* (the finest level allowed, at most 3), *subdivision* (s: indirection cells per
	coarse cell along each axis, 3^(L - 1) for the finest level L used, 1 when no brick is above
	level 1), *indirection* ([s nx, s ny, s nz]), and *cell_level* and *cell_first*: per
	indirection cell, i fastest, then j, then k, the level L of the finest brick over it and the
	offset of that brick's first probe from the set's *first*. A brick at level 0 is a coarse
	cell's 2 x 2 x 2 corners; at level L >= 1 it is 4 x 4 x 4 probes, spacing cell_size / 3^L,
	over a cube of edge cell_size / 3^(L - 1) (level 1: the whole coarse cell; level 2: one of its 27
	sub-cells), i fastest, then j, then k, faces included. The
	set's probes are the bricks, each once, one after the other (probes on a face two bricks share
	are stored in both). *placement*: *error_target*, *error_measure*, *worst_test_error* (the
	largest error, on the final set, of a test of a sub-cell that was not refined),
	*bricks_at_level*, *untested_at_max_level* (bricks at the finest level), *probes_baked*
	(distinct probes the bricks hold), *test_probes* (baked only to decide), *stitched* (face
	probes set to a coarser neighbour's interpolation), *refined* (sub-cells refined, by cause:
	*partly_inside*, corners partly inside geometry; *surface*, a surface through it; *tests*, a
	test off by more than the target; balance rounds not counted) and *rays_cast*.

	To sample at p (one indirection fetch): clamp p into the box; g = (p - min) / (max - min) x
	indirection; the cell c = floor(g) (the last cell on the box's upper faces); read level L
	and first; a brick at L covers n = s (L <= 1) or s / 3^(L - 1) cells per axis, starting at
	o = floor(c / n) x n; t = (g - o) / n x (side - 1), side 2 at level 0, 4 above; blend the 8
	brick probes around t trilinearly, giving invalid probes weight 0 and renormalising the
	others (unless all 8 are invalid). Where a brick meets a coarser one its face probes hold
	the coarser brick's interpolation, so the field is continuous across level changes (except
	where an invalid probe drops out of a blend). The runtime library's *ProbeFile::Sample* does
	this.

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
