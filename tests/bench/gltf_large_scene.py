#!/usr/bin/env python3
"""A large textured glTF scene built here, baked as a whole process: time, rays per second and peak
memory (issue 12).

The scene: a terrain of N x N quads (2 N^2 triangles, default N = 400: 320,000 triangles) under a
1024^2 8-bit sRGB base-colour texture, plus a 1024^2 normal map the bake must not decode, and 125
EXT_mesh_gpu_instancing boxes (12 triangles each) standing on it; lit by a sky colour. Baked with
`probebake probes -v` over a 4 x 2 x 4 grid above the terrain; the figures come from -v (rays,
Mrays/s, textures' memory) and /usr/bin/time -v (wall time, peak resident memory).

    tests/bench/gltf_large_scene.py BUILD_DIR [N] [RUNS]
"""
import base64, json, os, re, statistics, struct, subprocess, sys, tempfile, zlib


def png(width, height, pixel):
    rows = b"".join(b"\0" + bytes(c for x in range(width) for c in pixel(x, y)) for y in range(height))
    chunk = lambda kind, data: struct.pack(">I", len(data)) + kind + data + struct.pack(">I", zlib.crc32(kind + data))
    ihdr = struct.pack(">IIBBBBB", width, height, 8, 2, 0, 0, 0)
    return b"\x89PNG\r\n\x1a\n" + chunk(b"IHDR", ihdr) + chunk(b"IDAT", zlib.compress(rows, 6)) + chunk(b"IEND", b"")


def scene(folder, n):
    buf = bytearray()
    views, accessors = [], []

    def add(data, component, kind, count, extra=None):
        while len(buf) % 4:
            buf.append(0)
        views.append({"buffer": 0, "byteOffset": len(buf), "byteLength": len(data)})
        buf.extend(data)
        a = {"bufferView": len(views) - 1, "componentType": component, "count": count, "type": kind}
        a.update(extra or {})
        accessors.append(a)
        return len(accessors) - 1

    size = 40.0
    pos, uv = [], []
    for j in range(n + 1):
        for i in range(n + 1):
            x, z = size * (i / n - 0.5), size * (j / n - 0.5)
            pos += [x, 0.3 * ((i * 7 + j * 13) % 5) / 5.0, z]
            uv += [i / n * 8, j / n * 8]
    idx = []
    for j in range(n):
        for i in range(n):
            a = j * (n + 1) + i
            idx += [a, a + n + 1, a + n + 2, a, a + n + 2, a + 1]
    p = add(struct.pack("<%df" % len(pos), *pos), 5126, "VEC3", len(pos) // 3,
            {"min": [-size / 2, 0, -size / 2], "max": [size / 2, 0.3, size / 2]})
    t = add(struct.pack("<%df" % len(uv), *uv), 5126, "VEC2", len(uv) // 2)
    ix = add(struct.pack("<%dI" % len(idx), *idx), 5125, "SCALAR", len(idx))
    box_p = [x for c in [(-.5, 0, -.5), (.5, 0, -.5), (.5, 0, .5), (-.5, 0, .5), (-.5, 2, -.5), (.5, 2, -.5), (.5, 2, .5), (-.5, 2, .5)] for x in c]
    box_i = [0, 1, 2, 0, 2, 3, 4, 6, 5, 4, 7, 6, 0, 4, 5, 0, 5, 1, 1, 5, 6, 1, 6, 2, 2, 6, 7, 2, 7, 3, 3, 7, 4, 3, 4, 0]
    bp = add(struct.pack("<24f", *box_p), 5126, "VEC3", 8, {"min": [-.5, 0, -.5], "max": [.5, 2, .5]})
    bi = add(struct.pack("<36H", *box_i), 5123, "SCALAR", 36)
    tr = [v for k in range(125) for v in (size * ((k % 5) / 5 - 0.4), 0.3, size * ((k // 5 % 5) / 5 - 0.4) + (k // 25) * 1.5)]
    it = add(struct.pack("<%df" % len(tr), *tr), 5126, "VEC3", 125)
    with open(os.path.join(folder, "color.png"), "wb") as f:
        f.write(png(1024, 1024, lambda x, y: ((x * 5) & 255, (y * 3) & 255, ((x ^ y) * 7) & 255)))
    with open(os.path.join(folder, "normal.png"), "wb") as f:
        f.write(png(1024, 1024, lambda x, y: (128, 128, 255)))
    with open(os.path.join(folder, "large.bin"), "wb") as f:
        f.write(buf)
    j = {"asset": {"version": "2.0"}, "extensionsUsed": ["EXT_mesh_gpu_instancing"], "scene": 0,
         "scenes": [{"nodes": [0, 1]}],
         "nodes": [{"name": "terrain", "mesh": 0},
                   {"name": "boxes", "mesh": 1, "extensions": {"EXT_mesh_gpu_instancing": {"attributes": {"TRANSLATION": it}}}}],
         "meshes": [{"primitives": [{"attributes": {"POSITION": p, "TEXCOORD_0": t}, "indices": ix, "material": 0}]},
                    {"primitives": [{"attributes": {"POSITION": bp}, "indices": bi, "material": 1}]}],
         "materials": [{"pbrMetallicRoughness": {"baseColorTexture": {"index": 0}}, "normalTexture": {"index": 1}},
                       {"pbrMetallicRoughness": {"baseColorFactor": [0.7, 0.7, 0.7, 1]}}],
         "images": [{"uri": "color.png"}, {"uri": "normal.png"}], "textures": [{"source": 0}, {"source": 1}],
         "buffers": [{"uri": "large.bin", "byteLength": len(buf)}], "bufferViews": views, "accessors": accessors}
    path = os.path.join(folder, "large.gltf")
    with open(path, "w") as f:
        json.dump(j, f)
    return path, len(idx) // 3 + 125 * 12


def main():
    build = sys.argv[1]
    n = int(sys.argv[2]) if len(sys.argv) > 2 else 400
    runs = int(sys.argv[3]) if len(sys.argv) > 3 else 3
    with tempfile.TemporaryDirectory() as folder:
        path, triangles = scene(folder, n)
        wall, mrays, rss, verbose = [], [], [], ""
        for _ in range(runs):
            r = subprocess.run(["/usr/bin/time", "-v", os.path.join(build, "probebake"), "probes", path, "--grid", "-16,1,-16:16,3,16:4,2,4",
                                "--sky-color", "1,1,1", "--rays", "4096", "-v", "-o", os.path.join(folder, "out.json")],
                               capture_output=True, text=True)
            if r.returncode:
                sys.exit(r.stderr)
            verbose = next(l for l in r.stderr.splitlines() if "Mrays/s" in l)
            mrays.append(float(re.search(r"([0-9.]+) Mrays/s", verbose).group(1)))
            rss.append(int(re.search(r"Maximum resident set size \(kbytes\): (\d+)", r.stderr).group(1)) / 1024)
            m, s = re.search(r"Elapsed \(wall clock\) time \(h:mm:ss or m:ss\): (\d+):([0-9.]+)", r.stderr).groups()
            wall.append(int(m) * 60 + float(s))
        print(f"scene: {triangles} triangles placed, 1024^2 colour texture (+ an unread 1024^2 normal map), 32 probes x 4096 rays")
        print(f"last -v line: {verbose}")
        print(f"median of {runs}: wall {statistics.median(wall):.2f} s, {statistics.median(mrays):.2f} Mrays/s (bake only), "
              f"peak RSS {statistics.median(rss):.0f} MiB")


if __name__ == "__main__":
    main()
