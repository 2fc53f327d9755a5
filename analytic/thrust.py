"""Thrust models: callables T(v_G, v_W, rho) -> thrust [N].

Each model is a frozen dataclass whose numeric parameters may be arrays; they
broadcast with the speeds. ``at(index, shape)`` picks one case of a broadcast sweep
(the ODE integrates case by case).

Models
------
MFilePropellerThrust : the fixed-pitch propeller of the document's m-file, exactly as
    the m-file computes it, with a cited power lapse for density what-ifs.
ConstantThrust : T = const (the document's T = 2100 N at v_av).
TabulatedThrust : T interpolated in airspeed, e.g. from a JSBSim run.
"""
from collections.abc import Iterable
from dataclasses import Field, dataclass, replace
from typing import TYPE_CHECKING, Any, ClassVar, Protocol

import numpy as np
from numpy.typing import ArrayLike, NDArray

from analytic._types import FloatArray, FloatOrArray
from analytic.atmosphere import RHO_SL_KGM3
from analytic.validation import require_finite, require_positive

#: Power lapse laws P/P_SL = f(sigma), sigma = rho / 1.225 kg/m^3.
#: - "gagg-ferrar": P/P_SL = 1.132 sigma - 0.132, Gagg & Farrar (1934), the usual law
#:   for normally aspirated piston engines; as given by Gudmundsson, *General Aviation
#:   Aircraft Design* (2014), Eq. (7-16).
#: - "sigma": P/P_SL = sigma, the document's own statement that thrust is proportional
#:   to density (section 8, item 7).
#: - "none": power independent of density.
POWER_LAPSE_LAWS = ("gagg-ferrar", "sigma", "none")


class ThrustModel(Protocol):
    """What ``Takeoff``, the methods and ``analytic.sweep`` ask of a thrust model (every model here has it).

    A frozen dataclass (``at`` and ``sweep.stack_cases`` replace its fields) whose parameters named in
    ``_per_case`` may be arrays of a sweep's cases, callable as T(v_G, v_W, rho) [N].
    """

    __dataclass_fields__: ClassVar[dict[str, Field[Any]]]

    @property
    def _per_case(self) -> tuple[str, ...]: ...   # read-only here: each model's own tuple of names matches it

    @property
    def shape(self) -> tuple[int, ...]: ...

    def __call__(self, v_ground_mps: FloatOrArray, headwind_mps: FloatOrArray, rho_kgm3: FloatOrArray) -> FloatOrArray:
        ...

    def at(self, index: tuple[int, ...], shape: tuple[int, ...]) -> "ThrustModel": ...

    def check_airspeed_range(self, airspeed_low_mps: ArrayLike, airspeed_high_mps: ArrayLike) -> None: ...

    def breakpoints_mps(self) -> FloatArray: ...


def power_ratio(rho_kgm3: ArrayLike, law: str = "gagg-ferrar") -> FloatOrArray:
    """Piston power at density rho over its sea-level value [-]."""
    return _power_ratio(require_positive("rho_kgm3", rho_kgm3), law)


def _as_number(x: float | ArrayLike) -> FloatOrArray:
    """Floats stay floats (fast in the ODE's right-hand side); anything else becomes an array."""
    return x if isinstance(x, float) else np.asarray(x, dtype=float)


def _power_ratio(rho_kgm3: ArrayLike, law: str) -> FloatOrArray:
    sigma = _as_number(rho_kgm3) / RHO_SL_KGM3
    if law == "gagg-ferrar":
        ratio = 1.132 * sigma - 0.132
    elif law == "sigma":
        ratio = sigma
    elif law == "none":
        ratio = 1.0 if isinstance(sigma, float) else np.ones_like(sigma)
    else:
        raise ValueError(f"power_lapse: unknown law {law!r}; known: {', '.join(POWER_LAPSE_LAWS)}")
    if isinstance(ratio, float) and ratio > 0.0:
        return ratio
    if np.any(np.asarray(ratio) <= 0.0):
        raise ValueError(f"power_lapse: the {law} law gives no power at sigma = {np.min(sigma):.3f}")
    return ratio


class _PerCase:
    """Mixin: pick one case out of broadcast array parameters."""

    _per_case: ClassVar[tuple[str, ...]] = ()

    if TYPE_CHECKING:
        # each model is a frozen dataclass (``at`` replaces its fields) with a __call__ of this signature
        __dataclass_fields__: ClassVar[dict[str, Field[Any]]]

        def __call__(self, v_ground_mps: FloatOrArray, headwind_mps: FloatOrArray,
                     rho_kgm3: FloatOrArray) -> FloatOrArray: ...

    @property
    def shape(self) -> tuple[int, ...]:
        """Broadcast shape of the per-case parameters (``()`` for scalars)."""
        return np.broadcast_shapes(*(np.shape(getattr(self, n)) for n in self._per_case))

    def at(self, index: tuple[int, ...], shape: tuple[int, ...]) -> ThrustModel:
        values = {name: np.broadcast_to(np.asarray(getattr(self, name), dtype=float), shape)[index]
                  for name in self._per_case}
        return replace(self, **{k: float(v) for k, v in values.items()})

    def check_airspeed_range(self, airspeed_low_mps: ArrayLike, airspeed_high_mps: ArrayLike) -> None:
        """Raise if the model is not valid over the airspeeds a take-off needs (default: always valid)."""

    def breakpoints_mps(self) -> FloatArray:
        """Airspeeds [m/s] where T(v) is not smooth, shape (..., k); quadratures split there."""
        return np.zeros((*self.shape, 0))


@dataclass(frozen=True)
class MFilePropellerThrust(_PerCase):
    """Fixed-pitch propeller thrust exactly as the document's m-file ``fsG.m`` computes it.

    J = v / (n d) with the airspeed v = v_G + v_W; J_opt = v_c / (n_c d);
    J_rel = J / J_opt; eta = -7.982 J_rel^5 + 25.93 J_rel^4 - 31.6 J_rel^3
    + 17.0 J_rel^2 - 3.0 J_rel + 0.47, clamped to 0.3361 below J_rel = 0.2;
    T = eta P / (v_G + v_Jet / 2).

    The m-file puts the ground speed, not the airspeed, in the denominator; this is
    kept as written (it is the document's model, and the Bild 7 wind results depend on
    it). At standstill it gives about 6.9 kN, far above the static thrust of a
    150 hp fixed-pitch installation; the JSBSim comparison shows the consequence.

    Deviation: the m-file has no density dependence. For density what-ifs the
    sea-level power ``power_w`` lapses with ``power_lapse`` (default Gagg-Ferrar,
    see ``POWER_LAPSE_LAWS``); at rho = 1.225 kg/m^3 every law gives the m-file.

    Parameters
    ----------
    power_w : sea-level shaft power [W]; m-file: 0.92 x 111 855 W (92 % of 150 PS at 2400 rpm)
    prop_diameter_m : propeller diameter d [m]; m-file 1.91
    prop_rps : take-off propeller speed n [1/s]; m-file 40 (2400 rpm)
    cruise_speed_mps : cruise speed v_c [m/s]; m-file 57.2 (128 mph)
    cruise_rps : cruise propeller speed n_c [1/s]; m-file 41.67 (2500 rpm)
    v_jet_mps : slipstream speed v_Jet [m/s]; m-file 10 (assumed)
    power_lapse : name of the lapse law, one of ``POWER_LAPSE_LAWS``
    """

    power_w: FloatOrArray = 0.92 * 111_855.0
    prop_diameter_m: FloatOrArray = 1.91
    prop_rps: FloatOrArray = 40.0
    cruise_speed_mps: FloatOrArray = 57.2
    cruise_rps: FloatOrArray = 41.67
    v_jet_mps: FloatOrArray = 10.0
    power_lapse: str = "gagg-ferrar"

    _per_case = ("power_w", "prop_diameter_m", "prop_rps", "cruise_speed_mps", "cruise_rps", "v_jet_mps")

    def __post_init__(self) -> None:
        for name in self._per_case:
            require_positive(name, getattr(self, name))
        power_ratio(RHO_SL_KGM3, self.power_lapse)  # rejects an unknown law early

    @staticmethod
    def efficiency(j_rel: float | ArrayLike) -> FloatOrArray:
        """Propeller efficiency eta(J_rel) [-] of the m-file, with its clamp below J_rel = 0.2."""
        if isinstance(j_rel, float):  # scalar fast path for the ODE's right-hand side
            return (0.3361 if j_rel < 0.2
                    else ((((-7.982 * j_rel + 25.93) * j_rel - 31.6) * j_rel + 17.0) * j_rel - 3.0) * j_rel + 0.47)
        j = np.asarray(j_rel, dtype=float)
        eta = ((((-7.982 * j + 25.93) * j - 31.6) * j + 17.0) * j - 3.0) * j + 0.47
        return np.where(j < 0.2, 0.3361, eta)

    def breakpoints_mps(self) -> FloatArray:
        """The airspeed of the efficiency clamp, J_rel = 0.2: v = 0.2 v_c n / n_c."""
        v = 0.2 * np.asarray(self.cruise_speed_mps) * np.asarray(self.prop_rps) / np.asarray(self.cruise_rps)
        return np.broadcast_to(v, self.shape)[..., None]

    def __call__(self, v_ground_mps: ArrayLike, headwind_mps: FloatOrArray, rho_kgm3: ArrayLike) -> FloatOrArray:
        v_ground = _as_number(v_ground_mps)
        j = (v_ground + headwind_mps) / (self.prop_rps * self.prop_diameter_m)
        j_opt = self.cruise_speed_mps / (self.cruise_rps * self.prop_diameter_m)
        power = self.power_w * _power_ratio(rho_kgm3, self.power_lapse)
        return self.efficiency(j / j_opt) * power / (v_ground + 0.5 * self.v_jet_mps)


@dataclass(frozen=True)
class ConstantThrust(_PerCase):
    """T = thrust_n [N] at every speed and density (the document's T = 2100 N)."""

    thrust_n: FloatOrArray = 2100.0
    _per_case = ("thrust_n",)

    def __post_init__(self) -> None:
        require_positive("thrust_n", self.thrust_n)

    def __call__(self, v_ground_mps: ArrayLike, headwind_mps: ArrayLike, rho_kgm3: ArrayLike) -> FloatOrArray:
        shape = np.broadcast_shapes(np.shape(v_ground_mps), np.shape(headwind_mps), np.shape(rho_kgm3),
                                    np.shape(self.thrust_n))    # a sweep of thrusts broadcasts too
        return np.broadcast_to(self.thrust_n, shape) * 1.0


@dataclass(frozen=True)
class TabulatedThrust(_PerCase):
    """Thrust [N] interpolated linearly in airspeed [m/s], e.g. recorded in a JSBSim run.

    The table holds at the density and rpm history of the run it came from; it is not
    lapsed with density. Queries must stay inside the table's airspeed range
    (``check_airspeed_range``), so a method never extrapolates silently.
    """

    airspeed_mps: FloatArray     # given as any array_like: __post_init__ stores it as a float array
    thrust_n: FloatArray
    linear_between_breakpoints = True

    def __post_init__(self) -> None:
        v = require_finite("airspeed_mps", self.airspeed_mps)
        t = require_finite("thrust_n", self.thrust_n)
        if v.ndim != 1 or v.shape != t.shape or v.size < 2:
            raise ValueError("TabulatedThrust: airspeed_mps and thrust_n must be 1-D, of equal length >= 2")
        if np.any(np.diff(v) <= 0.0):
            raise ValueError("TabulatedThrust: airspeed_mps must increase strictly")
        object.__setattr__(self, "airspeed_mps", v)
        object.__setattr__(self, "thrust_n", t)

    def breakpoints_mps(self) -> FloatArray:
        return self.airspeed_mps

    def check_airspeed_range(self, airspeed_low_mps: ArrayLike, airspeed_high_mps: ArrayLike) -> None:
        lo, hi = self.airspeed_mps[0], self.airspeed_mps[-1]
        tol = 1e-9 * max(abs(hi), 1.0)
        if np.min(airspeed_low_mps) < lo - tol or np.max(airspeed_high_mps) > hi + tol:
            raise ValueError(
                f"thrust table: covers airspeeds {lo:.2f}..{hi:.2f} m/s, the take-off needs "
                f"{np.min(airspeed_low_mps):.2f}..{np.max(airspeed_high_mps):.2f} m/s"
            )

    def __call__(self, v_ground_mps: ArrayLike, headwind_mps: FloatOrArray, rho_kgm3: ArrayLike) -> FloatOrArray:
        v_air = np.asarray(v_ground_mps) + headwind_mps
        out = np.interp(v_air, self.airspeed_mps, self.thrust_n)
        return np.broadcast_to(out, np.broadcast(v_air, rho_kgm3).shape) * 1.0


@dataclass(frozen=True, init=False)
class TabulatedThrusts(_PerCase):
    """One ``TabulatedThrust`` per case of a sweep (shape ``(N,)``), interpolated row by row.

    A grid of JSBSim runs gives every case its own thrust table, of its own length; the
    vectorised methods (``analytic.sweep``) need them as one model. Shorter tables are padded
    past their last airspeed with their last thrust, which is what linear interpolation with
    end clamping gives anyway, so each row interpolates exactly as its ``TabulatedThrust``.
    """

    tables: tuple[TabulatedThrust, ...]
    airspeed_mps: FloatArray
    thrust_n: FloatArray
    linear_between_breakpoints = True
    if TYPE_CHECKING:   # set by __init__ beside the fields (not fields: no part in eq, repr or fields())
        _end_to_end: tuple[FloatArray, FloatArray, FloatArray]
        _last_own_panel: NDArray[np.intp]

    def __init__(self, tables: Iterable[TabulatedThrust]) -> None:
        tables = tuple(tables)
        if not tables or not all(isinstance(t, TabulatedThrust) for t in tables):
            raise ValueError("TabulatedThrusts: give one or more TabulatedThrust tables")
        width = max(t.airspeed_mps.size for t in tables)
        v = np.empty((len(tables), width))
        f = np.empty((len(tables), width))
        for row, t in enumerate(tables):
            k = t.airspeed_mps.size
            v[row, :k], f[row, :k] = t.airspeed_mps, t.thrust_n
            v[row, k:] = t.airspeed_mps[-1] + np.arange(1, width - k + 1)
            f[row, k:] = t.thrust_n[-1]
        object.__setattr__(self, "tables", tables)
        object.__setattr__(self, "airspeed_mps", v)
        object.__setattr__(self, "thrust_n", f)
        # the rows' airspeeds, each from 0, laid end to end with a gap of 1 m/s: one sorted array
        rel = v - v[:, :1]
        span = rel[:, -1]
        first = np.concatenate(([0.0], np.cumsum(span + 1.0)[:-1]))
        object.__setattr__(self, "_end_to_end", ((rel + first[:, None]).ravel(), first, span))
        # each row's last panel of its own (past it, the padding): a query beyond the table takes it, as the
        # row alone does
        object.__setattr__(self, "_last_own_panel", np.arange(len(tables)) * width
                           + np.array([t.airspeed_mps.size for t in tables]) - 2)

    @property
    def shape(self) -> tuple[int, ...]:
        return (len(self.tables),)

    def at(self, index: tuple[int, ...], shape: tuple[int, ...]) -> TabulatedThrust:
        return self.tables[int(index[-1])]   # broadcasting aligns the cases on the last axis

    def breakpoints_mps(self) -> FloatArray:
        return self.airspeed_mps

    def check_airspeed_range(self, airspeed_low_mps: ArrayLike, airspeed_high_mps: ArrayLike) -> None:
        low = np.broadcast_to(airspeed_low_mps, self.shape)
        high = np.broadcast_to(airspeed_high_mps, self.shape)
        for row, table in enumerate(self.tables):
            try:
                table.check_airspeed_range(low[row], high[row])
            except ValueError as exc:
                raise ValueError(f"{exc} (case index {row})") from None

    def __call__(self, v_ground_mps: ArrayLike, headwind_mps: FloatOrArray, rho_kgm3: ArrayLike) -> FloatArray:
        n, width = self.airspeed_mps.shape
        v_air = np.asarray(v_ground_mps, dtype=float) + headwind_mps
        shape = np.broadcast_shapes(v_air.shape, np.shape(rho_kgm3), (n,))
        query = np.broadcast_to(v_air, shape).reshape(-1, n)
        if query.shape[0] >= 8:
            # many speeds per case (a quadrature, the lift-off check): numpy's interp, row by row
            out = np.empty(query.shape)
            for row in range(n):
                out[:, row] = np.interp(query[:, row], self.airspeed_mps[row], self.thrust_n[row])
            return out.reshape(shape)
        # one speed per case (an ODE step): one search for every row at once, in the rows laid end to end
        # (each shifted to start where the one before ended, so that the whole is one sorted array)
        width_i = np.arange(n) * width
        flat, first, last = self._end_to_end
        rel = np.clip(query - self.airspeed_mps[:, 0], 0.0, last) + first
        last_i = self._last_own_panel
        lo = np.clip(np.searchsorted(flat, rel, side="right") - 1, width_i, last_i)
        knots, values = self.airspeed_mps.ravel(), self.thrust_n.ravel()
        # the shift rounds: a query within a rounding step of a knot may land a panel or more off.
        # Settled on the knots themselves: the last knot at or below the query, as numpy's interp takes
        while True:
            down = (lo > width_i) & (knots.take(lo) > query)
            up = (lo < last_i) & (knots.take(lo + 1) <= query)     # lo <= last_i: lo + 1 is in the row
            if not (down.any() or up.any()):
                break
            lo = lo - down + up
        hi = lo + 1
        x0, x1 = knots.take(lo), knots.take(hi)
        # knots a subnormal apart: the fraction overflows to inf past the panel's start, which the clip makes
        # the panel's end, as it is; no warning for it
        with np.errstate(over="ignore"):
            w = np.clip((query - x0) / (x1 - x0), 0.0, 1.0)
        out = (1.0 - w) * values.take(lo) + w * values.take(hi)
        return out.reshape(shape)
