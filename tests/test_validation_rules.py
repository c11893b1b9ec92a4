"""The estimation rules of the fleet validation (issue 16, item 3): each rule's
value for a constructed row."""

from __future__ import annotations

import numpy as np
import pytest
from numpy.testing import assert_allclose

from drivetrain import library
from drivetrain.exceptions import ParameterError, RangeWarning
from drivetrain.schemas.fleet import FleetRules, parse_fleet
from drivetrain.units import RPM
from drivetrain.workflows.validation import VARIANTS, fleet_arrays, normalized_curve

TEXT = library.text("fleets", "eurosegment_cars")


def _one_row(**cells):
    """The table's header and its first data row, with `cells` (column → text)
    replaced: a constructed car."""
    import csv
    import io

    lines = [ln for ln in TEXT.splitlines() if not ln.startswith("#")]
    header = next(csv.reader([lines[0]]))
    row = next(csv.reader([lines[1]]))
    for col, val in cells.items():
        row[header.index(col)] = val
    out = io.StringIO()
    csv.writer(out, lineterminator="\n").writerows([header, row])
    return out.getvalue()


ROW = _one_row(**{"Fuel Engine-Max power": "100", "Fuel Engine-Max power RPM": "6000",
                  "Fuel Engine-Max torque": "250", "Fuel Engine-Max torque RPM": "2000"})


def _engine_torque(args, j, omega):
    """Engine torque of row j at real engine speed omega: s f(k omega) k."""
    k, s = args["k"][j], args["torque_scale"][j]
    return s * k * np.asarray(args["torque_curve"](k * np.asarray(omega)))


@pytest.mark.parametrize("anchor", ["both_peaks", "power_peak"])
def test_acceleration_anchor(anchor):
    rules = FleetRules(acceleration_anchor=anchor)
    car = parse_fleet(ROW, "one.csv", rules).cars[0]
    args = fleet_arrays([car], rules, {"base": VARIANTS["base"],
                                       "curve_shape": VARIANTS["curve_shape"]})
    w = np.linspace(0.15, 1.2, 20001) * car.max_power_speed
    t_max = car.max_torque                      # 250 N·m
    p_max = car.max_power                       # 100 kW at 6000 rpm
    base, other = (0, 1)
    for j, through_both in ((base, anchor == "both_peaks"),
                            (other, anchor != "both_peaks")):
        torque = _engine_torque(args, j, w)
        p = torque * w
        # the power peak of the shape is always the car's P_max
        assert_allclose(p.max(), p_max, rtol=1e-4)
        if through_both:
            assert_allclose(torque.max(), t_max, rtol=1e-6)
        else:
            # the shape's own torque (1.2 T_P) at the power-peak speed
            tp = p_max / car.max_power_speed
            assert_allclose(_engine_torque(args, j, car.max_power_speed), tp, rtol=1e-9)
            assert not np.isclose(torque.max(), t_max, rtol=1e-3)


def test_acceleration_anchor_rejects_unknown():
    with pytest.raises(ParameterError, match="acceleration_anchor"):
        FleetRules(acceleration_anchor="torque")


def test_assumptions_state_the_anchor():
    text = " ".join(FleetRules().assumptions())
    assert "both catalogue peaks" in text
    assert "through the power peak (Pmax" in " ".join(
        FleetRules(acceleration_anchor="power_peak").assumptions())


def test_normalized_curve_is_one_at_the_reference():
    c = normalized_curve()
    assert_allclose(c(500.0), 1.0)


def test_dct_shift_time_rule():
    """A two-shaft automatic is a DCT and loses half of a 0.1 s handover plus
    half of a 0.2 s inertia phase at half engine torque; a manual loses 0.5 s."""
    gb = "Transmission  / Gear ratio-Gear Box Ratios"
    dct = _one_row(**{gb: "[3.77- 2.37- 1.58- 1.11- 1.14- 0.94- 0.78]",
                      "General Specifications-Transmission": "automatic"})
    man = _one_row(**{gb: "[3.77- 2.37- 1.58- 1.11- 0.94- 0.78]",
                      "General Specifications-Transmission": "manual"})
    rules = FleetRules()
    cars = [parse_fleet(t, "one.csv").cars[0] for t in (dct, man)]
    assert [c.kind for c in cars] == ["dct", "manual"]
    args = fleet_arrays(cars, rules, VARIANTS)
    st = args["shift_time"].reshape(len(VARIANTS), 2)
    handover, inertia_phase, torque_cut = 0.1, 0.2, 0.5
    assert_allclose(st[0], [0.5 * handover + torque_cut * inertia_phase, 0.5])
    names = list(VARIANTS)
    assert_allclose(st[names.index("shift_time_x1.5")], 1.5 * st[0])


def _aspiration(**cells):
    return parse_fleet(_one_row(**cells), "one.csv").cars[0]


def test_aspiration_from_the_column_else_by_rule():
    """'Turbo' column wins; empty: diesel turbo, petrol naturally aspirated
    when ω(Tmax) ≥ 0.55 ω(Pmax)."""
    turbo, fuel = "Fuel Engine-Turbo", "Drive-Fuel"
    wt, wp = "Fuel Engine-Max torque RPM", "Fuel Engine-Max power RPM"
    assert _aspiration(**{turbo: "no"}).turbo is False
    assert _aspiration(**{turbo: "yes", wt: "4500", wp: "6000"}).turbo is True
    late = _aspiration(**{turbo: "", fuel: "petrol", wt: "3400", wp: "6000"})
    early = _aspiration(**{turbo: "", fuel: "petrol", wt: "3200", wp: "6000"})
    diesel = _aspiration(**{turbo: "", fuel: "diesel", wt: "3300", wp: "4000"})
    assert (late.turbo, early.turbo, diesel.turbo) == (False, True, True)
    assert late.estimates["turbo_by_rule"] is False
    with pytest.warns(RangeWarning, match="Fuel Engine-Turbo = 'maybe'"):
        table = parse_fleet(_one_row(**{turbo: "maybe"}) + _one_row().split("\n", 1)[1],
                            "two.csv")
    assert len(table.cars) == 1 and len(table.skipped) == 1


def test_na_rows_run_on_the_na_shape_turbo_rows_unchanged():
    """In the one curve each row's normalized speeds lie on its own shape:
    an NA row's torque is NA_FULL_LOAD_SHAPE, a turbo row's FULL_LOAD_SHAPE
    (so switching the NA shape off changes no turbocharged row)."""
    from drivetrain.workflows.validation import (
        FULL_LOAD_SHAPE,
        NA_FULL_LOAD_SHAPE,
        combined_curve,
    )

    na = _aspiration(**{"Fuel Engine-Turbo": "no"})
    tc = _aspiration(**{"Fuel Engine-Turbo": "yes"})
    rules = FleetRules(acceleration_anchor="power_peak")
    args = fleet_arrays([na, tc], rules, {"base": VARIANTS["base"]})
    assert list(args["natural"]) == [True, False]
    for j, (car, shape) in enumerate(((na, NA_FULL_LOAD_SHAPE), (tc, FULL_LOAD_SHAPE))):
        x = np.linspace(0.12, 1.3, 301)
        got = _engine_torque(args, j, x * car.max_power_speed)
        tp = car.max_power / car.max_power_speed
        want = tp * np.asarray(normalized_curve(shape, 1.0)(x))
        assert_allclose(got, want, rtol=1e-12)
    c = combined_curve()
    assert c(1.3 * 500.0) == c(1.5 * 500.0)          # end value held into the gap
    off = fleet_arrays([na, tc], FleetRules(full_load_shape_by_aspiration=False,
                                            acceleration_anchor="power_peak"),
                       {"base": VARIANTS["base"]})
    assert not off["natural"].any()
    assert_allclose(off["k"][1], args["k"][1], rtol=0)
    assert not np.isclose(off["k"][0], args["k"][0])


def _agg(manual=(3.0, -1.0, 5.0), automatic=(6.0, 0.0, 9.0), top=2.5):
    """A constructed aggregate: (MAPE, bias, power-law MAPE) per group [%]."""
    def block(m, b, p, t=top):
        return {"cars": 1, "time_0_100": {"n": 1, "mape_pct": m, "bias_pct": b},
                "power_law": {"n": 1, "mape_pct": p},
                "top_speed": {"n": 1, "mape_pct": t, "bias_pct": 0.0}}
    man, aut = block(*manual), block(*automatic)
    return {"all": block(4.0, -0.5, 7.0), "transmission": {"manual": man,
                                                          "automatic": aut},
            "kind": {"manual": man, "converter": aut}, "drive": {"fwd": man},
            "fuel": {"petrol": aut}}


def test_targets_met_and_missed_on_a_constructed_aggregate():
    from drivetrain.workflows.validation import targets

    got = {(t["split"], t["group"], t["quantity"]): t for t in targets(_agg())}
    man = ("kind", "manual")
    assert got[(*man, "0–100 MAPE %")]["met"] is True             # 3 <= 4
    assert got[(*man, "0–100 |bias| %")]["value"] == 1.0          # |-1|
    assert got[("transmission", "automatic", "0–100 MAPE %")]["met"] is False
    assert got[("all", "all", "top speed MAPE %")]["met"] is True
    margin = "power law MAPE − model MAPE (points)"
    assert got[(*man, margin)]["value"] == pytest.approx(2.0)
    assert got[("fuel", "petrol", margin)]["met"] is True         # 9 - 6 = 3
    worse = {(t["split"], t["group"], t["quantity"]): t
             for t in targets(_agg(manual=(4.5, 2.0, 5.0), top=3.5))}
    assert worse[(*man, "0–100 MAPE %")]["met"] is False
    assert worse[(*man, "0–100 |bias| %")]["met"] is False
    assert worse[(*man, margin)]["met"] is False                   # 0.5 < 1.5
    assert worse[("all", "all", "top speed MAPE %")]["met"] is False
    absent = targets({**_agg(), "transmission": {"manual": _agg()["kind"]["manual"]}})
    auto = next(t for t in absent if t["group"] == "automatic")
    assert auto["met"] is None and auto["value"] is None


def test_chosen_on_table_states_the_current_values():
    rules = FleetRules(shift_times={"manual": 0.7, "converter": 0.0, "dct": 0.2,
                                    "cvt": 0.0}, area_fill=0.8)
    text = " ".join(rules.chosen_on_table())
    assert "manual shift time 0.7 s" in text and "DCT shift time 0.2 s" in text
    assert "0.8 × width × height" in text


# --- the physics rules of the accuracy round (issue 16): each on constructed rows

P_MAX, WP = "Fuel Engine-Max power", "Fuel Engine-Max power RPM"
TRANS = "General Specifications-Transmission"


def _car(**cells):
    return parse_fleet(_one_row(**cells), "one.csv").cars[0]


def test_rolling_resistance_rises_with_the_square_of_speed():
    rules = FleetRules()
    f0, f2 = rules.rolling_resistance_coefficient, rules.rolling_resistance_speed_coefficient
    v = np.array([0.0, 100 / 3.6, 200 / 3.6])
    assert_allclose(rules.rolling_resistance(v), [f0, f0 + f2, f0 + 4 * f2])
    assert rules.rolling_resistance(50 / 3.6) > f0
    flat = FleetRules(rolling_resistance_speed_coefficient=0.0)
    assert_allclose(flat.rolling_resistance(v), f0)


def test_speed_term_of_rolling_resistance_is_carried_beside_the_drag():
    """The batch's road load f0 m g + c v² equals m g f_R(v) + ½ρ C_d A v² of
    the car; the C_d variants scale the drag only, not the tyre term."""
    from drivetrain.constants import AIR_DENSITY, STANDARD_GRAVITY

    rules = FleetRules()
    car = _row_car()
    args = fleet_arrays([car], rules, {"base": VARIANTS["base"],
                                       "cd_plus_10": VARIANTS["cd_plus_10"]})
    cd = rules.drag_coefficients[car.body]
    drag = 0.5 * AIR_DENSITY * cd * rules.area_fill * car.frontal_area
    m = car.test_mass
    for v in (10.0, 30.0, 60.0):
        batch = (args["rolling_resistance_coefficient"] * m * STANDARD_GRAVITY
                 + args["aerodynamic_coefficient"][0] * v * v)
        want = m * STANDARD_GRAVITY * rules.rolling_resistance(v) + drag * v * v
        assert_allclose(batch, want, rtol=1e-12)
    assert_allclose(args["aerodynamic_coefficient"][1] - args["aerodynamic_coefficient"][0],
                    0.1 * drag, rtol=1e-12)


def _row_car():
    return parse_fleet(ROW, "one.csv").cars[0]


def test_speed_term_lowers_the_top_speed_only_a_little_at_low_speed():
    """The v² term of f_R costs top speed (high v) and little 0–100 km/h time."""
    from drivetrain.schemas.fleet import FleetTable
    from drivetrain.workflows.validation import FleetValidation

    car = _car(**{TRANS: "manual"})
    table = FleetTable("one.csv", (car,))
    flat = FleetValidation(table, FleetRules(
        rolling_resistance_speed_coefficient=0.0)).predictions()
    speed = FleetValidation(table, FleetRules(
        rolling_resistance_speed_coefficient=0.004)).predictions()
    dv = speed[1][0] / flat[1][0] - 1
    dt = speed[0]["base"][0] / flat[0]["base"][0] - 1
    assert dv < -0.005                    # slower at the top
    assert 0 < dt < abs(dv)               # a smaller share of the 0–100 km/h run


def test_performance_tyres_by_power_to_weight():
    rules = FleetRules()
    low = _car(**{P_MAX: "100", WP: "6000"})
    high = _car(**{P_MAX: "300", WP: "6000"})
    assert low.max_power / low.test_mass < rules.performance_tyre_power_to_mass
    assert high.max_power / high.test_mass >= rules.performance_tyre_power_to_mass
    args = fleet_arrays([low, high], rules, {"base": VARIANTS["base"]})
    assert_allclose(args["adhesion_coefficient"],
                    [rules.adhesion_coefficient, rules.performance_tyre_adhesion])
    # the threshold itself counts as a performance car
    edge = rules.performance_tyre_power_to_mass * 1000.0
    assert rules.adhesion_coefficients(edge, 1000.0) == rules.performance_tyre_adhesion
    off = FleetRules(performance_tyre_power_to_mass=float("inf"))
    assert_allclose(fleet_arrays([low, high], off, {"base": VARIANTS["base"]})
                    ["adhesion_coefficient"], rules.adhesion_coefficient)


def test_performance_tyres_shorten_an_adhesion_limited_launch():
    """A 300 kW rear-driven car is grip-limited at launch: more μ is faster;
    a 60 kW car is engine-limited: the rule does not touch it."""
    from drivetrain.schemas.fleet import FleetTable
    from drivetrain.workflows.validation import FleetValidation

    drive, trans = "Drive-Wheel drive", TRANS
    strong = _car(**{P_MAX: "300", WP: "6000", drive: "rear", trans: "manual",
                     "Fuel Engine-Max torque": "500"})
    weak = _car(**{P_MAX: "60", WP: "6000", drive: "rear", trans: "manual",
                   "Fuel Engine-Max torque": "120"})
    table = FleetTable("two.csv", (strong, weak))
    touring = FleetRules(performance_tyre_power_to_mass=float("inf"))
    t_tour = FleetValidation(table, touring).predictions()[0]["base"]
    t_uhp = FleetValidation(table, FleetRules()).predictions()[0]["base"]
    assert t_uhp[0] < 0.97 * t_tour[0]
    assert t_uhp[1] == t_tour[1]


def test_converter_stall_speed_rule():
    """K is sized so that the stall speed is 2300 rpm whatever the rated
    speed; held below 0.8 × the speed limit of a low-revving engine; None:
    the older fraction of ω(Pmax)."""
    rules = FleetRules()
    na = _car(**{"Fuel Engine-Turbo": "no", WP: "6500", "Fuel Engine-Max torque RPM":
                 "4000"})
    low = _car(**{"Drive-Fuel": "diesel", WP: "2000",
                  "Fuel Engine-Max torque RPM": "1500"})
    assert na.kind == low.kind == "converter"
    args = fleet_arrays([na, low], rules, {"base": VARIANTS["base"]})
    stall = args["converter"]["stall_speed"] / args["k"] / RPM
    w_max = rules.max_speed_over_power_speed["diesel"] * 2000.0
    assert_allclose(stall, [2300.0, 0.8 * w_max], rtol=1e-12)
    old = FleetRules(converter_stall_speed_rpm=None)
    args = fleet_arrays([na], old, {"base": VARIANTS["base"]})
    assert_allclose(args["converter"]["stall_speed"] / args["k"],
                    old.converter_stall_speed_over_power_speed * na.max_power_speed)


def test_a_lower_stall_speed_launches_a_converter_car_later():
    """Less engine speed at stall: less torque through the converter, a
    slower 0–100 km/h (the naturally aspirated engine's torque rises with
    speed)."""
    from drivetrain.schemas.fleet import FleetTable
    from drivetrain.workflows.validation import FleetValidation

    na = _car(**{"Fuel Engine-Turbo": "no", WP: "6500",
                 "Fuel Engine-Max torque RPM": "4000"})
    table = FleetTable("one.csv", (na,))
    t = [FleetValidation(table, FleetRules(converter_stall_speed_rpm=rpm))
         .predictions()[0]["base"][0] for rpm in (2000.0, 2900.0)]
    assert t[0] > t[1]


@pytest.mark.parametrize("name, value", [
    ("rolling_resistance_speed_coefficient", -0.001),
    ("rolling_resistance_coefficient", 0.5),
    ("performance_tyre_adhesion", 0.0),
    ("performance_tyre_power_to_mass", -1.0),
    ("converter_stall_speed_rpm", 100.0),
])
def test_rules_reject_values_out_of_range(name, value):
    with pytest.raises(ParameterError, match=name) as exc:
        FleetRules(**{name: value})
    assert "\n" not in str(exc.value) and exc.value.field == name


def test_new_rules_are_stated_and_the_picked_ones_marked():
    rules = FleetRules()
    text = " ".join(rules.assumptions())
    assert "(v / 100 km/h)²" in text and "1.15" in text and "2300 rpm" in text
    assert "Eqs. (4.19)–(4.20)" in text
    chosen = " ".join(rules.chosen_on_table())
    assert "performance tyres from 150 W/kg" in chosen
    assert "0.0015 × (v / 100 km/h)²" in chosen and "2300 rpm" in chosen


def test_two_fold_check_reports_top_speed_of_each_half():
    from drivetrain.workflows.validation import cross_validate

    rng = np.random.default_rng(1)
    n = 12
    pub = rng.uniform(6, 14, n)
    v_pub = rng.uniform(40, 70, n)
    v_pred = v_pub * 1.02
    scored = np.ones(n, dtype=bool)
    scored[0] = False
    v_pred[0] = 2 * v_pub[0]                      # a limited row: not scored
    cv = cross_validate(rng.uniform(5, 20, n), pub, pub * 1.05, seed=3,
                        top_speed=(v_pred, v_pub, scored))
    assert len(cv["folds"]) == 2
    for f in cv["folds"]:
        assert_allclose(f["model_mape_pct"], 5.0)
        assert_allclose(f["model_top_speed_mape_pct"], 2.0)


def test_load_following_awd_split_reaches_mu_w():
    """The 'load_following' split puts the torque where the dynamic axle
    loads are, so both axles reach μ together: F_T = μ m g (Eqs. (4.19)–
    (4.20) with Problem 4.6's split); never less grip than the fixed split."""
    from drivetrain.axle_loads import max_tractive_force
    from drivetrain.constants import STANDARD_GRAVITY
    from drivetrain.workflows.validation import awd_torque_shares

    rules = FleetRules(awd_torque_split="load_following")
    car = _car(**{"Drive-Wheel drive": "front+rear", P_MAX: "300"})
    args = fleet_arrays([car], rules, {"base": VARIANTS["base"]})
    s = awd_torque_shares(rules, args)[0]
    mu, bl, hl = (args[k][0] for k in ("adhesion_coefficient", "front_weight_fraction",
                                       "cg_height_ratio"))
    f_r = args["rolling_resistance_coefficient"]
    m = car.test_mass
    got = max_tractive_force(m, mu, bl, hl, f_r, "awd", s)
    assert_allclose(got, mu * m * STANDARD_GRAVITY, rtol=1e-9)
    fixed = max_tractive_force(m, mu, bl, hl, f_r, "awd", rules.awd_front_torque_share)
    assert fixed < got
    assert_allclose(awd_torque_shares(FleetRules(), args), FleetRules().awd_front_torque_share)
    with pytest.raises(ParameterError, match="awd_torque_split"):
        FleetRules(awd_torque_split="torsen")
