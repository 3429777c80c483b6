probebake-info(1)

# NAME

probebake info - describe an environment map, a texture file or a glTF scene

# SYNOPSIS

*probebake info* _file_ [*--from* _layout_] [*--json*]

*probebake info* _scene.gltf_|_scene.glb_ [*--scene* _N_|_NAME_] [*--json*]

# DESCRIPTION

Prints what probebake sees in a file: the container, the layout it recognises, the size, the
channels and pixel type, the compression, the colour space it was decoded from, the minimum,
maximum and mean luminance (the mean over the sphere, weighted by texel solid angle), and the
number of NaN, Inf and negative texels. For KTX2 and DDS it also gives the levels, faces and
pixel format. A square image whose layout is not given is described as unknown.

For a glTF scene (.gltf or .glb) it loads the scene as *probebake-probes*(1) does and prints its
bounds (the placed triangles' box, metres, glTF frame), the triangles placed and stored, the
distinct meshes and how often nodes and EXT_mesh_gpu_instancing instances place them (and how many
Embree instances that makes), the lights by type, the materials, the textures the bake reads
(count, texels and memory), each extension in *extensionsUsed* with how it is treated
(*supported*, *approximated* or *ignored*), and a suggested probe grid _MIN_:_MAX_:_COUNTS_ over the
bounds (as the grid flag of *probebake-probes*(1) takes it), with cells about an eighth of the longest side (at least 0.5 m). The loader's warnings go
to stderr as for a bake. JSON keys: *bounds* (*min*, *max*), *triangles*, *stored_triangles*,
*meshes*, *placements*, *instances*, *lights* (*directional*, *point*, *spot*), *materials*,
*textures* (*count*, *texels*, *bytes*), *extensions* (name: treatment), *suggested_grid*.

# OPTIONS

*--from* _layout_
	The layout of a square image: *mirrorball*, *angular* or *octahedral*. Refused for a glTF
	scene, as is *--colorspace*.

*--scene* _N_|_NAME_
	glTF only: which of the file's scenes to describe, by index or name (default: the file's
	*scene*, else 0). Refused for any other file.

*--colorspace* _name_
	The OpenColorIO colour space of the texels (default *sRGB* for 8/16-bit, *linear* for float).

*--json*
	Print one JSON object on stdout instead of text.

*--max-pixels* _N_
	Most texels one input file may decode to, over its faces and mip levels (default 2^27 =
	134,217,728, or *PROBEBAKE_MAX_PIXELS*); see LIMITS ON INPUT in *probebake*(1).

*-j, --threads* _N_
	Worker threads, 0 to 4096 for decoding; 0 (default) uses every core.

*-q, --quiet*
	Print no warnings.

*-v, --verbose*
	Print more detail on stderr.

# SEE ALSO

*probebake*(1), *probebake-convert*(1)
