probebake(1)

# NAME

probebake - bake light probes and environment maps for game engines

# SYNOPSIS

*probebake* _command_ [_options_] ...

*probebake* *--help* | *--version*

*probebake help* _command_

# DESCRIPTION

probebake converts HDR environment maps between the layouts engines use, projects them to
spherical harmonics, filters them into roughness mip chains and irradiance maps, and bakes light
probes from glTF scenes.

Every layout, the world frame (glTF: right-handed, +Y up, metres) and every formula probebake
uses are fixed by its conventions: lat-long with +X at the image centre and +Z at u = 0.75; cube
faces in the order +X, -X, +Y, -Y, +Z, -Z with the OpenGL/Vulkan/KTX2 "rd" face table; mirror ball
and angular map seen from +Z; octahedral after Cigolle et al. 2014.

# COMMANDS

*convert*
	Convert an environment map between layouts and formats. See *probebake-convert*(1).

*info*
	Describe an environment map or texture file. See *probebake-info*(1).

*sh*
	Project environment maps to spherical harmonics, many files per run. See *probebake-sh*(1).

*prefilter*
	Roughness mip chains, irradiance maps and the split-sum DFG table. See
	*probebake-prefilter*(1).

*capture*
	Render a reflection probe of a glTF scene into a cube, and its roughness chain. See
	*probebake-capture*(1).

*probes*
	Bake light probes of a glTF scene to SH coefficients with Embree. See *probebake-probes*(1),
	and *probebake-bake*(5) and *probebake-probes*(5) for its files.

*merge*
	Join the part files of a job split over processes with *--shard* into the output of one
	process. See *probebake-merge*(1).

*help* _command_
	Print a command's options.

# OPTIONS

*-h, --help*
	Print the commands and exit.

*--version*
	Print the version and exit.

# CONVENTIONS SHARED BY ALL COMMANDS

Results that a script reads go to stdout (plain text, or one JSON object per line with *--json*);
warnings go to stderr. A failed write to stdout (a full disk, */dev/full*) is a failure (exit 1).
The same inputs give bit-identical outputs for any *--threads* (0 to 4096; 0 uses every core).

# OUTPUTS

Every output is written to a temporary *.NAME.probebake-PID-XXXXXX.EXT* beside it and renamed
into place once every write succeeded, so an interrupted or failed run (a full disk included)
never leaves a half-written file under the final name and keeps the previous one. A run's files
(faces, chain levels, a probe file's .json, .bin, maps and textures) are renamed together at the
end under an exclusive *flock*(2) on their folders: two runs writing the same set leave the whole
set of one of them. A symlink is followed and its target replaced, as *cp*(1) does; a device,
FIFO, socket or folder is refused (exit 2), and so is an output that is one of the run's inputs
(same device and inode). After a SIGKILL, the next run writing the same output removes the
temporaries of that name whose writer is gone (its PID runs no process and holds no flock on it).
Half-float outputs clamp texels above 65504 to 65504 with a warning.

# LIMITS ON INPUT

Every reader checks a file's header before it allocates: an image of more than *--max-pixels*
texels (default 2^27 = 134,217,728 over all faces and mip levels: a 16384x8192 lat-long, or a
4096² cube with its full chain) fails, and so does a header claiming more texels than the file's
size could encode (uncompressed KTX2 and DDS exactly; Radiance HDR at its densest run-length
coding; PNG at deflate's 1032:1; OpenEXR per chunk at its compression's densest ratio). KTX2 and
DDS cubes need square faces; a DDS partial cube is refused; a KTX2 file's typeSize, Data Format
Descriptor, level count, level offsets (past the index, aligned, not overlapping) are checked.
An OpenEXR file with a damaged header or an empty chunk fails instead of decoding to black. glTF
scenes are checked as *probebake-probes*(1) describes.

*--max-pixels* _N_
	Raises (or lowers) the texel cap for this run; every command takes it.

# EXIT STATUS

*0*
	Success, and *--help*.

*1*
	Failure: unreadable input, bad data, an output that cannot be written. The message names the
	file and the problem: *probebake* _command_*: error:* _what_*:* _why_.

*2*
	Usage error: an unknown option, a missing argument, a value out of range.

# ENVIRONMENT

*OCIO*
	The OpenColorIO config used to decode 8/16-bit images and encode 8-bit outputs. Without it a
	built-in config with the colour spaces *linear*, *sRGB* and *raw* serves.

*PROBEBAKE_MAX_PIXELS*
	The texel cap when *--max-pixels* is not given (a positive integer).

*PROBEBAKE_MAX_TRIANGLES*
	The scene triangle cap of *probes* and *capture* when *--max-triangles* is not given.

*PROBEBAKE_PLUGIN_DIR*
	Where to look first for the OpenImageIO plugin (libprobebake_oiio.so) that reads and writes
	everything but OpenEXR, KTX2 and DDS.

# SEE ALSO

*probebake-convert*(1), *probebake-info*(1), *probebake-sh*(1), *probebake-probes*(1), *probebake-prefilter*(1), *probebake-capture*(1), *probebake-merge*(1), *probebake-bake*(5),
*probebake-probes*(5)
