#!/usr/bin/env python3
"""Writes the seed corpus of each fuzz target into corpus/TARGET/ (committed; this says how it was
made): small valid files, the texture ones written by probebake itself.
Usage: make_corpus.py PROBEBAKE_BINARY"""
import json, os, shutil, struct, subprocess, sys, tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
sys.path.insert(0, os.path.join(ROOT, "tests/hostile"))
import make_hostile as h  # noqa: E402  (the byte-level EXR, PNG and glTF builders)


def put(target, name, data):
    os.makedirs(os.path.join(HERE, "corpus", target), exist_ok=True)
    with open(os.path.join(HERE, "corpus", target, name), "wb") as f:
        f.write(data if isinstance(data, bytes) else data.encode())


def convert(binary, ext, args):
    with tempfile.TemporaryDirectory() as d:
        out = os.path.join(d, "t" + ext)
        subprocess.run([binary, "convert", os.path.join(ROOT, "examples/courtyard.exr"), "-q", "-o", out] + args, check=True)
        return open(out, "rb").read()


def probe_file(binary, args):
    """A bake by the CLI as one runtime_probes input: NAME.json, a NUL byte, NAME.bin."""
    with tempfile.TemporaryDirectory() as d:
        out = os.path.join(d, "p.json")
        subprocess.run([binary, "probes", os.path.join(ROOT, "examples/room.gltf"), "--sky", os.path.join(ROOT, "examples/courtyard.exr"),
                        "--rays", "16", "-q", "-o", out] + args, check=True)
        return open(out, "rb").read(), open(os.path.join(d, "p.bin"), "rb").read()


def texture_of(binary, args):
    """The first --ktx2 texture (coefficient 0 of the grid) of the same bake."""
    with tempfile.TemporaryDirectory() as d:
        out = os.path.join(d, "p.json")
        subprocess.run([binary, "probes", os.path.join(ROOT, "examples/room.gltf"), "--sky", os.path.join(ROOT, "examples/courtyard.exr"),
                        "--rays", "16", "-q", "-o", out] + args, check=True)
        return open(os.path.join(d, json.loads(open(out, "rb").read())["textures"][0]["file"]), "rb").read()


def four_coefficients(json_bytes, bin_bytes):
    """The same file cut to 4 coefficients (the library writes 4; the CLI only 9 or 16)."""
    j = json.loads(json_bytes)
    n, c = j["probe_count"], j["coeffs"]
    j["coeffs"] = j["settings"]["coeffs"] = 4
    j["binary"]["shape"] = [n, 4, 3]
    j["binary"]["bytes"] = n * 4 * 12
    b = b"".join(bin_bytes[p * c * 12:p * c * 12 + 48] for p in range(n))
    return json.dumps(j, indent=1, sort_keys=True).encode() + b"\n", b


def glb(gltf_text):
    j = gltf_text.encode()
    j += b" " * (-len(j) % 4)
    return b"glTF" + struct.pack("<II", 2, 12 + 8 + len(j)) + struct.pack("<I", len(j)) + b"JSON" + j


def main(binary):
    shutil.rmtree(os.path.join(HERE, "corpus"), ignore_errors=True)
    for ext, target in ((".ktx2", "ktx2"), (".dds", "dds")):
        put(target, "cube4_mips" + ext, convert(binary, ext, ["--to", "cube", "--size", "4", "--mips", "0", "--format", "rgba16f"]))
        put(target, "cube2_rgba32f" + ext, convert(binary, ext, ["--to", "cube", "--size", "2", "--format", "rgba32f"]))
        put(target, "latlong8x4_e5b9g9r9" + ext, convert(binary, ext, ["--to", "latlong", "--size", "4", "--format", "e5b9g9r9"]))
        put(target, "latlong8x4_rgba8srgb" + ext, convert(binary, ext, ["--to", "latlong", "--size", "4", "--format", "rgba8srgb"]))
    put("exr", "scanline_none_16x8.exr", h.exr(16, 8))
    put("exr", "zip_latlong_8x4.exr", convert(binary, ".exr", ["--to", "latlong", "--size", "4"]))
    with tempfile.TemporaryDirectory() as d:
        src = os.path.join(d, "s.exr")
        open(src, "wb").write(h.exr(16, 8))
        for name, args in (("tiled_piz_16x8.exr", ["--tile", "8", "8", "--compression", "piz"]),
                           ("rle_half_16x8.exr", ["-d", "half", "--compression", "rle"]),
                           ("dwab_half_16x8.exr", ["-d", "half", "--compression", "dwab"])):
            out = os.path.join(d, name)
            subprocess.run(["oiiotool", src, "--nosoftwareattrib", "--eraseattrib", ".*"] + args + ["-o", out], check=True)
            put("exr", name, open(out, "rb").read())
    put("png", "rgb8_16x8.png", h.png(16, 8))
    put("png", "latlong_8x4.png", convert(binary, ".png", ["--to", "latlong", "--size", "4"]))
    put("hdr", "latlong_16x8.hdr", convert(binary, ".hdr", ["--to", "latlong", "--size", "8"]))
    put("hdr", "latlong_8x4.hdr", convert(binary, ".hdr", ["--to", "latlong", "--size", "4"]))
    tri = h.gltf(h.TRI, indices=[0, 1, 2], lights=[{"type": "spot", "intensity": 3, "range": 5, "spot": {"outerConeAngle": 0.5}}])
    put("gltf", "triangle.gltf", tri)
    put("gltf", "room.gltf", open(os.path.join(ROOT, "examples/room.gltf")).read())
    put("glb", "triangle.glb", glb(tri))
    put("bake_description", "room_bake.json", open(os.path.join(ROOT, "examples/room_bake.json")).read())
    put("bake_description", "grid.json", '{"probes": [{"name": "g", "grid": {"min": [0, 0, 0], "max": [1, 1, 1], "spacing": 0.5}}],'
        ' "environment": {"color": [1, 1, 1], "intensity": 2}, "lights": {"a": {"falloff": "range", "spot_falloff": {"cosine_power": 2}}},'
        ' "rays": 64, "bounces": 1, "coeffs": 16, "window": "hann", "seed": 3, "relocate": true, "convention": "three"}\n')

    # The runtime's readers: small bakes of every set kind, 4/9/16 coefficients and three presets
    # (grid probes 0, 2 and 5 fall inside the room's furniture: invalid and filled), and chains.
    grid = ["--grid", "-0.85,0.3,-1.32:0.85,1.1,1.32:2,2,2"]
    for name, args in (("grid_raw_9", grid), ("grid_unity_16_ktx2", grid + ["--coeffs", "16", "--convention", "unity", "--ktx2"]),
                       ("points_ext-ibl_9", ["--points", "0,1.5,0;1,1,1;-1,0.5,2", "--convention", "ext-ibl"])):
        j, b = probe_file(binary, args)
        put("runtime_probes", name + ".runtime_probes", j + b"\0" + b)
        if name == "grid_unity_16_ktx2":  # a 2×2×2 probe texture with invalid probes (A = 0)
            put("runtime_ktx2", "probe_texture_2x2x2.ktx2", texture_of(binary, args))
        if name == "grid_raw_9":
            j4, b4 = four_coefficients(j, b)
            put("runtime_probes", "grid_raw_4.runtime_probes", j4 + b"\0" + b4)
    with tempfile.TemporaryDirectory() as d:
        for name, args in (("chain8_rgba16f.ktx2", ["--size", "8"]), ("chain4_rgba32f.ktx2", ["--size", "4", "--format", "rgba32f"])):
            out = os.path.join(d, name)
            subprocess.run([binary, "prefilter", os.path.join(ROOT, "examples/courtyard.exr"), "-q", "-o", out] + args, check=True)
            put("runtime_ktx2", name, open(out, "rb").read())

    # merge's part files (formats/part_file.h): shards of a JSON and a text batch, and of a probe bake.
    with tempfile.TemporaryDirectory() as d:
        for name, args in (("sh_json_1of2.part", ["--json", "--shard", "1/2"]), ("sh_text_0of3.part", ["--coeffs", "4", "--shard", "0/3"])):
            out = os.path.join(d, name)
            subprocess.run([binary, "sh"] + ["examples/courtyard.exr"] * 3 + ["-q", "-o", out] + args, check=True, cwd=ROOT)
            put("part", name, open(out, "rb").read())
        out = os.path.join(d, "probes_1of2.part")
        subprocess.run([binary, "probes", "examples/room.gltf", "--sky-color", "1,1,1", "--rays", "8", "--grid", "-0.85,0.3,-1.32:0.85,1.1,1.32:2,2,2",
                        "--points", "0,1.5,0;1,1,1", "-q", "--shard", "1/2", "-o", out], check=True, cwd=ROOT)
        put("part", "probes_1of2.part", open(out, "rb").read())


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: make_corpus.py PROBEBAKE_BINARY")
    main(sys.argv[1])
