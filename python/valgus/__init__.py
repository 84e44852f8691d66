"""valgus: a CPU renderer and colour-science toolkit, from Python.

    import numpy as np, valgus
    scene = valgus.load_scene("examples/demo.json")
    image = valgus.render(scene, width=320, height=240, dtype=np.uint8)  # (240, 320, 3) sRGB codes
    lab = valgus.color.convert(np.array([1.0, 0.5, 0.25]), "srgb", "lab")

Errors in scenes, files and colour names raise valgus.Error with the same
one-line message the `valgus` command prints; bad array shapes and dtypes
raise ValueError and TypeError. See docs/python.md.
"""
import sys as _sys

from ._valgus import Error, Scene, load_scene, read_png, render, write_png
from ._valgus import color

# `import valgus.color` and `from valgus.color import convert` work too.
_sys.modules[__name__ + ".color"] = color

__all__ = ["Error", "Scene", "load_scene", "render", "write_png", "read_png", "color"]
