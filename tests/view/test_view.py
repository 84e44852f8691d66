"""`valgus view` under Xvfb: the window shows exactly what `valgus render`
writes for the same camera, keys change what they say, edits of the scene
file and its meshes show up, a broken scene shows its error and keeps the
last good frame, and no display is one error line with exit status 1.

Expected pixels are never recorded: each is `valgus render` of a scene file
written here to say what the viewer should now show (another shading mode,
one light less, the orbited camera reported by the screenshot key). Window
pixels are read back with ImageMagick's `import`; input is sent with xdotool.
Every wait is bounded (WAIT seconds), so a hang fails instead of blocking.
"""
import json
import os
import shutil
import signal
import subprocess
import time

import pytest

VALGUS = os.environ.get("VALGUS_BINARY", "build/valgus")
SOURCE = os.environ.get("VALGUS_SOURCE_DIR", ".")
SPHERE = os.path.join(SOURCE, "examples", "meshes", "sphere.obj")
WAIT = 20.0

NEEDED = ["Xvfb", "xdotool", "import"]
MISSING = [tool for tool in NEEDED if shutil.which(tool) is None]


def scene(**changes):
    """A small scene that shows every setting: two lights, a specular
    material, Gouraud shading, 240 x 180."""
    s = {
        "image": {"width": 240, "height": 180, "background": [0.1, 0.1, 0.15]},
        "camera": {"eye": [0.5, 1, 3], "target": [0, 0, 0]},
        "ambient": [0.05, 0.05, 0.05],
        "lights": [
            {"type": "directional", "direction": [-1, -1, -1], "color": [0.9, 0.8, 0.7]},
            {"type": "point", "position": [2, 1, 2], "color": [0.2, 0.4, 1.0]},
        ],
        "materials": {"m": {"diffuse": [0.7, 0.5, 0.3], "specular": [0.6, 0.6, 0.6], "shininess": 12}},
        "objects": [{"mesh": "sphere.obj", "material": "m", "shading": "gouraud"}],
    }
    for key, value in changes.items():
        s[key] = value
    return s


def write_json(path, value):
    with open(path, "w") as f:
        json.dump(value, f)


def wait_for(predicate, what):
    deadline = time.monotonic() + WAIT
    while time.monotonic() < deadline:
        result = predicate()
        if result:
            return result
        time.sleep(0.05)
    raise AssertionError("timed out after %g s waiting for %s" % (WAIT, what() if callable(what) else what))


def read_ppm(data):
    """(width, height, pixel bytes) of a binary 8-bit P6 file."""
    fields, pos = [], 0
    while len(fields) < 4:
        while data[pos:pos + 1].isspace():
            pos += 1
        if data[pos:pos + 1] == b"#":
            pos = data.index(b"\n", pos)
            continue
        end = pos
        while not data[end:end + 1].isspace():
            end += 1
        fields.append(data[pos:end])
        pos = end
    assert fields[0] == b"P6" and fields[3] == b"255", fields
    return int(fields[1]), int(fields[2]), data[pos + 1:]


def render_ppm(tmp_path, value, name="expected"):
    """Pixels `valgus render` writes for the scene `value`."""
    path = tmp_path / (name + ".json")
    write_json(path, value)
    out = tmp_path / (name + ".ppm")
    subprocess.run([VALGUS, "render", str(path), "-o", str(out)], check=True, timeout=WAIT)
    return read_ppm(out.read_bytes())


@pytest.fixture(scope="module")
def display():
    if MISSING:
        pytest.skip("no Xvfb: %s not installed (Debian xvfb, xdotool, imagemagick); viewer tests skipped"
                    % ", ".join(MISSING))
    # An explicit display number per process (xvfb-run -a style) rather
    # than -displayfd's own choice: concurrent test runs (several checkouts)
    # then never race for the same display. Xvfb refuses a taken number.
    server, number = None, None
    for attempt in range(20):
        candidate = 100 + (os.getpid() * 7 + attempt) % 800
        read_end, write_end = os.pipe()
        server = subprocess.Popen(["Xvfb", ":%d" % candidate, "-displayfd", str(write_end), "-screen", "0",
                                   "1024x768x24", "-nolisten", "tcp"], pass_fds=[write_end],
                                  stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        os.close(write_end)
        reported = b""
        while not reported.endswith(b"\n"):
            chunk = os.read(read_end, 16)  # EOF when Xvfb gave up
            if not chunk:
                break
            reported += chunk
        os.close(read_end)
        if reported.strip() == str(candidate).encode():
            number = candidate
            break
        server.kill()
        server.wait()
    assert number is not None, "Xvfb could not start on any of 20 display numbers"
    yield ":%d" % number
    server.send_signal(signal.SIGTERM)
    server.wait(timeout=WAIT)


class Viewer:
    """One `valgus view` process and its window."""

    def __init__(self, display, tmp_path, scene_file, extra=()):
        self.env = dict(os.environ, DISPLAY=display)
        self.env.pop("WAYLAND_DISPLAY", None)
        self.shot = tmp_path / "shot.png"
        self.out = open(tmp_path / "view.out", "w+")
        self.err = open(tmp_path / "view.err", "w+")
        command = [VALGUS, "view", str(scene_file), "--threads", "1", "--screenshot", str(self.shot), *extra]
        # Xvfb resets itself when its last client leaves (the previous
        # viewer); a viewer connecting during that moment finds no display
        # and exits at once with that error. Then, and only then, start again.
        for attempt in range(5):
            self.process = subprocess.Popen(command, env=self.env, stdout=self.out, stderr=self.err)
            try:
                self.process.wait(timeout=0.5)
            except subprocess.TimeoutExpired:
                break
            if "no display" not in self.stderr():
                break
            self.err.seek(0)
            self.err.truncate()
            time.sleep(0.2)
        self.window = wait_for(self._find_window, "the viewer's window")
        wait_for(lambda: "triangles" in self.title() or "ERROR" in self.title(),
                 lambda: "the first frame (title %r, stderr %r)" % (self.title(), self.stderr()))

    def _find_window(self):
        assert self.process.poll() is None, "the viewer exited: " + self.stderr()
        # --all: both conditions (SDL may own other, unnamed windows).
        r = subprocess.run(["xdotool", "search", "--all", "--pid", str(self.process.pid), "--name",
                            "^valgus view"], env=self.env, capture_output=True, text=True, timeout=WAIT)
        for window in r.stdout.split():
            self.window = window
            if self.title().startswith("valgus view"):
                return window
        return None

    def stderr(self):
        self.err.seek(0)
        return self.err.read()

    def title(self):
        r = subprocess.run(["xdotool", "getwindowname", self.window], env=self.env, capture_output=True,
                           text=True, timeout=WAIT)
        return r.stdout.strip()

    def key(self, name):
        subprocess.run(["xdotool", "key", "--window", self.window, name], env=self.env, check=True,
                       timeout=WAIT)

    def pixels(self):
        r = subprocess.run(["import", "-window", self.window, "-depth", "8", "ppm:-"], env=self.env,
                           capture_output=True, check=True, timeout=WAIT)
        return read_ppm(r.stdout)

    def wait_pixels(self, expected, what):
        return wait_for(lambda: self.pixels() == expected, what)

    def screenshot(self):
        """Presses P; returns the JSON line the viewer prints for it."""
        self.out.seek(0, os.SEEK_END)
        lines_before = self.out.tell()
        if self.shot.exists():
            self.shot.unlink()
        self.key("p")
        wait_for(self.shot.exists, "the screenshot file")

        def line():
            self.out.seek(lines_before)
            text = self.out.read()
            return text if text.endswith("\n") else None

        return json.loads(wait_for(line, "the screenshot line"))

    def close(self):
        if self.process.poll() is None:
            # Key down alone (sent to the window, not the server's keyboard):
            # the window is gone before a key up could reach it.
            subprocess.run(["xdotool", "keydown", "--window", self.window, "q"], env=self.env,
                           capture_output=True, timeout=WAIT)
            try:
                self.process.wait(timeout=WAIT)
            except subprocess.TimeoutExpired:
                self.process.kill()
                self.process.wait()
                raise AssertionError("the viewer did not quit on q")
        self.out.close()
        self.err.close()


@pytest.fixture
def viewer(display, tmp_path):
    shutil.copy(SPHERE, tmp_path / "sphere.obj")
    write_json(tmp_path / "scene.json", scene())
    v = Viewer(display, tmp_path, tmp_path / "scene.json")
    yield v
    v.close()
    assert v.process.returncode == 0, v.stderr()


def test_window_shows_exactly_what_render_writes(viewer, tmp_path):
    expected = render_ppm(tmp_path, scene())
    assert expected[:2] == (240, 180)
    assert viewer.pixels() == expected  # one window pixel per image pixel
    title = viewer.title()
    assert "shading file" in title and "lights 1 2" in title and "triangles" in title, title
    # The screenshot is the file `valgus render` writes, byte for byte.
    line = viewer.screenshot()
    assert line["width"] == 240 and line["height"] == 180
    write_json(tmp_path / "same.json", scene())
    subprocess.run([VALGUS, "render", str(tmp_path / "same.json"), "-o", str(tmp_path / "same.png")],
                   check=True, timeout=WAIT)
    assert viewer.shot.read_bytes() == (tmp_path / "same.png").read_bytes()


def test_orbit_then_screenshot_matches_render_of_that_camera(viewer, tmp_path):
    before = viewer.pixels()
    viewer.key("Right")
    viewer.key("Up")
    viewer.key("minus")
    wait_for(lambda: viewer.pixels() != before, "the orbited view")
    line = viewer.screenshot()
    camera = line["camera"]
    assert camera["eye"] != [0.5, 1, 3]
    moved = scene(camera=camera)
    write_json(tmp_path / "moved.json", moved)
    subprocess.run([VALGUS, "render", str(tmp_path / "moved.json"), "-o", str(tmp_path / "moved.png")],
                   check=True, timeout=WAIT)
    assert viewer.shot.read_bytes() == (tmp_path / "moved.png").read_bytes()
    assert viewer.pixels() == render_ppm(tmp_path, moved)
    # R brings back the file's camera.
    viewer.key("r")
    viewer.wait_pixels(before, "the reset camera")


def test_a_resized_window_renders_at_its_new_size(viewer, tmp_path):
    # The frame follows the drawable: 300 x 150 pixels are render --width
    # 300 --height 150 (the file's vertical field of view, the new aspect).
    subprocess.run(["xdotool", "windowsize", viewer.window, "300", "150"], env=viewer.env, check=True,
                   timeout=WAIT)
    path = tmp_path / "expected.json"
    write_json(path, scene())
    out = tmp_path / "resized.ppm"
    subprocess.run([VALGUS, "render", str(path), "--width", "300", "--height", "150", "-o", str(out)], check=True,
                   timeout=WAIT)
    expected = read_ppm(out.read_bytes())
    assert expected[:2] == (300, 150)
    viewer.wait_pixels(expected, "the frame at 300 x 150")
    line = viewer.screenshot()
    assert (line["width"], line["height"]) == (300, 150)


def test_keys_change_shading_model_and_lights_as_the_file_would(viewer, tmp_path):
    gouraud = viewer.pixels()
    objects = lambda mode: [{"mesh": "sphere.obj", "material": "m", "shading": mode}]
    flat = render_ppm(tmp_path, scene(objects=objects("flat")), "flat")
    assert flat != gouraud
    viewer.key("s")
    viewer.wait_pixels(flat, "flat shading after S")
    assert "shading flat" in viewer.title()
    viewer.key("s")
    viewer.key("s")
    phong = render_ppm(tmp_path, scene(objects=objects("phong")), "phong")
    viewer.wait_pixels(phong, "Phong shading after S S S")
    # M: every material Blinn-Phong (second press; the first forces Phong).
    blinn = scene(objects=objects("phong"))
    blinn["materials"]["m"]["model"] = "blinn-phong"
    viewer.key("m")
    viewer.key("m")
    viewer.wait_pixels(render_ppm(tmp_path, blinn, "blinn"), "Blinn-Phong after M M")
    # 2: the point light off; the scene without it.
    blinn["lights"] = blinn["lights"][:1]
    viewer.key("2")
    viewer.wait_pixels(render_ppm(tmp_path, blinn, "one-light"), "light 2 off")
    assert "lights 1 -2" in viewer.title()
    viewer.key("s")  # back to the file's modes
    viewer.key("m")
    viewer.key("2")
    viewer.wait_pixels(gouraud, "the file's settings again")


def test_edits_of_the_scene_and_its_mesh_show_up_keeping_the_camera(viewer, tmp_path):
    viewer.key("Left")
    camera = viewer.screenshot()["camera"]
    edited = scene(camera=dict(scene()["camera"]))
    edited["materials"]["m"]["diffuse"] = [0.2, 0.7, 0.2]
    write_json(tmp_path / "scene.json", edited)
    shown = dict(edited, camera=camera)
    viewer.wait_pixels(render_ppm(tmp_path, shown, "edited"), "the edited material")
    # The mesh file changes: a square instead of the sphere.
    (tmp_path / "sphere.obj").write_text("v -1 -1 0\nv 1 -1 0\nv 1 1 0\nv -1 1 0\nf 1 2 3\nf 1 3 4\n")
    viewer.wait_pixels(render_ppm(tmp_path, shown, "square"), "the edited mesh")
    assert "2 triangles" in viewer.title()


def test_a_broken_scene_shows_its_error_and_keeps_the_last_good_frame(viewer, tmp_path):
    good = viewer.pixels()
    (tmp_path / "scene.json").write_text('{"image": {"width": 240,\n')
    wait_for(lambda: "ERROR" in viewer.title(), "the error in the title")
    title = viewer.title()
    assert "scene.json:2:1: malformed JSON" in title, title
    width, height, broken = viewer.pixels()
    row = width * 3
    # A band of text at the top; below it the last good frame, unchanged.
    assert broken[:row] != good[2][:row]
    assert broken[-row * 20:] == good[2][-row * 20:]
    assert viewer.process.poll() is None
    # A key error (not only JSON syntax) too, then the fix.
    bad = scene()
    bad["lights"][0]["cutoff"] = 10
    write_json(tmp_path / "scene.json", bad)
    wait_for(lambda: "lights[0].cutoff" in viewer.title(), "the key error")
    write_json(tmp_path / "scene.json", scene())
    viewer.wait_pixels(good, "the repaired scene")
    assert "ERROR" not in viewer.title()


def floor_scene():
    """The test scene with a floor under the sphere, so that shadows show."""
    s = scene()
    s["objects"].append({"mesh": {"positions": [[-3, -1, -3], [3, -1, -3], [3, -1, 3], [-3, -1, 3]],
                                  "triangles": [[0, 2, 1], [0, 3, 2]]}, "material": "m"})
    return s


def rendered_png(tmp_path, *flags):
    out = tmp_path / "rendered.png"
    subprocess.run([VALGUS, "render", str(tmp_path / "scene.json"), "--quiet", *flags, "-o", str(out)],
                   check=True, timeout=WAIT)
    return out.read_bytes()


def test_ray_tracer_refines_while_still_and_restarts_on_a_move(display, tmp_path):
    shutil.copy(SPHERE, tmp_path / "sphere.obj")
    write_json(tmp_path / "scene.json", floor_scene())
    v = Viewer(display, tmp_path, tmp_path / "scene.json", ["--renderer", "ray", "--spp", "4"])
    try:
        # Passes of 1 then 4 samples per pixel; the last is render --spp 4's frame.
        wait_for(lambda: "ray 4/4 spp" in v.title(), lambda: "the 4-sample pass (title %r)" % v.title())
        assert "shadows file" in v.title()
        line = v.screenshot()
        assert line["spp"] == 4 and line["shadows"] == "file"
        four = rendered_png(tmp_path, "--renderer", "ray", "--spp", "4")
        assert v.shot.read_bytes() == four and four != rendered_png(tmp_path, "--renderer", "ray", "--spp", "1")
        # H: shadows from every light, refined again from one sample.
        v.key("h")
        wait_for(lambda: "shadows all" in v.title() and "ray 4/4 spp" in v.title(), "shadows on, refined")
        v.screenshot()
        shadowed = rendered_png(tmp_path, "--renderer", "ray", "--spp", "4", "--shadows")
        assert v.shot.read_bytes() == shadowed and shadowed != four
        # A move restarts the passes; once still, the moved camera at 4 samples.
        v.key("Left")
        wait_for(lambda: v.screenshot()["camera"]["eye"] != line["camera"]["eye"], "the moved camera")
        wait_for(lambda: "ray 4/4 spp" in v.title(), "the moved view refined")
        moved = v.screenshot()
        assert moved["spp"] == 4
        write_json(tmp_path / "scene.json", dict(floor_scene(), camera=moved["camera"]))
        # (The edit reloads the viewer with the same camera: the same frame.)
        assert v.shot.read_bytes() == rendered_png(tmp_path, "--renderer", "ray", "--spp", "4", "--shadows")
    finally:
        v.close()
    assert v.process.returncode == 0, v.stderr()


def test_rasterizer_shadow_and_outline_keys(display, tmp_path):
    shutil.copy(SPHERE, tmp_path / "sphere.obj")
    s = floor_scene()
    s["lights"][0]["shadows"] = True  # the file's own shadows show from the start
    write_json(tmp_path / "scene.json", s)
    v = Viewer(display, tmp_path, tmp_path / "scene.json")
    try:
        assert "shadows file" in v.title() and "outlines file" in v.title()
        v.screenshot()
        file_shadows = rendered_png(tmp_path)
        assert v.shot.read_bytes() == file_shadows
        v.key("h")
        wait_for(lambda: "shadows all" in v.title(), "shadows of every light")
        v.screenshot()
        all_shadows = rendered_png(tmp_path, "--shadows")
        assert v.shot.read_bytes() == all_shadows and all_shadows != file_shadows
        v.key("h")
        # O: every object outlined (the default style), as "outline": true in the file.
        v.key("o")
        wait_for(lambda: "outlines on" in v.title() and "shadows file" in v.title(), "outlines on")
        v.screenshot()
        outlined = dict(s, objects=[dict(o, outline=True) for o in s["objects"]])
        write_json(tmp_path / "outlined.json", outlined)
        out = tmp_path / "outlined.png"
        subprocess.run([VALGUS, "render", str(tmp_path / "outlined.json"), "--quiet", "-o", str(out)], check=True,
                       timeout=WAIT)
        assert v.shot.read_bytes() == out.read_bytes() and out.read_bytes() != file_shadows
        v.key("o")
        wait_for(lambda: "outlines off" in v.title(), "outlines off")
        v.key("o")
        wait_for(lambda: "outlines file" in v.title(), "the file's outlines")
        v.screenshot()
        assert v.shot.read_bytes() == file_shadows
    finally:
        v.close()
    assert v.process.returncode == 0, v.stderr()


def test_no_display_is_one_line_and_exit_1(tmp_path):
    write_json(tmp_path / "scene.json", scene())
    env = {k: v for k, v in os.environ.items() if k not in ("DISPLAY", "WAYLAND_DISPLAY", "SDL_VIDEODRIVER")}
    r = subprocess.run([VALGUS, "view", str(tmp_path / "scene.json")], env=env, capture_output=True, text=True,
                       timeout=WAIT)
    assert r.returncode == 1
    assert r.stdout == ""
    assert r.stderr.count("\n") == 1 and r.stderr.startswith("valgus: view: cannot open a window: no display"), r.stderr
