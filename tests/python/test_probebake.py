"""`import probebake` against closed forms and the CLI: run by ctest (python_module) as
PYTHONPATH=build/python PROBEBAKE_BINARY=build/probebake python3 -m pytest -q tests/python"""
import json
import math
import os
import subprocess

import numpy as np
import pytest

import probebake

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
BINARY = os.environ.get("PROBEBAKE_BINARY", os.path.join(ROOT, "build", "probebake"))


def test_constant_map_projects_to_two_sqrt_pi_c():
    # L_0 = ∫ c Y_0 dω = 2√π c; every other coefficient vanishes.
    sh = probebake.project_sh(np.full((32, 64, 3), 3.0), 9)
    assert sh.shape == (9, 3)
    assert np.allclose(sh[0], 2 * math.sqrt(math.pi) * 3.0, rtol=1e-9)
    # The others vanish up to the lat-long quadrature's error (texel centres, exact row solid angles).
    assert np.allclose(sh[1:], 0, atol=1e-5 * sh[0, 0])


def test_projection_matches_the_cli():
    env = probebake.read_env_map(os.path.join(ROOT, "examples/courtyard.exr"))
    assert env["layout"] == "latlong"
    image = np.clip(env["faces"][0][:, :, :3], 0, None)  # `sh` clamps negative texels to 0
    out = subprocess.run([BINARY, "sh", os.path.join(ROOT, "examples/courtyard.exr"), "--json", "-q"], check=True,
                         capture_output=True, text=True).stdout
    want = np.array(json.loads(out)["sh"])
    assert np.allclose(probebake.project_sh(image, 9), want, rtol=1e-6, atol=1e-9)


def test_reconstruction_evaluates_the_basis_at_texel_centres():
    rng = np.random.default_rng(1)
    sh = rng.uniform(-1, 1, (16, 3))
    image = probebake.reconstruct_sh(sh, 16, 8)
    # Texel (x, y) looks along the CONVENTIONS lat-long direction of its centre.
    x, y = 5, 2
    phi, theta = 2 * math.pi * ((x + 0.5) / 16 - 0.5), math.pi * (y + 0.5) / 8
    d = np.array([[math.cos(phi) * math.sin(theta), math.cos(theta), math.sin(phi) * math.sin(theta)]])
    assert np.allclose(image[y, x], probebake.evaluate_sh(sh, d)[0], atol=1e-12)


def test_irradiance_of_a_constant_is_pi_c():
    sh = np.zeros((9, 3))
    sh[0] = 2 * math.sqrt(math.pi) * 2.0
    e = probebake.evaluate_sh(sh, np.array([[0, 1, 0], [0.3, -0.4, 0.5]]), irradiance=True)
    assert np.allclose(e, math.pi * 2.0)


def test_rotation_turns_the_function():
    # g(d) = f(Rᵀ d): the rotated coefficients at R d give the original at d.
    rng = np.random.default_rng(2)
    sh = rng.uniform(-1, 1, (16, 3))
    a = 0.7
    r = np.array([[math.cos(a), 0, math.sin(a)], [0, 1, 0], [-math.sin(a), 0, math.cos(a)]])
    dirs = rng.normal(size=(20, 3))
    dirs /= np.linalg.norm(dirs, axis=1, keepdims=True)
    rotated = probebake.rotate_sh(sh, r)
    assert np.allclose(probebake.evaluate_sh(rotated, dirs @ r.T), probebake.evaluate_sh(sh, dirs), atol=1e-9)
    with pytest.raises(ValueError):
        probebake.rotate_sh(sh, np.diag([1.0, 1.0, -1.0]))


def test_read_probes_matches_the_files(tmp_path):
    out = tmp_path / "p.json"
    subprocess.run([BINARY, "probes", os.path.join(ROOT, "examples/room.gltf"), "--grid", "-0.85,0.3,-1.32:0.85,1.1,1.32:2,2,2",
                    "--sky", os.path.join(ROOT, "examples/courtyard.exr"), "--rays", "16", "--convention", "godot", "-q", "-o", str(out)],
                   check=True)
    p = probebake.read_probes(str(out))
    j = json.loads(out.read_text())
    stored = np.fromfile(tmp_path / "p.bin", dtype="<f4").reshape(8, 9, 3).astype(np.float64)
    assert p["convention"] == "godot" and p["coeffs"] == 9
    assert np.array_equal(p["stored"], stored)
    assert np.allclose(p["raw"], stored * math.pi, rtol=1e-12)  # godot stores L_i / π
    assert list(p["valid"]) == j["probes"]["valid"]
    assert np.array_equal(p["position"], np.array(j["probes"]["position"]))
    assert p["sets"][0]["kind"] == "grid" and p["sets"][0]["counts"] == [2, 2, 2]


def test_adaptive_sets_are_read_and_sampled(tmp_path):
    out = tmp_path / "a.json"
    subprocess.run([BINARY, "probes", os.path.join(ROOT, "examples/room.gltf"), "--grid", "-1.7,0.3,-2.2:1.7,2.7,2.2:3,2,3",
                    "--adaptive", "--error", "0.1", "--min-spacing", "0.5", "--rays", "32", "-q", "-o", str(out)], check=True)
    p = probebake.read_probes(str(out))
    j = json.loads(out.read_text())["sets"][0]
    s = p["sets"][0]
    assert s["kind"] == "adaptive" and s["cells"] == j["cells"] and s["subdivision"] == j["subdivision"]
    assert list(s["cell_level"]) == j["cell_level"] and list(s["cell_first"]) == j["cell_first"]
    # At the interior probe (1, 1, 1) of a valid level-1 brick the sample is that probe; between
    # two neighbours of a level-0 cell, their mean.
    checked = 0
    for level, first in zip(s["cell_level"], s["cell_first"]):
        if level == 1:
            k = int(first) + 1 + 4 * (1 + 4 * 1)
            if p["valid"][k]:
                got = probebake.sample_probes(str(out), 0, p["position"][k][None, :])[0]
                assert np.allclose(got, p["raw"][k], rtol=1e-5, atol=1e-6)
                checked += 1
        elif level == 0 and p["valid"][first] and p["valid"][first + 1]:
            mid = 0.5 * (p["position"][first] + p["position"][first + 1])
            got = probebake.sample_probes(str(out), 0, mid[None, :])[0]
            assert np.allclose(got, 0.5 * (p["raw"][first] + p["raw"][first + 1]), rtol=1e-5, atol=1e-6)
            checked += 1
    assert checked > 0
    with pytest.raises(ValueError):
        probebake.sample_probes(str(out), 0, np.zeros((4, 2)))


def test_errors_name_the_file(tmp_path):
    bad = tmp_path / "bad.json"
    bad.write_text("{")
    with pytest.raises(probebake.Error, match="bad.json"):
        probebake.read_probes(str(bad))
    with pytest.raises(probebake.Error, match="missing.exr"):
        probebake.read_env_map(str(tmp_path / "missing.exr"))
    with pytest.raises(ValueError):
        probebake.project_sh(np.zeros((4, 8, 2)))
