#!/usr/bin/python3
"""Writes examples/meshes/terrain.png: a 257 x 257 16-bit grayscale height map
(valgus's own, free to use) of a few ridges and valleys: a sum of Gaussian
hills and sine octaves with a fixed seed, normalised to [0, 65535].
Usage: /usr/bin/python3 scripts/make_terrain.py OUT.png  (needs numpy and ImageMagick's convert)."""
import subprocess
import sys

import numpy as np

n = 257
rng = np.random.default_rng(1998)
y, x = np.mgrid[0:n, 0:n] / (n - 1)
h = np.zeros((n, n))
for _ in range(14):
    cx, cy, r, a = rng.uniform(0, 1), rng.uniform(0, 1), rng.uniform(0.06, 0.25), rng.uniform(0.2, 1.0)
    h += a * np.exp(-((x - cx) ** 2 + (y - cy) ** 2) / (2 * r * r))
for octave in range(1, 6):
    f = 2 ** octave
    phase = rng.uniform(0, 2 * np.pi, 2)
    h += 0.5 / (f * f) * np.sin(2 * np.pi * f * x + phase[0] + 3 * np.sin(2 * np.pi * y)) * np.sin(2 * np.pi * f * y + phase[1])
h = (h - h.min()) / (h.max() - h.min())
codes = np.round(h * 65535).astype(">u2")  # big-endian, as PNG stores 16-bit samples
subprocess.run(["convert", "-endian", "MSB", "-size", f"{n}x{n}", "-depth", "16", "gray:-", "-define", "png:color-type=0",
                "-define", "png:bit-depth=16", sys.argv[1]], input=codes.tobytes(), check=True)
