probebake-convert(1)

# NAME

probebake convert - convert an environment map between layouts and formats

# SYNOPSIS

*probebake convert* _input_ *-o* _output_ [*--from* _layout_] [*--to* _layout_] [*--size* _N_] [*--format* _F_] [*--colorspace* _C_] [*--mips* _N_] [*--nan* zero|fail]

# DESCRIPTION

Reads an environment map in any layout, resamples it into another layout and size, and writes it.
Each output texel is the solid-angle-weighted mean of the input over the texel's footprint, found
with a product rule of 2.5 nodes per input texel along each axis (at least three per axis) that
reads the input bilinearly,
continuously across cube edges and corners, the lat-long seam and poles, the octahedral fold and
the disc rim. The solid-angle integral of every channel changes by less than 0.1% (measured on
real HDRIs, see the README).

# LAYOUTS

*latlong*
	Equirectangular, 2:1. Image centre = +X, u = 0.75 = +Z, top row = +Y.

*mirrorball*, *angular*
	A disc seen from +Z: centre = +Z, rim = -Z. Texels outside the disc get alpha 0.

*octahedral*
	Cigolle et al. 2014 on (x, y, z), pole along z.

*cube*
	A KTX2 or DDS cube texture.

*hcross*, *vcross*, *hstrip*, *vstrip*
	One image with six square faces (4:3, 3:4, 6:1, 1:6), as cmft and CubeMapGen lay them out.

*faces*
	Six files _NAME_\_px._EXT_ ... _NAME_\_nz._EXT_.

The input layout is recognised from the file: 2:1 is lat-long; 4:3, 3:4, 6:1 and 1:6 are crosses
and strips; KTX2 and DDS cubes are cubes; _NAME_\_px._EXT_ (or _NAME_._EXT_ with _NAME_\_px._EXT_
beside it) is a set of six faces. A square image may be a mirror ball, an angular map or an
octahedral map: *--from* must say which.

# FILE FORMATS

Read: OpenEXR (half, float; scanline, tiled; every compression), Radiance HDR, PNG, JPEG, TIFF
(8/16-bit images are decoded to linear through OpenColorIO), KTX2 and DDS (uncompressed,
in the formats below).

Written, by extension: *.exr* (*--format* half or float), *.hdr*, *.png* (sRGB, alpha outside a
disc), *.ktx2* and *.dds* (2-D or cube; *--format* rgba16f, rgba32f, b10g11r11, e5b9g9r9 or
rgba8srgb; optional mips). An unknown extension fails with the list of known ones.

# OPTIONS

*-o, --output* _file_
	The output file. Its extension picks the format.

*--from* _layout_
	The input's layout, when it cannot be recognised (a square image) or to override recognition.

*--to* _layout_
	The output's layout. Default: *cube* for .ktx2 and .dds, *latlong* otherwise.

*--size* _N_
	Cube face edge, square map side, or lat-long height (the width is 2N). Default 0: the same
	number of texels as the input, rounded to the nearest power of two. Otherwise 2 to 32768.

*--format* _F_
	EXR: *half* (default) or *float*. KTX2 and DDS: *rgba16f* (default), *rgba32f*, *b10g11r11*,
	*e5b9g9r9*, *rgba8srgb*. Half floats end at 65504: a brighter texel is written as 65504, with
	a warning that counts them (*float* and *rgba32f* keep it).

*--colorspace* _name_
	The OpenColorIO colour space of the input's texels. Default: *sRGB* for 8/16-bit files,
	*linear* for float ones. OpenEXR is always linear.

*--output-colorspace* _name_
	The colour space 8-bit outputs are encoded to. Default *sRGB*.

*--mips* _N_
	Mip levels of a KTX2 or DDS output, 0 to 16: 1 (default) writes level 0 only, 0 the full chain. Each
	level is resampled from the one above by the same footprint integral.

*--nan* zero|fail
	What to do with NaN and Inf texels: *zero* (default) sets them to 0 with a warning that counts
	them; *fail* stops with an error. Negative values are always set to 0 with a warning.

*--max-pixels* _N_
	Most texels one input file may decode to, over its faces and mip levels (default 2^27 =
	134,217,728, or *PROBEBAKE_MAX_PIXELS*); see LIMITS ON INPUT in *probebake*(1).

*-j, --threads* _N_
	Worker threads, 0 to 4096; 0 (default) uses every core. The output does not depend on it.

*-q, --quiet*
	Print nothing but errors.

*-v, --verbose*
	Print the layouts, sizes, the solid-angle integral drift and timings on stderr.

*--json*
	Print one JSON object on stdout: input and output files, layouts, sizes, NaN/Inf/negative
	counts and the energy drift per channel.

# EXAMPLES

	probebake convert sky.exr -o sky.ktx2 --size 256 --mips 0

	probebake convert sky.exr --to mirrorball -o ball.png

	probebake convert probe.png --from angular -o sky.exr --to latlong

	probebake convert sky.exr --to faces -o cube.png   # cube_px.png ... cube_nz.png

# SEE ALSO

*probebake*(1), *probebake-info*(1)
