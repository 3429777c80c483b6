probebake-probes(1)

# NAME

probebake probes - bake light probes of a glTF scene to spherical harmonics

# SYNOPSIS

*probebake probes* _scene_ [*--bake* _file.json_] *-o* _name.json_ [_options_]

# DESCRIPTION

Loads one scene of a glTF 2.0 file (.gltf or .glb; *--scene*): its triangles (lists, strips and
fans; a mesh that several nodes or EXT_mesh_gpu_instancing instances place is kept once and
instanced; skinned meshes posed by their joints' node transforms and inverse bind matrices, morph
targets' POSITION, TEXCOORD_0, TEXCOORD_1 and COLOR_0 blended with the node's or mesh's default
*weights*; KHR_mesh_quantization's byte
and short attributes, KHR_draco_mesh_compression and EXT_meshopt_compression decoded), base colour (times the COLOR_0
vertex colours) and emission (with their textures, read from TEXCOORD_0 or TEXCOORD_1 as the
material says, through KHR_texture_transform and the sampler's wrap modes: repeat, clamp-to-edge,
mirrored-repeat), KHR_materials_emissive_strength, sparse accessors, KHR_materials_unlit (approximated: the base
colour factor and texture become emission, base colour 1 as 1 nit, and the surface reflects
nothing; vertex colours do not tint it), KHR_materials_pbrSpecularGlossiness (its diffuse factor
and texture as the base colour), KHR_materials_transmission (approximated as alpha: the material
becomes BLEND with its alpha times 1 - transmissionFactor x the R channel of its
transmissionTexture, so where it transmits more than half it lets all light through and where it
transmits less it blocks it; KHR_materials_volume is not read and is listed as ignored), alpha masks, double-sidedness and KHR_lights_punctual lights. Only the images these
read are decoded (normal, occlusion and metal-roughness maps are not); 8-bit ones stay 8-bit in
memory, and *-v* reports the textures' count and memory. Adds what glTF lacks from a bake description (*probebake-bake*(5)) and
the flags below, which override it. Then, for every probe, casts rays with Embree in a spherical
Fibonacci set turned by a random rotation of the probe's own, follows each into the scene (emission,
direct light of every light and of the sky by shadow rays, the sky importance-sampled and combined
with the bounce by multiple importance sampling, Lambertian bounces with Russian roulette), and
projects the radiance to 9 or 16 SH coefficients. The sky sample and the bounce at each ray's
first hit come from a lattice spread along the probe's rays, shifted at random per probe, rather
than from each path's own random numbers: neighbouring rays, whose first hits lie near each other,
then cover the sky and the hemisphere together (unbiased, no extra rays). Point, spot and directional lights are invisible
to rays: the direct light of each one a probe sees is added as a delta in its direction.

The sky a probe sees directly is not point-sampled by its rays: the bake starts from the sky's
exact projection (as *probebake-sh*(1) computes it, with the intensity, rotation and ambient) and
the rays estimate only what geometry changes. A ray that leaves the scene adds nothing; one that
hits geometry adds the surface's radiance and takes away the sky it hides; the sky's small bright
parts (a sun, a studio's lamps: where it is more than 16 times brighter than its mean) are tested
instead by shadow rays from the probe drawn over them alone, a quarter as many as the rays. So a
probe with a clear view of the sky gives the map's own projection at any ray count, and a sun is
never missed or hit by chance.

Probes that come out exactly black (L0 = 0 in every channel: no light reached them) are counted
in one warning, per probe set; a single-sided surface around the scene that blocks the sky is
the usual cause.

A probe whose rays hit back faces more often than the threshold is inside geometry. With
*--relocate* it moves to the nearest valid point within half a grid cell; otherwise, or when none
is found, it is marked invalid and takes the mean of its valid neighbours. When more than half of
an invalid probe's back-face hits fall on one mesh as one node places it, that mesh is its
culprit: each culprit (up to five, most probes first) gets one warning naming the mesh and node
(name and index), how many of the invalid probes it holds, and the fixes: *--exclude* _node_ (or
the description's *exclude*) when it is a single-sided shell around the scene such as a sky dome,
or *--double-sided*. *--json* lists every culprit as *inside_geometry*; with *--shard* the parts
carry each probe's culprit and *probebake merge* warns.

ADAPTIVE PLACEMENT: with *--adaptive* every grid is the coarse level of an adaptive set, refined
only where its interpolation misses an error target, and only there: the set is a sparse tree of
bricks. A brick at level 0 is a coarse cell's 8 corners; at level L >= 1 it is 4 x 4 x 4 probes
(as Unity's Adaptive Probe Volumes store them), spacing cell / 3^L, over a cube of edge
cell / 3^(L - 1): level 1 covers the coarse cell, level 2 one of its 27 sub-cells, level 3 one of
theirs. Level by level, every brick still refining is baked, then each of its sub-cells (the cubes
between its probes) is tested by one test probe at its centre (where trilinear interpolation
misses most; in the example room one test a cell placed as many bricks for the same error as the
nine the placement used before, and needed half the rays). Test probes are baked with twice
*--rays*, so their own noise weighs less than the brick's. A test's error is the RMS difference, over 14 normals,
between the irradiance of the brick's trilinear interpolation and of the test probe, relative to
the test probe's mean irradiance, less 3 times the noise both carry (the probes' own noise
estimates, each at least the brick's pooled mean per ray), so noise alone does not subdivide. A
sub-cell becomes a brick of the next level, until the spacing would fall below *--min-spacing*,
when its worst test exceeds *--error* or, in a coarse cell, when its corners are partly inside
geometry. (The library can also refine every sub-cell a surface passes through, as Unity's APV
places bricks by distance to geometry; in the example room that added probes without lowering
the error, so *probes* does not.) *--error* is thus a target on the interpolation error a
sub-cell's tests measure beyond noise, at the points they sit; the error a runtime sees at a
point adds the probes' own noise (about 1.6 times their relative noise of L_0: lower it with
*--rays* or *--noise-target*) and whatever lies between the tests. Then the face probes of each
brick beside a coarser
brick test that brick's face (its own tests lie inside its sub-cells): a coarser sub-cell they
find off by more than *--error* refines too, round after round until none does. A runtime
samples the set with one indirection fetch: an
indirection grid at the finest level used names, per cell, the finest brick over it. Where a brick
meets a coarser one, its face probes take the coarser brick's interpolation (counted as
_stitched_), so the lighting is continuous across level changes. (The library can instead make
each coarse cell beside a finer brick an interpolated level-1 brick that is not baked, so the finer
brick keeps all its baked probes; for the same bake the runtime then holds about twice the
probes, so *probes* stitches.) Probes inside geometry are not
relocated: the sampler weighs them out. The placement is deterministic: each round's new probes
are baked in lattice order with the round's own seed, so the same bytes for any *--threads*. It
is reported on stderr (and in *--json* as *adaptive*): the bricks at each level, the worst error a
test of an unrefined sub-cell reaches on the final set, the probes the bricks hold, the probes
baked only as tests, the probes stored (shared face probes repeated), the stitched probes, the
indirection cells and the runtime memory; the probe file keeps the same figures
(*probebake-probes*(5), "placement"). Bricks at the finest level are not tested again (counted as
untested). *--adaptive* does not split over *--shard* (each round depends on the last): it is
refused.

GLTF EXTENSIONS: the file's *extensionsRequired* is checked before anything else is read. One the
loader does not read (any but EXT_mesh_gpu_instancing, EXT_meshopt_compression,
KHR_draco_mesh_compression, KHR_lights_punctual, KHR_materials_emissive_strength,
KHR_materials_pbrSpecularGlossiness, KHR_materials_transmission, KHR_materials_unlit,
KHR_mesh_quantization and KHR_texture_transform) stops the load with a message naming it and the
fix: for KHR_texture_basisu, *gltf-transform ktxdecompress* _in_ _out_. The extensions in *extensionsUsed* that are
not read are listed in one warning, by name. Points and lines are skipped with a warning; a
texture reading TEXCOORD_2 or higher is read from TEXCOORD_0, with a warning.

The scene is refused, with a message naming the file and the mesh, accessor, node or light, when
it breaks what glTF requires or what a bake can take: an accessor reaching past its buffer view or
buffer; indices that are not unsigned integers or not whole triangles; a vertex (after its node's
transform) or a light that is not finite or lies beyond 1e18 m; a node with two parents, a cycle,
or a scene listing a child node; a light of negative intensity or colour, a range of 0 or less, a
spot cone outside 0 <= inner < outer <= pi/2; an image that is not PNG or JPEG or has more than
*--max-pixels* texels; more than *--max-triangles* triangles; a buffer or image URI outside the
asset's folder unless *--allow-outside-uris*.

Writes _name.json_ and _name.bin_ (*probebake-probes*(5)). The files depend only on the inputs and
the seed: the same bytes for any *--threads*. While baking, a terminal shows the probes done, the
rays per second and the time left; Ctrl-C stops with no output left behind.

# OPTIONS

*-o, --output* _name.json_
	The probe file; _name.bin_ is written beside it.

*--preview* _image_
	Also write a picture: each probe of each grid's middle layer (and of each point list) as a
	small sphere seen from above, shaded by its irradiance.

*--store* _cube|octahedral_
	Also keep a small environment map per probe (beside its coefficients), rendered like
	*probebake-capture*(1) at the probe's final position and tiled into _name_\_maps.exr
	(*probebake-probes*(5)).

*--store-size* _n_
	Face edge (cube) or side (octahedral) of each probe's map, 2 to 256 (default 16).

*--store-samples* _n_
	Rays per texel of each probe's map, 1 to 65536 (default 16).

*--shard* _K/N_ | *auto* | *auto/*_N_
	Bake only shard _K_ of _N_ (from 0): probes _K_, _K_+_N_, _K_+2_N_, ... of the bake's global
	order (the sets in order, each in its own order), interleaved so that neighbouring probes,
	which cost alike, spread over the shards. Each probe is baked from its own random streams, as
	in the one-process bake. *-o* then names the part file to write (any name), which holds each
	probe as baked (before invalid probes are filled, which needs neighbours of other shards) and
	the bake's identity: a hash of the scene file, the description file, the sky map, the cookies
	and every setting that shapes the probe file. *probebake merge* _parts_ *-o* _name.json_ fills
	the invalid probes and writes _name.json_, _name.bin_ and the *--ktx2* textures and
	*--preview* the shards were given, byte for byte what one process writes (*probebake-merge*(1)).
	Give every shard the same arguments (the same paths too: the scene's path is recorded in the
	probe file); only *-j*, *-q*, *-v* and *--shard* may differ. *--preview* is then written by
	merge, at the path as given (relative to merge's folder). *--store* does not split (a usage
	error with *--shard*). *auto* takes the shard from a Slurm job array (*SLURM_ARRAY_TASK_ID* -
	*SLURM_ARRAY_TASK_MIN* of *SLURM_ARRAY_TASK_COUNT*), *auto/*_N_ from Slurm or a Kubernetes
	Indexed Job (*JOB_COMPLETION_INDEX*). A rerun shard writes the same bytes.

*--ktx2*
	Also write each grid as 3D RGBA16F KTX2 textures, one per coefficient:
	_name_\__set_\_sh_i_.ktx2, texel (i, j, k) = probe (i, j, k) (*probebake-probes*(5)).

*--bake* _file.json_
	The bake description: probe sets, environment, ambient, per-light settings, rays, bounces,
	coefficients, window, seed (*probebake-bake*(5)).

*--points* _"x,y,z;x,y,z"_
	Adds a set of probes at these points (metres, glTF frame). Every coordinate must be a finite
	number from -1e18 to 1e18, as for *--grid* and the bake description (NaN, Inf and 1e308 are
	rejected, exit 2).

*--grid* _MIN:MAX:COUNTS_
	Adds a grid, e.g. *0,0,0:4,3,5:5,4,6*: probe (i, j, k) at min + (i, j, k)(max - min)/(n - 1).

*--spacing* _d_
	With *--grid* _MIN:MAX_: the counts that keep neighbours at most _d_ apart (1e-9 to 1e18).

*--sky* _map_
	The environment map, in any layout *probebake-convert*(1) reads.

*--sky-from* _layout_
	The layout of a square map: *mirrorball*, *angular* or *octahedral*.

*--sky-intensity* _s_
	Multiplies the map, 0 to 1e9 (default 1).

*--sky-rotation* _degrees_
	Turns the map about +Y, -1e6 to 1e6 (default 0).

*--sky-color* _r,g,b_
	A constant environment radiance in nits instead of a map, each component 0 to 1e12.

*--ambient* _r,g,b_
	Ambient light: a constant radiance from every direction, blocked by geometry, each component
	0 to 1e12 nits.

*--rays* _n_
	Rays per probe, 4 to 16777216 (default 1024).

*--bounces* _n_
	Diffuse reflections between emitter and probe 0 to 64 (default 2; 0 gives only what the probe sees).

*--noise-target* _e_
	An error target instead of a fixed ray count: a probe whose noise estimate (the relative
	standard error of L_0's luminance, from the spread of four interleaved groups of its rays,
	the part the rays' directions alone fix counted at 8/sqrt(N) of it, between 1/3 and 1; after a
	doubling, pooled with the estimates of the two bakes before) is above _e_ is baked again with twice the rays, up to *--max-rays*.
	Measured against converged references it is 0.75 to 1.26 times the true error, at fixed ray
	counts and under a target. The rays each probe used are in the file.
	0 to 1000. Probes still above _e_ at *--max-rays* are reported in a warning that names how many missed
	the target and the worst noise, counted in *--json* output as *noise_target_missed* and in
	the probe file (*probebake-probes*(5)).

*--max-rays* _n_
	The most rays per probe under *--noise-target*, 4 to 16777216 (default 16 x *--rays*).

*--cache-rays* _n_
	Light that a probe ray's first hit receives from the sky outside its peaks and from other
	surfaces taken from a cache shared by every probe, each of its cells gathered once with _n_
	paths, instead of a path per probe ray (final gathering); the direct light of the punctual
	lights and of the sky's peaks is still sampled at each hit (the emissive surfaces' light is
	in the cache). Cells are a quarter of their distance from the probe across, so the cache's
	bias is the irradiance's change within that; its noise is in each probe's noise estimate.
	The same bytes for any thread count and shard. 0 to 65536 (default 0: no cache). At 64, in
	a room lit through an opening, the corpus median error at 1024 rays was 3.2% against 8.8%
	without it (README, "Probe bake"); where many probes see many small cells it costs far more than it
	saves (the example room: about 4x the time at 16).

*--coeffs* _9|16|auto_
	SH coefficients per probe (default 9). *auto*: bake with 16 and keep 4, 9 or 16: band l is
	kept when the 95th percentile over a set's valid probes of its RMS radiance relative to the
	mean, less 3 sqrt(2l+1) times the probe's noise, exceeds *--error* (default 0.05). The file
	holds one count for every probe (the largest a set needs); its *coeffs_auto* object, stderr
	and *--json* give each set's count and figures. Refused with *--shard*. A bake description asks for
	the same with *"coeffs": "auto"* and *"coeffs_error"* (*probebake-bake*(5)); the flags override it.

*--window* _w_
	Window against ringing: *none* (default), *hann*, *lanczos*, *auto* (see *probebake-sh*(1)).

*--convention* _preset_
	How the coefficients are stored: *raw* (default), *three*, *filament*, *unity*, *godot*,
	*babylon*, *ext-ibl* (see *probebake-sh*(1)).

*--seed* _n_
	Seed of the ray directions and paths, 0 to 9.2e18 (default 1).

*--backface-threshold* _f_
	Fraction of back-face hits above which a probe is inside geometry, 0 to 1 (default 0.25).

*--scene* _N_|_name_
	Which of the file's *scenes* to bake, by index or name (default: the file's *scene*, else 0;
	the description's *scene* key). An unknown one is a usage error listing the scenes.

*--exclude* _name_[,_name_...]
	Leave these nodes (with their children) and meshes out, by name (the description's
	*exclude*, which this replaces). A name matching nothing is warned about.

*--double-sided*
	Treat every surface as double-sided (the description's *double_sided*).

*--relocate*
	Move probes inside geometry to a valid point within half a cell (not in adaptive sets).

*--adaptive*
	Place probes where the lighting needs them: every grid (of at least 2 probes along each
	axis) becomes the coarse level of an adaptive set (see ADAPTIVE PLACEMENT). A bake
	description's grid does the same with its *adaptive* key (*probebake-bake*(5)).

*--error* _e_
	The target of *--adaptive* (the relative interpolation error of irradiance; replaces a
	description grid's own) and of *--coeffs auto*, 1e-6 to 10 (default 0.05).

*--min-spacing* _d_
	The smallest probe spacing *--adaptive* refines to (default: the grid's smallest spacing / 9,
	two levels; at most three levels, spacing / 27).


*--json*
	Print a JSON summary on stdout: files written, probe counts, rays, seconds, rays per second,
	and *inside_geometry*: for each culprit mesh (above), *probes*, *mesh*, *mesh_index*, *node*,
	*node_index* (an unnamed one's name is empty).

*--max-pixels* _N_
	Most texels one input file may decode to, over its faces and mip levels (default 2^27 =
	134,217,728, or *PROBEBAKE_MAX_PIXELS*); see LIMITS ON INPUT in *probebake*(1).

*--max-triangles* _N_
	Most triangles the scene may store, an instanced mesh counted once (default 2^26 =
	67,108,864, or *PROBEBAKE_MAX_TRIANGLES*).

*--allow-outside-uris*
	Let the glTF's buffer and image URIs name files outside the asset's folder (*../x.bin*, an
	absolute path, a symlink out). Without it such a scene fails, naming the URI.

*-j, --threads* _N_
	Worker threads, 0 to 4096; 0 (default) uses every core.

*-q, --quiet*
	Print no warnings and no progress.

*-v, --verbose*
	Print the scene's size and the bake's speed.

The ranges of the settings are the bake description's (*probebake-bake*(5)): a flag out of range
is a usage error (exit 2), the same value in the description a bad file (exit 1). A light brighter
than 1e15 (intensity times colour) and a bake whose coefficients would not be finite 32-bit
floats fail (exit 1) before anything is written. No output may be one of the inputs (the scene,
its buffers and images, the description, the sky map, cookies); the run's files are renamed
into place together (*probebake*(1), OUTPUTS).

# EXAMPLES

```
probebake probes room.gltf --bake room_bake.json -o room_probes.json --preview room.png
probebake probes room.gltf --points "0,1.2,0;1,1.2,0" --sky sky.exr -o probes.json
probebake probes level.glb --grid -10,0,-10:10,4,10 --spacing 1 --relocate --convention unity -o level.json

# The same bake as 8 shards on the cores of one machine (or a farm), then merged:
parallel probebake probes level.glb --grid -10,0,-10:10,4,10 --spacing 1 --relocate --convention unity \
  -j1 --shard {}/8 -o parts/{}.part ::: $(seq 0 7)
probebake merge parts/*.part -o level.json
```

# SEE ALSO

*probebake*(1), *probebake-bake*(5), *probebake-probes*(5), *probebake-merge*(1), *probebake-sh*(1)
