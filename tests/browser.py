"""Headless Chromium for the pages the harness writes: the images load, and a screenshot has content.

The project's set-up (``make test``) installs Debian's ``chromium`` where it is missing; a test that
still finds none installs it here (``apt-get update`` first: a fresh machine's package lists are
empty). Where that is impossible the test is skipped, saying why, except under ``CI=true``, where a
browser test that cannot run fails: CI must not pass without looking at the pages.
"""
import os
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


def _cannot(reason):
    """Skip, saying why; under CI=true fail instead."""
    if os.environ.get("CI", "").lower() == "true":
        pytest.fail(f"CI=true and no browser: {reason}", pytrace=False)
    pytest.skip(reason)


def install_commands():
    """The commands that install Debian's chromium here, or None where apt-get cannot run."""
    if shutil.which("apt-get") is None:
        return None
    sudo = [] if os.geteuid() == 0 else (["sudo", "-n"] if shutil.which("sudo") else None)
    if sudo is None:
        return None
    return [[*sudo, "apt-get", "update", "-q"], [*sudo, "apt-get", "install", "-y", "-q", "chromium"]]


def ensure_installed():
    """(the path of chromium, None), installing Debian's where it is missing; (None, why not) where impossible."""
    found = shutil.which("chromium")
    if found:
        return found, None
    commands = install_commands()
    if commands is None:
        return None, "no chromium, and no apt-get (as root or through sudo) to install Debian's chromium"
    for command in commands:
        proc = subprocess.run(command, capture_output=True, text=True, timeout=600)
        if proc.returncode != 0:
            return None, f"{' '.join(command)} failed: {proc.stderr.strip()[-300:]}"
    found = shutil.which("chromium")
    return (found, None) if found else (None, "apt-get installed chromium, but no chromium is on the PATH")


def chromium():
    found, why_not = ensure_installed()
    if found is None:
        _cannot(why_not)
    return found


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


WIDTH_PROBE = ("<script>window.addEventListener('load', function () {"
               "var wide = [], els = document.querySelectorAll('table, img, pre, figure');"
               "for (var i = 0; i < els.length; i++) { var r = els[i].getBoundingClientRect();"
               "  if (r.right > window.innerWidth + 0.5) { var h = els[i].previousElementSibling;"
               "    wide.push(els[i].tagName + ' ' + Math.round(r.width) + ' px'"
               " + (h ? ' after: ' + h.textContent.slice(0, 80) : '')); } }"
               "document.body.setAttribute('data-page-width', document.documentElement.scrollWidth);"
               "document.body.setAttribute('data-wide', wide.join(' | ')); });</script>")


def wider_than_window(page_path, tmp_path, width=1280):
    """(the page's scroll width, what sticks out past a ``width`` px window) as Chromium lays the page out."""
    probed = tmp_path / "width-probe.html"
    probed.write_text(page_path.read_text().replace("</body>", WIDTH_PROBE + "</body>"))
    proc = subprocess.run([chromium(), *FLAGS, f"--user-data-dir={tmp_path / 'profile-width'}",
                           f"--window-size={width},900", "--virtual-time-budget=10000", "--dump-dom", probed.as_uri()],
                          capture_output=True, text=True, timeout=120)
    page_width = re.search(r'data-page-width="(\d+)"', proc.stdout)
    wide = re.search(r'data-wide="([^"]*)"', proc.stdout)
    assert page_width and wide is not None, proc.stderr[-500:]
    return int(page_width.group(1)), [w for w in wide.group(1).split(" | ") if w]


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


if __name__ == "__main__":       # make test's set-up: install it before the tests need it
    path, reason = ensure_installed()
    print(f"chromium: {path}" if path else
          f"chromium: not installed ({reason}); the browser tests skip, and fail under CI=true")
