"""ICAO standard atmosphere (troposphere) with a non-standard temperature.

Constants are those of ICAO Doc 7488/3, *Manual of the ICAO Standard Atmosphere*
(1993), Table A: p0 = 101 325 Pa, T0 = 288.15 K, lapse rate 6.5 K/km,
R = 287.052 87 J/(kg K), g0 = 9.806 65 m/s^2. Only the troposphere is needed for
aerodrome elevations; heights outside [-610 m, 11 000 m] are refused.
"""
import numpy as np
from numpy.typing import ArrayLike

from analytic._types import FloatArray, FloatOrArray
from analytic.validation import require_finite, require_in_range, require_positive

P_SL_PA = 101_325.0
T_SL_K = 288.15
RHO_SL_KGM3 = 1.225
LAPSE_RATE_K_PER_M = 0.0065
R_AIR_JPKGK = 287.05287
G0_MPS2 = 9.80665
ZERO_CELSIUS_K = 273.15

_EXPONENT = G0_MPS2 / (R_AIR_JPKGK * LAPSE_RATE_K_PER_M)  # 5.2559
_H_MIN_M, _H_MAX_M = -610.0, 11_000.0


def isa_temperature_c(pressure_altitude_m: ArrayLike) -> FloatOrArray:
    """ISA temperature [degC] at a pressure altitude [m] (troposphere)."""
    h = require_in_range("pressure_altitude_m", pressure_altitude_m, _H_MIN_M, _H_MAX_M)
    return T_SL_K - LAPSE_RATE_K_PER_M * h - ZERO_CELSIUS_K


def pressure_pa(pressure_altitude_m: ArrayLike) -> FloatOrArray:
    """Static pressure [Pa] at a pressure altitude [m]; ICAO Doc 7488 eq. for the troposphere."""
    h = require_in_range("pressure_altitude_m", pressure_altitude_m, _H_MIN_M, _H_MAX_M)
    return P_SL_PA * (1.0 - LAPSE_RATE_K_PER_M * h / T_SL_K) ** _EXPONENT


def density_kgm3(pressure_altitude_m: ArrayLike = 0.0, oat_c: ArrayLike | None = None) -> FloatOrArray:
    """Air density [kg/m^3] from pressure altitude [m] and outside air temperature [degC].

    rho = p(H) / (R T), the ideal gas law with the ISA pressure at the pressure
    altitude and the actual temperature; ``oat_c=None`` means ISA temperature.
    """
    t_c = isa_temperature_c(pressure_altitude_m) if oat_c is None else require_finite("oat_c", oat_c)
    t_k = require_positive("oat_c (as kelvin)", t_c + ZERO_CELSIUS_K)
    return pressure_pa(pressure_altitude_m) / (R_AIR_JPKGK * t_k)


def density_altitude_m(rho_kgm3: ArrayLike) -> FloatOrArray:
    """Density altitude [m]: the ISA height whose density is ``rho_kgm3``.

    Inverts rho/rho0 = (T/T0)^(g0/(R L) - 1) of the ISA troposphere.
    """
    rho = require_positive("rho_kgm3", rho_kgm3)
    sigma = rho / RHO_SL_KGM3
    return T_SL_K / LAPSE_RATE_K_PER_M * (1.0 - sigma ** (1.0 / (_EXPONENT - 1.0)))


def isa_density_kgm3(density_altitude_m: ArrayLike) -> FloatOrArray:
    """ISA density [kg/m^3] at a height [m]: the density a density altitude stands for."""
    return density_kgm3(density_altitude_m)


def pressure_altitude_for_density_m(density_altitude_m: ArrayLike, oat_c: ArrayLike | None = None) -> FloatArray:
    """The pressure altitude [m] at which air of ``oat_c`` has the density of ``density_altitude_m``.

    Closed form: the ideal gas gives the pressure p = rho R T of that density at that
    temperature, and the ICAO pressure-height relation of ``pressure_pa`` inverts to
    H = T0/L (1 - (p/p0)^(1/n)), n = g0/(R L). ``oat_c=None`` means the ISA temperature of
    the density altitude, where the pressure altitude equals it.
    """
    da = require_in_range("density_altitude_m", density_altitude_m, _H_MIN_M, _H_MAX_M)
    if oat_c is None:
        return np.asarray(da, dtype=float)
    t_k = require_positive("oat_c (as kelvin)", require_finite("oat_c", oat_c) + ZERO_CELSIUS_K)
    p = isa_density_kgm3(da) * R_AIR_JPKGK * t_k
    h = T_SL_K / LAPSE_RATE_K_PER_M * (1.0 - (p / P_SL_PA) ** (1.0 / _EXPONENT))
    return require_in_range("pressure_altitude_m (from density_altitude_m and oat_c)", h, _H_MIN_M, _H_MAX_M)


def tas_from_cas_mps(v_cas_mps: ArrayLike, rho_kgm3: ArrayLike) -> FloatOrArray:
    """True airspeed [m/s] for a calibrated airspeed [m/s] at density ``rho_kgm3``.

    Incompressible: CAS is taken equal to EAS, so TAS = CAS sqrt(rho0 / rho).
    At take-off speeds (Mach < 0.1) the compressibility correction CAS -> EAS is
    below 0.05 % at aerodrome pressure altitudes, well inside what the hand methods
    resolve. At rho = 1.225 kg/m^3 TAS equals CAS, as the document assumes.
    """
    v = require_positive("v_lof_mps", v_cas_mps)
    rho = require_positive("rho_kgm3", rho_kgm3)
    return v * np.sqrt(RHO_SL_KGM3 / rho)


def pressure_altitude_from_qnh_m(field_elevation_m: ArrayLike, qnh_pa: ArrayLike) -> FloatOrArray:
    """The pressure altitude [m] of a field from its elevation [m] and the QNH [Pa].

    QNH is the pressure that the ISA troposphere would have at sea level for an altimeter set to it to read the
    field's elevation on the ground (ICAO Doc 8168, altimeter setting): the field's static pressure is the ISA
    law's at the elevation scaled by QNH / p_0, and its pressure altitude the ISA altitude of that pressure,
    h_p = (T_0 / L) (1 - (p / p_0)^(R L / g)).
    """
    qnh = require_in_range("qnh_pa", qnh_pa, 85_000.0, 110_000.0)
    p_field = np.asarray(pressure_pa(field_elevation_m)) * qnh / P_SL_PA
    return T_SL_K / LAPSE_RATE_K_PER_M * (1.0 - (p_field / P_SL_PA) ** (1.0 / _EXPONENT))
