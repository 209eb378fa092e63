#!/usr/bin/python3
"""Render a report.html in a real browser (Debian's headless Chromium): every
image decoded, every video's metadata loaded, no script error or console
error; and a screenshot of the page kept for a person to look at.

Usage: check_report_in_browser.py REPORT_HTML SCREENSHOT_PNG

The page is checked through a copy beside it with a probe script put first
in its <head>; the probe writes what it found into the page, which Chromium
prints (--dump-dom) once the page has loaded and settled.
"""
import os
import re
import shutil
import subprocess
import sys

PROBE = """<script>
window.__problems = [];
window.addEventListener('error', e => window.__problems.push('error: ' + (e.message || (e.target && (e.target.src || e.target.currentSrc)) || 'unknown')), true);
const consoleError = console.error;
console.error = (...a) => { window.__problems.push('console.error: ' + a.join(' ')); consoleError(...a); };
window.addEventListener('load', () => {
  const images = [...document.images];
  for (const img of images) if (!img.complete || img.naturalWidth === 0) window.__problems.push('image not loaded: ' + img.getAttribute('src'));
  const videos = [...document.querySelectorAll('video')];
  let pending = videos.length;
  const finish = () => {
    const out = document.createElement('pre');
    out.id = '__probe';
    out.textContent = 'PROBE images=' + images.length + ' videos=' + videos.length + ' problems=' + JSON.stringify(window.__problems);
    document.body.appendChild(out);
  };
  if (!pending) return finish();
  for (const v of videos) {
    const done = ok => { if (!ok) window.__problems.push('video not loaded: ' + v.getAttribute('src') + ' (error ' + (v.error ? v.error.code : 'none') + ')'); if (--pending === 0) finish(); };
    if (v.readyState >= 1) done(true);
    else { v.addEventListener('loadedmetadata', () => done(true), {once: true}); v.addEventListener('error', () => done(false), {once: true}); v.load(); }
  }
});
</script>"""


def chromium():
    for name in ("chromium", "chromium-browser", "google-chrome"):
        path = shutil.which(name)
        if path:
            return path
    sys.exit("no Chromium on PATH: scripts/install-deps installs Debian's 'chromium'")


def run(args):
    # Root in a container: no sandbox; software rendering, no GPU.
    base = [chromium(), "--headless", "--no-sandbox", "--disable-gpu", "--hide-scrollbars",
            "--allow-file-access-from-files", "--autoplay-policy=no-user-gesture-required"]
    return subprocess.run(base + args, capture_output=True, text=True, timeout=120)


def main():
    report, screenshot = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
    text = open(report).read()
    probed = os.path.join(os.path.dirname(report), ".browser_check.html")
    with open(probed, "w") as f:
        f.write(text.replace("<head>", "<head>" + PROBE, 1))
    try:
        result = run(["--virtual-time-budget=30000", "--dump-dom", "file://" + probed])
    finally:
        os.remove(probed)
    found = re.search(r"PROBE images=(\d+) videos=(\d+) problems=(.*?)</pre>", result.stdout)
    if not found:
        sys.exit(f"Chromium did not finish loading the page (exit {result.returncode}): {result.stderr[-2000:]}")
    images, videos, problems = int(found.group(1)), int(found.group(2)), found.group(3)
    if problems != "[]":
        sys.exit(f"{report} in Chromium: {problems}")
    if images == 0:
        sys.exit(f"{report}: no image on the page")
    shot = run([f"--screenshot={screenshot}", "--window-size=1280,4000", "file://" + report])
    if not os.path.exists(screenshot) or os.path.getsize(screenshot) < 10000:
        sys.exit(f"no screenshot of {report} (exit {shot.returncode}): {shot.stderr[-2000:]}")
    print(f"Chromium: {images} images and {videos} video(s) loaded, no errors; screenshot {screenshot}")


if __name__ == "__main__":
    main()
