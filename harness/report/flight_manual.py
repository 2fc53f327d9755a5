"""Against the flight manuals: the 172M chart's sea-level row, its wind and grass rules, and every cell of
each aircraft's own take-off sheet (with the 172M sheet's climb, energy and air-segment tables)."""
from harness.io import figures
from harness.reconcile import manual, sheets

MANUAL_ROW = "Against the flight manual: the 172M chart's sea-level row, 2300 lb, short field"
MANUAL_RULES = "Against the flight manual: its wind and grass rules, as factors on the no-wind paved distance"


def add(rep, processes, case_timeout_s, aircraft_root):
    section = manual.build(processes=processes, case_timeout_s=case_timeout_s, aircraft_root=aircraft_root)
    rep.failed += section.failed
    rep.tables[MANUAL_ROW] = section.row
    rep.notes[MANUAL_ROW] = (
        "The JSBSim aircraft lift off and pass 50 ft; the hand methods end at the manual's lift-off speed, 52 KIAS "
        "= 56.4 KCAS by its airspeed calibration: (a) the document's aeroplane and m-file thrust, (b) c172m's polar "
        "and the thrust its propeller produced in that cell. c172m is calibrated on this row's ground rolls, its "
        "totals over 50 ft and the chart's lift-off speed (three constants, aircraft/c172m/README.md). "
        "c172_roll flies the document's polar (C_D0 = 0.10) and c172p is the jsbsim package's model, all three at the "
        "chart's 2300 lb (c172m's and c172_roll's cells are their sheets' sea-level cells below, flown once for both).")
    rep.manual = manual.paragraphs(section)
    add_sheets(rep, processes, case_timeout_s, aircraft_root)
    rep.tables[MANUAL_RULES] = section.rules
    rep.notes[MANUAL_RULES] = (
        "The chart's notes: -10 % per 9 kt of headwind, +10 % per 2 kt of tailwind up to 10 kt, +15 % of the ground "
        "roll on dry grass (Table 2 grass, mu = 0.05, here). Each factor is the distance with the wind or grass over "
        "the one without, at sea level, 15 C, the wind as it blows. A manual's rule is meant to be conservative: a "
        "factor below the manual's for headwind and grass, and above it never, means the rule is on the safe side.")


SHEET_CELLS = "Against each aircraft's own flight manual: every cell of its take-off sheet"
SHEET_ENERGY = "The 172M sheet in energy terms: the excess power its air distance asks, against the climb table's"
SHEET_CLIMB = "c172m's rate of climb against the 172M climb table (standard temperature)"
SHEET_AIR = "c172m's air segment (lift-off to 50 ft) per cell of the 172M sheet, as an energy budget"


def add_sheets(rep, processes, case_timeout_s, aircraft_root):
    section = sheets.build(processes=processes, case_timeout_s=case_timeout_s, aircraft_root=aircraft_root)
    # the manual's sea-level row flies c172m's and c172_roll's sea-level cells: a failed one is listed once
    rep.failed += [f for f in section.failed if f not in rep.failed]
    rep.tables[SHEET_CELLS] = section.cells
    rep.notes[SHEET_CELLS] = (
        "c172m and c172_roll at 2300 lb against the 172M chart (flaps up, lift-off 52 KIAS, 59 KIAS at 50 ft), "
        "c172p at 2400 lb against the 172P chart (flaps 10 deg, 51 and 56 KIAS), each flying its manual's "
        "speeds. c172m's three constants were fitted on the sea-level row of its sheet only; the rows above are "
        "evidence. c172p is the jsbsim package's model as it is: nothing is tuned on it. Its generic pilot "
        "rotates at the manual's lift-off speed to a fixed 8 deg attitude and lifts off about 4-5 kt above the "
        "manual's speed, which lengthens its ground roll. A cell that failed is empty and listed as failed. "
        f"c172_roll, the document's aeroplane, flies the sea-level row only (above it its C_D0 = 0.10 cannot climb "
        f"to 50 ft); the rest of its sheet is one `{sheets.rest_of_sheet_command('c172_roll')}` away.")
    rep.tables[SHEET_CLIMB] = section.climbs
    rep.notes[SHEET_CLIMB] = (
        "Steady climbs at the table's speeds (KIAS through the manual's airspeed calibration), measured from 100 to "
        "650 ft above the runway where the speed is held; the table is taken at the mean height flown. Not fitted.")
    rep.tables[SHEET_ENERGY] = section.energy
    rep.notes[SHEET_ENERGY] = (
        "Excess power (T - D) v / W in ft/min. The chart's air distance (total minus ground roll) asks for the "
        "energy height from 52 KIAS on the runway to 59 KIAS at 50 ft over its length (analytic/energy.py). The "
        "climb table gives it at Vy (rate of climb times 1 + (v/g) dv/dh at constant CAS); c172m's own polar "
        "(out of ground effect, lift = weight) and propeller carry it to the chart's speeds and the cell's "
        "temperature. 'Total the climb table gives' is the chart's ground roll plus the air distance at that "
        "excess power. It has no ground effect: c172m's own air segment, which accelerates in ground effect "
        "before it climbs, is shorter than that estimate.")
    rep.tables[SHEET_AIR] = section.air
    rep.notes[SHEET_AIR] = (
        "Each run's work of thrust (T cos alpha) and drag along the path, lift-off to 50 ft, against the energy "
        "height it gained (harness/sim/air_segment.py): 'energy closure' checks the books. The candidates for "
        "missing physics, each as the part of the air distance it moves at first order (an energy gained elsewhere "
        "takes the segment's mean excess power): c172m's ground effect (the lifting-line law, not the document's "
        "Eq. (10): c172m's README), the Eq. (10) law instead, the induced drag of a lift other than the weight "
        "(the pull-up and the climb angle), and the engine's power from lift-off to 50 ft (the mixture). 'Best "
        "technique' is the shortest air distance any way of flying from the lift-off to the 50 ft speed could "
        "take with c172m's steady climb gradient out of ground effect. 'Thrust to fly the chart's air' is the "
        "uniform change of thrust that would give the chart's air distance; the ground roll the same change "
        "would give is beside it, against a chart whose ground roll c172m already meets.")
    rep.manual += sheets.paragraphs(section)
    rep.figures["manual_sheets"] = (
        "Each aircraft against its own manual's sheet, every cell, against density altitude: ground roll and total "
        "over 50 ft.", figures.manual_sheet_errors(section.cells))

