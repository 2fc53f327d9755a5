"""What every figure of the pages shares: a figure drawn without pyplot, and its PNG encoding.

``subplots`` gives a figure and its axes on a canvas of its own; ``png`` writes a figure as the
pages show it (``DPI``, no Software tag) with its smallest text size in a tEXt chunk, which
``png_text_size`` reads back to check that the page shows no text too small to read.
"""
from __future__ import annotations

import io
import struct
import zlib
from typing import Any, Literal

import matplotlib
import matplotlib.text
from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure
from matplotlib.transforms import Bbox

DPI = 110
#: the pages' text column (1200 px less its padding): a wider figure is shown scaled down to it [px]
SHOWN_WIDTH_PX = 1168
#: the smallest text a figure may hold [pt at DPI]: shown unscaled it is 12.2 px, 9.2 pt of the page
MIN_FONT_PT = 8.0
#: the widest figure [in]: SHOWN_WIDTH_PX at DPI, less what bbox_inches="tight" may add
MAX_WIDTH_IN = 10.4
TEXT_KEY = b"smallest-text-pt"


def subplots(nrows: int = 1, ncols: int = 1, *, figsize: tuple[float, float] | None = None,
             layout: Literal["constrained", "compressed", "tight"] | None = None,
             **subplot_kw: Any) -> tuple[Figure, Any]:
    """A figure and its axes without pyplot: no global backend, nothing kept open, so a notebook that calls
    the harness keeps its own (inline) backend. ``matplotlib.pyplot.subplots``'s arguments."""
    fig = Figure(figsize=figsize, layout=layout)
    FigureCanvasAgg(fig)            # the canvas that measures text and writes PNG, this figure's own
    return fig, fig.subplots(nrows, ncols, **subplot_kw)


def _smallest_text_pt(fig: Figure) -> float:
    """The smallest font size of any text the figure draws (titles, labels, ticks, legends) [pt]."""
    # get_fontsize is annotated float | str, but a Text's size is always resolved to points
    sizes = [float(t.get_fontsize()) for t in fig.findobj(matplotlib.text.Text)
             if t.get_visible() and t.get_text().strip() and t.figure is not None]
    return min(sizes) if sizes else float("nan")


def _with_text_chunk(png: bytes, key: bytes, value: str) -> bytes:
    """The PNG with a tEXt chunk ``key=value`` after its header (IHDR is always 25 bytes after the signature)."""
    data = key + b"\0" + value.encode("ascii")
    chunk = struct.pack(">I", len(data)) + b"tEXt" + data + struct.pack(">I", zlib.crc32(b"tEXt" + data))
    return png[:33] + chunk + png[33:]


def png_text_size(png: bytes) -> tuple[int, float, float]:
    """``(width [px], smallest text [pt], smallest text as the page shows it [pt])`` of a figure ``png`` wrote.

    The page shows a figure at its width up to ``SHOWN_WIDTH_PX`` and scales a wider one down; a CSS
    point is 4/3 px.
    """
    width: int = struct.unpack(">I", png[16:20])[0]
    at = png.find(b"tEXt" + TEXT_KEY + b"\0")
    if at < 0:
        raise ValueError("not a figure of harness.presentation.figures (no smallest-text-pt chunk)")
    length: int = struct.unpack(">I", png[at - 4:at])[0]
    smallest = float(png[at + 4 + len(TEXT_KEY) + 1:at + 4 + length])
    shown_px = smallest * DPI / 72.0 * min(1.0, SHOWN_WIDTH_PX / width)
    return width, smallest, shown_px * 0.75


def _tight_bbox(fig: Figure) -> Bbox | Literal["tight"]:
    """What ``bbox_inches="tight"`` cuts the figure to, measured without drawing it where it can be.

    For "tight", savefig draws the figure once without rendering to place its artists and again to render it.
    A figure without a layout engine (laid out by ``tight_layout`` when it was made) has its artists placed
    already, so its extent is measured on a renderer at ``DPI`` alone and handed to savefig, which then draws
    once; with a layout engine savefig's first draw is the layout, and "tight" is kept.
    """
    if fig.get_layout_engine() is not None:
        return "tight"
    canvas = fig.canvas
    assert isinstance(canvas, FigureCanvasAgg), "a figure of subplots(), on its own Agg canvas"
    dpi, fig.dpi = fig.dpi, DPI           # measured at the DPI it is saved at, as savefig measures it
    try:
        extent = fig.get_tightbbox(canvas.get_renderer())
    finally:
        fig.dpi = dpi
    pad = matplotlib.rcParams["savefig.pad_inches"]
    return extent.padded(pad, pad)


def png(fig: Figure) -> bytes:
    """The figure as the pages show it: PNG at ``DPI``, cut to what it draws, its smallest text size noted."""
    buf = io.BytesIO()
    # no Software tag: the report must not carry any URL, not even inside an image
    fig.savefig(buf, format="png", dpi=DPI, bbox_inches=_tight_bbox(fig), metadata={"Software": None})
    smallest = _smallest_text_pt(fig)          # after the drawing: the tick labels exist now
    return _with_text_chunk(buf.getvalue(), TEXT_KEY, f"{smallest:.2f}")
