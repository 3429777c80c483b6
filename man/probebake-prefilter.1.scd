probebake-prefilter(1)

# NAME

probebake prefilter - roughness mip chains, irradiance maps and the split-sum DFG table

# SYNOPSIS

*probebake prefilter* _input_ *-o* _output_ [*--model* ggx|phong|blinn] [*--size* _n_|auto] [*--levels* _n_|auto] [*--error* _e_] [*--tolerance* _t_] [*--samples* _n_] [*--irradiance* _file_] [*--brdf-lut* _file_] [*--gltf* _file_.gltf]

# DESCRIPTION

Turns an environment map (any layout *probebake-convert*(1) reads) into what a physically based
engine samples at run time: a cube with one mip level per roughness. Level k of N has perceptual
roughness r = k/(N - 1) and GGX alpha = r^2 (the Phong / Blinn-Phong exponent is 2/alpha^2 - 2);
level 0 is the mirror image, the input resampled by its footprint. Each texel of a rougher level
is the normalised convolution of the map with the lobe about its direction (the split sum,
n = v = r), Sum L w Omega / Sum w Omega over the texels of level 0. By default it is computed
deterministically over a hierarchy of level 0's texels: near the lobe's peak every texel counts
on its own, farther out groups of texels count as one where that changes the result by less than
*--tolerance* of the map's mean radiance, and a bright source is taken texel by texel wherever
the lobe's weight changes across it, so a sun neither turns into speckles nor blurs. At the default tolerance every level is within 1%
relative RMS (solid-angle weighted, over R, G and B, relative to the level's own RMS) of the exact
convolution over every texel, on the 22 maps of the test corpus including a one-texel
30,000-nit sun. *--samples* _n_ instead sums _n_ lobe samples per texel with filtered importance
sampling (Krivanek and Colbert 2008), the method of earlier versions: 3-20% off at 128 samples.
The chain goes down to 4x4 faces, where roughness stops changing the result.

The roughness mapping, the model and the convention are written into the KTX2 key/value data
(*probebake.roughness*, *probebake.model*, *probebake.convolution*, *probebake.convention*), or
into a JSON sidecar _output_.json for DDS.

# OPTIONS

*-o, --output* _file_
	*.ktx2* or *.dds*: one cube with every level. *.exr*, *.hdr*, *.png*: one image per level
	and face, _name_\_L_k_\__face_._ext_.

*--model* _ggx|phong|blinn_
	The lobe (default ggx).

*--size* _n_|*auto*
	Face edge of level 0, 4 to 8192 (default 256). *auto*: the smallest power of two whose
	level 0, upsampled to the map's own resolution (a lat-long's width / 4, a cube's face), is
	within *--error* of level 0 made at that resolution.

*--levels* _n_|*auto*
	Number of levels, 0 to 14 (default 0: down to 4x4 faces). *auto*: the fewest levels for
	which blending the two levels around each roughness linearly (lod = r (N - 1), as trilinear
	mip filtering does) reproduces every level of the full chain within *--error*.

*--error* _e_
	The target of *--size auto* and *--levels auto*: the solid-angle-weighted relative RMS
	difference, above 0 and below 1 (default 0.01). The choices are printed on stderr (with the
	error reached and the error one step coarser), in *--json* (*auto_size*, *auto_levels*) and
	kept in the KTX2 key/value data (*probebake.auto_size*, *probebake.auto_levels*; DDS: the
	sidecar).

*--tolerance* _t_
	How far a group of texels that counts as one may move a texel of the result, as a fraction
	of the map's mean radiance (default 0.004; 1e-6 to 1). Larger is faster: 0.02 takes about
	two thirds of the default's time, at up to 1.6% relative RMS per level on the test corpus (the
	default: up to 0.7%). From 0.1 up, level 0 is the fast conversion that *convert* makes with
	*--quality fast* (bilinear taps, not the exact footprint mean: 1-19% relative RMS on the test
	corpus at the default size, 0.9% for the courtyard at 128x128 from 1024x512), since the exact
	conversion was then most of the time; every rougher level is still the convolution of that
	level 0. 1 gives 5-10% per level on the test maps. *--reference* always starts from the exact
	level 0.

*--samples* _n_
	Sum _n_ filtered importance samples of the lobe per texel instead of the convolution (the
	sampler of earlier versions; 0, the default, is the convolution; at most 1048576). Its error falls as the
	samples grow: 3-20% relative RMS per level at 128.

*--reference*
	The exact convolution over every texel of level 0 instead of sampling: slow, for small sizes
	and for checking.

*--unfiltered*
	With *--samples*: plain importance sampling, every sample reading level 0: shows the
	fireflies filtered sampling removes.

*--format* _f_
	EXR *half* or *float*; KTX2/DDS *rgba16f* (default), *rgba32f*, *b10g11r11*, *e5b9g9r9*,
	*rgba8srgb*.

*--irradiance* _file_
	Also write the irradiance map, E(n)/pi (the radiance of a white Lambertian surface), as a
	cube (.ktx2/.dds) or six face images.

*--irradiance-method* _sh|brute_
	Through 9 SH coefficients (default) or by brute force over every texel.

*--irradiance-size* _n_
	Its face edge, 1 to 1024 (default 32).

*--brdf-lut* _file_
	Also write the split-sum DFG table (.exr, or .ktx2 RG16F, RG32F with *--format rgba32f*): x = n.v, y = roughness
	(row 0 is 0), R = A and G = B with specular = F0 A + B, for GGX with the height-correlated
	Smith visibility and Schlick's Fresnel.

*--brdf-lut-size* _n_
	Its edge, 2 to 4096 (default 128).

*--gltf* _file_.gltf
	Also write the chain as glTF's EXT_lights_image_based light, as Babylon.js loads it: every
	level as six RGBD PNGs (_file_\_specular\_L<k>\_px.png ... \_nz.png beside the .gltf; level k
	has roughness k/(N-1)), the 9 irradiance coefficients of level 0 in the *ext-ibl* preset (see
	*probebake-sh*(1)), and an intensity that keeps the brightest texel within RGBD's 255 (1 when
	it already is). Babylon places a glTF scene x-mirrored in its left-handed world; the faces and
	coefficients are mirrored the same way, so the light matches the scene. Needs a power-of-two
	*--size*.

*--from* _layout_
	The layout of a square input: *mirrorball*, *angular* or *octahedral*.

*--colorspace* _name_
	The OpenColorIO colour space of the input texels.

*--json*
	Print the files written, the levels and the time as one JSON object.

*--max-pixels* _N_
	Most texels one input file may decode to, over its faces and mip levels (default 2^27 =
	134,217,728, or *PROBEBAKE_MAX_PIXELS*); see LIMITS ON INPUT in *probebake*(1).

*-j, --threads* _N_
	Worker threads, 0 to 4096; 0 (default) uses every core. The output is the same for any N.

*-q, --quiet*
	Print no warnings.

*-v, --verbose*
	Print the time taken.

# EXAMPLES

```
probebake prefilter sky.exr -o sky_ggx.ktx2 --irradiance sky_irr.ktx2 --brdf-lut dfg.exr
probebake prefilter sky.hdr -o sky.dds --model blinn --size 128
probebake prefilter sky.exr -o sky_fast.ktx2 --tolerance 0.02
```

# SEE ALSO

*probebake*(1), *probebake-convert*(1), *probebake-sh*(1)
