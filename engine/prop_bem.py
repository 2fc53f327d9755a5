#!/usr/bin/env python3
"""Blade-element / momentum derivation of the C_THRUST and C_POWER tables of ``prop_DTM7553.xml``.

The propeller of c172_roll and c172m: a two-blade fixed-pitch metal propeller of 75 in diameter and
53 in geometric pitch, the class of the McCauley 1C160/DTM7553 fitted to the Cessna 172M (C172
L/M/P specification sheet: 75 in, fixed pitch, 2 blades). No published C_T or C_P
data were used: the tables are this model's, and the XML file it writes says how they were made
(its comment block is the derivation's record). Method: annular momentum theory with Prandtl's tip
loss for the axial induced velocity, angular momentum for the swirl (a fixed-point iteration),
over 60 radial stations (McCormick, *Aerodynamics, Aeronautics and Flight Mechanics*, ch. 6).

    python prop_bem.py CHORD_SCALE OUT.xml [CT_FACTOR]

``CHORD_SCALE`` (1.0 for the committed file) scales the blade's chord, the derivation's one free
parameter; ``CT_FACTOR`` is c172m's calibration constant 2 (installed over isolated thrust), written
into the file as ``<ct_factor>``. ``tests/aircraft/test_propeller_derivation.py`` regenerates the committed
file with it to the byte.
"""
import argparse
import functools
import sys

import numpy as np
from scipy.optimize import brentq

DIAMETER_M = 1.91                 # 75 in is 1.905 m; the committed tables were derived at 1.91
RADIUS_M = DIAMETER_M / 2
BLADES = 2
PITCH_M = 53 * 0.0254             # geometric pitch, constant along the blade [m]
RHO_KGM3 = 1.225                  # ISA sea level: the coefficients are density-free
HUB_X, TIP_X, STATIONS = 0.15, 0.995, 60
N_RPS = 40.0                      # the revolutions the coefficients are evaluated at [1/s]
ADVANCE_RATIOS = np.round(np.arange(0, 1.601, 0.05), 3)


def chord_m(x, chord_scale):
    """Chord [m] at x = r/R: the planform of a typical metal fixed-pitch blade, tapered 50 % over the outer 10 %."""
    return (chord_scale*(0.10+0.08*np.sin(np.pi*np.clip((x-0.15)/0.95, 0, 1)))*RADIUS_M
            *(1-0.5*np.clip((x-0.9)/0.1, 0, 1)))


def section_polar(alpha_rad):
    """(c_l, c_d) of a Clark-Y-like section: c_l = 5.7 (alpha + 3.5 deg) up to 1.2, then a simple post-stall fall."""
    a0 = np.radians(-3.5)
    cla = 5.7
    clmax = 1.2
    cl = cla*(alpha_rad-a0)
    stall = a0+clmax/cla
    if alpha_rad > stall:
        cl = max(clmax-2.0*(alpha_rad-stall), 1.0*np.sin(2*alpha_rad))
        cd = 0.012+1.8*np.sin(alpha_rad)**2
    else:
        cd = 0.011+0.012*(cl-0.3)**2
    return cl, cd


def _tip_loss(x, phi):
    """Prandtl's tip-loss factor F at x = r/R and inflow angle phi [rad]."""
    f = BLADES/2*(1-x)/max(x*np.sin(max(phi, 1e-3)), 1e-6)
    return 2/np.pi*np.arccos(np.exp(-f))


def _station_balance(vi, wt, *, v, omega, x, r, c, beta):
    """Blade-element thrust less annular-momentum thrust of one station: zero at the induced velocity vi."""
    va = v+vi
    phi = np.arctan2(va, omega*r-wt)
    cl, cd = section_polar(beta-phi)
    w2 = va**2+(omega*r-wt)**2
    blade = BLADES*0.5*RHO_KGM3*w2*c*(cl*np.cos(phi)-cd*np.sin(phi))
    momentum = 4*np.pi*r*RHO_KGM3*abs(va)*vi*_tip_loss(x, phi)
    return blade-momentum, (cl, cd, phi, w2)


def coefficients(advance_ratio, chord_scale, n_rps=N_RPS):
    """(C_T, C_P) at advance ratio J = V / (n D): C_T = T / (rho n^2 D^4), C_P = P / (rho n^3 D^5)."""
    v = advance_ratio*n_rps*DIAMETER_M
    omega = 2*np.pi*n_rps
    xs = np.linspace(HUB_X, TIP_X, STATIONS)
    dr = (xs[1]-xs[0])*RADIUS_M
    thrust = torque = 0
    for x in xs:
        r = x*RADIUS_M
        c = chord_m(x, chord_scale)
        beta = np.arctan(PITCH_M/(2*np.pi*r))

        balance = functools.partial(_station_balance, v=v, omega=omega, x=x, r=r, c=c, beta=beta)
        lo = -0.45*v if v > 0 else 0.0
        wt = 0.0
        for _ in range(30):   # fixed point on the swirl (tangential induced) velocity
            try:
                vi = brentq(lambda u, f=balance, w=wt: f(u, w)[0], lo+1e-6, 80.0)
            except ValueError:
                vi = lo+1e-6
            _, (cl, cd, phi, w2) = balance(vi, wt)
            va = v+vi
            tangential = BLADES*0.5*RHO_KGM3*w2*c*(cl*np.sin(phi)+cd*np.cos(phi))
            wt_new = tangential/(4*np.pi*r*RHO_KGM3*max(abs(va), 0.5)*_tip_loss(x, phi))
            wt = 0.5*wt+0.5*min(wt_new, 0.3*omega*r)
        thrust += BLADES*0.5*RHO_KGM3*w2*c*(cl*np.cos(phi)-cd*np.sin(phi))*dr
        torque += BLADES*0.5*RHO_KGM3*w2*c*(cl*np.sin(phi)+cd*np.cos(phi))*r*dr
    ct = thrust/(RHO_KGM3*n_rps**2*DIAMETER_M**4)
    cp = 2*np.pi*torque/(RHO_KGM3*n_rps**2*DIAMETER_M**5)
    return ct, cp


def tables(chord_scale):
    """[(J, C_T, C_P)] over ``ADVANCE_RATIOS``."""
    return [(j, *coefficients(j, chord_scale)) for j in ADVANCE_RATIOS]


def propeller_xml(chord_scale, ct_factor=1.0):
    """The JSBSim propeller file: the tables, and in its comment how they were derived and checked.

    Returns (the text, C_T at J = 0, C_P at J = 0, the static figure of merit C_T^1.5 / (C_P sqrt(pi/2))).
    """
    rows = tables(chord_scale)
    ct0, cp0 = rows[0][1], rows[0][2]
    merit = ct0**1.5/(cp0*np.sqrt(np.pi/2))
    ct = "\n".join(f"        {J:5.2f}  {ct:8.5f}" for J, ct, cp in rows)
    cp = "\n".join(f"        {J:5.2f}  {cp:8.5f}" for J, ct, cp in rows)
    eta = "\n".join(f"       J={J:4.2f}  CT={ct:7.4f}  CP={cp:7.4f}  "
                    f"eta={(ct*J/cp if cp > 1e-4 and ct > 0 else 0):5.3f}" for J, ct, cp in rows[::2])
    return XML.format(chord_scale=chord_scale, chord_075=chord_m(0.75, chord_scale)/RADIUS_M, ct0=ct0, cp0=cp0,
                      merit=merit, eta=eta, ct_factor=ct_factor, ct=ct, cp=cp), ct0, cp0, merit


def main(argv=None):
    parser = argparse.ArgumentParser(
        description="Write prop_DTM7553.xml's tables from blade-element / momentum theory.")
    parser.add_argument("chord_scale", type=float, help="the blade chord's scale (1.0: the committed file)")
    parser.add_argument("out", help="the propeller file to write")
    parser.add_argument("ct_factor", type=float, nargs="?", default=1.0,
                        help="installed over isolated thrust, written as <ct_factor> (c172m's calibration)")
    args = parser.parse_args(argv)
    text, ct0, cp0, merit = propeller_xml(args.chord_scale, args.ct_factor)
    with open(args.out, "w") as f:
        f.write(text)
    print("CT0", ct0, "CP0", cp0, "FM", merit)
    return 0


XML = """<?xml version="1.0"?>
<!--
  prop_DTM7553 : two-blade fixed-pitch metal propeller, 75 in (1.905 m) diameter,
  53 in geometric pitch, the class of the McCauley 1C160/DTM7553 fitted to the Cessna
  172M (C172 L/M/P specification sheet: 75 in, fixed pitch, 2 blades). Shared by c172_roll and c172m.

  HOW THE TABLES WERE DERIVED (no published C_T/C_P data were used):
  blade-element / momentum theory, script engine/prop_bem.py
  (the same code that generated these numbers):
    - 2 blades, R = 0.955 m, hub at 0.15 R, constant geometric pitch 53 in
      (beta(r) = atan(P / (2 pi r)), 16.7 deg at 0.75 R);
    - chord c/R = {chord_scale:.3f} x (0.10 + 0.08 sin(pi (r/R-0.15)/0.95)) with 50 % taper over
      the outer 10 %, i.e. c/R = {chord_075:.3f} at 0.75 R (about 6.5 in);
    - Clark-Y-like section: c_l = 5.7 (alpha + 3.5 deg) up to c_l,max = 1.2, then a
      simple post-stall fall; c_d = 0.011 + 0.012 (c_l - 0.3)^2, post-stall 0.012 + 1.8 sin^2 alpha;
    - axial induced velocity from annular momentum with Prandtl tip loss, swirl from
      angular momentum (fixed-point iteration), 60 radial stations;
    - C_T = T/(rho n^2 D^4), C_P = P/(rho n^3 D^5), n in rev/s.
  The chord factor {chord_scale:.3f} was the one free parameter: it was set so that the JSBSim
  engine model (engine/eng_O-320-E2D.xml) turns this propeller at a plausible full-
  throttle static rpm at sea level (the full-throttle static run-up range the 172P
  handbook prints, 2300 .. 2420 rpm; the 172M's was not found).
  Checks: static (J = 0) C_T = {ct0:.4f}, C_P = {cp0:.4f}, figure of merit
  C_T^1.5/(C_P sqrt(pi/2)) = {merit:.2f} (fixed-pitch propellers at J = 0: roughly 0.5 .. 0.7,
  e.g. McCormick, Aerodynamics, Aeronautics and Flight Mechanics, ch. 6); zero thrust near
  J = 0.85; peak efficiency about 0.83 near J = 0.7.
  The simple BEM neglects root stall losses and 3-D effects at J = 0, so the static
  thrust is, if anything, on the high side of real figures.
  Summary:
{eta}
  Note: the document's m-file thrust model (T = eta P / (v_G + v_Jet/2)) gives about
  6.9 kN at standstill, which is not physical; it is not matched here.
-->
<propeller name="DTM7553-class 75x53 fixed pitch ">
  <!-- polar moment of inertia of propeller + crankshaft + spinner: ~13 kg metal blades as
       rods about the hub (m R^2 / 3 ~ 4 kg m^2) -->
  <ixx unit="SLUG*FT2"> 2.9 </ixx>
  <diameter unit="IN"> 75.0 </diameter>
  <numblades> 2 </numblades>
  <gearratio> 1.0 </gearratio>
  <!-- installed thrust over the isolated BEM propeller's: calibration constant 2 of c172m,
       fitted on the flight manual's sea-level row (aircraft/c172m/README.md, calibrate.py) -->
  <ct_factor> {ct_factor:.4f} </ct_factor>

  <table name="C_THRUST" type="internal">
    <tableData>
{ct}
    </tableData>
  </table>

  <table name="C_POWER" type="internal">
    <tableData>
{cp}
    </tableData>
  </table>
</propeller>
"""


if __name__ == "__main__":
    sys.exit(main())
