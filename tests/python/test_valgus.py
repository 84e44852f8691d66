"""The Python module `valgus`, checked against values worked out here or
published: the IEC 61966-2-1 sRGB matrix and curve, CIE 15's D65 white,
Sharma, Wu & Dalal's CIEDE2000 test pairs, the lecture's lighting formula
I = k_a A + k_d (n.l) L on a lit quad, a turntable turned by hand, and the
bytes `valgus render` writes. Run by ctest (python_module) with the module
just built on PYTHONPATH."""
import math
import os
import subprocess
import threading

import numpy as np
import pytest

import valgus
import valgus.color
from valgus.color import convert, delta_E

SOURCE = os.environ.get("VALGUS_SOURCE_DIR", ".")

# IEC 61966-2-1:1999, linear sRGB -> XYZ (D65), as published (4 decimals).
IEC_M = np.array([[0.4124, 0.3576, 0.1805], [0.2126, 0.7152, 0.0722], [0.0193, 0.1192, 0.9505]])


def srgb_decode(v):
    return v / 12.92 if v <= 0.04045 else ((v + 0.055) / 1.055) ** 2.4


def srgb_code(linear):
    v = min(max(linear, 0.0), 1.0)
    e = 12.92 * v if v <= 0.0031308 else 1.055 * v ** (1 / 2.4) - 0.055
    return math.floor(e * 255 + 0.5)


# --- colour -------------------------------------------------------------

@pytest.mark.parametrize("rgb", [(1, 1, 1), (1, 0, 0), (0, 1, 0), (0, 0, 1), (0.5, 0.5, 0.5), (0.2, 0.7, 0.9)])
def test_srgb_to_xyz_is_the_iec_matrix_on_the_decoded_values(rgb):
    linear = np.array([srgb_decode(c) for c in rgb])
    expected = 100 * IEC_M @ linear  # the white at Y = 100
    # The published matrix is rounded to 4 decimals: 5e-5 per entry.
    np.testing.assert_allclose(convert(np.array(rgb, dtype=float), "srgb", "xyz"), expected, atol=100 * 3 * 5e-5)


def test_convert_is_vectorised_over_any_leading_shape_and_numeric_dtype():
    rng = np.random.default_rng(7)
    a = rng.random((2, 4, 3))
    out = convert(a, "srgb", "lab")
    assert out.shape == (2, 4, 3) and out.dtype == np.float64
    for i in range(2):
        for j in range(4):
            np.testing.assert_array_equal(out[i, j], convert(a[i, j], "srgb", "lab"))
    # Integers are numbers too: 8-bit codes are not special, 1 is the white.
    white = convert(np.array([[1, 1, 1]], dtype=np.uint8), "srgb", "lab")
    np.testing.assert_allclose(white, [[100, 0, 0]], atol=1e-9)
    # A round trip comes back.
    np.testing.assert_allclose(convert(convert(a, "srgb", "oklab"), "oklab", "srgb"), a, atol=1e-9)
    assert "oklab" in valgus.color.spaces()


def test_convert_errors():
    with pytest.raises(ValueError, match="last axis of length 3"):
        convert(np.zeros((5, 4)), "srgb", "xyz")
    with pytest.raises(TypeError, match="real numbers"):
        convert(np.array([["a", "b", "c"]]), "srgb", "xyz")
    with pytest.raises(TypeError, match="NumPy array"):
        convert([1, 0, 0], "srgb", "xyz")
    with pytest.raises(valgus.Error, match="srgbb"):
        convert(np.zeros(3), "srgbb", "xyz")


def test_delta_e_2000_matches_sharma_wu_dalal_test_pairs():
    # Sharma, Wu & Dalal (2005), Table 1: pairs 1, 7 and 17.
    a = np.array([[50.0, 2.6772, -79.7751], [50.0, 0.0, 0.0], [50.0, 2.5, 0.0]])
    b = np.array([[50.0, 0.0, -82.7485], [50.0, -1.0, 2.0], [73.0, 25.0, -18.0]])
    np.testing.assert_allclose(delta_E(a, b), [2.0425, 2.3669, 27.1492], atol=5e-5)
    assert delta_E(a, b).shape == (3,)
    # Broadcast: one reference against many; symmetric; zero for equal colours.
    np.testing.assert_allclose(delta_E(a, a[0]), [0, delta_E(a[1], a[0]), delta_E(a[2], a[0])])
    np.testing.assert_allclose(delta_E(b, a), delta_E(a, b), atol=1e-12)
    with pytest.raises(ValueError):
        delta_E(a, b, method="CMC")


def test_spectrum_to_xyz_of_the_perfect_reflector_is_the_cie_d65_white():
    w = np.arange(360.0, 831.0, 5.0)
    xyz = valgus.color.spectrum_to_xyz(w, np.ones_like(w), illuminant="D65")
    np.testing.assert_allclose(xyz, [95.047, 100.0, 108.883], atol=0.01)  # CIE 15:2004 Table T.3
    # An emitter of 1 W/nm everywhere: Y = 683 lm/W x the integral of y-bar.
    wl, cmfs = valgus.color.observer("1931")
    emitted = valgus.color.spectrum_to_xyz(wl, np.ones_like(wl), illuminant=None)
    np.testing.assert_allclose(emitted[1], 683 * cmfs[:, 1].sum(), rtol=1e-9)


def test_observers_and_illuminants_are_the_cie_tables():
    wl, cmfs = valgus.color.observer("1931")
    assert wl[0] == 360 and wl[-1] == 830 and cmfs.shape == (471, 3)
    assert cmfs[555 - 360, 1] == pytest.approx(1.0)     # y-bar peaks at 1 at 555 nm
    assert cmfs[600 - 360, 0] == pytest.approx(1.0622, abs=1e-4)  # x-bar(600)
    wl10, _ = valgus.color.observer("1964")
    assert len(wl10) == 471
    w, d65 = valgus.color.illuminant("D65")
    assert d65[list(w).index(560.0)] == pytest.approx(100.0)
    with pytest.raises(valgus.Error):
        valgus.color.illuminant("F99")


def test_colorchecker_has_24_patches_with_published_values():
    patches = valgus.color.colorchecker()
    assert len(patches) == 24
    assert patches[0]["name"] == "dark skin" and patches[0]["number"] == 1
    assert len(patches[0]["wavelengths"]) == len(patches[0]["reflectance"])


# --- scenes and rendering ------------------------------------------------

def lit_quad(**material):
    """A 2 x 2 quad at z = 0 facing +z, filling a 90-degree view from z = 1,
    one directional light travelling along (0, -sin 30, -cos 30)."""
    m = {"ambient": [1, 1, 1], "diffuse": [0.5, 0.25, 0.125]}
    m.update(material)
    return {
        "image": {"width": 32, "height": 24},
        "camera": {"eye": [0, 0, 1], "target": [0, 0, 0], "fov_y": 90},
        "ambient": [0.1, 0.1, 0.1],
        "lights": [{"type": "directional", "direction": [0, -0.5, -math.sqrt(3) / 2]}],
        "materials": {"m": m},
        "objects": [{"mesh": {"positions": [[-4, -4, 0], [4, -4, 0], [4, 4, 0], [-4, 4, 0]],
                              "triangles": [[0, 1, 2], [0, 2, 3]]},
                     "material": "m", "shading": "phong"}],
    }


def test_render_gives_the_lecture_formula_per_pixel():
    image = valgus.render(valgus.Scene(lit_quad()))
    assert image.shape == (24, 32, 3) and image.dtype == np.float32
    n_dot_l = math.cos(math.radians(30))
    expected = [0.1 + kd * n_dot_l for kd in (0.5, 0.25, 0.125)]  # k_a A + k_d (n.l) L
    np.testing.assert_allclose(image.reshape(-1, 3), np.tile(expected, (24 * 32, 1)), rtol=1e-5)
    codes = valgus.render(valgus.Scene(lit_quad()), dtype=np.uint8, width=8, height=6)
    assert codes.shape == (6, 8, 3) and codes.dtype == np.uint8
    assert codes[3, 4].tolist() == [srgb_code(v) for v in expected]


def test_render_returns_an_array_that_owns_the_renderers_buffer():
    image = valgus.render(valgus.Scene(lit_quad()), width=4, height=4)
    assert not image.flags.owndata and type(image.base).__name__ == "PyCapsule"
    assert image.flags.c_contiguous and image.flags.writeable
    image[0, 0] = 7  # ours to change
    del image


def test_uint8_render_is_what_valgus_render_writes(tmp_path):
    binary = os.environ.get("VALGUS_BINARY", os.path.join(SOURCE, "build", "valgus"))
    if not os.path.exists(binary):
        pytest.skip("no valgus binary at " + binary)
    path = os.path.join(SOURCE, "examples", "spot.json")
    subprocess.run([binary, "render", path, "-o", str(tmp_path / "cli.png")], check=True, timeout=60)
    codes = valgus.render(valgus.load_scene(path), dtype=np.uint8)
    valgus.write_png(str(tmp_path / "py.png"), codes)
    assert (tmp_path / "py.png").read_bytes() == (tmp_path / "cli.png").read_bytes()
    # read_png decodes to linear: codes come back through the IEC curve.
    back = valgus.read_png(str(tmp_path / "py.png"))
    np.testing.assert_allclose(back[10, 10], [srgb_decode(c / 255) for c in codes[10, 10]], atol=1e-6)


def test_meshes_from_numpy_render_as_the_inline_mesh_does():
    reference = valgus.render(valgus.Scene(lit_quad()))
    description = lit_quad()
    del description["objects"]
    scene = valgus.Scene(description)
    positions = np.array([[-4, -4, 0], [4, -4, 0], [4, 4, 0], [-4, 4, 0]], dtype=np.float32)
    triangles = np.array([[0, 1, 2], [0, 2, 3]], dtype=np.uint32)
    normals = np.tile(np.array([0, 0, 2], dtype=np.float32), (4, 1))  # normalised on the way in
    uvs = np.array([[0, 1], [1, 1], [1, 0], [0, 0]], dtype=np.float32)
    scene.add_mesh(positions, triangles, normals=normals, uvs=uvs, material="m", shading="phong")
    assert scene.triangle_count == 2
    np.testing.assert_array_equal(valgus.render(scene), reference)
    # Without normals they are computed from the faces: the same +z here.
    computed = valgus.Scene(description)
    computed.add_mesh(positions, triangles, material="m", shading="phong")
    np.testing.assert_array_equal(valgus.render(computed), reference)


def test_bad_arrays_raise_type_and_value_errors():
    scene = valgus.Scene()
    p = np.zeros((3, 3), dtype=np.float32)
    t = np.array([[0, 1, 2]], dtype=np.uint32)
    with pytest.raises(TypeError, match="positions must have dtype float32, got float64"):
        scene.add_mesh(p.astype(np.float64), t)
    with pytest.raises(TypeError, match="triangles must have dtype uint32"):
        scene.add_mesh(p, t.astype(np.int64))
    with pytest.raises(TypeError, match="NumPy array"):
        scene.add_mesh(p.tolist(), t)
    with pytest.raises(ValueError, match=r"positions must have shape \(N, 3\), got \(3, 2\)"):
        scene.add_mesh(p[:, :2].copy(), t)
    with pytest.raises(ValueError, match="vertex index 3 out of range"):
        scene.add_mesh(p, np.array([[0, 1, 3]], dtype=np.uint32))
    with pytest.raises(ValueError, match="one per position"):
        scene.add_mesh(p, t, normals=np.ones((2, 3), dtype=np.float32))
    with pytest.raises(ValueError, match="unknown material"):
        scene.add_mesh(p, t, material="gold")
    with pytest.raises(TypeError, match="dtype must be"):
        valgus.render(scene, dtype=np.int16)
    with pytest.raises(ValueError, match="renderer"):
        valgus.render(scene, renderer="scanline")
    assert scene.triangle_count == 0  # nothing half-added


def test_scene_errors_are_valgus_errors_with_the_parsers_message(tmp_path):
    with pytest.raises(valgus.Error, match=r"<dict>: camera.fov_y: must be in \(0, 180\), got 200"):
        valgus.Scene({"camera": {"fov_y": 200}})
    with pytest.raises(valgus.Error, match="no such file"):
        valgus.load_scene(str(tmp_path / "missing.json"))
    with pytest.raises(valgus.Error, match="unknown key"):
        valgus.Scene({"lights": [{"type": "point", "position": [0, 0, 0], "cutoff": 3}]})
    assert issubclass(valgus.Error, Exception)


def test_scene_dict_mesh_paths_are_relative_to_base_dir():
    scene = valgus.Scene({"objects": [{"mesh": "meshes/sphere.obj"}]}, base_dir=os.path.join(SOURCE, "examples"))
    assert scene.triangle_count > 0


def test_turntable_frames_turn_the_camera_as_worked_out_by_hand():
    d = lit_quad()
    d["camera"] = {"eye": [0, 1, 3], "target": [0, 0, 0]}
    d["animation"] = {"turntable": {"degrees_per_frame": 10}}
    scene = valgus.Scene(d)
    cam = scene.camera_at_frame(9)  # +90 degrees about +y: +z goes to +x
    np.testing.assert_allclose(cam["eye"], [3, 1, 0], atol=1e-5)
    turned = valgus.render(scene, frame=9)
    assert scene.camera["eye"] == (0, 1, 3)  # the scene itself is unchanged
    scene.camera = {"eye": cam["eye"], "up": cam["up"]}
    np.testing.assert_array_equal(valgus.render(scene), turned)
    with pytest.raises(ValueError):
        scene.camera = {"eye": [0, 0, 0]}  # the target


def test_render_releases_the_gil():
    scene = valgus.Scene(lit_quad())
    done = threading.Event()
    result = {}

    def work():
        result["image"] = valgus.render(scene, width=2000, height=2000, threads=1)
        done.set()

    thread = threading.Thread(target=work)
    spins = 0
    thread.start()
    while not done.is_set():
        spins += 1  # runs only while the renderer does not hold the GIL
    thread.join()
    assert result["image"].shape == (2000, 2000, 3)
    assert spins > 1000, spins


def test_ray_renderer_and_docstrings():
    d = lit_quad()
    ray = valgus.render(valgus.Scene(d), renderer="ray")
    raster = valgus.render(valgus.Scene(d))
    np.testing.assert_allclose(ray, raster, atol=1e-4)  # no shadows here: the same formula
    for f in (valgus.render, valgus.load_scene, valgus.Scene.add_mesh, valgus.color.convert, valgus.color.delta_E,
              valgus.color.spectrum_to_xyz, valgus.color.observer, valgus.color.illuminant):
        assert f.__doc__ and len(f.__doc__) > 40, f
