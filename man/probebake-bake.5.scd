probebake-bake(5)

# NAME

probebake-bake - the bake description of probebake probes

# DESCRIPTION

A JSON object that adds to a glTF scene what a probe bake needs and glTF lacks. Every key is
optional; unknown keys are errors, so a typo never bakes with a default. Relative paths are
relative to the description's folder. Flags of *probebake-probes*(1) override the values here
and add probe sets.

# KEYS

The ranges below are the command line's too (a flag out of range exits 2, a key out of range
exits 1 naming the file and the key). Positions (points, grid corners) are finite numbers
from -1e18 to 1e18 metres; radiance components (colour, ambient) 0 to 1e12 nits; *rays* and
*max_rays* 4 to 16777216; *cache_rays* 0 to 65536; *bounces* 0 to 64; *backface_threshold* 0 to 1; *noise_target* 0 to
1000; *seed* 0 to 9.2e18; *intensity* 0 to 1e9; *rotation* -1e6 to 1e6.

*probes*: array
	Probe sets, baked in order. Each is an object with an optional *name* and exactly one of:

	*grid*: {*min*: [x,y,z], *max*: [x,y,z], *counts*: [nx,ny,nz]} or {..., *spacing*: d}: probe
	(i, j, k) at min + (i, j, k)(max - min)/(n - 1) (a count of 1 puts it at the centre), stored i
	fastest, then j, then k. With *spacing*, the counts keep neighbours at most d apart.
	With *adaptive*: {*error*: e, *min_spacing*: d} (a grid of at least 2 probes along each axis)
	the grid is the coarse level of an adaptive set, refined where interpolation misses e (above 0,
	at most 10), down to spacing d (default: the grid's / 9); see *probebake-probes*(1),
	ADAPTIVE PLACEMENT.

	*points*: [[x,y,z], ...]: explicit positions.

*environment*: object
	Either {*map*: file, *layout*: for a square map *mirrorball*, *angular* or *octahedral*,
	*intensity*: s (1), *rotation*: degrees about +Y (0)}, a map in any layout
	*probebake-convert*(1) reads, radiance in nits times *intensity*; or {*color*: [r,g,b]}.
	Default: black.

*ambient*: [r,g,b]
	A constant radiance from every direction, blocked by geometry (default black).

*lights*: object
	Settings per KHR_lights_punctual light, keyed by the light's name; *\** applies to the rest:

	*falloff*: *inverse-square* (default; glTF's range window when the light has a range),
	*linear* (1/d), *none*, or *range* (max(min(1 - (d/range)^4, 1), 0)/d^2).

	*spot_falloff*: *"gltf"* (default: saturate(cos s + o)^2 between the outer and inner cone) or
	{*cosine_power*: p}: cos^p inside the outer cone.

	*cookie*: an image projected from a spot along its -Z, filling the outer cone, oriented by the
	light node's +X (right) and +Y (up).

	*contribution*: *all* (default: the probe sees the light and its bounces) or *indirect* (only
	the bounces, for lights the engine draws at run time).

*rays*: integer
	Rays per probe (1024).

*noise_target*: number
	Re-bake with twice the rays any probe whose relative noise of L_0 exceeds it (0: off).

*max_rays*: integer
	The most rays per probe under *noise_target* (16 x rays).

*cache_rays*: integer
	Paths gathered per cell of the surface cache shared by every probe, 0 to 65536 (0: no
	cache). See *--cache-rays* in *probebake-probes*(1).

*bounces*: integer
	Diffuse reflections between emitter and probe (2).

*coeffs*: 9, 16 or "auto"
	SH coefficients (9). With *"auto"* the probes are baked with 16 and the file keeps 4, 9 or
	16, what the sets need for the target *coeffs_error*, as *--coeffs auto* does
	(*probebake-probes*(1)); the flags *--coeffs* and *--error* override both keys.

*coeffs_error*: number
	The error target of *"coeffs": "auto"* (above 0, at most 10; 0.05). Only with it.

*window*: string
	*none*, *hann*, *lanczos* or *auto* (none).

*seed*: integer
	Seed of the directions and paths (1).

*backface_threshold*: number
	Back-face hit fraction above which a probe is inside geometry (0.25, as DDGI and Unity use).

*relocate*: boolean
	Move probes inside geometry within half a cell (false).

*convention*: string
	The SH preset stored: *raw*, *three*, *filament*, *unity*, *godot*, *babylon*, *ext-ibl* (raw).

*scene*: integer or string
	Which of the glTF file's *scenes* to bake, by index or name (the file's *scene*, else 0);
	*--scene* overrides it. One the file does not have is an error listing its scenes.

*exclude*: array of strings
	Nodes (with their children) and meshes left out of the bake, by name: a sky cylinder or a
	proxy that blocks the probes. A name that matches no node or mesh of the scene is warned
	about. *--exclude* replaces the list. The probe file's *settings* record it (and
	*double_sided*) when given, and shards baked with different lists are different batches.

*double_sided*: boolean
	Treat every surface as double-sided (false): a single-sided shell whose back faces the probes
	see then reflects and emits instead of absorbing. *--double-sided* sets it.

# EXAMPLE

```
{
  "probes": [{"name": "room", "grid": {"min": [-1.7, 0.3, -2.2], "max": [1.7, 2.7, 2.2], "counts": [5, 4, 6]}}],
  "environment": {"map": "courtyard.exr", "intensity": 1.0},
  "lights": {"spot": {"spot_falloff": {"cosine_power": 8}, "contribution": "all"}},
  "rays": 1024, "bounces": 2, "relocate": true
}
```

# SEE ALSO

*probebake-probes*(1), *probebake-probes*(5)
