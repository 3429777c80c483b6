probebake-info(1)

# NAME

probebake info - describe an environment map or texture file

# SYNOPSIS

*probebake info* _file_ [*--from* _layout_] [*--json*]

# DESCRIPTION

Prints what probebake sees in a file: the container, the layout it recognises, the size, the
channels and pixel type, the compression, the colour space it was decoded from, the minimum,
maximum and mean luminance (the mean over the sphere, weighted by texel solid angle), and the
number of NaN, Inf and negative texels. For KTX2 and DDS it also gives the levels, faces and
pixel format. A square image whose layout is not given is described as unknown.

# OPTIONS

*--from* _layout_
	The layout of a square image: *mirrorball*, *angular* or *octahedral*.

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
