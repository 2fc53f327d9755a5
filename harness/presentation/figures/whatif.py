"""The figures of a what-if frame (``harness.studies.whatif``): distance against density altitude, small
multiples over the grid, the flight-manual style chart, each method's error map, and a sample's spread.

A what-if grid may span thousands of cases over several axes: a figure draws at most ``MOST_LINES`` lines of
one colour and ``MOST_PANELS`` panels across, the axes it does not draw held at a stated value.
"""
from __future__ import annotations

from collections.abc import Iterable, Iterator, Mapping, Sequence
from typing import TYPE_CHECKING, Any

import matplotlib
import matplotlib.lines
import matplotlib.patches
import numpy as np

from harness.io.output_units import axis_unit, unit_suffix
from harness.presentation.canvas import MAX_WIDTH_IN, png, subplots
from harness.sim import units

if TYPE_CHECKING:
    import pandas as pd
    from matplotlib.artist import Artist
    from matplotlib.axes import Axes
    from matplotlib.figure import Figure
    from numpy.typing import NDArray


def distance_vs_density_altitude(frame: pd.DataFrame, title: str, methods: Sequence[str] = ("eq5", "eq23", "ode"),
                                 labels: Mapping[str, str] | None = None, system: str = "si") -> bytes:
    """Distance against density altitude, one panel per OAT offset: JSBSim and hand methods (a), (b).

    ``frame`` is a what-if frame (``harness.studies.whatif``): rows per case x method with
    ``density_altitude_m``, ``method``, ``thrust_model``, ``s_m``, ``status`` and an ``isa_offset_k``
    column that names the panel. ``system`` "us": both axes in ft.
    """
    labels = labels or {}
    k, unit = axis_unit("_m", system)
    offsets = sorted(frame["isa_offset_k"].unique())
    fig, axes = subplots(1, len(offsets), figsize=(min(5.4 * len(offsets), MAX_WIDTH_IN), 4.5), sharey=True,
                         squeeze=False)
    ok = frame[frame["status"] == "ok"]
    for ax, off in zip(axes[0], offsets, strict=True):
        part = ok[ok["isa_offset_k"] == off]
        for method, style, name in (("jsbsim_liftoff", dict(color="black", lw=2), "JSBSim lift-off"),
                                    ("jsbsim_v_lof_crossing", dict(color="black", ls="--"), "JSBSim v_LOF crossing")):
            rows = part[part["method"] == method].sort_values("density_altitude_m")
            ax.plot(rows["density_altitude_m"] * k, rows["s_m"] * k, marker="o", label=name, **style)
        for i, m in enumerate(methods):
            for tm, ls in (("jsbsim", "-"), ("document", ":")):
                rows = part[(part["method"] == m) & (part["thrust_model"] == tm)].sort_values("density_altitude_m")
                ax.plot(rows["density_altitude_m"] * k, rows["s_m"] * k, ls=ls, color=f"C{i}",
                        label=f"{labels.get(m, m)} ({'b' if tm == 'jsbsim' else 'a'})")
        ax.set_title(f"ISA{off:+g} K")
        ax.set_xlabel(f"density altitude [{unit}]")
        ax.grid(True, alpha=0.3)
    axes[0][0].set_ylabel(f"distance [{unit}]")
    axes[0][-1].legend(fontsize=8, loc="upper left")
    fig.suptitle(title)
    return png(fig)



WHATIF_SERIES = (("jsbsim_liftoff", "jsbsim", "JSBSim lift-off"),
                 ("jsbsim_v_lof_crossing", "jsbsim", "JSBSim v_R crossing"),
                 ("ode", "jsbsim", "ode (b)"), ("eq23", "jsbsim", "eq23 (b)"), ("eq5", "jsbsim", "eq5 (b)"),
                 ("eq23", "document", "eq23 (a)"))
#: the axes that set the density: a figure draws the distance against density altitude along them
ALONG = ("pressure_altitude_m", "density_altitude_m", "oat_c")


#: the most lines of one colour a what-if figure draws: a reader tells about six colours apart
MOST_LINES = 6
#: the most panels across of the flight-manual style chart
MOST_PANELS = 3


def _spread_values(values: Iterable[Any], most: int = MOST_LINES) -> list[Any]:
    """At most ``most`` of the distinct ``values``, sorted and evenly spaced, the first and the last among them."""
    values = sorted(set(values))
    if len(values) <= most:
        return values
    return [values[i] for i in np.unique(np.round(np.linspace(0, len(values) - 1, most)).astype(int))]


def _held_value(values: Iterable[Any]) -> Any:
    """The value an axis not drawn is held at: the middle of its sorted values (the first of names)."""
    values = sorted(set(values))
    return values[0] if isinstance(values[0], str) else values[(len(values) - 1) // 2]


def _value_text(value: Any) -> str:
    return f"{value:g}" if isinstance(value, (int, float, np.floating, np.integer)) else str(value)


def _line_colours(values: Sequence[Any]) -> dict[Any, Any]:
    """A colour per value, none repeated: a sequential map for numbers, categorical colours for names."""
    if values and isinstance(values[0], str):
        return {v: f"C{k}" for k, v in enumerate(values)}
    cmap = matplotlib.colormaps["viridis"]
    at = np.linspace(0.0, 0.85, len(values)) if len(values) > 1 else [0.0] * len(values)
    return {v: cmap(a) for v, a in zip(values, at, strict=True)}


def _lines_and_bands(frame: pd.DataFrame, x: str, colour_axis: str | None,
                     rest: Sequence[str]) -> tuple[list[Any], list[Any], dict[str, Any], list[tuple[Any, ...]]]:
    """What a what-if panel draws: for each value of ``colour_axis`` shown (``_spread_values``), the line at
    the ``rest`` axes' held values and the band of the distance over the rest, each against ``x``.

    Returns (colour values shown, all its values, {rest axis: held value}, [(value, x, s, x_band, lo, hi)])."""
    every = sorted(set(frame[colour_axis])) if colour_axis else [None]
    shown = _spread_values(every) if colour_axis else [None]
    held = {a: _held_value(frame[a]) for a in rest}
    out = []
    for value in shown:
        part = frame if colour_axis is None else frame[frame[colour_axis] == value]
        line = part
        for a, v in held.items():
            line = line[line[a] == v]
        line = line.sort_values(x)
        band = part.groupby(x, sort=True, observed=True)["s_m"].agg(["min", "max"]) if rest else None
        out.append((value, line[x].to_numpy(float), line["s_m"].to_numpy(float),
                    None if band is None else band.index.to_numpy(float),
                    None if band is None else band["min"].to_numpy(float),
                    None if band is None else band["max"].to_numpy(float)))
    return shown, every, held, out


def _legend_below(fig: Figure, handles: Sequence[Any], title: str | None) -> None:
    """The legend outside the data, under the panels (constrained layout keeps it clear of them)."""
    fig.legend(handles=handles, loc="outside lower center", ncol=min(len(handles), 4), fontsize=8,
               title=title, title_fontsize=8, frameon=False)


def _colour_title(colour_axis: str | None, shown: Sequence[Any], every: Sequence[Any]) -> str | None:
    if colour_axis is None:
        return None
    return colour_axis + ("" if len(shown) == len(every) else f" ({len(shown)} of its {len(every)} values)")


def _held_text(held: Mapping[str, Any], band: bool) -> str:
    if not held:
        return ""
    return ("lines at " + ", ".join(f"{a} = {_value_text(v)}" for a, v in held.items())
            + (f"; band: the range over {', '.join(held)}" if band else ""))


#: what the what-if figures read of a row besides its grid axes
WHATIF_FIGURE_COLUMNS = ("method", "thrust_model", "s_m", "density_altitude_m", "pressure_altitude_m", "oat_c",
                         "mass_kg")


def _axis(key: str, system: str) -> tuple[float, str]:
    """The factor and the label of an axis of the grid key ``key`` (``pressure_altitude_m``): in "us" a length,
    mass or speed in ft, lb or kt; in "si" the key's own suffix as its unit."""
    suffix = unit_suffix(key)
    if suffix and suffix in ("_m", "_kg", "_mps"):
        factor, unit = axis_unit(suffix, system) if system == "us" else (1.0, suffix[1:])
        return factor, f"{key[: -len(suffix)].replace('_', ' ')} [{unit}]"
    return 1.0, key.replace("_", " ")


def _valid_rows(frame: pd.DataFrame, axes: Sequence[str]) -> pd.DataFrame:
    """The valid runs' rows, only the columns the figures read: a copy per case, not of every column."""
    columns = [c for c in dict.fromkeys([*axes, *WHATIF_FIGURE_COLUMNS]) if c in frame.columns]
    return frame.loc[frame["status"] == "ok", columns]


def whatif_distance_lines_figure(frame: pd.DataFrame, axes: Sequence[str], labels: Mapping[str, str],
                                 system: str = "si") -> Figure:
    """Small multiples, one panel per series (JSBSim and the hand methods): distance against density
    altitude (or the first grid axis), a line per value of the next grid axis (at most ``MOST_LINES``,
    evenly spaced, a colour each), the other axes held at their middle value, with the band of the
    distance over them; the legend under the panels; ``system`` "us": the axes in ft (lb, kt). The figure,
    for a caller that inspects it."""
    ok = _valid_rows(frame, axes)
    along = next((a for a in ALONG if a in axes), axes[0] if axes else None)
    x = "density_altitude_m" if along in ALONG else along
    others = [a for a in axes if a != along]
    colour_axis, rest = (others[0], others[1:]) if others else (None, [])
    names = {m: labels.get(m, m) for m, _, _ in WHATIF_SERIES}
    k, unit = axis_unit("_m", system)
    if x is None:
        raise ValueError("axes: a what-if figure draws along a grid axis, and none was given")
    kx, x_label = _axis(x, system)
    fig, panels = subplots(2, 3, figsize=(MAX_WIDTH_IN, 7.4), sharex=True, sharey=True, layout="constrained")
    colours: dict[Any, Any] = {}
    shown: list[Any] = [None]
    every: list[Any] = [None]
    held: dict[str, Any] = {}
    for ax, (method, tm, title) in zip(panels.flat, WHATIF_SERIES, strict=True):
        rows = ok[(ok["method"] == method) & (ok["thrust_model"] == tm)]
        if rows.empty:
            ax.set_title(f"{title}: not reached", fontsize=9)
            continue
        shown, every, held, drawn = _lines_and_bands(rows, x, colour_axis, rest)
        colours = _line_colours(shown) if colour_axis else {None: "C0"}
        _draw_lines_and_bands(ax, drawn, colours, kx, k)
        ax.set_title(title.replace(method, names.get(method, method)) if not method.startswith("jsbsim") else title,
                     fontsize=9)
        ax.grid(True, alpha=0.3)
        ax.tick_params(labelsize=8)
    for ax in panels[1]:
        ax.set_xlabel(x_label, fontsize=9)
    for ax in panels[:, 0]:
        ax.set_ylabel(f"distance [{unit}]", fontsize=9)
    handles: list[Artist] = [matplotlib.lines.Line2D([], [], marker="o", ms=3, color=c, label=_value_text(v))
                             for v, c in colours.items() if v is not None]
    if rest:
        handles.append(matplotlib.patches.Patch(color="0.5", alpha=0.3, label=f"range over {', '.join(rest)}"))
    if handles:
        _legend_below(fig, handles, _colour_title(colour_axis, shown, every))
    if held:
        fig.suptitle(_held_text(held, band=True), fontsize=9)
    return fig


def _draw_lines_and_bands(ax: Axes, drawn: Sequence[tuple[Any, ...]], colours: Mapping[Any, Any], kx: float,
                          k: float) -> None:
    """A panel's lines and bands (``_lines_and_bands``), x scaled by ``kx`` and the distance by ``k``."""
    for value, xs, s, xb, lo, hi in drawn:
        if xb is not None:
            ax.fill_between(np.asarray(xb) * kx, np.asarray(lo) * k, np.asarray(hi) * k, color=colours[value],
                            alpha=0.15, lw=0)
        ax.plot(np.asarray(xs) * kx, np.asarray(s) * k, "o-", ms=3, color=colours[value])


def whatif_distance_lines(frame: pd.DataFrame, axes: Sequence[str], labels: Mapping[str, str],
                          system: str = "si") -> bytes:
    """``whatif_distance_lines_figure`` as PNG bytes."""
    return png(whatif_distance_lines_figure(frame, axes, labels, system))


def whatif_manual_chart_figure(frame: pd.DataFrame, axes: Sequence[str], system: str = "si") -> Figure | None:
    """Flight-manual style: JSBSim's ground roll and total over 50 ft against OAT, a line per pressure altitude
    (at most ``MOST_LINES``, evenly spaced), a panel per mass (at most ``MOST_PANELS``: the lightest, the
    heaviest and one between), any other axis held at its first valid value, stated above; None without both
    PA and OAT axes. ``system`` "us": distances in ft and masses in lb, as the manual prints them."""
    if not {"pressure_altitude_m", "oat_c"} <= set(axes):
        return None
    ok = _valid_rows(frame, axes)
    rest = [a for a in axes if a not in ("pressure_altitude_m", "oat_c", "mass_kg")]
    held: dict[str, Any] = {}
    for a in rest:
        held[a] = sorted(ok[a].unique())[0]          # the value drawn: the first among the valid runs
        ok = ok[ok[a] == held[a]]
    every_mass = sorted(ok["mass_kg"].unique()) if "mass_kg" in axes else [None]
    masses = _spread_values(every_mass, MOST_PANELS) if "mass_kg" in axes else [None]
    altitudes = _spread_values(ok["pressure_altitude_m"].unique())
    every_altitude = sorted(ok["pressure_altitude_m"].unique())
    colours = _line_colours(altitudes)
    k, unit = axis_unit("_m", system)
    mass_text = ((lambda m: f", {m / units.LB_KG:.0f} lb") if system == "us" else (lambda m: f", {m:g} kg"))
    fig, panels = subplots(2, len(masses), figsize=(min(MAX_WIDTH_IN, 4.0 + 3.2 * len(masses)), 7.4),
                           sharex=True, sharey="row", squeeze=False, layout="constrained")
    for col, mass in enumerate(masses):
        part = ok if mass is None else ok[ok["mass_kg"] == mass]
        for row, (method, what) in enumerate((("jsbsim_liftoff", "ground roll (lift-off)"),
                                              ("jsbsim_screen_50ft", "total over 50 ft"))):
            ax = panels[row, col]
            rows = part[part["method"] == method]
            for pa in altitudes:
                line = rows[rows["pressure_altitude_m"] == pa].sort_values("oat_c")
                ax.plot(line["oat_c"], line["s_m"] * k, "o-", ms=3, color=colours[pa])
            ax.set_title(what + (mass_text(mass) if mass is not None else ""), fontsize=9)
            ax.grid(True, alpha=0.3)
            ax.tick_params(labelsize=8)
        panels[1, col].set_xlabel("OAT [C]", fontsize=9)
    for row in range(2):
        panels[row, 0].set_ylabel(f"distance [{unit}]", fontsize=9)
    handles = [matplotlib.lines.Line2D([], [], marker="o", ms=3, color=colours[pa], label=f"{pa / units.FT_M:.0f} ft")
               for pa in altitudes]
    title = "pressure altitude" + ("" if len(altitudes) == len(every_altitude)
                                   else f" ({len(altitudes)} of its {len(every_altitude)} values)")
    _legend_below(fig, handles, title)
    stated = [f"{a} = {_value_text(v)}" for a, v in held.items()]
    if len(masses) < len(every_mass):
        stated.append(f"{len(masses)} of {len(every_mass)} masses")
    if stated:
        fig.suptitle(", ".join(stated), fontsize=9)
    return fig


def whatif_manual_chart(frame: pd.DataFrame, axes: Sequence[str], system: str = "si") -> bytes | None:
    """``whatif_manual_chart_figure`` as PNG bytes, or None."""
    fig = whatif_manual_chart_figure(frame, axes, system)
    return None if fig is None else png(fig)


def _thin_ticks(values: Sequence[Any], most: int = 8) -> tuple[list[int], list[str]]:
    """Every k-th tick so that at most ``most`` are labelled: (positions, labels)."""
    step = max(1, -(-len(values) // most))
    at = list(range(0, len(values), step))
    return at, [f"{values[i]:.4g}" if not isinstance(values[i], str) else values[i] for i in at]


def whatif_error_map(frame: pd.DataFrame, axes: Sequence[str], labels: Mapping[str, str],
                     methods: Sequence[tuple[str, str]] = (("ode", "jsbsim"), ("eq23", "jsbsim"), ("eq5", "jsbsim"),
                                                           ("eq23", "document"))) -> bytes:
    """Each method's error against JSBSim's distance to v_R over the first two grid axes (mean over the rest),
    two by two."""
    ok = _valid_rows(frame, axes)
    x_axis, y_axis = axes[0], axes[1] if len(axes) > 1 else None
    keys = [x_axis] + ([y_axis] if y_axis else [])
    cross = ok[ok["method"] == "jsbsim_v_lof_crossing"].groupby(keys, observed=True)["s_m"].mean()
    fig, panels = subplots(2, 2, figsize=(MAX_WIDTH_IN, 7.6), squeeze=False)
    for ax, (m, tm) in zip(panels.flat, methods, strict=False):     # fewer methods: the panels left stay empty
        s = ok[(ok["method"] == m) & (ok["thrust_model"] == tm)].groupby(keys, observed=True)["s_m"].mean()
        err = 100.0 * (s / cross.reindex(s.index) - 1.0)
        if y_axis:
            grid = err.unstack(y_axis)
            values = grid.to_numpy(dtype=float)
            bound = np.nanmax(np.abs(values)) if np.isfinite(values).any() else 1.0
            image = ax.imshow(values, aspect="auto", origin="lower", cmap="RdBu_r", vmin=-bound, vmax=bound)
            ax.set_yticks(*_thin_ticks(list(grid.index)), fontsize=8)
            ax.set_xticks(*_thin_ticks(list(grid.columns)), fontsize=8, rotation=30)
            ax.set_ylabel(x_axis, fontsize=9)
            ax.set_xlabel(y_axis, fontsize=9)
            bar = fig.colorbar(image, ax=ax)
            bar.set_label("error [%]", fontsize=9)
            bar.ax.tick_params(labelsize=8)
        else:
            ax.plot(err.index, err.to_numpy(), marker="o")
            ax.set_xlabel(x_axis, fontsize=9)
            ax.set_ylabel("error [%]", fontsize=9)
            ax.tick_params(labelsize=8)
        ax.set_title(f"{labels.get(m, m)} ({'b' if tm == 'jsbsim' else 'a'})", fontsize=9)
    fig.tight_layout()
    return png(fig)


def _sample_series(frame: pd.DataFrame, pairs: Iterable[tuple[str, str]],
                   labels: Mapping[str, str]) -> Iterator[tuple[str, NDArray[np.float64]]]:
    for method, tm in pairs:
        rows = frame[(frame.method == method) & (frame.thrust_model == tm) & (frame.status == "ok")]
        s = rows["s_m"].dropna().to_numpy()
        if len(s):
            name = method.replace("jsbsim_", "JSBSim ") if method.startswith("jsbsim") else \
                f"{labels.get(method, method)} ({'a' if tm == 'document' else 'b'})"
            yield name, s


def sample_histograms(frame: pd.DataFrame, pairs: Sequence[tuple[str, str]], labels: Mapping[str, str],
                      system: str = "si") -> bytes:
    """The distances over the samples as histograms, one panel per distance (in ft where ``system`` is "us")."""
    k, unit = axis_unit("_m", system)
    series = [(name, s * k) for name, s in _sample_series(frame, pairs, labels)]
    cols = 2
    rows = (len(series) + 1) // cols
    fig, axes = subplots(rows, cols, figsize=(10, 2.6 * rows), squeeze=False)
    for ax, (name, s) in zip(axes.flat, series, strict=False):      # an odd count: the last panel is turned off
        ax.hist(s, bins=min(50, max(10, len(s) // 20)), color="C0", alpha=0.8)
        ax.axvline(np.percentile(s, 95), color="black", ls="--", lw=0.8, label="P95")
        ax.set_title(name, fontsize=8)
        ax.set_xlabel(f"distance [{unit}]", fontsize=8)
        ax.legend(fontsize=8)
    for ax in list(axes.flat)[len(series):]:
        ax.axis("off")
    fig.tight_layout()
    return png(fig)


def sample_ecdfs(frame: pd.DataFrame, pairs: Sequence[tuple[str, str]], labels: Mapping[str, str],
                 system: str = "si") -> bytes:
    """The empirical CDFs of the same distances on one axes (in ft where ``system`` is "us")."""
    k, unit = axis_unit("_m", system)
    fig, ax = subplots(figsize=(9, 5))
    for name, s in _sample_series(frame, pairs, labels):
        x = np.sort(s * k)
        ax.step(x, np.arange(1, len(x) + 1) / len(x), where="post", label=name,
                lw=2 if name.startswith("JSBSim") else 1)
    ax.axhline(0.95, color="gray", ls=":", lw=0.8)
    ax.set_xlabel(f"distance [{unit}]")
    ax.set_ylabel("share of samples at or below")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    return png(fig)
