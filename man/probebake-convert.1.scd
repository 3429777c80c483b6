probebake-convert(1)

# NAME

probebake convert - convert an environment map between layouts and formats

# SYNOPSIS

*probebake convert* _input_ *-o* _output_ [*--from* _layout_] [*--to* _layout_] [*--size* _N_] [*--format* _F_] [*--colorspace* _C_] [*--mips* _N_] [*--quality* exact|fast] [*--nan* zero|fail] [*--negative* keep|zero|fail]

# DESCRIPTION

Reads an environment map in any layout, resamples it into another layout and size, and writes it.

Where the output is coarser than the input, or up to 2× finer along each axis (an output texel
covering at least a quarter of the input texel under its centre), each output texel is the exact
mean of the input over its footprint, each input texel taken as constant over its own solid angle
(conservative remapping, as climate models regrid fluxes): the input texel's integral is shared
among the output texels in proportion to the exact solid angles of their overlaps. The
solid-angle integral ∫ L dω of every channel is then conserved to float rounding (below 1e-5 in
every conversion of the README's corpus, a one-texel 30,000-nit sun included), a one-texel sun
keeps its energy, and a same-size conversion in the same layout returns the input unchanged. No
filter is applied beyond the footprint: there is no blur, and no new extrema. From a lat-long map
to a cube or to another lat-long size the overlaps are integrated in closed form (contour
integrals round each cube texel; a separable product for lat-long resizes), as exact and much
faster; other pairs of layouts clip each input texel's outline, which can take seconds for large
outputs whose texels' edges curve in the input (a cube to a lat-long, the disc layouts).

Where the output is finer still, each texel is the solid-angle-weighted mean of one (or 2×2)
bilinear taps, continuous across cube edges and corners, the lat-long seam and poles, the
octahedral fold and the disc rim. That is smooth but not energy exact: a magnified region's
integral moves by the bilinear filter's error (a few 1e-4 in the tests, more where a bright
source is magnified; see the README).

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
	Mip levels of a KTX2 or DDS output, 0 to 16: 1 (default) writes level 0 only, 0 the full chain.
	Each level is the exact footprint mean of the level above.

*--quality* exact|fast
	*exact* (default): every output texel is the exact mean of the input over its solid-angle
	footprint (bilinear only where the output is more than 2× finer along each axis), so the
	energy of every channel is kept to rounding. *fast*: every texel is the solid-angle-weighted
	mean of k × k bilinear taps about one input texel apart, one tap where the output texel is at
	most 2.25× as large as the input's (the default size): no exact footprints, not energy exact
	(a one-texel sun spreads over its neighbours), for previews and pipelines that trade accuracy
	for time. Near the poles of a lat-long input, where a cube texel covers a few rows but hundreds
	of narrow columns, the taps read copies of those rows averaged over 2, 4, 8, ... columns
	(each row's energy kept), so that a few taps cover what hundreds would. On the frontier's maps at the default size its relative RMS against the exact mean is
	1–14% (cmft's own conversion: 10–94%); see the README's "Speed against accuracy" for times.

*--nan* zero|fail
	What to do with NaN and Inf texels: *zero* (default) sets them to 0 with a warning that counts
	them; *fail* stops with an error.

*--negative* keep|zero|fail
	What to do with texels that have a negative channel (DWAB compression noise, out-of-gamut
	colour conversions, direction or normal maps): *keep* (default) keeps them, with a warning
	that counts them, since a resampling is linear and must not alter data; *zero* clamps them to
	0; *fail* stops with an error (exit 1) naming the file and the count. Output formats that
	cannot hold a negative value (.hdr, .png, *e5b9g9r9*, *b10g11r11*, *rgba8srgb*) clamp it to 0
	when they are written. (*probebake sh*, *prefilter* and *probes* always clamp negatives to 0,
	with a warning: radiance cannot be negative, and their filters would spread a negative lobe.)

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
