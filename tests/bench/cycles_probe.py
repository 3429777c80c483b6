# Blender Cycles as the peer of `probebake probes` (README "Speed against accuracy",
# issue 14): renders an equirectangular panorama at each probe position of a glTF scene, lit as
# probebake bakes it, for tests/bench/frontier.sh to project with `probebake sh` and compare.
#   blender -b --factory-startup --python tests/bench/cycles_probe.py -- \
#     [--gltf SCENE.gltf] --sky MAP.exr --bounces B --at "x,y,z;x,y,z" --width W --samples S \
#     --seed N --threads T --out PREFIX [--no-lights]
# writes PREFIX0.exr, PREFIX1.exr, ... (float RGB, W × W/2, CONVENTIONS.md's lat-long at each
# position) and prints "kernel_seconds=S", the sum of the renders alone (scene set-up and Blender's
# start excluded).
# The scene is made to be what probebake bakes (NOTES.md, "Peers"):
# - geometry from Blender's bundled glTF importer (glTF +Y up becomes Blender's +Z: (x, y, z) ->
#   (x, -z, y)); Debian's importer needs numpy's removed `np.bool` alias put back;
# - every material replaced by a Diffuse BSDF of the glTF base colour factor plus an Emission of
#   emissiveFactor × KHR_materials_emissive_strength (a Principled BSDF with specular 0 and
#   roughness 1 is not Lambertian), on front faces only unless the material is doubleSided: a back
#   face is black, as a single-sided surface is in probebake (absorbs, emits nothing). Textures and
#   vertex colours are not carried over (the scenes measured have none);
# - the world is the map with no rotation (Blender's equirect world mapping and CONVENTIONS.md's
#   lat-long agree), strength 1 (1 = 1 nit), sampled by importance (MIS);
# - the camera is a panoramic equirectangular one turned (90°, 0, −90°), which matches
#   CONVENTIONS.md's lat-long; pixel filter a box of one pixel (each pixel the mean over its
#   footprint, as `sh` assumes a texel constant); no denoiser, no adaptive sampling, no clamping,
#   light threshold 0;
# - Cycles' diffuse bounces = probebake's bounces − 1 (Cycles counts bounces after the first hit,
#   whose direct light it always adds; probebake counts reflections between emitter and probe);
#   no glossy, transmission or volume bounces;
# - punctual lights: with --no-lights they are deleted (frontier.sh then excludes them from our
#   bake too): Cycles' spot cone edge is a smoothstep, not glTF's saturate(cos s + o)^2.
import json
import math
import sys
import time

import bpy
import numpy

numpy.bool = bool  # Debian's glTF importer (Blender 3.4) still uses the alias numpy 1.24 removed


def parse():
    argv = sys.argv[sys.argv.index("--") + 1:] if "--" in sys.argv else []
    opts = {"bounces": 2, "width": 64, "samples": 16, "seed": 1, "threads": 2, "no_lights": False}
    i = 0
    while i < len(argv):
        key = argv[i][2:].replace("-", "_")
        if key == "no_lights":
            opts[key] = True
            i += 1
            continue
        opts[key] = argv[i + 1]
        i += 2
    for k in ("bounces", "width", "samples", "seed", "threads"):
        opts[k] = int(opts[k])
    opts["at"] = [tuple(float(v) for v in p.split(",")) for p in opts["at"].split(";") if p]
    return opts


def diffuse_material(name, base, emission, double_sided):
    m = bpy.data.materials.new(name)
    m.use_nodes = True
    nodes, links = m.node_tree.nodes, m.node_tree.links
    nodes.clear()
    out = nodes.new("ShaderNodeOutputMaterial")
    diffuse = nodes.new("ShaderNodeBsdfDiffuse")
    diffuse.inputs["Color"].default_value = (*base, 1.0)
    diffuse.inputs["Roughness"].default_value = 0.0  # Lambertian (Oren–Nayar above 0)
    shader = diffuse.outputs["BSDF"]
    if max(emission) > 0:
        emit = nodes.new("ShaderNodeEmission")
        emit.inputs["Color"].default_value = (*emission, 1.0)
        emit.inputs["Strength"].default_value = 1.0
        add = nodes.new("ShaderNodeAddShader")
        links.new(shader, add.inputs[0])
        links.new(emit.outputs["Emission"], add.inputs[1])
        shader = add.outputs["Shader"]
    if not double_sided:
        black = nodes.new("ShaderNodeBsdfDiffuse")
        black.inputs["Color"].default_value = (0, 0, 0, 1)
        geometry = nodes.new("ShaderNodeNewGeometry")
        mix = nodes.new("ShaderNodeMixShader")
        links.new(geometry.outputs["Backfacing"], mix.inputs["Fac"])
        links.new(shader, mix.inputs[1])
        links.new(black.outputs["BSDF"], mix.inputs[2])
        shader = mix.outputs["Shader"]
    links.new(shader, out.inputs["Surface"])
    return m


def build_scene(opts):
    for o in list(bpy.data.objects):
        bpy.data.objects.remove(o, do_unlink=True)
    gltf = {}
    if opts.get("gltf"):  # none: the sky alone (frontier.sh's check of the frame)
        bpy.ops.import_scene.gltf(filepath=opts["gltf"])
        gltf = json.load(open(opts["gltf"]))
    replacement = {}
    for gm in gltf.get("materials", []):
        pbr = gm.get("pbrMetallicRoughness", {})
        base = pbr.get("baseColorFactor", [1, 1, 1, 1])[:3]
        strength = gm.get("extensions", {}).get("KHR_materials_emissive_strength", {}).get("emissiveStrength", 1.0)
        emission = [c * strength for c in gm.get("emissiveFactor", [0, 0, 0])]
        replacement[gm.get("name", "")] = diffuse_material("pb_" + gm.get("name", ""), base, emission, gm.get("doubleSided", False))
    default = diffuse_material("pb_default", [1, 1, 1], [0, 0, 0], False)
    for o in list(bpy.data.objects):
        if o.type == "LIGHT" and opts["no_lights"]:
            bpy.data.objects.remove(o, do_unlink=True)
        elif o.type == "MESH":
            for slot in o.material_slots:
                slot.material = replacement.get(slot.material.name if slot.material else "", default)
            if not o.material_slots:
                o.data.materials.append(default)

    scene = bpy.context.scene
    world = bpy.data.worlds.new("pb_sky")
    world.use_nodes = True
    nodes = world.node_tree.nodes
    nodes.clear()
    env = nodes.new("ShaderNodeTexEnvironment")
    env.image = bpy.data.images.load(opts["sky"])
    env.interpolation = "Closest"  # a texel is constant over its footprint, as in probebake
    background = nodes.new("ShaderNodeBackground")
    background.inputs["Strength"].default_value = 1.0
    out = nodes.new("ShaderNodeOutputWorld")
    world.node_tree.links.new(env.outputs["Color"], background.inputs["Color"])
    world.node_tree.links.new(background.outputs["Background"], out.inputs["Surface"])
    world.cycles.sampling_method = "MANUAL"
    world.cycles.sample_map_resolution = max(env.image.size[0], 64)
    scene.world = world

    camera_data = bpy.data.cameras.new("pb_pano")
    camera_data.type = "PANO"
    if hasattr(camera_data, "panorama_type"):
        camera_data.panorama_type = "EQUIRECTANGULAR"
    else:
        camera_data.cycles.panorama_type = "EQUIRECTANGULAR"
    camera = bpy.data.objects.new("pb_pano", camera_data)
    camera.rotation_euler = (math.radians(90), 0.0, math.radians(-90))
    scene.collection.objects.link(camera)
    scene.camera = camera

    scene.render.engine = "CYCLES"
    c = scene.cycles
    c.device = "CPU"
    c.samples = opts["samples"]
    c.use_adaptive_sampling = False
    c.use_denoising = False
    c.seed = opts["seed"]
    c.max_bounces = max(opts["bounces"] - 1, 0)
    c.diffuse_bounces = max(opts["bounces"] - 1, 0)
    c.glossy_bounces = 0
    c.transmission_bounces = 0
    c.volume_bounces = 0
    c.transparent_max_bounces = 0
    c.caustics_reflective = False
    c.caustics_refractive = False
    c.sample_clamp_direct = 0.0
    c.sample_clamp_indirect = 0.0
    c.light_sampling_threshold = 0.0
    c.pixel_filter_type = "BOX"
    c.filter_width = 1.0
    scene.render.threads_mode = "FIXED"
    scene.render.threads = opts["threads"]
    scene.render.resolution_x = opts["width"]
    scene.render.resolution_y = opts["width"] // 2
    scene.render.resolution_percentage = 100
    scene.render.film_transparent = False
    scene.view_settings.view_transform = "Standard"
    scene.view_settings.look = "None"
    scene.view_settings.exposure = 0.0
    scene.view_settings.gamma = 1.0
    settings = scene.render.image_settings
    settings.file_format = "OPEN_EXR"
    settings.color_mode = "RGB"
    settings.color_depth = "32"
    settings.exr_codec = "NONE"
    return scene, camera


def main():
    opts = parse()
    scene, camera = build_scene(opts)
    kernel = 0.0
    for i, (x, y, z) in enumerate(opts["at"]):
        camera.location = (x, -z, y)  # glTF's +Y up is Blender's +Z
        scene.render.filepath = "%s%d.exr" % (opts["out"], i)
        start = time.perf_counter()
        bpy.ops.render.render(write_still=True)
        kernel += time.perf_counter() - start
    print("kernel_seconds=%.6f" % kernel)


if __name__ == "__main__":  # tests/bench/cycles_capture.py imports build_scene
    main()
