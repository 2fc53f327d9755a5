"""Headless Chromium for the pages the harness writes: the images load, and a screenshot has content.

Debian's ``chromium`` is installed with apt-get where it is missing; where that is impossible the
test is skipped, saying why.
"""
import re
import shutil
import subprocess

import pytest

PROBE = ("<script>window.addEventListener('load', function () {"
         "var imgs = document.images, bad = 0;"
         "for (var i = 0; i < imgs.length; i++) { if (!imgs[i].complete || imgs[i].naturalWidth === 0) bad++; }"
         "document.body.setAttribute('data-images', imgs.length);"
         "document.body.setAttribute('data-broken', bad); });</script>")
FLAGS = ["--headless", "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
         "--disable-background-networking", "--disable-component-update", "--disable-sync", "--hide-scrollbars"]


def chromium():
    found = shutil.which("chromium")
    if found:
        return found
    if shutil.which("apt-get") is None:
        pytest.skip("no chromium and no apt-get to install Debian's chromium")
    proc = subprocess.run(["apt-get", "install", "-y", "-q", "chromium"], capture_output=True, text=True, timeout=600)
    if proc.returncode != 0 or not shutil.which("chromium"):
        pytest.skip(f"Debian's chromium could not be installed: {proc.stderr.strip()[-300:]}")
    return shutil.which("chromium")


def images_in_page(page_path, tmp_path):
    """(images, broken images) of the page as Chromium loads it."""
    probed = tmp_path / "probe.html"
    probed.write_text(page_path.read_text().replace("</body>", PROBE + "</body>"))
    proc = subprocess.run([chromium(), *FLAGS, f"--user-data-dir={tmp_path / 'profile'}",
                           "--virtual-time-budget=10000", "--dump-dom", probed.as_uri()],
                          capture_output=True, text=True, timeout=120)
    images = re.search(r'data-images="(\d+)"', proc.stdout)
    broken = re.search(r'data-broken="(\d+)"', proc.stdout)
    assert images and broken, proc.stderr[-500:]
    return int(images.group(1)), int(broken.group(1))


def screenshot(page_path, tmp_path, width=1200, height=1600):
    """A PNG of the page's top as Chromium draws it, as an RGB(A) array."""
    import matplotlib.image
    png = tmp_path / "screenshot.png"
    proc = subprocess.run([chromium(), *FLAGS, f"--user-data-dir={tmp_path / 'profile-shot'}",
                           f"--window-size={width},{height}", f"--screenshot={png}", page_path.as_uri()],
                          capture_output=True, text=True, timeout=120)
    assert png.exists(), proc.stderr[-500:]
    return matplotlib.image.imread(png)


def drawn_rows(pixels):
    """How many pixel rows hold more than the background (white): a blank page draws none."""
    rgb = pixels[..., :3]
    return int(((rgb < 0.9).any(axis=2)).any(axis=1).sum())
