# Blender Cycles as the peer of `probebake capture` (README "Speed against accuracy", issue 14):
# renders the reflection probe of a glTF scene at a point as a cube, six 90° perspective renders in
# CONVENTIONS.md's face orientation, lit as probebake bakes it, for tests/bench/frontier.sh to
# compare with our capture texel by texel.
#   blender -b --factory-startup --python tests/bench/cycles_capture.py -- \
#     [--gltf SCENE.gltf] --sky MAP.exr --bounces B --at "x,y,z" --width N --samples S \
#     --seed N --threads T --out PREFIX [--no-lights]
# writes PREFIX_px.exr PREFIX_nx.exr PREFIX_py.exr PREFIX_ny.exr PREFIX_pz.exr PREFIX_nz.exr (float
# RGB, N × N, the `faces` layout `probebake capture --to faces` writes) and prints
# "kernel_seconds=S", the sum of the six renders alone (scene set-up, Blender's start and the
# faces' flip and write excluded).
# The scene, world, materials, bounces, sampling and film are cycles_probe.py's (imported), so both
# peers of the README's table see the same Cycles set-up; only the camera differs:
# - a perspective camera of 90° field of view (square sensor fit), one render per face: its image
#   plane is the cube face's plane, so a pixel is a face texel and the box filter of one pixel
#   averages it uniformly over the face coordinates (s, t), as our capture's stratified grid does;
# - a cube face as CONVENTIONS.md stores it is the view from the centre mirrored left to right
#   (face +Z: s to +x, t to −y, looking along +z, so right × up = forward): the camera looks along
#   the face's axis with the face's up (−t) as its up, which puts s at its left; each render is
#   then flipped left to right (whole columns: exact) before it is written.
import math
import os
import sys
import time

import bpy
import mathutils
import numpy

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import cycles_probe  # noqa: E402

# CONVENTIONS.md's face table: (suffix, forward = the major axis, down = the direction of +t),
# in the glTF frame
FACES = [
    ("px", (1, 0, 0), (0, -1, 0)),
    ("nx", (-1, 0, 0), (0, -1, 0)),
    ("py", (0, 1, 0), (0, 0, 1)),
    ("ny", (0, -1, 0), (0, 0, -1)),
    ("pz", (0, 0, 1), (0, -1, 0)),
    ("nz", (0, 0, -1), (0, -1, 0)),
]


def blender_axis(v):
    """glTF (+Y up) to Blender (+Z up): (x, y, z) -> (x, -z, y)."""
    return mathutils.Vector((v[0], -v[2], v[1]))


def face_rotation(forward, down):
    """The camera's rotation for a face: its local −Z along `forward`, its local +Y (image up)
    along −down, its local +X (image right) = up × back, as a right-handed camera has it."""
    f, up = blender_axis(forward), -blender_axis(down)
    back = -f
    right = up.cross(back)
    return mathutils.Matrix((right, up, back)).transposed()


def flip_columns(path):
    """Rewrites the float EXR at `path` mirrored left to right."""
    image = bpy.data.images.load(path)
    w, h = image.size
    pixels = numpy.empty(w * h * image.channels, dtype=numpy.float32)
    image.pixels.foreach_get(pixels)
    pixels = pixels.reshape(h, w, image.channels)[:, ::-1, :].copy()
    image.pixels.foreach_set(pixels.ravel())
    image.filepath_raw = path
    image.file_format = "OPEN_EXR"
    image.save()
    bpy.data.images.remove(image)


def main():
    opts = cycles_probe.parse()
    if len(opts["at"]) != 1:
        sys.exit("cycles_capture.py: --at takes one point")
    scene, camera = cycles_probe.build_scene(opts)
    camera.data.type = "PERSP"
    camera.data.lens_unit = "FOV"
    camera.data.angle = math.pi / 2
    camera.data.sensor_fit = "AUTO"
    camera.data.shift_x = camera.data.shift_y = 0.0
    camera.data.clip_start = 1e-4
    scene.render.resolution_x = scene.render.resolution_y = opts["width"]
    scene.render.pixel_aspect_x = scene.render.pixel_aspect_y = 1.0
    x, y, z = opts["at"][0]
    location = mathutils.Vector((x, -z, y))  # glTF's +Y up is Blender's +Z
    kernel = 0.0
    paths = []
    for suffix, forward, down in FACES:
        camera.matrix_world = mathutils.Matrix.Translation(location) @ face_rotation(forward, down).to_4x4()
        scene.render.filepath = "%s_%s.exr" % (opts["out"], suffix)
        start = time.perf_counter()
        bpy.ops.render.render(write_still=True)
        kernel += time.perf_counter() - start
        paths.append(scene.render.filepath)
    for path in paths:
        flip_columns(path)
    print("kernel_seconds=%.6f" % kernel)


main()
