probebake-sh(1)

# NAME

probebake sh - project environment maps to spherical harmonics

# SYNOPSIS

*probebake sh* _file_... [*--coeffs* 4|9|16] [*--window* _w_] [*--irradiance*] [*--convention* _preset_] [*--rotate* _yaw,pitch,roll_] [*--json*] [*-o* _out_] [*--reconstruct* _image_]

# DESCRIPTION

Projects each map onto the real spherical-harmonic basis of probebake's conventions
(orthonormal, no Condon-Shortley phase, coefficient i = l(l+1)+m, polar axis +Z) and prints its
coefficients, L_i = integral of L(d) Y_i(d) over the sphere, per RGB channel. A constant radiance
c gives L_0 = 2 sqrt(pi) c.

Any layout *convert* reads is accepted. Texels are weighted by a quadrature exact for smooth maps:
Fejer's rule over the rows of a lat-long map, the end-corrected midpoint rule on cube faces, the
exact texel solid angle elsewhere; the weights sum to 4 pi, and sums are kept in double.

Many files are projected in one process, spread over the worker threads; results are printed in
input order. A file that fails is reported on stderr and the others go on; the exit status is
then 1. When stderr is a terminal, a batch shows how many files are done.

# OPTIONS

*--coeffs* _n_
	4, 9 or 16 coefficients (bands l <= 1, 2, 3). Default 9.

*--window* _w_
	Scales band l by a window factor against ringing: *none* (default); *hann*,
	0.5(1 + cos(pi l/(L+1))); *lanczos*, sinc(pi l/(L+1)); *auto*, the window that makes the
	reconstruction non-negative over the whole sphere and keeps the most of its peak (found among
	the hann, lanczos, sinc^4 and heat-kernel families by bisection). The output reports the
	fraction of the peak the window kept and the minimum of the reconstruction.

*--irradiance*
	The window keeps irradiance (not radiance) non-negative; with *--convention raw* the printed
	coefficients are irradiance coefficients A_l L_i (A_0 = pi, A_1 = 2pi/3, A_2 = pi/4, A_3 = 0);
	*--reconstruct* writes irradiance. The other presets already fold A_l in where their consumer
	needs it.

*--convention* _preset_
	How the coefficients are stored: *raw* (L_i, default), *three* (three.js SphericalHarmonics3),
	*filament* (L_i K_i A_l/pi, as cmgen --sh-shader), *unity* (as filament with x mirrored, plus
	the packed unity_SHAr ... unity_SHC), *godot* (L_i/pi), *babylon* (Condon-Shortley signs, A_l/pi,
	x mirrored, as Babylon's glTF loader places a glTF scene), *ext-ibl* (glTF
	EXT_lights_image_based irradianceCoefficients, the same frame).

*--rotate* _yaw[,pitch[,roll]]_
	Rotate the map before projecting, in degrees: roll about +Z, then pitch about +X, then yaw about
	+Y (up); positive angles turn counter-clockwise looking down the axis.

*--json*
	Print one JSON object per file, one per line: *file*, *coeffs*, *convention*, *irradiance*,
	*window*, *window_chosen*, *band_factors*, *peak_kept*, *minimum*, *minimum_unwindowed*, *peak*,
	*sh* (sh[i] = [r, g, b] for coefficient i), *unity_packed* (unity only), *reconstruction*, and
	the *nan*, *inf* and *negative* texel counts.

*-o, --output* _file_
	Write the results to _file_ (atomically) instead of stdout.

*--reconstruct* _image_
	Write the reconstruction, clamped at zero, for a person to compare with the input. With several
	inputs the name must hold *{}*, replaced by each input's name without extension.

*--reconstruct-layout* _layout_
	The reconstruction's layout (default: cube for .ktx2/.dds, else latlong).

*--reconstruct-size* _n_
	Its cube face edge, square side or lat-long height: 0 (default: 256; cube faces 128) or 2 to
	8192. It must not be one of the inputs (*{}.exr* beside *map.exr* is refused).

*--from* _layout_
	The layout of square inputs: *mirrorball*, *angular* or *octahedral*.

*--colorspace* _name_
	The OpenColorIO colour space of the input texels (default *sRGB* for 8/16-bit, *linear* for float).

*--nan* _zero|fail_
	NaN and Inf texels are set to 0 with a warning (default), or the file fails.

*--shard* _K/N_|*auto*|*auto/*_N_
	Project only shard _K_ of _N_ (from 0) of the inputs: inputs _K_, _K_+_N_, _K_+2_N_, ... (interleaved,
	so that neighbouring files, which tend to cost alike, spread over the shards), and write a part
	file instead of the results: a header naming the batch (a hash of the settings and the whole
	input list) and the shard, then one line per input holding exactly what the one-process run
	prints for it. *probebake merge* joins the parts into the one-process output, byte for byte;
	see *probebake-merge*(1). Every shard must be given the same input list and settings (threads,
	*-q* and *-v* may differ). *auto* takes _K_ and _N_ from a Slurm job array
	(SLURM_ARRAY_TASK_ID - SLURM_ARRAY_TASK_MIN of SLURM_ARRAY_TASK_COUNT); *auto/*_N_ takes _K_ from
	Slurm or from a Kubernetes Indexed Job (JOB_COMPLETION_INDEX), of _N_ shards. A rerun shard
	writes the same bytes.

*--max-pixels* _N_
	Most texels one input file may decode to, over its faces and mip levels (default 2^27 =
	134,217,728, or *PROBEBAKE_MAX_PIXELS*); see LIMITS ON INPUT in *probebake*(1).

*-j, --threads* _N_
	Worker threads, 0 to 4096; 0 (default) uses every core. The results are identical for any N.

*-q, --quiet*
	Print no warnings.

*-v, --verbose*
	Print more detail on stderr.

# INPUTS

_file_ is a path, *@*_list_ (a file of paths, one per line; blank lines and lines starting with
# are skipped), or *-* (paths on stdin).

# EXAMPLES

```
probebake sh sky.exr
probebake sh maps/*.exr --coeffs 16 --window auto --json -o sh.jsonl
find maps -name '*.hdr' | probebake sh - --convention three --json
probebake sh sky.exr --convention unity --irradiance
probebake sh sky.exr --reconstruct sky_sh.exr --window auto
parallel probebake sh @maps.txt --json --shard {}/8 -o part{}.jsonl ::: $(seq 0 7) && probebake merge part*.jsonl -o sh.jsonl
```

# EXIT STATUS

*0* every file was projected; *1* some file failed (each is named on stderr); *2* a usage error.

# SEE ALSO

*probebake*(1), *probebake-convert*(1), *probebake-merge*(1)
