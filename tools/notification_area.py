#!/usr/bin/env python3
"""Prints the share of the viewer's notification area (the screenshot's top-right corner) covered by toasts.

The Rerun viewer shows its start-up notifications ("running inside a Docker container", "software rasterizer")
as grey cards over the top-right of the window for a few seconds; a screenshot taken while they show is retaken
(tools/screenshots.sh). A card's grey (mean 30-60 of 255, neutral) covers over half of that corner; the plots'
black background and lines about a seventh. Reads the PNG through `convert FILE ppm:-`.
"""
import subprocess
import sys

ppm = subprocess.run(["convert", sys.argv[1], "ppm:-"], capture_output=True, check=True).stdout
magic, width, height, _maxval, pixels = ppm.split(maxsplit=4)
assert magic == b"P6", "a binary PPM"
w, h = int(width), int(height)
grey = total = 0
for y in range(int(h * 0.04), int(h * 0.45), 2):
    row = y * w * 3
    for x in range(int(w * 0.79), int(w * 0.995), 2):
        r, g, b = pixels[row + 3 * x : row + 3 * x + 3]
        total += 1
        grey += 30 <= (r + g + b) // 3 <= 60 and abs(r - b) < 8
print(f"{grey / total:.3f}")
