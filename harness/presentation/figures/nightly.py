"""The nightly's figure: each headline figure over the history of nightly runs."""
from __future__ import annotations

from typing import TYPE_CHECKING

from harness.presentation.canvas import png, subplots

if TYPE_CHECKING:
    import pandas as pd

#: the trend's run axis labels at most this many runs
MAX_RUN_TICKS = 12


def nightly_trends(series: pd.DataFrame, title: str) -> bytes:
    """Each headline figure over the nightly history: one panel per figure, a line per case."""
    names = list(dict.fromkeys(series["figure"]))
    fig, axes = subplots(len(names), 1, figsize=(9, 2.4 * len(names)), squeeze=False, sharex=True)
    for ax, name in zip(axes[:, 0], names, strict=True):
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
    bottom.set_xticks(ids[::step], [f"{i}\n{d}" for i, d in zip(ids[::step], dates[::step], strict=True)], fontsize=8)
    bottom.set_xlim(ids.min() - 0.5, ids.max() + 0.5)
    bottom.set_xlabel("nightly run (history id, date UTC)", fontsize=9)
    axes[0, 0].set_title(title)
    return png(fig)
