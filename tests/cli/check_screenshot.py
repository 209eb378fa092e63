#!/usr/bin/python3
"""A screenshot is not blank: it varies, with many distinct colours, not one
fill. With --robot SHARE, at least that share of its pixels are the robot's
body (config: the body's box is dark blue, .2 .3 .45; under MuJoCo's lights
blue stays well above red and green, which no terrain, wall or sky has)."""
import argparse
import sys

import matplotlib.image as mpimg

parser = argparse.ArgumentParser()
parser.add_argument("png")
parser.add_argument("--robot", type=float, default=0.0, help="least share of the frame that is the robot's body")
args = parser.parse_args()
image = mpimg.imread(args.png)
if image.ndim != 3 or image.shape[0] < 100 or image.shape[1] < 100:
    sys.exit(f"unexpected image shape {image.shape}")
rgb = image[..., :3]
spread = float(rgb.std())
colours = len({tuple((p * 255).astype(int)) for p in rgb[::8, ::8].reshape(-1, 3)})
if spread < 0.03 or colours < 50:
    sys.exit(f"blank screenshot: spread {spread:.3f}, {colours} colours")
r, g, b = rgb[..., 0], rgb[..., 1], rgb[..., 2]
body = (b > r + 0.08) & (b > g + 0.03) & (b > 0.12)
share = float(body.mean())
if share < args.robot:
    sys.exit(f"the robot is not in the picture: {100 * share:.2f} % of the pixels are its body, wanted {100 * args.robot:.2f} %")
print(f"ok: {image.shape[1]}x{image.shape[0]}, spread {spread:.3f}, {colours} colours, robot body {100 * share:.1f} %")
