"""The report's figures (matplotlib, without pyplot), each returned as PNG bytes.

Every figure takes the numbers the analytic and harness APIs returned; none computes a
result of its own beyond what it plots.
"""
from __future__ import annotations

import io
import struct
import zlib
from collections.abc import Iterable, Iterator, Mapping, Sequence
from typing import TYPE_CHECKING, Any

import matplotlib
import matplotlib.lines
import matplotlib.patches
import matplotlib.text
import matplotlib.ticker
import numpy as np

from analytic import euler, ode_reference
from analytic.methods import ode_time_history
from harness.io.output_units import axis_unit, unit_suffix
from harness.presentation.chart_page import chart_error_map_figure, subplots
from harness.sim import units

if TYPE_CHECKING:
    import pandas as pd
    from matplotlib.figure import Figure
    from numpy.typing import NDArray

    from analytic import Takeoff
    from harness.sim.record.timehistory import RunResult

EVENT_STYLE = {"v_lof_crossing": ("v_LOF crossing", "tab:red"), "nose_off": ("nose-off", "tab:purple"),
               "liftoff": ("lift-off", "tab:green"), "screen_50ft": ("50 ft", "tab:gray")}


DPI = 110
#: the pages' text column (1200 px less its padding): a wider figure is shown scaled down to it [px]
SHOWN_WIDTH_PX = 1168
#: the smallest text a figure may hold [pt at DPI]: shown unscaled it is 12.2 px, 9.2 pt of the page
MIN_FONT_PT = 8.0
#: the widest figure [in]: SHOWN_WIDTH_PX at DPI, less what bbox_inches="tight" may add
MAX_WIDTH_IN = 10.4
TEXT_KEY = b"smallest-text-pt"


def _smallest_text_pt(fig: Figure) -> float:
    """The smallest font size of any text the figure draws (titles, labels, ticks, legends) [pt]."""
    sizes = [t.get_fontsize() for t in fig.findobj(matplotlib.text.Text)
             if t.get_visible() and t.get_text().strip() and t.figure is not None]
    return min(sizes) if sizes else np.nan


def _with_text_chunk(png: bytes, key: bytes, value: str) -> bytes:
    """The PNG with a tEXt chunk ``key=value`` after its header (IHDR is always 25 bytes after the signature)."""
    data = key + b"\0" + value.encode("ascii")
    chunk = struct.pack(">I", len(data)) + b"tEXt" + data + struct.pack(">I", zlib.crc32(b"tEXt" + data))
    return png[:33] + chunk + png[33:]


def png_text_size(png: bytes) -> tuple[int, float, float]:
    """``(width [px], smallest text [pt], smallest text as the page shows it [pt])`` of a figure ``_png`` wrote.

    The page shows a figure at its width up to ``SHOWN_WIDTH_PX`` and scales a wider one down; a CSS
    point is 4/3 px.
    """
    width = struct.unpack(">I", png[16:20])[0]
    at = png.find(b"tEXt" + TEXT_KEY + b"\0")
    if at < 0:
        raise ValueError("not a figure of harness.presentation.figures (no smallest-text-pt chunk)")
    length = struct.unpack(">I", png[at - 4:at])[0]
    smallest = float(png[at + 4 + len(TEXT_KEY) + 1:at + 4 + length])
    shown_px = smallest * DPI / 72.0 * min(1.0, SHOWN_WIDTH_PX / width)
    return width, smallest, shown_px * 0.75


def _png(fig: Figure) -> bytes:
    buf = io.BytesIO()
    # no Software tag: the report must not carry any URL, not even inside an image
    fig.savefig(buf, format="png", dpi=DPI, bbox_inches="tight", metadata={"Software": None})
    smallest = _smallest_text_pt(fig)          # after the drawing: the tick labels exist now
    return _with_text_chunk(buf.getvalue(), TEXT_KEY, f"{smallest:.2f}")


def _euler_history(case: Takeoff, dt_s: float) -> tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]:
    from analytic import euler_table
    df = euler_table(case, dt_s=dt_s)
    return df["t_n"].to_numpy(), df["v_G,n"].to_numpy(), df["s_n"].to_numpy()


def time_histories(result: RunResult, matched: Takeoff, document: Takeoff, euler_dt_s: float,
                   system: str = "si") -> bytes:
    """v_G(t) and s(t): JSBSim against Euler and the reference ODE, (b) matched and (a) document; ``system`` "us":
    in kt and ft."""
    kv, uv = axis_unit("_mps", system)
    ks, us_ = axis_unit("_m", system)
    df = result.timehistory
    end = result.events["screen_50ft"]["t_s"] if result.events["screen_50ft"] else df["t_s"].max()
    roll = df[(df["t_s"] >= 0) & (df["t_s"] <= end)]
    fig, (ax_v, ax_s) = subplots(2, 1, figsize=(8, 7), sharex=True)
    ax_v.plot(roll["t_s"], roll["vg_mps"] * kv, color="black", lw=2, label=f"JSBSim {result.aircraft}")
    ax_s.plot(roll["t_s"], roll["s_m"] * ks, color="black", lw=2, label=f"JSBSim {result.aircraft}")
    for case, tag, style in ((matched, "(b) JSBSim thrust", "-"), (document, "(a) m-file thrust", "--")):
        t, v, s = ode_time_history(case)
        ax_v.plot(t, v * kv, style, color="tab:blue", label=f"ODE {tag}")
        ax_s.plot(t, s * ks, style, color="tab:blue", label=f"ODE {tag}")
        te, ve, se = _euler_history(case, euler_dt_s)
        ax_v.plot(te, ve * kv, style, color="tab:orange", lw=1, label=f"Euler dt {euler_dt_s:g} s {tag}")
        ax_s.plot(te, se * ks, style, color="tab:orange", lw=1, label=f"Euler dt {euler_dt_s:g} s {tag}")
    for name, (label, color) in EVENT_STYLE.items():
        e = result.events.get(name)
        if e:
            for ax in (ax_v, ax_s):
                ax.axvline(e["t_s"], color=color, lw=0.8, ls=":")
            ax_s.plot(e["t_s"], e["s_m"] * ks, "o", color=color, label=f"{label}: {e['s_m'] * ks:.0f} {us_}")
    ax_v.set_ylabel(f"ground speed v_G [{uv}]")
    ax_s.set_ylabel(f"distance from brake release s [{us_}]")
    ax_s.set_xlabel("time from brake release t [s]")
    ax_v.legend(fontsize=8, loc="lower right")
    ax_s.legend(fontsize=8, loc="upper left")
    ax_v.set_title(f"{result.aircraft}: JSBSim take-off against Euler (Table 3) and ODE")
    for ax in (ax_v, ax_s):
        ax.grid(alpha=0.3)
    return _png(fig)


def run_figure(result: RunResult, title: str) -> Figure:
    """One run: airspeed and ground speed, and the CG's height above its start, against the distance from brake
    release, the events marked (``harness.Run.plot``). Drawn through pyplot, unlike the report's figures: it is
    for a user at a prompt or in a notebook, whose backend shows pyplot's figures (a bare Figure it would not)."""
    import matplotlib.pyplot as plt
    df = result.timehistory
    fig, (top, bottom) = plt.subplots(2, 1, sharex=True, figsize=(7.0, 5.0), layout="constrained")
    top.plot(df["s_m"], df["vcas_mps"], label="CAS")
    top.plot(df["s_m"], df["vg_mps"], label="ground speed", linestyle="--")
    top.set_ylabel("speed [m/s]")
    bottom.plot(df["s_m"], df["h_agl_m"] - df["h_agl_m"].iloc[0])
    bottom.set_ylabel("height of the CG above its start [m]")
    bottom.set_xlabel("distance from brake release [m]")
    for name, e in result.events.items():
        if e and name != "brake_release":
            for ax in (top, bottom):
                ax.axvline(e["s_m"], color="0.6", linewidth=0.8)
            top.annotate(name, (e["s_m"], top.get_ylim()[1]), rotation=90, va="top", ha="right", fontsize=8)
    top.legend(loc="lower right")
    top.set_title(title)
    return fig


def forces_against_speed(result: RunResult, document: Takeoff, matched: Takeoff, system: str = "si") -> bytes:
    """T, D, F_f and the excess thrust over ground speed; the constant excess Eq. (5) assumes; ``system`` "us":
    in lbf over kt."""
    kv, uv = axis_unit("_mps", system)
    kf, uf = axis_unit("_n", system)
    fig, axes = subplots(1, 2, figsize=(MAX_WIDTH_IN, 4.5), sharey=True)
    for ax, case, title in ((axes[0], document, "(a) document: m-file thrust"),
                            (axes[1], matched, f"(b) matched to JSBSim {result.aircraft}")):
        v = np.linspace(0.0, float(case.v_ground_lof_mps), 200)
        f = case.forces(v)
        ax.plot(v * kv, f.thrust_n * kf, label="thrust T")
        ax.plot(v * kv, f.drag_n * kf, label="drag D")
        ax.plot(v * kv, f.friction_n * kf, label="rolling friction F_f")
        ax.plot(v * kv, f.excess_n * kf, color="black", lw=2, label="excess T - D - F_f")
        mean = float(case.forces(case.v_mean_air_mps - case.headwind_mps).excess_n) * kf
        ax.axhline(mean, color="black", ls="--", label=f"Eq. (5): constant {mean:.0f} {uf} at v_av")
        ax.set_title(title)
        ax.set_xlabel(f"ground speed v_G [{uv}]")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
    w = result.timehistory
    roll = w[(w["phase"] == 2) & (w["t_s"] > 0)]
    axes[1].plot(roll["vg_mps"] * kv, (roll["thrust_along_n"] - roll["drag_n"] + roll["gear_fx_n"]) * kf, ".",
                 ms=2, color="tab:red", label="JSBSim net force (recorded)")
    axes[1].legend(fontsize=8)
    axes[0].set_ylabel(f"force along the runway [{uf}]")
    return _png(fig)


def thrust_curves(runs: Iterable[RunResult], document: Takeoff, system: str = "si") -> bytes:
    """Thrust over airspeed: the m-file model against the JSBSim propellers; ``system`` "us": lbf over kt."""
    kv, uv = axis_unit("_mps", system)
    kf, uf = axis_unit("_n", system)
    fig, ax = subplots(figsize=(7, 4.5))
    v_air = np.linspace(0.0, float(document.v_lof_tas_mps), 200)
    ax.plot(v_air * kv,
            document.thrust(v_air - document.headwind_mps, document.headwind_mps, document.rho_kgm3) * kf,
            color="black", lw=2, label="m-file model (document), T = eta P / (v_G + v_Jet/2)")
    for run in runs:
        w = run.timehistory
        roll = w[(w["t_s"] >= 0) & (w["phase"] <= 3)]
        ax.plot(roll["vtas_mps"] * kv, roll["thrust_n"] * kf, label=f"JSBSim {run.aircraft} propeller")
    ax.set_xlabel(f"true airspeed v [{uv}]")
    ax.set_ylabel(f"thrust T [{uf}]")
    ax.set_title("Thrust during the ground roll, sea-level ISA, no wind")
    ax.grid(alpha=0.3)
    ax.legend(fontsize=8)
    return _png(fig)


def ground_roll_bars(labels: Sequence[str], values_m: Sequence[float], colors: Sequence[str], poh_m: float,
                     title: str, system: str = "si") -> bytes:
    """s_G per method as bars, with the flight manual's figure as a line (PNG); ``system`` "us": in ft."""
    return _png(ground_roll_bars_figure(labels, values_m, colors, poh_m, title, system))


def ground_roll_bars_figure(labels: Sequence[str], values_m: Sequence[float], colors: Sequence[str], poh_m: float,
                            title: str, system: str = "si") -> Figure:
    k, unit = axis_unit("_m", system)
    values_m, poh_m = [v * k for v in values_m], poh_m * k          # in the figure's unit from here
    fig, ax = subplots(figsize=(9, 4.5))
    x = np.arange(len(labels))
    ax.bar(x, values_m, color=colors)
    top = max(np.nanmax(values_m), poh_m)
    # headroom for the value labels: without it the tallest bar's label is cut at the frame
    ax.set_ylim(0.0, 1.12 * top)
    for xi, v in zip(x, values_m):
        ax.annotate(f"{v:.0f}", (xi, v), xytext=(0, 2), textcoords="offset points", ha="center", va="bottom",
                    fontsize=8)
    ax.axhline(poh_m, color="black", ls="--", label=f"POH {poh_m:.0f} {unit}")
    ax.set_xticks(x, labels, rotation=35, ha="right", fontsize=8)
    ax.set_ylabel(f"ground roll s_G [{unit}]")
    ax.set_title(title)
    ax.legend()
    ax.grid(alpha=0.3, axis="y")
    return fig


def euler_convergence(case: Takeoff, steps_s: Sequence[float], system: str = "si") -> tuple[bytes, NDArray[np.float64]]:
    """|Euler - reference ODE| against dt on log axes, with a first-order slope: (PNG, errors [m])."""
    fig, errors = euler_convergence_figure(case, steps_s, system)
    return _png(fig), errors


def euler_convergence_figure(case: Takeoff, steps_s: Sequence[float],
                             system: str = "si") -> tuple[Figure, NDArray[np.float64]]:
    """The figure and the errors [m]; ``system`` "us": the axis in ft."""
    k, unit = axis_unit("_m", system)
    ref = float(ode_reference(case).s_m)
    errors = np.array([abs(float(euler(case, dt_s=dt).s_m) - ref) for dt in steps_s])
    fig, ax = subplots(figsize=(6, 4.5))
    ax.loglog(steps_s, errors * k, "o-", label="Euler (Table 3), interpolated end")
    ax.loglog(steps_s, errors[0] * k * np.asarray(steps_s) / steps_s[0], "k--", lw=0.8,
              label="first order: error ~ dt")
    # one plain label per step flown; matplotlib's minor log labels (2x10^-2, 3x10^-2, ...) ran into each other
    ax.set_xticks(list(steps_s), [f"{dt:g}" for dt in steps_s])
    ax.xaxis.set_minor_formatter(matplotlib.ticker.NullFormatter())
    ax.yaxis.set_minor_formatter(matplotlib.ticker.NullFormatter())
    ax.set_xlabel("time step dt [s]")
    ax.set_ylabel(f"|s_G(Euler) - s_G(ODE)| [{unit}]")
    ax.set_title("Euler error against the step, built-in case (a)")
    ax.grid(alpha=0.3, which="both")
    ax.legend(fontsize=8)
    return fig, errors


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
    for ax, off in zip(axes[0], offsets):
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
    return _png(fig)


#: the series of the what-if's small multiples: (method, thrust model, panel title)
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
    at = np.linspace(0.0, 0.85, len(values)) if len(values) > 1 else [0.0]
    return {v: cmap(a) for v, a in zip(values, at)}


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
    kx, x_label = _axis(x, system) if x is not None else (1.0, "")
    fig, panels = subplots(2, 3, figsize=(MAX_WIDTH_IN, 7.4), sharex=True, sharey=True, layout="constrained")
    colours, shown, every, held = {}, [None], [None], {}
    for ax, (method, tm, title) in zip(panels.flat, WHATIF_SERIES):
        rows = ok[(ok["method"] == method) & (ok["thrust_model"] == tm)]
        if rows.empty:
            ax.set_title(f"{title}: not reached", fontsize=9)
            continue
        shown, every, held, drawn = _lines_and_bands(rows, x, colour_axis, rest)
        colours = _line_colours(shown) if colour_axis else {None: "C0"}
        for value, xs, s, xb, lo, hi in drawn:
            if xb is not None:
                ax.fill_between(np.asarray(xb) * kx, np.asarray(lo) * k, np.asarray(hi) * k, color=colours[value],
                                alpha=0.15, lw=0)
            ax.plot(np.asarray(xs) * kx, np.asarray(s) * k, "o-", ms=3, color=colours[value])
        ax.set_title(title.replace(method, names.get(method, method)) if not method.startswith("jsbsim") else title,
                     fontsize=9)
        ax.grid(True, alpha=0.3)
        ax.tick_params(labelsize=8)
    for ax in panels[1]:
        ax.set_xlabel(x_label, fontsize=9)
    for ax in panels[:, 0]:
        ax.set_ylabel(f"distance [{unit}]", fontsize=9)
    handles = [matplotlib.lines.Line2D([], [], marker="o", ms=3, color=c, label=_value_text(v))
               for v, c in colours.items() if v is not None]
    if rest:
        handles.append(matplotlib.patches.Patch(color="0.5", alpha=0.3, label=f"range over {', '.join(rest)}"))
    if handles:
        _legend_below(fig, handles, _colour_title(colour_axis, shown, every))
    if held:
        fig.suptitle(_held_text(held, band=True), fontsize=9)
    return fig


def whatif_distance_lines(frame: pd.DataFrame, axes: Sequence[str], labels: Mapping[str, str],
                          system: str = "si") -> bytes:
    """``whatif_distance_lines_figure`` as PNG bytes."""
    return _png(whatif_distance_lines_figure(frame, axes, labels, system))


def whatif_manual_chart_figure(frame: pd.DataFrame, axes: Sequence[str], system: str = "si") -> Figure | None:
    """Flight-manual style: JSBSim's ground roll and total over 50 ft against OAT, a line per pressure altitude
    (at most ``MOST_LINES``, evenly spaced), a panel per mass (at most ``MOST_PANELS``: the lightest, the
    heaviest and one between), any other axis held at its first valid value, stated above; None without both
    PA and OAT axes. ``system`` "us": distances in ft and masses in lb, as the manual prints them."""
    if not {"pressure_altitude_m", "oat_c"} <= set(axes):
        return None
    ok = _valid_rows(frame, axes)
    rest = [a for a in axes if a not in ("pressure_altitude_m", "oat_c", "mass_kg")]
    held = {}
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
    return None if fig is None else _png(fig)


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
    for ax, (m, tm) in zip(panels.flat, methods):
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
    return _png(fig)


#: the trend's run axis labels at most this many runs
MAX_RUN_TICKS = 12


def nightly_trends(series: pd.DataFrame, title: str) -> bytes:
    """Each headline figure over the nightly history: one panel per figure, a line per case."""
    names = list(dict.fromkeys(series["figure"]))
    fig, axes = subplots(len(names), 1, figsize=(9, 2.4 * len(names)), squeeze=False, sharex=True)
    for ax, name in zip(axes[:, 0], names):
        for case, part in series[series.figure == name].groupby("case_id", sort=False):
            ax.plot(part["run_id"], part["value"], "o-", ms=3, label=case)
        ax.set_ylabel(name, fontsize=8)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8, loc="best")
    # a tick per run (at most MAX_RUN_TICKS of them), its history id and date; whole runs only, even for one
    runs = series.drop_duplicates("run_id").sort_values("run_id")
    ids = runs["run_id"].to_numpy()
    dates = [str(t)[:10] for t in runs["time_utc"]] if "time_utc" in runs else [""] * len(ids)
    step = max(1, -(-len(ids) // MAX_RUN_TICKS))
    bottom = axes[-1, 0]
    bottom.set_xticks(ids[::step], [f"{i}\n{d}" for i, d in zip(ids[::step], dates[::step])], fontsize=8)
    bottom.set_xlim(ids.min() - 0.5, ids.max() + 0.5)
    bottom.set_xlabel("nightly run (history id, date UTC)", fontsize=9)
    axes[0, 0].set_title(title)
    return _png(fig)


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
    for ax, (name, s) in zip(axes.flat, series):
        ax.hist(s, bins=min(50, max(10, len(s) // 20)), color="C0", alpha=0.8)
        ax.axvline(np.percentile(s, 95), color="black", ls="--", lw=0.8, label="P95")
        ax.set_title(name, fontsize=8)
        ax.set_xlabel(f"distance [{unit}]", fontsize=8)
        ax.legend(fontsize=8)
    for ax in list(axes.flat)[len(series):]:
        ax.axis("off")
    fig.tight_layout()
    return _png(fig)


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
    return _png(fig)


def chart_error_maps(cells: pd.DataFrame, title: str) -> bytes:
    """One aircraft's errors against its manual's chart as the manual's page: a heatmap per weight and quantity
    (ground roll, total over 50 ft), pressure altitude down, OAT across, each on its own scale centred on 0.

    ``cells`` is ``harness.reconcile.validate.cell_rows``'s frame; the panels are ``harness.presentation.chart_page``'s.
    """
    return _png(chart_error_map_figure(cells, title))


def class_bands(table: pd.DataFrame, labels: Mapping[str, str] | None = None) -> bytes:
    """Each hand method's distance error band against JSBSim, per aircraft: (b) bars, (a) hollow bars.

    ``table`` is ``harness.reconcile.classes.bands``: one row per aircraft x method; three methods a row.
    ``labels``: how the panels name each method id (``analytic.LABELS``), else by its id.
    """
    labels = labels or {}
    methods = list(dict.fromkeys(table["method"]))
    aircraft = list(dict.fromkeys(table["aircraft"]))
    cols = min(3, len(methods))
    rows = -(-len(methods) // cols)
    fig, axes = subplots(rows, cols, figsize=(MAX_WIDTH_IN, rows * (0.42 * len(aircraft) + 1.9)), sharey=True,
                             squeeze=False)
    y = np.arange(len(aircraft))
    for ax, method in zip(axes.flat, methods):
        part = table[table["method"] == method].set_index("aircraft").reindex(aircraft)
        for tag, offset, style in (("b", -0.15, dict(color="C0", lw=5)), ("a", 0.15, dict(color="C3", lw=2))):
            for k, (lo, hi) in enumerate(zip(part[f"{tag}_ds_min_pct"], part[f"{tag}_ds_max_pct"])):
                if np.isfinite(lo):
                    ax.plot([lo, hi] if hi > lo else [lo - 0.05, hi + 0.05], [y[k] + offset] * 2,
                            solid_capstyle="butt", label=f"({tag})" if k == 0 else None, **style)
        ax.axvline(0.0, color="black", lw=0.8)
        ax.set_title(labels.get(method, method), fontsize=9)
        ax.set_xlabel("vs JSBSim [%]", fontsize=9)
        ax.grid(True, axis="x", alpha=0.3)
        ax.tick_params(labelsize=9)
        ax.set_yticks(y, aircraft, fontsize=9)
    for ax in list(axes.flat)[len(methods):]:
        ax.set_visible(False)
    axes[0, 0].invert_yaxis()
    axes[0, 0].legend(fontsize=8, loc="lower left")
    fig.tight_layout()
    return _png(fig)


def answer_bands(bands: pd.DataFrame, labels: Mapping[str, str], manual_name: str) -> bytes:
    """The report's answer as a picture: a row per method, its distance error bands on one axis [%].

    ``bands``: ``harness.report.answer.Answer.bands`` (distance rows are drawn): against JSBSim (b) thick, (a)
    thin; against the manual, where given, the same two hollow.
    """
    dist = bands[bands["quantity"] == "distance"]
    methods = list(dict.fromkeys(dist["method"]))
    fig, ax = subplots(figsize=(MAX_WIDTH_IN, 0.55 * len(methods) + 1.6), layout="constrained")
    y = np.arange(len(methods))
    styles = (("jsbsim", "jsbsim", -0.24, dict(color="C0", lw=6), "(b) vs JSBSim"),
              ("jsbsim", "document", -0.08, dict(color="C3", lw=2.5), "(a) vs JSBSim"),
              ("manual", "jsbsim", 0.08, dict(color="C0", lw=6, alpha=0.35), f"(b) vs {manual_name}"),
              ("manual", "document", 0.24, dict(color="C3", lw=2.5, alpha=0.35), f"(a) vs {manual_name}"))
    for basis, thrust, offset, style, label in styles:
        part = dist[(dist["basis"] == basis) & (dist["thrust_model"] == thrust)].set_index("method")
        shown = False
        for k, m in enumerate(methods):
            if m not in part.index or not np.isfinite(part.loc[m, "err_min_pct"]):
                continue
            lo, hi = float(part.loc[m, "err_min_pct"]), float(part.loc[m, "err_max_pct"])
            ax.plot([lo, hi] if hi > lo else [lo - 0.05, hi + 0.05], [y[k] + offset] * 2, solid_capstyle="butt",
                    label=None if shown else label, **style)
            shown = True
    ax.axvline(0.0, color="black", lw=0.8)
    ax.set_yticks(y, [labels.get(m, m) for m in methods], fontsize=9)
    ax.invert_yaxis()
    ax.set_xlabel("distance to v_LOF, error band [%]", fontsize=9)
    ax.grid(True, axis="x", alpha=0.3)
    ax.tick_params(labelsize=9)
    ax.legend(fontsize=8, loc="lower center", bbox_to_anchor=(0.5, 1.0), ncol=4, frameon=False)
    return _png(fig)
