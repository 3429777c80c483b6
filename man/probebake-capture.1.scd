probebake-capture(1)

# NAME

probebake capture - render a reflection probe of a glTF scene into a cube

# SYNOPSIS

*probebake capture* _scene_ *--at* _x,y,z_ *-o* _output_ [*--size* _n_] [*--samples* _n_] [*--prefilter* _chain_]

# DESCRIPTION

Renders the radiance arriving at a point of the scene into a cube with the path tracer of
*probebake-probes*(1): each texel averages *--samples* rays over its footprint, at
multi-jittered points (one in each cell of a grid and one in each of *--samples* strata of either
texel axis, so an edge along a face's axis, a lamp's or a window's, is resolved to one sample),
each ray gathering emission, the direct light of lights, emitters and sky, and diffuse
bounces. Punctual lights are invisible to rays, as in engines' reflection probes: they show only
in what they light. With *--prefilter* the capture's roughness mip chain is written too, as
*probebake-prefilter*(1) writes it. The output depends only on the inputs and the seed.

# OPTIONS

*--at* _x,y,z_
	The probe's position (metres, glTF frame); each coordinate a finite number from -1e18 to 1e18.

*-o, --output* _file_
	A .ktx2 or .dds cube, or an image in the layout *--to* names.

*--to* _layout_
	Output layout (default: cube for .ktx2/.dds, else latlong).

*--size* _n_
	Cube face edge, 1 to 4096 (default 128).

*--samples* _n_
	Rays per texel, 1 to 65536 (default 64).

*--prefilter* _chain_
	Also write the capture's roughness chain (.ktx2/.dds, or images per level and face).

*--model* _ggx|phong|blinn_
	The chain's lobe (default ggx).

*--prefilter-samples* _n_
	Sum _n_ filtered importance samples of the lobe per texel of the chain instead of the
	convolution, 0 to 1048576 (default 0: the convolution, as *probebake-prefilter*(1) does).

*--bake* _file.json_
	A bake description (*probebake-bake*(5)) for the environment, ambient, light settings,
	bounces and seed; its probe sets are not used.

*--scene* _N_|_name_, *--exclude* _names_, *--double-sided*, *--sky* _map_, *--sky-from* _layout_, *--sky-intensity* _s_, *--sky-rotation* _degrees_, *--sky-color* _r,g,b_, *--ambient* _r,g,b_, *--bounces* _n_, *--seed* _n_
	As in *probebake-probes*(1).

*--json*
	Print the files written and the time as one JSON object.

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
	Print no warnings.

*-v, --verbose*
	Print the time taken.

# SEE ALSO

*probebake-probes*(1), *probebake-prefilter*(1), *probebake-bake*(5)
