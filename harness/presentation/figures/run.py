"""The figures of one JSBSim run: its time histories against the hand methods', its forces, its thrust.

``run_figure`` is ``harness.Run.plot``'s (through pyplot, for a prompt or a notebook); the others are the
report's built-in case, as PNG bytes.
"""
from __future__ import annotations

from collections.abc import Iterable
from dataclasses import dataclass
from typing import TYPE_CHECKING

import numpy as np

from harness.io.output_units import axis_unit
from harness.presentation.canvas import MAX_WIDTH_IN, png, subplots

if TYPE_CHECKING:
    import pandas as pd
    from matplotlib.figure import Figure
    from numpy.typing import NDArray

    from analytic import Takeoff
    from harness.sim.record.timehistory import RunResult

EVENT_STYLE = {"v_lof_crossing": ("v_LOF crossing", "tab:red"), "nose_off": ("nose-off", "tab:purple"),
               "liftoff": ("lift-off", "tab:green"), "screen_50ft": ("50 ft", "tab:gray")}


@dataclass(frozen=True)
class HandHistory:
    """One hand case's take-off over time, as ``time_histories`` draws it.

    ``ode``: the reference ODE's ``(t [s], v_G [m/s], s [m])`` (``analytic.ode_time_history``); ``euler``:
    Euler's Table 3 (``analytic.euler_table``: ``t_n`` [s], ``v_G,n`` [m/s], ``s_n`` [m]).
    """

    ode: tuple[NDArray[np.float64], NDArray[np.float64], NDArray[np.float64]]
    euler: pd.DataFrame


def time_histories(result: RunResult, matched: HandHistory, document: HandHistory, euler_dt_s: float,
                   system: str = "si") -> bytes:
    """v_G(t) and s(t): JSBSim against Euler (its step ``euler_dt_s`` [s]) and the reference ODE, (b) matched and
    (a) document; ``system`` "us": in kt and ft."""
    kv, uv = axis_unit("_mps", system)
    ks, us_ = axis_unit("_m", system)
    df = result.timehistory
    end = result.events["screen_50ft"]["t_s"] if result.events["screen_50ft"] else df["t_s"].max()
    roll = df[(df["t_s"] >= 0) & (df["t_s"] <= end)]
    fig, (ax_v, ax_s) = subplots(2, 1, figsize=(8, 7), sharex=True)
    ax_v.plot(roll["t_s"], roll["vg_mps"] * kv, color="black", lw=2, label=f"JSBSim {result.aircraft}")
    ax_s.plot(roll["t_s"], roll["s_m"] * ks, color="black", lw=2, label=f"JSBSim {result.aircraft}")
    for hand, tag, style in ((matched, "(b) JSBSim thrust", "-"), (document, "(a) m-file thrust", "--")):
        t, v, s = hand.ode
        ax_v.plot(t, v * kv, style, color="tab:blue", label=f"ODE {tag}")
        ax_s.plot(t, s * ks, style, color="tab:blue", label=f"ODE {tag}")
        te, ve, se = (hand.euler[c].to_numpy() for c in ("t_n", "v_G,n", "s_n"))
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
    return png(fig)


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
    return png(fig)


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
    return png(fig)
