"""The estimation rules of the fleet validation (issue 16, item 3): each rule's
value for a constructed row."""

from __future__ import annotations

import numpy as np
import pytest
from numpy.testing import assert_allclose

from drivetrain import library
from drivetrain.exceptions import ParameterError, RangeWarning
from drivetrain.schemas.fleet import FleetRules, parse_fleet
from drivetrain.units import KPH as KPH_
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
    ("fast_shift_power_to_mass", -5.0),
    ("fast_shift_time", -0.1),
    ("converter_slip_efficiency", 1.2),
    ("converter_open_gears", 1.5),
    ("converter_open_max_gears", 0),
    ("dct_top_ratio", 0.1),
    ("dct_max_gears", True),
    ("drag_era_year", 1800.0),
    ("drag_era_rate", -0.01),
    ("unmarked_limit_margin", float("nan")),
    ("unmarked_limit_step_kph", 0.0),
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


# --- the rules of the residual round (issue 16): each on constructed rows

GB = "Transmission  / Gear ratio-Gear Box Ratios"
SEVEN_LONG = "[3.69- 2.15- 1.34- 0.97- 0.74- 0.57- 0.46]"


@pytest.mark.parametrize("ratios, trans, rules, kind", [
    (SEVEN_LONG, "automatic", FleetRules(), "dct"),
    # the same overdrive with eight gears: a planetary automatic (ZF 9HP-like)
    ("[4.7- 3.1- 2.1- 1.7- 1.3- 1.0- 0.8- 0.46]", "automatic", FleetRules(),
     "converter"),
    ("[3.69- 2.15- 1.34- 0.97- 0.8- 0.67]", "automatic", FleetRules(), "converter"),
    (SEVEN_LONG, "automatic", FleetRules(dct_top_ratio=None), "converter"),
    (SEVEN_LONG, "manual", FleetRules(), "manual"),
])
def test_dct_by_its_top_gearbox_ratio(ratios, trans, rules, kind):
    text = _one_row(**{GB: ratios, TRANS: trans})
    assert parse_fleet(text, "one.csv", rules).cars[0].kind == kind


def test_declared_type_wins_over_the_top_ratio_rule():
    text = _one_row(**{GB: SEVEN_LONG, TRANS: "automatic"})
    header, row = text.splitlines()
    text = f"{header},General Specifications-Automatic type\n{row},converter\n"
    assert parse_fleet(text, "one.csv").cars[0].kind == "converter"


def test_fast_shift_from_the_power_to_weight_threshold():
    """Manual cars of at least 80 W/kg shift in 0.35 s, the others in 0.5 s;
    the error bar's variants scale the car's own shift time; None: 0.5 s."""
    rules = FleetRules()
    slow = _car(**{P_MAX: "60", TRANS: "manual"})
    fast = _car(**{P_MAX: "150", TRANS: "manual"})
    assert slow.max_power / slow.test_mass < rules.fast_shift_power_to_mass
    assert fast.max_power / fast.test_mass >= rules.fast_shift_power_to_mass
    args = fleet_arrays([slow, fast], rules, VARIANTS)
    st = args["shift_time"].reshape(len(VARIANTS), 2)
    assert_allclose(st[0], [rules.shift_times["manual"], rules.fast_shift_time])
    assert_allclose(st[list(VARIANTS).index("shift_time_x0.5")], 0.5 * st[0])
    off = fleet_arrays([slow, fast], FleetRules(fast_shift_power_to_mass=None),
                       {"base": VARIANTS["base"]})
    assert_allclose(off["shift_time"], rules.shift_times["manual"])
    edge = rules.fast_shift_power_to_mass * 1000.0
    assert rules.shift_time("manual", edge, 1000.0) == rules.fast_shift_time
    # automatics keep their own interruption whatever their power
    assert rules.shift_time("converter", 10 * edge, 1000.0) == 0.0


def test_fast_shift_shortens_only_the_fast_car():
    from drivetrain.schemas.fleet import FleetTable
    from drivetrain.workflows.validation import FleetValidation

    table = FleetTable("two.csv", (_car(**{P_MAX: "60", TRANS: "manual"}),
                                   _car(**{P_MAX: "150", TRANS: "manual"})))
    t_off = FleetValidation(table, FleetRules(fast_shift_power_to_mass=None)) \
        .predictions()[0]["base"]
    t_on = FleetValidation(table, FleetRules()).predictions()[0]["base"]
    assert t_on[0] == t_off[0]
    assert t_on[1] < t_off[1]


def _conv(ratios):
    return _car(**{GB: ratios, TRANS: "automatic"})


def test_open_converter_in_the_low_gears_of_a_six_speed():
    """A 6-speed converter automatic runs gears 1–2 with the converter open
    (× ν = 0.92), gears 3–6 locked; an 8-speed and a manual are locked
    throughout; the launch itself (to the coupling point) keeps the plain
    efficiency."""
    rules = FleetRules()
    six = _conv("[4.17- 2.34- 1.52- 1.14- 0.87- 0.69]")
    eight = _conv("[4.71- 3.14- 2.11- 1.67- 1.29- 1.0- 0.84- 0.67]")
    man = _car(**{GB: "[4.17- 2.34- 1.52- 1.14- 0.87- 0.69]", TRANS: "manual"})
    assert [c.kind for c in (six, eight, man)] == ["converter", "converter", "manual"]
    args = fleet_arrays([six, eight, man], rules, {"base": VARIANTS["base"]})
    eta = args["driveline_efficiency"]
    base = args["converter"]["launch_efficiency"][:, 0]
    assert eta.shape == (3, 8)
    nu = rules.converter_slip_efficiency
    assert_allclose(eta[0], base[0] * np.array([nu, nu, 1, 1, 1, 1, 1, 1]))
    assert_allclose(eta[1], base[1])
    assert_allclose(eta[2], base[2])
    assert_allclose(base, [rules.driveline_efficiencies["fwd"]
                           * rules.automatic_efficiency["converter"]] * 2
                    + [rules.driveline_efficiencies["fwd"]])


def test_open_converter_costs_time_not_top_speed():
    from drivetrain.schemas.fleet import FleetTable
    from drivetrain.workflows.validation import FleetValidation

    table = FleetTable("one.csv", (_conv("[4.17- 2.34- 1.52- 1.14- 0.87- 0.69]"),))
    t_on, v_on = FleetValidation(table, FleetRules()).predictions()
    t_off, v_off = FleetValidation(table, FleetRules(converter_open_gears=0)) \
        .predictions()
    assert t_on["base"][0] > t_off["base"][0]
    assert_allclose(v_on, v_off, rtol=1e-12)


def test_residual_round_rules_are_stated_and_marked():
    rules = FleetRules()
    text = " ".join(rules.assumptions())
    assert "0.35 s" in text and "80 W/kg" in text
    assert "converter open (coupling range, efficiency 0.92) in gears 1–2" in text
    chosen = " ".join(rules.chosen_on_table())
    assert "0.35 s from 80 W/kg" in chosen
    assert "converter open in gears 1–2" in chosen
    assert "top gearbox ratio below 0.55" in chosen
    off = FleetRules(fast_shift_power_to_mass=None, converter_open_gears=0,
                     dct_top_ratio=None)
    assert "W/kg (the fast-shift" not in " ".join(off.chosen_on_table())
    assert "converter open" not in " ".join(off.assumptions())


def test_each_upshift_below_100_kph_costs_its_interruption_and_some_coast():
    """The 0–100 km/h time pays every upshift below 100 km/h (the shift time
    plus the speed lost while coasting, regained after it) and none above:
    the difference to a run with instant shifts lies between 1 and 1.3 shift
    times per such upshift."""
    from drivetrain.schemas.fleet import FleetTable
    from drivetrain.shifting import rules as shift_rules
    from drivetrain.workflows.validation import FleetValidation

    car = _car(**{TRANS: "manual", P_MAX: "90"})
    table = FleetTable("one.csv", (car,))
    rules = FleetRules()
    instant = FleetRules(shift_times={**rules.shift_times, "manual": 0.0},
                         fast_shift_time=0.0)
    dt = (FleetValidation(table, rules).predictions()[0]["base"][0]
          - FleetValidation(table, instant).predictions()[0]["base"][0])
    a = fleet_arrays([car], rules, {"base": VARIANTS["base"]})
    n = a["overall_ratios"]
    eta = a["driveline_efficiency"] * a["torque_scale"][:, None]
    ctx = shift_rules.ShiftContext.from_arrays(
        n, a["torque_curve"], a["idle_speed"], a["max_speed"], a["wheel_radius"], eta)
    w_up = shift_rules.upshift_engine_speeds(ctx, rules.shift_rule)
    v_up = w_up * a["wheel_radius"][:, None] / n[:, :-1]
    below = int(np.sum(v_up[0, :car.gear_count - 1] < 100 / 3.6))
    st = rules.shift_time("manual", car.max_power, car.test_mass)
    assert below >= 1
    assert below * st < dt < 1.3 * below * st


# --- round 3 (issue 16): the drag era and the unmarked-limit rule, on constructed rows

YEAR = "General Specifications-Release date"
TOP = "Performance-Top speed"


def test_release_year_is_read_and_checked():
    assert _car(**{YEAR: "1994"}).release_year == 1994.0
    assert _car(**{YEAR: ""}).release_year is None
    with pytest.warns(RangeWarning, match="Release date = '19x4'"):
        table = parse_fleet(_one_row(**{YEAR: "19x4"}) + _one_row().split("\n", 1)[1],
                            "two.csv")
    assert len(table.cars) == 1 and len(table.skipped) == 1


def test_drag_era_raises_the_drag_of_older_designs_only():
    """C_d × (1 + 0.01 (2010 − year)) before 2010; the body value from 2010 on,
    without a year, or with the rule off — and only the drag part of the v²
    term moves (the rolling-resistance speed term stays)."""
    old, new, none = (_car(**{YEAR: y}) for y in ("1994", "2014", ""))
    rules = FleetRules()
    base = {"base": VARIANTS["base"]}
    c = fleet_arrays([old, new, none], rules, base)["aerodynamic_coefficient"]
    off = fleet_arrays([old, new, none], FleetRules(drag_era_year=None), base)[
        "aerodynamic_coefficient"]
    no_rr = FleetRules(rolling_resistance_speed_coefficient=0.0)
    drag = fleet_arrays([old], no_rr, base)["aerodynamic_coefficient"][0]
    drag_off = fleet_arrays([old], FleetRules(rolling_resistance_speed_coefficient=0.0,
                                              drag_era_year=None), base)[
        "aerodynamic_coefficient"][0]
    assert_allclose(drag / drag_off, 1 + 0.01 * (2010 - 1994), rtol=1e-12)
    assert c[0] > off[0]
    assert_allclose(c[1:], off[1:], rtol=0)
    assert rules.drag_coefficient("sedan", 2010) == rules.drag_coefficient("sedan") \
        == rules.drag_coefficients["sedan"]


def test_drag_era_lowers_the_top_speed_of_an_older_car():
    from drivetrain.workflows.validation import FleetValidation

    table = parse_fleet(_one_row(**{YEAR: "1994"}), "one.csv")
    v_on = FleetValidation(table, FleetRules()).predictions()[1][0]
    v_off = FleetValidation(table, FleetRules(drag_era_year=None)).predictions()[1][0]
    assert v_on < v_off


def _unmarked(published_kph, rules=None):
    """The run of the first row with its published top speed replaced."""
    from drivetrain.workflows.validation import FleetValidation

    text = _one_row(**{TOP: f"{published_kph:g}"})
    table = parse_fleet(text + text.split("\n", 1)[1], "two.csv")
    return FleetValidation(table, rules or FleetRules(unmarked_limit_margin=0.10)).run() \
        .results


def test_round_top_speed_far_below_the_prediction_is_an_unmarked_limit():
    """The row's predicted top speed (~ 175 km/h): a published 150 km/h (a
    multiple of 5, 17 % below) is excluded as a limit the table does not mark,
    listed in the notes and out of the score; 152 km/h (not round) and 170 km/h
    (within 10 %) are scored; with the rule off (the default) nothing is
    excluded."""
    res = _unmarked(150)
    pred = res.rows[0]["predicted_top_speed_kph"]
    assert pred > 1.1 * 150
    assert all(r["top_speed_unmarked_limit"] and r["top_speed_limited"]
               for r in res.rows)
    assert res.aggregate["all"]["top_speed"]["n"] == 0
    assert res.aggregate["all"]["top_speed_excluded_unmarked"] == 2
    assert any("unmarked-limit rule" in n and "150 km/h" in n for n in res.notes)
    assert pred < 1.1 * 170
    for pub, rules in ((152, None), (170, None),
                       (150, FleetRules(unmarked_limit_margin=None)), (150, FleetRules())):
        res = _unmarked(pub, rules)
        assert not any(r["top_speed_unmarked_limit"] for r in res.rows)
        assert res.aggregate["all"]["top_speed"]["n"] == 2
        assert not any("unmarked-limit rule" in n for n in res.notes)


def test_unmarked_limit_rule_step_and_margin():
    v = np.array([155.0, 152.0, 155.0, 160.0]) * KPH_
    pred = v * np.array([1.2, 1.2, 1.08, 1.2])
    on = FleetRules(unmarked_limit_margin=0.10)
    assert on.unmarked_limits(v, pred).tolist() == [True, False, False, True]
    assert not FleetRules().unmarked_limits(v, pred).any()      # off by default
    assert FleetRules(unmarked_limit_margin=0.10,
                      unmarked_limit_step_kph=10).unmarked_limits(v, pred).tolist() \
        == [False, False, False, True]
    assert FleetRules(unmarked_limit_margin=0.05).unmarked_limits(v, pred).tolist() \
        == [True, False, True, True]


def test_round_3_rules_are_stated_and_marked():
    rules = FleetRules(unmarked_limit_margin=0.10)
    text = " ".join(rules.assumptions())
    assert "released before 2010" in text and "a rule of the data, not physics" in text
    chosen = " ".join(rules.chosen_on_table())
    assert "+1 %/year before 2010" in chosen and "unmarked electronic limits" in chosen
    off = FleetRules(drag_era_year=None, unmarked_limit_margin=None)
    assert "before 2010" not in " ".join(off.assumptions() + off.chosen_on_table())
    assert "unmarked" not in " ".join(off.assumptions() + off.chosen_on_table())
