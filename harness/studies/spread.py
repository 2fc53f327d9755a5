"""How a sampled distance spreads: percentiles with bootstrap intervals, conservatism, sensitivities.

All from scipy (``stats.bootstrap``, ``stats.spearmanr``) and SALib (Sobol indices from a
Saltelli design); none of it is code of our own beyond arranging the columns.
"""
from __future__ import annotations

from collections.abc import Iterable, Sequence
from typing import Any

import numpy as np
import pandas as pd
from numpy.typing import NDArray

from harness.studies.sampling import scipy_stats

PERCENTILES = (5, 50, 95, 99)
BOOTSTRAP_RESAMPLES = 1000
#: resamples drawn at once: all 1000 of 10 000 samples are 80 MB of indices and as much of values, 16 kB a
#: sample (the parent's memory per case, bench/bench_whatif_memory.py); 25 at a time, the same draws and the
#: same intervals (scipy draws the resamples one batch after another from the one generator), 0.4 kB a sample,
#: and no slower than 100 at a time
BOOTSTRAP_BATCH = 25
CONFIDENCE = 0.95
#: the P95 is converged when dropping the last half of the samples moves it by less than this (the rule
#: docs/commands/whatif.md states)
CONVERGED_P95 = 0.005
#: the distances summarised: JSBSim's, and each hand method's (a) and (b)
JSBSIM = (("jsbsim_liftoff", "jsbsim"), ("jsbsim_screen_50ft", "jsbsim"))


def quantities(frame: pd.DataFrame) -> list[tuple[str, str]]:
    """(method, thrust_model) pairs present in a sampled frame, JSBSim's first."""
    # the two columns of the valid rows, once each (a copy of every column of them was 2 kB a case)
    present = set(frame.loc[frame.status == "ok", ["method", "thrust_model"]].drop_duplicates()
                  .itertuples(index=False, name=None))
    pairs = [p for p in JSBSIM if p in present]
    pairs += sorted((m, tm) for m, tm in present if not str(m).startswith("jsbsim") and tm != "")
    return pairs


def distances(frame: pd.DataFrame, method: str, thrust_model: str) -> pd.Series:
    """s [m] per sample (index: sample), the valid ones."""
    rows = frame.loc[(frame.method == method) & (frame.thrust_model == thrust_model) & (frame.status == "ok"),
                     ["sample", "s_m"]]
    return rows.set_index("sample")["s_m"].dropna()


def percentile_table(frame: pd.DataFrame, seed: int = 0) -> pd.DataFrame:
    """One row per distance: n, mean, sd, and each percentile with its bootstrap interval.

    One bootstrap per distance gives the intervals of all of ``PERCENTILES`` (the statistic is
    the vector of them): each resample is drawn and partitioned once, not once per percentile.
    """
    rows = []
    rng = np.random.default_rng(seed)
    for method, tm in quantities(frame):
        s = distances(frame, method, tm).to_numpy()
        row = {"method": method, "thrust_model": tm, "n": len(s), "mean_m": np.mean(s) if len(s) else np.nan,
               "sd_m": np.std(s, ddof=1) if len(s) > 1 else np.nan}
        ci = None
        if len(s) >= 10:
            ci = scipy_stats().bootstrap((s,), lambda x, axis: np.percentile(x, PERCENTILES, axis=axis),
                                 vectorized=True, n_resamples=BOOTSTRAP_RESAMPLES, batch=BOOTSTRAP_BATCH,
                                 confidence_level=CONFIDENCE,
                                 method="percentile", rng=rng).confidence_interval
        for k, p in enumerate(PERCENTILES):
            row[f"P{p}_m"] = np.percentile(s, p) if len(s) else np.nan
            row[f"P{p} CI"] = f"{ci.low[k]:.1f}..{ci.high[k]:.1f}" if ci is not None else "too few"
        rows.append(row)
    return pd.DataFrame(rows)


def conservative_share(frame: pd.DataFrame) -> pd.DataFrame:
    """Per hand method: the share of samples in which it is longer than JSBSim (conservative).

    Two references: JSBSim's lift-off, the distance a runway must hold, and its v_R crossing,
    where the hand methods end (like for like).
    """
    refs = {"lift-off": distances(frame, "jsbsim_liftoff", "jsbsim"),
            "v_R crossing": distances(frame, "jsbsim_v_lof_crossing", "jsbsim")}
    rows = []
    for method, tm in quantities(frame):
        if method.startswith("jsbsim"):
            continue
        s = distances(frame, method, tm)
        row: dict[str, Any] = {"method": method, "thrust_model": tm}
        for name, ref in refs.items():
            both = s.index.intersection(ref.index)
            row[f"n ({name})"] = len(both)
            row[f"longer than JSBSim's {name} [%]"] = (100.0 * float(np.mean(s[both] > ref[both]))
                                                       if len(both) else np.nan)
        rows.append(row)
    return pd.DataFrame(rows)


def rank_correlations(frame: pd.DataFrame, keys: Iterable[str],
                      target: tuple[str, str] = ("jsbsim_liftoff", "jsbsim")) -> pd.DataFrame:
    """Spearman's rank correlation of each sampled numeric key with the target distance."""
    s = distances(frame, *target)
    per_sample = frame.drop_duplicates("sample").set_index("sample")
    rows = []
    for key in keys:
        x = per_sample.loc[s.index, key]
        if x.dtype == object:
            x = x.astype("category").cat.codes
        rho, p = scipy_stats().spearmanr(x.to_numpy(dtype=float), s.to_numpy()) if x.nunique() > 1 else (np.nan, np.nan)
        rows.append({"key": key, "rank correlation": rho, "p-value": p})
    return pd.DataFrame(rows)


def sobol_indices(frame: pd.DataFrame, keys: Sequence[str], n_base: int,
                  target: tuple[str, str] = ("jsbsim_liftoff", "jsbsim")) -> pd.DataFrame | None:
    """First-order and total Sobol indices of the target (SALib), from a Saltelli design.

    Needs every sample's distance: a failed sample leaves no index.
    """
    from SALib.analyze import sobol  # type: ignore[import-untyped]  # SALib ships no annotations (no py.typed)
    s = distances(frame, *target)
    total = n_base * (len(keys) + 2)
    if len(s) != total:
        return None
    problem = {"num_vars": len(keys), "names": list(keys), "bounds": [[0.0, 1.0]] * len(keys)}
    res = sobol.analyze(problem, s.sort_index().to_numpy(), calc_second_order=False)
    return pd.DataFrame({"key": list(keys), "S1": res["S1"], "S1 CI": res["S1_conf"], "ST": res["ST"],
                         "ST CI": res["ST_conf"]})


def _p95_change(s: NDArray[np.float64]) -> float:
    return abs(np.percentile(s, 95) / np.percentile(s[: len(s) // 2], 95) - 1.0)


def convergence(frame: pd.DataFrame, target: tuple[str, str] = ("jsbsim_liftoff", "jsbsim")
                ) -> tuple[float, float, float, bool, int | None]:
    """(P95 of all samples, P95 of the first half, relative change, converged?, samples needed).

    Samples needed: the smallest of 16, 32, 64, ... (and N) from which on the P95 of the first n
    samples moves by less than 0.5 % when their last half is dropped; None if N is not enough.
    """
    s = distances(frame, *target).sort_index().to_numpy()
    if len(s) < 4:
        return np.nan, np.nan, np.nan, False, None
    full, half = np.percentile(s, 95), np.percentile(s[: len(s) // 2], 95)
    change = abs(full / half - 1.0)
    sizes = [n for n in (16 * 2 ** i for i in range(20)) if n < len(s)] + [len(s)]
    ok = [_p95_change(s[:n]) < CONVERGED_P95 for n in sizes]
    needed = next((n for i, n in enumerate(sizes) if all(ok[i:])), None)
    return full, half, change, bool(change < CONVERGED_P95), needed
