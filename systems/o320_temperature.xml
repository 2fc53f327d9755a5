<?xml version="1.0"?>
<!--
  o320_temperature : Lycoming's temperature correction of full-throttle power, applied to
  JSBSim's piston engine model (engine/eng_O-320-E2D.xml). Shared by c172_roll and c172m.

  Why: JSBSim's piston model makes its power from the mass of air the cylinders draw,
  MAP / (R T_ambient), so at constant pressure altitude its power falls with 1/T and,
  with the friction on top, by 8.5-9 % for +20 K (measured with this project's c172m).
  Lycoming's power charts correct for a non-standard intake temperature with
      hp = hp_standard x sqrt(T_std / T)          (absolute temperatures; about 1 % per
                                                   10 F, Lycoming operator's manuals)
  i.e. 3.3 % for +20 K: the charge is warmed in the induction system either way, so it
  feels the outside temperature less than 1/T says.

  How: the engine's indicated power is fuel flow / ISFC (FGPiston), and the fuel flow
  follows the air mass, MAP/T. Writing ISFC = ISFC_std x sqrt(T_std/T) each step turns
  the 1/T of the air mass into Lycoming's 1/sqrt(T) without touching the fuel-air ratio,
  so the mixture, the leaning and the altitude lapse (JSBSim's own, checked against
  Gagg-Ferrar in tests/aircraft/test_engine.py) stay as they are. T_std is the ISA temperature at
  the pressure altitude the engine is at; on a standard day the factor is exactly 1.
  The correction acts on indicated power; the friction is not scaled, so the brake power
  moves by about 1.13 x the square root (the test measures it).
-->
<system name="o320_temperature">
  <channel name="Lycoming temperature correction">
    <fcs_function name="propulsion/o320/t-std-R">
      <description>ISA temperature at the pressure altitude: 518.67 R - 3.56616e-3 R/ft x h_p (ICAO Doc 7488)</description>
      <function>
        <difference>
          <value>518.67</value>
          <product> <value>0.00356616</value> <property>atmosphere/pressure-altitude</property> </product>
        </difference>
      </function>
    </fcs_function>
    <fcs_function name="propulsion/o320/temperature-factor">
      <description>sqrt(T_std / T)</description>
      <function>
        <pow>
          <quotient> <property>propulsion/o320/t-std-R</property> <property>atmosphere/T-R</property> </quotient>
          <value>0.5</value>
        </pow>
      </function>
    </fcs_function>
    <fcs_function name="propulsion/o320/bsfc-lbs_hphr">
      <function>
        <product>
          <property>propulsion/o320/bsfc-std-lbs_hphr</property>
          <property>propulsion/o320/temperature-factor</property>
        </product>
      </function>
      <output>propulsion/engine/bsfc-lbs_hphr</output>
    </fcs_function>
  </channel>
</system>
