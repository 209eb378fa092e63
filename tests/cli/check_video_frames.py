#!/usr/bin/python3
"""A run's video shows the motion and says what it shows (issue 35): two
frames about a second apart, decoded with ffmpeg, differ over the ground (the
lower third of the picture: the checkered ground moves past the tracked
robot), and each frame's top-left corner holds the overlay (white text on
a dark box: both near-white and dark pixels there, and more bright pixels
than anywhere else of the same size along the top edge).

Usage: check_video_frames.py VIDEO.mp4 T1 T2
"""
import subprocess
import sys

import numpy as np

W, H = 800, 450  # the recorder's frame size (video_recorder.hpp)


def frame(video, t):
    raw = subprocess.run(["ffmpeg", "-loglevel", "error", "-ss", str(t), "-i", video, "-frames:v", "1", "-f", "rawvideo",
                          "-pix_fmt", "gray", "-"], capture_output=True, check=True).stdout
    if len(raw) != W * H:
        sys.exit(f"FAIL: {video} at {t} s: {len(raw)} bytes, not one {W}x{H} frame")
    return np.frombuffer(raw, np.uint8).reshape(H, W).astype(float)


video, t1, t2 = sys.argv[1], float(sys.argv[2]), float(sys.argv[3])
a, b = frame(video, t1), frame(video, t2)
problems = []
ground = np.abs(a[2 * H // 3:, :] - b[2 * H // 3:, :]).mean()
print(f"ground: mean change {ground:.1f} grey levels between {t1} s and {t2} s")
if ground < 8.0:
    problems.append(f"the ground barely changes between the frames ({ground:.1f} grey levels): no motion to see")
for t, f in ((t1, a), (t2, b)):
    corner = f[5:95, 5:205]
    bright, dark = (corner > 200).mean(), (corner < 60).mean()
    others = max((f[5:95, x:x + 200] > 200).mean() for x in range(300, W - 200, 50))
    print(f"overlay at {t} s: {bright:.3f} of the corner bright, {dark:.3f} dark; elsewhere at most {others:.3f} bright")
    if not (bright > 0.02 and dark > 0.3 and bright > 2 * others):
        problems.append(f"no overlay in the top-left corner at {t} s")
for p in problems:
    print("FAIL:", p)
sys.exit(1 if problems else 0)
