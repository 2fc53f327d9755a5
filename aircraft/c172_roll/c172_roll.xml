<?xml version="1.0"?>
<!--
  c172_roll : Cessna 172M-class aircraft written for the take-off validation harness.

  Purpose: a JSBSim model whose ground-roll forces are, by construction, those of the
  worked example (section 11 and appendix m-file fsG.m) of the lecture note
  "Berechnung der Rollstrecke beim Start konventioneller Flugzeuge" (the project's
  reference document, German lecture notes):
      C_L = C_L0 + 2 pi alpha_wing,     C_D = C_D0 + phi(h/b) C_L^2 / (pi e Lambda),
      phi = (16 h/b)^2 / (1 + (16 h/b)^2)          (document Eq. 10)
  with C_L0 = 0.2, C_D0 = 0.10, e = 0.74, Lambda = b^2/S, h = 1.8 m, alpha_wing = 5 deg
  on the gear, m = 1043 kg, S = 16.3 m^2, b = 10.97 m, mu = 0.02.

  Written from the physics for this project; no part is taken from the JSBSim
  stock aircraft. See README.md in this folder for the property table and the
  derivations.

  One airframe, two aircraft: this folder's metrics, mass_balance, gear, slope,
  propulsion and polar files, the engine and propeller in the JSBSim root's engine/
  and the pilot in systems/takeoff_pilot.xml are shared with aircraft/c172m, the real
  Cessna 172M. This file gives only what makes it the document's aeroplane: the
  polar's numbers and the take-off technique of the m-file.

  Frames: JSBSim structural frame, inches; x positive aft of the datum (datum = front
  face of the firewall, as in the C172 POH weight-and-balance data), y positive right,
  z positive up, z = 0 at the bottom of the uncompressed main-wheel tyres.
-->
<fdm_config name="c172_roll" version="2.0" release="ALPHA"
    xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
    xsi:noNamespaceSchemaLocation="http://jsbsim.sourceforge.net/JSBSim.xsd">

  <fileheader>
    <author>take-off validation harness project</author>
    <filecreationdate>2026-12-13</filecreationdate>
    <version>1.0</version>
    <description>Cessna 172M-class aircraft at MTOW for take-off ground-roll validation</description>
    <reference refID="DOC" author="(lecture note)" title="Berechnung der Rollstrecke beim Start konventioneller Flugzeuge, section 11 and appendix m-file fsG.m" date="n/a"/>
    <reference refID="SPEC" author="Cessna Aircraft Co. (as tabulated in a public C172 L/M/P specification sheet)" title="Cessna 172 L/M/P performance specifications: C172M std. empty weight 1387 lb, MTOW 2300 lb, usable fuel 38 US gal (std tanks), O-320-E2D 150 BHP at 2700 rpm, McCauley 1C160/DTM7553 fixed-pitch 2-blade 75 in propeller, propeller ground clearance 11.75 in, baggage 120 lb" date="1976"/>
    <reference refID="AC120-27" author="FAA" title="Advisory Circular 120-27E, Aircraft Weight and Balance Control: standard average adult passenger weight 190 lb (summer, incl. personal items)" date="2005"/>
    <reference refID="ROSKAM-I" author="J. Roskam" title="Airplane Flight Dynamics and Automatic Flight Controls, Part I, Appendix B (light single-engine airplane data, 'Airplane A')" date="1995"/>
    <reference refID="ROSKAM-V" author="J. Roskam" title="Airplane Design Part V, ch. 10: non-dimensional radii of gyration for single-engine propeller airplanes (Rx ~ 0.25, Ry ~ 0.38, Rz ~ 0.39)" date="1985"/>
  </fileheader>

  <metrics file="metrics"/>
  <mass_balance file="mass_balance"/>
  <ground_reactions file="gear"/>
  <external_reactions file="slope"/>
  <propulsion file="propulsion"/>

  <!-- the take-off pilot with the m-file's technique: the roll at alpha = 5 deg, rotation at
       v_R = 28.6 m/s CAS by +5 deg in 1.5 s, climb-out at v_2 = 31.3 m/s CAS -->
  <!-- Lycoming's temperature correction of the engine's power (see the file) -->
  <system file="o320_temperature"/>

  <system file="takeoff_pilot">
    <property value="55.594">  ap/pilot/vr-kcas </property>             <!-- DOC: v_R = 28.6 m/s CAS (28.6/0.514444 kt) -->
    <property value="60.842">  ap/pilot/vcas-cmd-kts </property>        <!-- DOC: v_2 = 31.3 m/s CAS -->
    <property value="5.0">     ap/pilot/alpha-wing-roll-deg </property> <!-- DOC: alpha = 5 deg on the gear -->
    <property value="5.0">     ap/pilot/rotate-deg </property>
    <property value="3.333333"> ap/pilot/rotate-rate-degps </property>
  </system>

  <!-- the document's polar (m-file fsG.m) in the shared form of polar.xml -->
  <aerodynamics file="polar">
    <property value="0.2">     aero/polar/cl0 </property>              <!-- DOC: C_L0 (profile catalogue, NACA 2412) -->
    <property value="6.283185307"> aero/polar/cla-per-rad </property>  <!-- DOC: dC_L/dalpha = 2 pi -->
    <property value="0.10">    aero/polar/cd0 </property>              <!-- DOC: C_D0 (estimate) -->
    <property value="0.74">    aero/polar/oswald-e </property>         <!-- DOC: e (measured) -->
    <property value="1.576">   aero/polar/clmax </property>            <!-- 2 g (m/S)/(rho vS^2), vS = 25.5 m/s, m = 1043 kg -->
    <property value="2.516">   aero/polar/incidence-deg </property>    <!-- wing incidence i_w: alpha_wing = alpha_body + i_w; tuned so alpha_wing = 5.00 deg in the roll (5.06 deg standing, engine off) -->
    <property value="0">       aero/polar/ground-effect-law </property>   <!-- DOC: Eq. (10) -->
  </aerodynamics>

</fdm_config>
