"""The chromaticities of the 24 ColorChecker patches under D65 (CIE 1931 2°),
computed from their measured reflectance spectra and plotted in the CIE xy
diagram with the sRGB gamut (PNG).

    PYTHONPATH=build/python /usr/bin/python3 examples/python/colorchecker_chromaticity.py [out.png]
"""
import sys

import numpy as np

import valgus.color as color

output = sys.argv[1] if len(sys.argv) > 1 else "colorchecker-xy.png"

points = []
for patch in color.colorchecker():
    xyz = color.spectrum_to_xyz(patch["wavelengths"], patch["reflectance"], illuminant="D65")
    x, y, _ = color.convert(xyz, "xyz", "xyy")
    points.append((x, y, str(patch["number"])))
    print("%2d %-22s x = %.4f  y = %.4f  Y = %6.2f" % (patch["number"], patch["name"], x, y, xyz[1]))

color.chromaticity_diagram(output, points=points, gamuts=["srgb"], legend="ColorChecker under D65")
print("wrote " + output)
