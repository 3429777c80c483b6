#!/usr/bin/env python3
"""Writes the hand-built hostile inputs of issue 11 into this folder (they are committed; this
script says how each was made). Usage: make_hostile.py PROBEBAKE_BINARY
KTX2 and DDS files start from small valid ones written by probebake and are patched; EXR, PNG,
HDR, glTF and bake descriptions are built here byte by byte. cases.txt says what each must do."""
import base64, json, os, struct, subprocess, sys, tempfile, zlib

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))


def write(name, data):
    with open(os.path.join(HERE, name), "wb") as f:
        f.write(data if isinstance(data, bytes) else data.encode())


# ---- KTX2 / DDS, patched from probebake's own output -------------------------------------------
def probebake_texture(binary, ext, size, mips, to="cube"):
    with tempfile.TemporaryDirectory() as d:
        out = os.path.join(d, "t" + ext)
        subprocess.run([binary, "convert", os.path.join(ROOT, "examples/courtyard.exr"), "--to", to, "--size", str(size),
                        "--mips", str(mips), "--format", "rgba16f", "-q", "-o", out], check=True)
        return bytearray(open(out, "rb").read())


def ktx2_cases(binary):
    base = probebake_texture(binary, ".ktx2", 8, 1)
    # A cube whose faces claim 8x4 (level 0 holds 8*4*6 texels): a non-square cube.
    b = bytearray(base)
    struct.pack_into("<I", b, 24, 4)
    struct.pack_into("<QQ", b, 80 + 8, 8 * 4 * 6 * 8, 8 * 4 * 6 * 8)
    write("cube_8x4_faces.ktx2", bytes(b[: struct.unpack_from("<Q", b, 80)[0] + 8 * 4 * 6 * 8]))
    # 4096x2 faces, as in the issue (the file is short: the face check comes first).
    b = bytearray(base)
    struct.pack_into("<II", b, 20, 4096, 2)
    write("cube_4096x2_faces.ktx2", bytes(b))
    # Level offset 0.
    b = bytearray(base)
    struct.pack_into("<Q", b, 80, 0)
    write("level_offset_0.ktx2", bytes(b))
    # typeSize 4 for RGBA16F (whose typeSize is 2).
    b = bytearray(base)
    struct.pack_into("<I", b, 16, 4)
    write("wrong_type_size.ktx2", bytes(b))
    # A DFD claiming sRGB transfer for a float format.
    b = bytearray(base)
    dfd = struct.unpack_from("<I", b, 48)[0]
    w3 = struct.unpack_from("<I", b, dfd + 12)[0]
    struct.pack_into("<I", b, dfd + 12, (w3 & ~(0xff << 16)) | (2 << 16))
    write("dfd_mismatch.ktx2", bytes(b))
    # levelCount 32 for an 8-texel image (the index entries are there, all of them).
    chain = probebake_texture(binary, ".ktx2", 8, 0)
    b = bytearray(chain)
    struct.pack_into("<I", b, 40, 32)
    write("level_count_32.ktx2", bytes(b))
    # Two levels sharing bytes: level 1 placed on level 2.
    b = bytearray(chain)
    struct.pack_into("<Q", b, 80 + 24, struct.unpack_from("<Q", b, 80 + 48)[0])
    write("overlapping_levels.ktx2", bytes(b))


def dds_cases(binary):
    base = probebake_texture(binary, ".dds", 8, 1)
    b = bytearray(base)
    struct.pack_into("<I", b, 12, 4)  # height 4: non-square faces
    write("cube_8x4_faces.dds", bytes(b[: 148 + 8 * 4 * 6 * 8]))
    # DDSCAPS2_CUBEMAP with only +X and -X: a partial cube, as a legacy (non-DX10) RGBA16F file.
    b = bytearray(base[:128]) + base[148:]
    struct.pack_into("<I", b, 76 + 8, 0x4)       # DDPF_FOURCC
    struct.pack_into("<I", b, 76 + 12, 113)      # D3DFMT_A16B16G16R16F
    struct.pack_into("<I", b, 112, 0x200 | 0x400 | 0x800)
    write("partial_cube.dds", bytes(b))


# ---- EXR, written by hand (scanline, no compression, float RGB) --------------------------------
def attr(name, type_, data):
    return name.encode() + b"\0" + type_.encode() + b"\0" + struct.pack("<i", len(data)) + data


def exr(w, h, claim=None, zero_chunk=False, attr_size=None):
    chlist = b"".join(c + b"\0" + struct.pack("<iBBBBii", 2, 0, 0, 0, 0, 1, 1) for c in (b"B", b"G", b"R")) + b"\0"
    cw, ch = claim or (w, h)
    header = b"".join([
        attr("channels", "chlist", chlist),
        attr("compression", "compression", b"\0"),
        attr("dataWindow", "box2i", struct.pack("<iiii", 0, 0, cw - 1, ch - 1)),
        attr("displayWindow", "box2i", struct.pack("<iiii", 0, 0, cw - 1, ch - 1)),
        attr("lineOrder", "lineOrder", b"\0"),
        attr("pixelAspectRatio", "float", struct.pack("<f", 1)),
        attr("screenWindowCenter", "v2f", struct.pack("<ff", 0, 0)),
        attr("screenWindowWidth", "float", struct.pack("<f", 1)),
    ])
    if attr_size is not None:  # an attribute claiming attr_size bytes, with a few after it
        header += b"comments\0string\0" + struct.pack("<i", attr_size) + b"x" * 16
    start = 8 + len(header) + 1 + 8 * h
    line = struct.pack("<f", 0.5) * (3 * w)
    chunks, offsets = b"", []
    for y in range(h):
        offsets.append(start + len(chunks))
        data = b"" if (zero_chunk and y == 1) else line
        chunks += struct.pack("<ii", y, len(data)) + data
    return b"v/1\x01" + struct.pack("<i", 2) + header + b"\0" + b"".join(struct.pack("<Q", o) for o in offsets) + chunks


def exr_cases():
    write("valid_16x8.exr", exr(16, 8))
    write("zero_length_chunk.exr", exr(16, 8, zero_chunk=True))
    write("claims_20000x20000.exr", exr(16, 8, claim=(20000, 20000)))
    write("attribute_size_2g.exr", exr(16, 8, attr_size=0x7FFFFFFF)[:780])


# ---- PNG and HDR ---------------------------------------------------------------------------------
def png_chunk(kind, data):
    return struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data) & 0xFFFFFFFF)


def png(w, h, rows=None, break_crc=False):
    raw = b"".join(b"\0" + bytes([128, 64, 32]) * w for _ in range(rows if rows is not None else h))
    idat = png_chunk(b"IDAT", zlib.compress(raw, 9))
    if break_crc:
        idat = idat[:-4] + bytes(4)
    return b"\x89PNG\r\n\x1a\n" + png_chunk(b"IHDR", struct.pack(">IIBBBBB", w, h, 8, 2, 0, 0, 0)) + idat + png_chunk(b"IEND", b"")


def png_hdr_cases():
    write("claims_20000x20000.png", png(20000, 20000, rows=4))
    write("broken_crc.png", png(16, 8, break_crc=True))
    # A tEXt chunk claiming 1.9 GB in a file of a hundred bytes (a fuzzer's find): libpng allocated
    # the claimed length before reading it, 2 GB for an 8x4 image.
    good = png(16, 8)
    write("chunk_claims_1.9GB.png", good[:33] + struct.pack(">I", 1912602648) + b"tEXtSoftware\0probebake" + good[33:])
    write("claims_36000x18000.hdr", b"#?RADIANCE\nFORMAT=32-bit_rle_rgbe\nEXPOSURE=1.0\n"
          b"# a header claiming 36000x18000 texels (7.7 GB as floats) in a file of a few bytes\n\n-Y 18000 +X 36000\n")


# ---- glTF and bake descriptions ----------------------------------------------------------------
def gltf(positions, indices=None, index_type=5125, extra=None, uri=None, nodes=None, lights=None, byte_offset=0):
    pos = b"".join(struct.pack("<fff", *p) for p in positions)
    idx = b""
    if indices is not None:
        fmt = {5125: "<I", 5126: "<f", 5122: "<h"}[index_type]
        idx = b"".join(struct.pack(fmt, i) for i in indices)
        idx += b"\0" * (-len(idx) % 4)
    data = pos + idx
    buffer = {"byteLength": len(data), "uri": uri or "data:application/octet-stream;base64," + base64.b64encode(data).decode()}
    prim = {"attributes": {"POSITION": 0}}
    accessors = [{"bufferView": 0, "componentType": 5126, "count": len(positions), "type": "VEC3", "byteOffset": byte_offset}]
    views = [{"buffer": 0, "byteOffset": 0, "byteLength": len(pos)}]
    if indices is not None:
        views.append({"buffer": 0, "byteOffset": len(pos), "byteLength": len(idx)})
        accessors.append({"bufferView": 1, "componentType": index_type, "count": len(indices), "type": "SCALAR"})
        prim["indices"] = 1
    g = {"asset": {"version": "2.0"}, "buffers": [buffer], "bufferViews": views, "accessors": accessors,
         "meshes": [{"name": "hostile", "primitives": [prim]}], "nodes": nodes or [{"mesh": 0}], "scenes": [{"nodes": [0]}], "scene": 0}
    if lights:
        g["extensionsUsed"] = ["KHR_lights_punctual"]
        g["extensions"] = {"KHR_lights_punctual": {"lights": lights}}
        g["nodes"].append({"extensions": {"KHR_lights_punctual": {"light": 0}}, "translation": [0, 2, 0]})
        g["scenes"][0]["nodes"].append(len(g["nodes"]) - 1)
    if extra:
        g.update(extra)
    return json.dumps(g, indent=1)


TRI = [(0, 0, 0), (1, 0, 0), (0, 0, 1)]


def gltf_cases():
    write("byte_offset_2e64.gltf", gltf(TRI, byte_offset=18446744073709551000))
    write("vertex_inf.gltf", gltf([(0, 0, 0), (float("inf"), 0, 0), (0, 0, 1)]))
    write("vertex_3e38.gltf", gltf([(0, 0, 0), (3e38, 0, 0), (0, 0, 1)]))
    # 40 levels, each node listing the next one twice: 2^40 paths.
    chain = [{"mesh": 0, "children": [1, 1]}] + [{"children": [k + 1, k + 1]} for k in range(1, 40)] + [{"mesh": 0}]
    write("two_parents_40_levels.gltf", gltf(TRI, nodes=chain))
    write("cycle.gltf", gltf(TRI, nodes=[{"mesh": 0, "children": [1]}, {"children": [2]}, {"children": [1]}]))
    write("float_indices.gltf", gltf(TRI, indices=[0, 1, 2], index_type=5126))
    write("signed_indices.gltf", gltf(TRI, indices=[0, 1, 2], index_type=5122))
    write("indices_not_triangles.gltf", gltf(TRI, indices=[0, 1, 2, 0]))
    write("uri_dotdot_passwd.gltf", gltf(TRI, uri="../../../../../../../../etc/passwd"))
    write("uri_absolute_passwd.gltf", gltf(TRI, uri="/etc/passwd"))
    write("light_negative_intensity.gltf", gltf(TRI, lights=[{"type": "point", "intensity": -5}]))
    write("light_negative_color.gltf", gltf(TRI, lights=[{"type": "point", "color": [1, -1, 1]}]))
    write("light_range_0.gltf", gltf(TRI, lights=[{"type": "point", "range": 0}]))
    write("spot_outer_below_inner.gltf", gltf(TRI, lights=[{"type": "spot", "spot": {"innerConeAngle": 0.6, "outerConeAngle": 0.3}}]))
    write("spot_outer_past_half_pi.gltf", gltf(TRI, lights=[{"type": "spot", "spot": {"outerConeAngle": 2.0}}]))
    bomb = "data:image/png;base64," + base64.b64encode(png(20000, 20000, rows=4)).decode()
    write("image_20000x20000.gltf", gltf(TRI, extra={
        "materials": [{"pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}}],
        "textures": [{"source": 0}], "images": [{"uri": bomb}]}).replace('"attributes"', '"material": 0, "attributes"'))
    write("number_1e999.gltf", gltf(TRI).replace('"version": "2.0"', '"version": "2.0", "extras": 1e999'))
    write("number_1e999_bake.json", '{"rays": 64, "ambient": [1e999, 0, 0]}\n')


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: make_hostile.py PROBEBAKE_BINARY")
    ktx2_cases(sys.argv[1])
    dds_cases(sys.argv[1])
    exr_cases()
    png_hdr_cases()
    gltf_cases()
