<?xml version="1.0"?>
<!--
  prop_DTM7553 : two-blade fixed-pitch metal propeller, 75 in (1.905 m) diameter,
  53 in geometric pitch, the class of the McCauley 1C160/DTM7553 fitted to the Cessna
  172M (C172 L/M/P specification sheet: 75 in, fixed pitch, 2 blades). Shared by c172_roll and c172m.

  HOW THE TABLES WERE DERIVED (no published C_T/C_P data were used):
  blade-element / momentum theory, script engine/prop_bem.py
  (the same code that generated these numbers):
    - 2 blades, R = 0.955 m, hub at 0.15 R, constant geometric pitch 53 in
      (beta(r) = atan(P / (2 pi r)), 16.7 deg at 0.75 R);
    - chord c/R = 1.000 x (0.10 + 0.08 sin(pi (r/R-0.15)/0.95)) with 50 % taper over
      the outer 10 %, i.e. c/R = 0.173 at 0.75 R (about 6.5 in);
    - Clark-Y-like section: c_l = 5.7 (alpha + 3.5 deg) up to c_l,max = 1.2, then a
      simple post-stall fall; c_d = 0.011 + 0.012 (c_l - 0.3)^2, post-stall 0.012 + 1.8 sin^2 alpha;
    - axial induced velocity from annular momentum with Prandtl tip loss, swirl from
      angular momentum (fixed-point iteration), 60 radial stations;
    - C_T = T/(rho n^2 D^4), C_P = P/(rho n^3 D^5), n in rev/s.
  The chord factor 1.000 was the one free parameter: it was set so that the JSBSim
  engine model (engine/eng_O-320-E2D.xml) turns this propeller at a plausible full-
  throttle static rpm at sea level (the full-throttle static run-up range the 172P
  handbook prints, 2300 .. 2420 rpm; the 172M's was not found).
  Checks: static (J = 0) C_T = 0.1197, C_P = 0.0526, figure of merit
  C_T^1.5/(C_P sqrt(pi/2)) = 0.63 (fixed-pitch propellers at J = 0: roughly 0.5 .. 0.7,
  e.g. McCormick, Aerodynamics, Aeronautics and Flight Mechanics, ch. 6); zero thrust near
  J = 0.85; peak efficiency about 0.83 near J = 0.7.
  The simple BEM neglects root stall losses and 3-D effects at J = 0, so the static
  thrust is, if anything, on the high side of real figures.
  Summary:
       J=0.00  CT= 0.1197  CP= 0.0526  eta=0.000
       J=0.10  CT= 0.1163  CP= 0.0542  eta=0.215
       J=0.20  CT= 0.1099  CP= 0.0549  eta=0.400
       J=0.30  CT= 0.1003  CP= 0.0545  eta=0.552
       J=0.40  CT= 0.0870  CP= 0.0521  eta=0.668
       J=0.50  CT= 0.0699  CP= 0.0467  eta=0.749
       J=0.60  CT= 0.0512  CP= 0.0384  eta=0.800
       J=0.70  CT= 0.0315  CP= 0.0272  eta=0.810
       J=0.80  CT= 0.0108  CP= 0.0128  eta=0.673
       J=0.90  CT=-0.0109  CP=-0.0051  eta=0.000
       J=1.00  CT=-0.0334  CP=-0.0266  eta=0.000
       J=1.10  CT=-0.0568  CP=-0.0520  eta=0.000
       J=1.20  CT=-0.0809  CP=-0.0814  eta=0.000
       J=1.30  CT=-0.1059  CP=-0.1149  eta=0.000
       J=1.40  CT=-0.1317  CP=-0.1525  eta=0.000
       J=1.50  CT=-0.1583  CP=-0.1945  eta=0.000
       J=1.60  CT=-0.1857  CP=-0.2410  eta=0.000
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
  <ct_factor> 0.8358 </ct_factor>

  <table name="C_THRUST" type="internal">
    <tableData>
         0.00   0.11969
         0.05   0.11831
         0.10   0.11626
         0.15   0.11345
         0.20   0.10988
         0.25   0.10548
         0.30   0.10028
         0.35   0.09412
         0.40   0.08697
         0.45   0.07881
         0.50   0.06991
         0.55   0.06072
         0.60   0.05125
         0.65   0.04151
         0.70   0.03151
         0.75   0.02126
         0.80   0.01078
         0.85   0.00007
         0.90  -0.01087
         0.95  -0.02202
         1.00  -0.03339
         1.05  -0.04497
         1.10  -0.05676
         1.15  -0.06875
         1.20  -0.08094
         1.25  -0.09334
         1.30  -0.10593
         1.35  -0.11873
         1.40  -0.13173
         1.45  -0.14493
         1.50  -0.15833
         1.55  -0.17192
         1.60  -0.18572
    </tableData>
  </table>

  <table name="C_POWER" type="internal">
    <tableData>
         0.00   0.05260
         0.05   0.05353
         0.10   0.05418
         0.15   0.05469
         0.20   0.05491
         0.25   0.05494
         0.30   0.05455
         0.35   0.05366
         0.40   0.05211
         0.45   0.04975
         0.50   0.04666
         0.55   0.04290
         0.60   0.03843
         0.65   0.03323
         0.70   0.02724
         0.75   0.02044
         0.80   0.01281
         0.85   0.00431
         0.90  -0.00509
         0.95  -0.01540
         1.00  -0.02664
         1.05  -0.03885
         1.10  -0.05203
         1.15  -0.06621
         1.20  -0.08139
         1.25  -0.09760
         1.30  -0.11486
         1.35  -0.13316
         1.40  -0.15254
         1.45  -0.17300
         1.50  -0.19454
         1.55  -0.21720
         1.60  -0.24097
    </tableData>
  </table>
</propeller>
