probebake-runtime(3)

# NAME

probebake-runtime - read probe files and roughness chains in an engine or tool (C++17, no dependencies)

# SYNOPSIS

```
#include <probebake/runtime/probe_file.h>
#include <probebake/runtime/probe_textures.h>
#include <probebake/runtime/cube_chain.h>
#include <probebake/runtime/sh.h>

find_package(probebake CONFIG REQUIRED COMPONENTS runtime)
target_link_libraries(game PRIVATE probebake::runtime)
```

GLSL and WGSL: _share/probebake/shaders/probebake_probes.glsl_, _probebake_probes.wgsl_

# DESCRIPTION

A small static library, *probebake::runtime*, for the programs that consume a bake: it reads the
probe file of *probebake-probes*(5) and the KTX2 roughness chain of *probebake-prefilter*(1),
samples them at a point and a direction, and evaluates SH radiance and irradiance exactly as the
baker defines them. It needs C++17 and the standard library only (no OpenEXR, TBB, Embree, GLM or
JSON library: its JSON and KTX2 parsers are its own). Everything is in namespace
*probebake::runtime*; every failure throws *probebake::runtime::Error*, whose message is one line
naming the file and the problem, for example _cannot read 'room.json': sets[0].counts: 3 entries
expected, it has 2_. Vectors (*Vec3*) and colours (*Rgb*) are *std::array<double, 3>*, in the glTF
frame (+Y up, metres).

# PROBE FILES

*ProbeFile::Read*(_"NAME.json"_) reads _NAME.json_ and _NAME.bin_ beside it (*ProbeFile::Parse*
takes both from memory). Every set kind (*grid*, *points*), 4, 9 or 16 coefficients and every
convention preset are read. The reader is strict: the JSON must be valid (RFC 8259, nested at most
64 deep, no duplicate keys, at most 256 MiB), every field the baker writes must be there with its
type (*format* "probebake-probes", *format_version* 1, *coeffs*, *convention*, *probe_count*,
*sets* with consecutive *first* and a grid's *counts* multiplying to its *count*, the seven
*probes* arrays of *probe_count* entries, *binary*), _NAME.bin_ must hold exactly probe_count x
coeffs x 3 x 4 bytes, and every coefficient must be a finite float. At most 2^24 probes.

*Sets*(), *Probes*() (final position, *valid*, *relocated*, *filled*, backface fraction, noise,
rays) and *Textures*() give the JSON's contents. *Stored*(_p_) is probe _p_'s coefficients as the
file holds them (in its preset), *Raw*(_p_) the raw radiance projection L_i (nits), the preset
undone.

*Sample*(_set_, _p_) gives raw coefficients at point _p_:

- A grid: _p_ is clamped into the grid's box and the 8 probes around it are blended trilinearly
  (probe (i, j, k) at min + (i, j, k)(max - min)/(n - 1), i fastest in the file; an axis with one
  probe has weight 1 on it). Probes marked invalid (inside geometry) get weight 0 and the weights
  of the valid ones are divided by their sum. Only where every probe with a non-zero weight is
  invalid (a cell wholly inside geometry, or _p_ exactly on an invalid probe) are their own
  coefficients used, with the plain weights: those are what the bake filled them with, the mean of
  their valid neighbours.
- A point list: the nearest valid probe (the nearest of all if none is valid; ties to the lower
  index).

*Radiance*(_set_, _p_, _d_) = sum of L_i Y_i(d), the radiance arriving at _p_ from direction _d_;
*Irradiance*(_set_, _p_, _n_) = sum of A_l L_i Y_i(n) with A_0 = pi, A_1 = 2pi/3, A_2 = pi/4, A_3 =
0, the irradiance (lux) on a surface of normal _n_; a Lambertian surface of albedo rho leaves
rho E/pi nits.

# PROBE TEXTURES

*ProbeTextures::Read*(_"NAME.json"_) reads the 3D KTX2 textures *probebake probes --ktx2* wrote
beside a probe file (its *textures*; see *probebake-probes*(5)), one RGBA16F texture of nx x ny x
nz texels per grid set and coefficient, RGB the coefficient in the file's preset, A 1 for a valid
probe and 0 for an invalid one. _NAME.json_ and _NAME.bin_ give the boxes and the preset. Each
texture is checked as a chain is (header, level index, key/value data), and must have one level,
faceCount 1, KTXorientation "rdi", the grid's counts, finite texels and A 0 or 1; the file names
must be plain names beside the JSON, every coefficient of a set must have its texture, and A must
say what the JSON's *valid* says. *ProbeTextures::ParseTexture* reads one texture from memory.

*Stored*(_set_, _i_, _j_, _k_) and *Valid*(...) give a texel; *Sample*, *Radiance* and *Irradiance*
are *ProbeFile*'s, by the same rule (trilinear, invalid probes weighted out), on the half-float
texels: they agree with the probe file to 2^-11 of the largest coefficients.

# SHADERS

_share/probebake/shaders/probebake_probes.glsl_ (GLSL ES 3.00 for WebGL 2, and GLSL 3.30 and
later; paste it after the *#version* line and *precision highp float;*) evaluates the same things
on a GPU. Upload the C coefficient textures of one grid as one *sampler3D* of nx x ny x (nz C)
texels, coefficient c in slices c nz to c nz + nz - 1 (WebGL 2 cannot index an array of samplers
by a loop variable); the functions use *texelFetch* only. The grid is a struct *PbGrid* { *boxMin*,
*boxMax*, *counts* (ivec3), *coeffs*, *convention* (*PB_RAW* 0, *PB_THREE* 1, *PB_FILAMENT* 2,
*PB_UNITY* 3, *PB_GODOT* 4, *PB_BABYLON* 5, *PB_EXT_IBL* 6, as the file's *convention* says) }.

*pbIrradiance*(_sh_, _grid_, _p_, _n_)
	E(n) at p, lux: the 8 texels around p, trilinear, invalid probes (A = 0) weighted out as above,
	the preset undone per coefficient (*pbConventionFactor*).

*pbRadiance*(_sh_, _grid_, _p_, _d_), *pbShCoefficient*(_sh_, _grid_, _p_, _i_)
	L(d) at p, nits; one raw coefficient L_i at p.

*pbChainLevel*(_r_, _N_), *pbSampleChain*(_chain_, _d_, _r_, _N_)
	The level r(N - 1) of roughness r in a chain of N levels, and *textureLod* of the cube there.
	Upload the faces +X -X +Y -Y +Z -Z with their rows as stored (KTX2 "rd" is the GL cube rule; no
	flip). With *NEAREST_MIPMAP_LINEAR* it gives *CubeChain::Sample*'s value; with
	*LINEAR_MIPMAP_LINEAR* a seamless filtered one.

_probebake_probes.wgsl_ has the same functions for WebGPU (*PbGrid* as a uniform: boxMin at byte 0,
boxMax 16, counts 32, coeffs 44, convention 48, 64 bytes; the stacked texture a *texture_3d<f32>*
of *rgba16float*; *pbSampleChain* takes the *texture_cube<f32>* and a *sampler*, mipmapFilter
"linear" and nearest min/mag filters for *CubeChain::Sample*'s value).

Each function, in both languages, is tested against this library in headless Chromium (ctest
*browser_shaders*: the example room in all 7 presets with 16 coefficients, and a chain); the
viewer in _examples/viewer/_ of the source tree uses the GLSL.

# PACKAGE

*find_package(probebake CONFIG COMPONENTS runtime)* loads *probebake::runtime* alone and looks up
none of the baker's dependencies (Embree, OpenEXR, TBB, glm, tinygltf, draco, meshoptimizer,
nlohmann-json); *COMPONENTS baker*, or no components, loads the baker's libraries with them. The
Python module (*import probebake*) installs into _PREFIX/lib/python3/dist-packages_.

# SPHERICAL HARMONICS

*sh.h*: *ShBasis* (the real orthonormal basis without the Condon-Shortley phase, i = l(l+1)+m, polar
axis +Z), *ConventionFactor*, *ToRaw*, *EvaluateRadiance*, *EvaluateIrradiance*. The presets store
f_i L_i; *ToRaw* divides by f_i. The presets *filament*, *unity*, *babylon* and *ext-ibl* multiply by
A_l, which is 0 for band 3: in a 16-coefficient file of those presets band 3 is 0 and cannot be
recovered, so their radiance has 9 coefficients (*RecoverableCoeffs* says how many); irradiance is
exact in every preset.

# ROUGHNESS CHAINS

*CubeChain::Read*(_"NAME.ktx2"_) reads a cube (faceCount 6, square faces, KTXorientation "rd" or
absent, no supercompression) in RGBA16F or RGBA32F with its levels. Its level index is checked
before any texel is decoded (each level of the size its dimensions give, past the index, aligned,
inside the file, no two overlapping), its key/value data must hold *probebake.roughness* ("level k
of N: perceptual roughness r = k/(N-1), ...", with N its level count), and every texel must be
finite. Faces of at most 16384 texels.

*LevelRoughness*(_k_) = k/(N - 1); *RoughnessToLevel*(_r_) = r(N - 1), clamped to [0, N - 1].
*Sample*(_d_, _r_): in each of the two levels around *RoughnessToLevel*(_r_), the nearest texel of
the face _d_ points at (the major axis, ties to x, then y, then z; faces +X -X +Y -Y +Z -Z and the
(s, t) table of probebake's conventions, texel floor(s n), floor(t n)), then linear between the
two levels. It does not filter across texels or faces: a GPU's seamless trilinear lookup of the
same chain differs from it by up to one texel's variation. *Texel*(_level_, _face_, _x_, _y_) and
*SampleLevel*(_d_, _level_) give single texels.

# EXAMPLE

```
namespace rt = probebake::runtime;
const rt::ProbeFile probes = rt::ProbeFile::Read("room.json");
const rt::Rgb e = probes.Irradiance(0, {0.5, 1.2, 0}, {0, 1, 0});   // lux on a floor
const rt::CubeChain sky = rt::CubeChain::Read("sky_ggx.ktx2");
const rt::Rgb l = sky.Sample({0, 0.7, 0.7}, 0.4);                    // nits at roughness 0.4
```

# SEE ALSO

*probebake-probes*(5), *probebake-probes*(1), *probebake-prefilter*(1)
