#pragma once
// What a reader accepts from a file before it allocates anything: the decoded size cap, the
// least number of bytes a claimed image could be encoded in, and whether a glTF asset may name
// files outside its own folder. A hostile header (a 153-byte .hdr claiming 36000x18000) fails
// here with a one-line message instead of allocating gigabytes.
//
// The cap counts the texels one file decodes to, over every face and mip level: by default
// 2^27 = 134,217,728 (16384x8192 lat-long, or a 4096² cube with its full mip chain; 2 GiB as RGBA
// float). `--max-pixels N` or the environment variable PROBEBAKE_MAX_PIXELS raises or lowers it.
#include <cstdint>
#include <string>

namespace probebake {

inline constexpr uint64_t kDefaultMaxPixels = uint64_t(1) << 27;
// No side may be longer than this, whatever the cap: sides are ints in the image code.
inline constexpr uint64_t kMaxImageSide = uint64_t(1) << 20;

// The cap in force: SetMaxPixels's, else $PROBEBAKE_MAX_PIXELS's, else kDefaultMaxPixels.
// Throws a UsageError if the environment variable is not a positive integer.
uint64_t MaxPixels();
void SetMaxPixels(uint64_t texels);  // also sets $PROBEBAKE_MAX_PIXELS (0 clears both)

// Throws "cannot read 'PATH': the WxH image decodes to T texels, more than the limit of L (raise it
// with --max-pixels or PROBEBAKE_MAX_PIXELS)"; `images` same-sized images count together. Also
// throws for a zero side or one longer than kMaxImageSide.
void CheckPixelCount(const std::string& path, uint64_t width, uint64_t height, uint64_t images = 1);
// The same for a total already summed (faces and mip levels of a texture).
void CheckTexelTotal(const std::string& path, uint64_t texels, const std::string& what);

// Throws "cannot read 'PATH': WHAT needs at least LEAST bytes, the file has only HAS" when a
// header claims more than the file could hold.
void CheckFileHolds(const std::string& path, uint64_t fileBytes, long double leastBytes, const std::string& what);

// Walks a PNG's chunks (length, type) up to IEND, reading only their headers, and throws "cannot
// read 'PATH': chunk 'T' at byte N claims L bytes, past the end of the S-byte file" for one that
// does not fit: libpng allocates a chunk's claimed length before it reads it (a 324-byte file
// with a 1.9 GB tEXt chunk took 2 GB). Does nothing for a file that is not a PNG.
void CheckPngChunks(const std::string& path);

// The most triangles (and three times as many vertices) a glTF scene may store, instanced meshes
// counted once: 2^26 = 67,108,864 by default (about 6 GB with Embree's robust BVH).
// `--max-triangles N` or PROBEBAKE_MAX_TRIANGLES changes it.
inline constexpr uint64_t kDefaultMaxTriangles = uint64_t(1) << 26;
uint64_t MaxTriangles();
void SetMaxTriangles(uint64_t triangles);  // also sets $PROBEBAKE_MAX_TRIANGLES (0 clears both)

// glTF buffers and images whose URI leaves the asset's folder (`../x.bin`, `/etc/passwd`, a
// symlink out) are refused unless this is set (`--allow-outside-uris`).
bool AllowOutsideUris();
void SetAllowOutsideUris(bool allow);

}  // namespace probebake
