"""36 frames of a turntable of the Stanford bunny, rendered from Python and
laid out as a 6 x 6 contact sheet (PNG).

    PYTHONPATH=build/python /usr/bin/python3 examples/python/turntable.py [out.png]

The scene is examples/turntable.json (10 degrees per frame about +y); each
frame is a NumPy array of 8-bit sRGB codes, exactly what
`valgus render examples/turntable.json --frames 0:35` writes to its files.
"""
import os
import sys

import numpy as np

import valgus

HERE = os.path.dirname(os.path.abspath(__file__))
output = sys.argv[1] if len(sys.argv) > 1 else "turntable-sheet.png"

scene = valgus.load_scene(os.path.join(HERE, "..", "turntable.json"))
width, height = 160, 120
frames = [valgus.render(scene, width=width, height=height, frame=f, dtype=np.uint8) for f in range(36)]

columns = 6
rows = len(frames) // columns
gap = 2
sheet = np.full((rows * (height + gap) - gap, columns * (width + gap) - gap, 3), 255, dtype=np.uint8)
for i, frame in enumerate(frames):
    r, c = divmod(i, columns)
    sheet[r * (height + gap):r * (height + gap) + height, c * (width + gap):c * (width + gap) + width] = frame
valgus.write_png(output, sheet)
print("wrote %s: %d frames of %d x %d, %d triangles each" % (output, len(frames), width, height, scene.triangle_count))
