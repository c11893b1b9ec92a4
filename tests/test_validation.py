"""Validation against real cars (issue 16): parsing, scores, consistency."""

from __future__ import annotations

import warnings

import numpy as np
import pytest
from numpy.testing import assert_allclose

from drivetrain import library
from drivetrain.components import Engine
from drivetrain.exceptions import InputFileError, RangeWarning
from drivetrain.performance import acceleration_performance
from drivetrain.schemas.fleet import (
    COLUMNS,
    FleetRules,
    parse_fleet,
    parse_ratios,
    split_ratio_sets,
)
from drivetrain.units import KPH
from drivetrain.workflows.validation import (
    FULL_LOAD_SHAPE,
    NA_FULL_LOAD_SHAPE,
    VARIANTS,
    FleetValidation,
    fleet_arrays,
    power_law_fit,
    score,
)

TEXT = library.text("fleets", "eurosegment_cars")
TABLE = library.fleet("eurosegment_cars")


@pytest.fixture(scope="module")
def result():
    return FleetValidation(TABLE).run().results


def _lines():
    body = [ln for ln in TEXT.splitlines() if not ln.startswith("#")]
    return body[0], body[1:]


def _set(line, header, column, value):
    import csv
    import io

    cells = next(csv.reader([line]))
    cells[next(csv.reader([header])).index(column)] = value
    out = io.StringIO()
    csv.writer(out, lineterminator="").writerow(cells)
    return out.getvalue()


def test_every_row_parses_with_its_types():
    assert len(TABLE.cars) == 101 and not TABLE.skipped
    kinds = [c.kind for c in TABLE.cars]
    assert kinds.count("manual") == 58
    assert kinds.count("converter") + kinds.count("dct") + kinds.count("cvt") == 43
    assert {c.drive for c in TABLE.cars} == {"fwd", "rwd", "awd"}
    assert {c.fuel for c in TABLE.cars} == {"petrol", "diesel"}
    assert "coupe" in {c.body for c in TABLE.cars}     # 'coup?' in the source
    for c in TABLE.cars:
        n = np.array(c.overall_ratios)
        assert np.all(np.diff(n) < 0)
        assert_allclose(n, np.array(c.gear_ratios) * np.array(c.final_drives))
        assert c.test_mass > c.empty_mass


def test_two_shaft_boxes_get_two_final_drives():
    two = [c for c in TABLE.cars if c.two_final_drives]
    assert two
    for c in two:
        sets = split_ratio_sets(c.gear_ratios)
        assert len(sets) == 2
        fd = sorted(set(c.final_drives))
        assert len(fd) == 2
        # the table's final drive is the top set's: the engine speed at 120 km/h
        # (where given) implies it within 5 %
        implied = c.estimates.get("top_final_drive_from_rpm_at_120")
        if implied is not None:
            assert abs(implied / c.final_drives[-1] - 1) < 0.05
        # the first set's final drive continues the progression (geometric mean)
        k = len(sets[0]) - 1
        n = c.overall_ratios
        if k >= 1:
            assert_allclose(n[k] ** 2, n[k - 1] * n[k + 1], rtol=1e-12)
    # two-shaft automatics are dual-clutch boxes by the classification rule
    assert all(c.automatic_type == "dct" for c in two if c.transmission == "automatic")


def test_ratio_string_forms():
    assert parse_ratios("[3.5- 2.1- 1.0]") == (3.5, 2.1, 1.0)
    assert parse_ratios("3.5, 2.1; 1.0") == (3.5, 2.1, 1.0)


def test_malformed_rows_are_skipped_named_and_counted():
    header, rows = _lines()
    gb = COLUMNS["gear_ratios"][0]
    mass = COLUMNS["empty_mass"][0]
    bad = [_set(rows[0], header, gb, "[4.1- x- 1.34]"), _set(rows[1], header, mass, ""), *rows[2:5]]
    with pytest.warns(RangeWarning) as rec:
        table = parse_fleet("\n".join([header, *bad]), "cars.csv")
    assert len(table.cars) == 3 and len(table.skipped) == 2
    msgs = [str(w.message) for w in rec]
    assert any("cars.csv: row 1" in m and gb in m and "'[4.1- x- 1.34]'" in m
               for m in msgs)
    assert any("row 2" in m and mass in m and "is required" in m for m in msgs)
    assert all("\n" not in m for m in msgs)


def test_no_usable_row_is_one_line_error():
    header, rows = _lines()
    gb = COLUMNS["gear_ratios"][0]
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", RangeWarning)
        with pytest.raises(InputFileError, match=r"cars.csv: no usable row \(1 read, "
                                                 r"1 skipped\)"):
            parse_fleet("\n".join([header, _set(rows[0], header, gb, "[]")]),
                        "cars.csv")
    with pytest.raises(InputFileError, match="missing column"):
        parse_fleet("a,b\n1,2\n", "cars.csv")


@pytest.mark.parametrize("turbo", [True, False])
def test_one_row_of_the_batch_is_the_cars_own_engine(turbo):
    """Normalizing speed via the ratios and torque via torque_scale gives the
    run of the car's own curve T_P f(w / w_P) in real engine speeds: a
    turbocharged car on FULL_LOAD_SHAPE, a naturally aspirated one on
    NA_FULL_LOAD_SHAPE (the other speed range of the one curve)."""
    rules = FleetRules(acceleration_anchor="power_peak")
    car = next(c for c in TABLE.cars if c.kind == "manual" and c.drive == "fwd"
               and c.turbo == turbo and c.gear_count >= 5)
    args = fleet_arrays([car], rules, {"base": VARIANTS["base"]})
    drives, _, k = args.pop("drives"), args.pop("real_gears"), args.pop("k")
    assert args.pop("natural")[0] == (not turbo)
    args.pop("converter")
    got = acceleration_performance(drive="awd", front_torque_share=1.0, **args)
    x, y = (np.asarray(a) for a in (FULL_LOAD_SHAPE if turbo else NA_FULL_LOAD_SHAPE))
    eng = Engine.from_table(x * car.max_power_speed,
                            y * car.max_power / car.max_power_speed)
    w_max = args["max_speed"][0] / k[0]
    ref = acceleration_performance(
        np.array(car.overall_ratios), eng.full_load_curve, args["idle_speed"][0] / k[0],
        w_max, car.test_mass, car.wheel_radius,
        rules.rolling_resistance_coefficient, args["aerodynamic_coefficient"][0],
        args["adhesion_coefficient"][0], args["front_weight_fraction"][0],
        args["cg_height_ratio"][0], drive=str(drives[0]),
        driveline_efficiency=args["driveline_efficiency"][0, 0],
        engine_inertia=args["engine_inertia"][0] * k[0] ** 2,
        gearbox_inertia=rules.gearbox_inertia, wheel_inertia=args["wheel_inertia"][0],
        shift_speed=rules.shift_rule, shift_time=args["shift_time"][0],
        launch_speed=args["launch_speed"] / k[0])
    assert_allclose(got.time_to_speed, ref.time_to_speed, rtol=1e-6)


def test_aggregates_recomputed_from_rows(result):
    rows = result.rows
    assert len(rows) == 101
    man = [r for r in rows if r["transmission"] == "manual"]
    e = np.array([(r["predicted_0_100_s"] - r["published_0_100_s"])
                  / r["published_0_100_s"] for r in man]) * 100
    agg = result.aggregate["transmission"]["manual"]["time_0_100"]
    assert_allclose(agg["mape_pct"], np.mean(np.abs(e)))
    assert_allclose(agg["bias_pct"], np.mean(e))
    scored = [r for r in rows if not r["top_speed_limited"]]
    ev = np.array([r["error_top_speed_pct"] for r in scored])
    assert_allclose(result.aggregate["all"]["top_speed"]["mape_pct"],
                    np.mean(np.abs(ev)))
    # excluded: the 250 km/h limits and those of the unmarked-limit rule
    unmarked = [r for r in rows if r["top_speed_unmarked_limit"]]
    assert all(r["top_speed_limited"] for r in unmarked)
    assert result.aggregate["all"]["top_speed_excluded_unmarked"] == len(unmarked)
    assert result.aggregate["all"]["top_speed_excluded_limited"] == sum(
        r["published_top_speed_kph"] == pytest.approx(250.0) for r in rows) \
        + len(unmarked)
    for r in unmarked:
        pub, pred = r["published_top_speed_kph"], r["predicted_top_speed_kph"]
        assert pub % 5 == pytest.approx(0.0, abs=0.5) and pred > 1.1 * pub
    for split in ("drive", "fuel", "transmission"):
        assert sum(b["cars"] for b in result.aggregate[split].values()) == 101
    # the power law is the least-squares fit in logs of these rows
    a, b = result.power_law["a"], result.power_law["b"]
    x = np.log([r["test_mass_kg"] / r["max_power_kw"] for r in rows])
    y = np.log([r["published_0_100_s"] for r in rows])
    assert_allclose(np.polyfit(x, y, 1), [b, np.log(a)])
    worst = [abs(w["error_0_100_pct"]) for w in result.worst]
    assert len(worst) == 10 and worst == sorted(worst, reverse=True)
    assert worst[-1] >= np.percentile(
        [abs(r["error_0_100_pct"]) for r in rows], 85)


def test_error_bars_and_flags(result):
    for r in result.rows:
        s = r["sensitivity_0_100_s"]
        assert set(s) == {"drag", "curve_shape", "shift_time"}
        assert_allclose(r["error_bar_0_100_s"], np.sqrt(sum(v * v for v in s.values())))
        # every type but the CVT has its model now
        assert r["stand_in"] == (r["automatic_type"] == "cvt")
    # more drag is never faster
    assert all(r["sensitivity_0_100_s"]["drag"] > 0 for r in result.rows)


def test_top_speed_is_a_balance_or_the_limit(result):
    for c, r in zip(TABLE.cars, result.rows, strict=True):
        v = r["predicted_top_speed_kph"] * KPH
        assert 0.5 * c.top_speed < v < 1.5 * c.top_speed


def test_power_law_and_score():
    a, b = power_law_fit([2.0, 4.0, 8.0], 3.0 * np.array([2.0, 4.0, 8.0]) ** 0.8)
    assert_allclose([a, b], [3.0, 0.8])
    assert score([], []) == {"n": 0, "mape_pct": None, "bias_pct": None}


def test_report_marks_the_unmarked_limits(result):
    from drivetrain.report.validation import car_rows

    shown = {row[0]: row[8] for row in car_rows(result)}
    for r in result.rows:
        if r["top_speed_unmarked_limit"]:
            assert shown[r["id"]].endswith("(unmarked limit, by rule)")
        elif r["top_speed_limited"]:
            assert shown[r["id"]].endswith("(limit)")
