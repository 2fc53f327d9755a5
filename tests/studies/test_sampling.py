"""Random what-ifs: distributions, Latin hypercube samples, the spread they give, Dask.

Sources: the definitions of the distributions (scipy.stats, a Kolmogorov-Smirnov test at a
fixed seed), the definition of a Latin hypercube (one point per stratum of every axis), Eq. (5)
in closed form (with a normal thrust, its percentiles are known exactly), the Sobol indices of
a linear function of uniform inputs (S1 = a_i^2 / sum a^2), and ``--executor local`` itself for
the equality of the engines.
"""
import os

import clirun
import numpy as np
import pandas as pd
import pytest
from scipy import stats

from analytic import build_case, eq5
from harness.studies import spread
from harness.studies.sampling import check_ranges, draw, parse_dist, parse_samples, unit_samples


@pytest.mark.parametrize("key, text, message", [
    ("mass_kg", "normal(1000)", "normal takes 2"),
    ("mass_kg", "normal(1000,-3)", "sd > 0"),
    ("mu", "uniform(0.05,0.02)", "lo < hi"),
    ("oat_c", "triangular(0,40,30)", "lo <= mode <= hi"),
    ("surface", "uniform(0,1)", "choice"),
    ("surface", "choice(concrete,mud)", "unknown surface"),
    ("wingspan", "uniform(1,2)", "not a run key"),
    ("mass_kg", "gamma(2,3)", "is not normal"),
])
def test_bad_distributions_are_refused_naming_the_key(key, text, message):
    with pytest.raises(ValueError, match=message) as err:
        parse_dist(key, text)
    assert f"--sample {key}" in str(err.value)


def test_lhs_marginals_are_the_distributions_asked_for():
    dists = parse_samples(["mass_kg=normal(1000,40)", "mu=uniform(0.02,0.05)", "oat_c=triangular(0,15,40)",
                           "surface=choice(concrete,grass,gravel)"])
    n = 3000
    samples = draw(dists, n, seed=7)
    for key in ("mass_kg", "mu", "oat_c"):
        assert stats.kstest(samples[key].astype(float), dists[key].cdf).pvalue > 0.05, key
    counts = pd.Series(samples["surface"]).value_counts()
    assert counts.max() - counts.min() <= 1          # LHS: each third of [0, 1) holds n/3 points


def test_a_latin_hypercube_has_one_point_in_every_stratum():
    u = unit_samples(3, 500, seed=1)
    for j in range(3):
        assert sorted(np.floor(u[:, j] * 500).astype(int)) == list(range(500))


def test_the_same_seed_gives_the_same_samples_bit_for_bit():
    dists = parse_samples(["mass_kg=normal(1000,40)", "surface=choice(concrete,grass)"])
    a, b, c = draw(dists, 64, seed=3), draw(dists, 64, seed=3), draw(dists, 64, seed=4)
    assert np.array_equal(a["mass_kg"], b["mass_kg"]) and list(a["surface"]) == list(b["surface"])
    assert not np.array_equal(a["mass_kg"], c["mass_kg"])
    for sampler in ("random", "saltelli"):
        assert np.array_equal(draw(dists, 16, 3, sampler)["mass_kg"], draw(dists, 16, 3, sampler)["mass_kg"])


def test_samples_outside_the_physical_range_are_refused_naming_the_key():
    samples = draw(parse_samples(["mass_kg=normal(1000,400)"]), 200, seed=0)
    with pytest.raises(ValueError, match=r"--sample mass_kg: \d+ of 200 samples lie outside"):
        check_ranges(samples, {"mass_kg": (700.0, 1600.0)})
    with pytest.raises(ValueError, match="--sample oat_c"):
        check_ranges(draw(parse_samples(["oat_c=normal(20,30)"]), 200, seed=0), {})


def _frame(method, s, thrust_model="document"):
    return pd.DataFrame({"sample": np.arange(len(s)), "method": method, "thrust_model": thrust_model,
                         "s_m": s, "status": "ok"})


def test_percentiles_of_eq5_with_a_normal_thrust_match_the_closed_form():
    # Eq. (5): s = m v^2 / (2 (T - R)) with R = D + F_f at v_av independent of T, so s falls
    # monotonically with T and its q-percentile is s at the (1 - q)-percentile of T
    mean, sd, n = 2100.0, 100.0, 4000
    thrust = draw(parse_samples(["mass_kg=normal(2100,100)"]), n, seed=11)["mass_kg"].astype(float)
    s = eq5(build_case(thrust_n=thrust).case).s_m
    table = spread.percentile_table(_frame("eq5", s), seed=0).iloc[0]
    one = build_case(thrust_n=mean).case
    resist = mean - float(one.forces(one.v_mean_air_mps).excess_n)
    for q in spread.PERCENTILES:
        t_q = stats.norm.ppf(1.0 - q / 100.0, mean, sd)
        want = one.mass_kg * one.v_ground_lof_mps ** 2 / (2.0 * (t_q - resist))
        assert table[f"P{q}_m"] == pytest.approx(want, rel=0.004), q
        low, high = (float(x) for x in table[f"P{q} CI"].split(".."))
        assert low - 0.1 <= want <= high + 0.1, q      # the bootstrap interval holds the exact value


def test_the_bootstrap_drawn_a_batch_at_a_time_gives_the_intervals_drawn_at_once(monkeypatch):
    # BOOTSTRAP_BATCH bounds the resamples held at once; the draws, so the intervals, are the same
    s = np.random.default_rng(2).normal(300.0, 20.0, 3000)
    batched = spread.percentile_table(_frame("eq5", s), seed=0)
    monkeypatch.setattr(spread, "BOOTSTRAP_BATCH", None)        # scipy's default: every resample at once
    pd.testing.assert_frame_equal(batched, spread.percentile_table(_frame("eq5", s), seed=0))
    assert spread.BOOTSTRAP_BATCH is None and batched["P95 CI"].iloc[0] != "too few"


def test_the_convergence_check_says_when_n_is_too_small():
    thrust = draw(parse_samples(["mass_kg=normal(2100,100)"]), 4000, seed=5)["mass_kg"].astype(float)
    s = eq5(build_case(thrust_n=thrust).case).s_m
    big = _frame("jsbsim_liftoff", s, "jsbsim")
    small = _frame("jsbsim_liftoff", s[:12], "jsbsim")
    converged, needed = spread.convergence(big)[3:]
    assert converged is True and 16 <= needed <= 4000
    # from `needed` on, dropping the last half of the first n samples moves the P95 by under 0.5 %
    p95 = lambda x: np.percentile(x, 95)          # noqa: E731
    assert abs(p95(s[:needed]) / p95(s[:needed // 2]) - 1.0) < 0.005
    assert spread.convergence(small)[3] is False and spread.convergence(small)[4] is None


def test_sobol_indices_of_a_linear_function_are_its_variance_shares():
    # Y = 3 X1 + 1 X2 + 0 X3, X uniform on [0, 1): S1 = (9, 1, 0) / 10 and ST = S1 (no interaction)
    n = 1024
    u = unit_samples(3, n, seed=2, sampler="saltelli")
    y = 3.0 * u[:, 0] + 1.0 * u[:, 1]
    got = spread.sobol_indices(_frame("jsbsim_liftoff", y, "jsbsim"), ["a", "b", "c"], n)
    np.testing.assert_allclose(got["S1"], [0.9, 0.1, 0.0], atol=0.03)
    np.testing.assert_allclose(got["ST"], [0.9, 0.1, 0.0], atol=0.03)


def test_conservative_share_and_rank_correlation():
    x = np.linspace(0.0, 1.0, 50)
    jsbsim = 300.0 + 50.0 * x
    frame = pd.concat([_frame("jsbsim_liftoff", jsbsim, "jsbsim"),
                       _frame("jsbsim_v_lof_crossing", jsbsim - 40, "jsbsim"),
                       _frame("eq5", jsbsim - 45.0 + 10.0 * (x > 0.5), "jsbsim")]).assign(mass_kg=np.tile(x, 3))
    share = spread.conservative_share(frame).iloc[0]
    assert share["longer than JSBSim's lift-off [%]"] == 0.0
    assert share["longer than JSBSim's v_R crossing [%]"] == pytest.approx(50.0)
    rho = spread.rank_correlations(frame, ["mass_kg"]).iloc[0]["rank correlation"]
    assert rho == pytest.approx(1.0)


# --- flown ---------------------------------------------------------------------------------------

def _whatif(out, *extra, env=None):
    return clirun.run(["whatif", "--aircraft", "c172m", "--no-cache", "--sample", "mass_kg=uniform(950,1100)",
                                 "--sample", "mu=triangular(0.02,0.03,0.05)", "--samples", "8", "--seed", "42",
                                 "--out", str(out), *extra], env=env, timeout=600)


@pytest.mark.jsbsim
def test_a_sample_outside_the_physical_range_exits_2_naming_the_key(tmp_path):
    got = clirun.run(["whatif", "--sample", "mass_kg=normal(1000,600)", "--samples", "50",
                                "--out", str(tmp_path)])
    assert got.returncode == 2
    assert "--sample mass_kg" in got.stderr and "physical range" in got.stderr
    assert not (tmp_path / "whatif.csv").exists()


@pytest.mark.jsbsim
def test_the_same_seed_gives_the_same_results_on_1_2_4_workers_and_dask(tmp_path):
    frames = {}
    for name, extra in (("p1", ["--processes", "1"]), ("p2", ["--processes", "2"]), ("p4", ["--processes", "4"]),
                        ("dask", ["--executor", "dask", "--processes", "2"])):
        got = _whatif(tmp_path / name, *extra)
        assert got.returncode == 0, got.stderr[-2000:]
        frames[name] = pd.read_csv(tmp_path / name / "whatif.csv")
    ref = frames["p1"]
    assert ref["sample"].nunique() == 8
    for name, f in frames.items():
        assert list(f["mass_kg"]) == list(ref["mass_kg"]) and list(f["mu"]) == list(ref["mu"])   # bit for bit
        # a reset FDM carries 1e-8 of the previous case (docs/accuracy.md): the workers' order shows at 1e-7
        np.testing.assert_allclose(f["s_m"], ref["s_m"], rtol=1e-6, err_msg=name)
    md = (tmp_path / "p1" / "whatif.md").read_text()
    assert "bootstrap intervals" in md and "NOT converged" in md         # 8 samples are too few, and it says so


@pytest.mark.jsbsim
def test_a_dask_worker_killed_mid_run_costs_only_its_cases(tmp_path):
    from harness.studies.whatif import run_cases
    cases = [({"sample": i}, {"mass_kg": 950.0 + 10.0 * i}) for i in range(12)]
    os.environ["TAKEOFF_HARNESS_TEST_KILL_CASE"] = "5"
    try:
        frame = run_cases("c172m", cases, processes=2, executor="dask")
    finally:
        del os.environ["TAKEOFF_HARNESS_TEST_KILL_CASE"]
    failed = frame[frame.method == "failed"]
    assert list(failed["sample"]) == [5]
    assert "worker died" in failed.status.iloc[0]
    ok = frame[(frame.method == "jsbsim_liftoff") & (frame.status == "ok")]
    assert sorted(ok["sample"]) == [i for i in range(12) if i != 5]


@pytest.mark.jsbsim
def test_samples_on_a_grid_give_each_cell_its_spread(tmp_path):
    got = _whatif(tmp_path / "g", "--grid", "surface=concrete,grass")
    assert got.returncode == 2 and "mu and surface both given" in got.stderr      # refused before flying
    got = clirun.run(["whatif", "--no-cache", "--grid", "surface=concrete,grass", "--sample",
                                "mass_kg=uniform(950,1100)", "--sample", "oat_c=normal(15,8)", "--samples", "6",
                                "--out", str(tmp_path / "g")], timeout=600)
    assert got.returncode == 0, got.stderr[-2000:]
    frame = pd.read_csv(tmp_path / "g" / "whatif.csv")
    assert frame.groupby("surface")["sample"].nunique().to_dict() == {"concrete": 6, "grass": 6}
    md = (tmp_path / "g" / "whatif.md").read_text()
    assert "surface = concrete [m]" in md and "surface = grass [m]" in md


def test_a_density_altitude_grid_with_a_sampled_oat_is_refused(tmp_path):
    got = clirun.run(["whatif", "--grid", "density_altitude_m=0,1500", "--sample", "oat_c=uniform(0,30)",
                                "--samples", "4", "--out", str(tmp_path)])
    assert got.returncode == 2 and "density-altitude grid" in got.stderr
