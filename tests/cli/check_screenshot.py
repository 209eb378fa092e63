#!/usr/bin/python3
"""A screenshot is not blank: it varies, with many distinct colours, not one fill."""
import sys

import matplotlib.image as mpimg

image = mpimg.imread(sys.argv[1])
if image.ndim != 3 or image.shape[0] < 100 or image.shape[1] < 100:
    sys.exit(f"unexpected image shape {image.shape}")
spread = float(image[..., :3].std())
colours = len({tuple((p * 255).astype(int)) for p in image[::8, ::8, :3].reshape(-1, 3)})
if spread < 0.03 or colours < 50:
    sys.exit(f"blank screenshot: spread {spread:.3f}, {colours} colours")
print(f"ok: {image.shape[1]}x{image.shape[0]}, spread {spread:.3f}, {colours} colours")
