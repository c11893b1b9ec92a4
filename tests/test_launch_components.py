"""Launch components (constant-torque source, releases, scenario) and the launch file's
reuse of the clutch file's tables (issue 9)."""

import math
import tomllib
from dataclasses import replace
from pathlib import Path

import numpy as np
import pytest
from numpy.testing import assert_allclose

from drivetrain import clutch_linkage
from drivetrain.book import ex_4_5_engagement as ex
from drivetrain.components import ConstantTorque, Gearbox
from drivetrain.components.launch import (
    RELEASES,
    LaunchScenario,
    PedalRelease,
    TorqueLaw,
    UniformRelease,
)
from drivetrain.components.powertrain import DirectCoupling, Powertrain
from drivetrain.dynamics.inertia import driveline_inertia
from drivetrain.exceptions import InputFileError, ParameterError
from drivetrain.io.clutch import clutch_from_dict
from drivetrain.io.launch import dumps_toml, launch_from_dict, load_launch, loads_launch
from drivetrain.library import default_engine
from drivetrain.units import RPM
from drivetrain.workflows.engagement import (
    ClutchEngagementStudy,
    table_4_11_powertrain,
    table_4_11_vehicle,
)

ROOT = Path(__file__).resolve().parents[1]
EXAMPLES = ROOT / "examples"
CLUTCH_TABLES = ("plate", "spring", "actuation", "cushion")


# -- the constant-torque source ----------------------------------------------------
def test_constant_torque_source():
    src = ConstantTorque(60.0, inertia=0.25)
    w = np.array([0.0, 100.0, 1e4])
    assert_allclose(src.torque(w), 60.0)
    assert np.shape(src.torque(w)) == (3,)
    assert src.max_torque == 60.0 and src.kind == "constant_torque"
    assert_allclose(src.power(100.0), 6000.0)
    pt = Powertrain(src, Gearbox((3.5,), 4.0))
    assert isinstance(pt.coupling, DirectCoupling)  # no idle speed: no slipping clutch
    assert ConstantTorque(0.0).max_torque == 0.0  # Problem 4.14: engine dragged
    for kw, field in ((dict(torque_value=-1.0), "torque"),
                      (dict(torque_value=60.0, inertia=-0.1), "inertia"),
                      (dict(torque_value=60.0, idle_speed=100.0, max_speed=50.0),
                       "max_speed")):
        with pytest.raises(ParameterError, match=field):
            ConstantTorque(**kw)


def test_constant_torque_study_has_no_throttle_and_needs_inertia():
    veh = table_4_11_vehicle()
    with pytest.raises(ParameterError, match="needs an Engine"):
        ClutchEngagementStudy(veh, table_4_11_powertrain(), UniformRelease(1.0, 110.0),
                              LaunchScenario(1000 * RPM, throttle_scenario="sudden",
                                             throttle=0.5))
    with pytest.raises(ParameterError, match="inertia"):
        ClutchEngagementStudy(veh, table_4_11_powertrain(ConstantTorque(60.0)),
                              UniformRelease(1.0, 110.0), LaunchScenario(1000 * RPM))
    s = ClutchEngagementStudy(veh, table_4_11_powertrain(), UniformRelease(1.0, 110.0),
                              LaunchScenario(1000 * RPM), stop_at_lockup=True)
    r = s.run().results
    assert_allclose(r.engine_torque, 60.0)
    assert np.isnan(r.throttle).all()  # a constant torque has no throttle
    # an engine at full throttle whose curve is flat gives the same launch
    flat = Powertrain(replace(default_engine(), polynomial=(60.0,), inertia=0.25),
                      s.powertrain.gearbox)
    e = ClutchEngagementStudy(veh, flat, UniformRelease(1.0, 110.0),
                              LaunchScenario(1000 * RPM), stop_at_lockup=True).run()
    assert_allclose(e.results.lockup_time, r.lockup_time, rtol=1e-9)


# -- the driveline numbers come from the powertrain -------------------------------------
def test_inertias_of_the_engaged_gear_and_the_output_shaft():
    box = Gearbox((3.5, 2.0), 4.0, gear_inertias=(0.02, 0.01), input_inertia=0.05,
                  output_inertia=0.1)
    pt = Powertrain(ConstantTorque(60.0, inertia=0.25), box)
    veh = table_4_11_vehicle()
    s = ClutchEngagementStudy(veh, pt, UniformRelease(1.0, 110.0),
                              LaunchScenario(1000 * RPM), gear=2)
    assert s.gear_ratio == 2.0 and s.final_drive_ratio == 4.0
    expect = driveline_inertia(0.05 + 0.01, 0.1, veh.wheel_inertia, veh.mass,
                               veh.wheel_radius, 2.0, 4.0)
    assert_allclose(s.driveline_inertia, expect, rtol=1e-15)
    # the performance model sees the same inertia referred to the input, Eq. (4.178)
    assert_allclose(pt.gearbox_inertias(), [0.07 + 0.1 / 3.5**2, 0.06 + 0.1 / 4.0])
    assert_allclose(pt.gearbox_inertias()[1] + (veh.wheel_inertia + veh.mass
                                                * veh.wheel_radius**2) / 8.0**2,
                    s.driveline_inertia)
    with pytest.raises(ParameterError, match="output_inertia"):
        Gearbox((3.5,), output_inertia=-1.0)
    with pytest.raises(ParameterError, match="gear"):
        box.clutch_side_inertia(3)


def test_initial_vehicle_speed_sets_the_plate_speed():
    s = ex.problem_4_14_study()
    _, w_c, _ = ex.problem_4_14_speeds()
    assert_allclose(s.initial_clutch_speed, w_c, rtol=1e-14)


# -- releases ----------------------------------------------------------------------
def test_release_registry_and_laws():
    assert RELEASES.names() == ("uniform", "pedal", "torque")
    assert RELEASES.get("pedal") is PedalRelease
    law = UniformRelease(2.0, 100.0).torque_law()
    assert [law(t) for t in (-1.0, 1.0, 3.0)] == [0.0, 50.0, 100.0]
    free = UniformRelease(2.0, 100.0, torque_limit=False)
    assert free.torque_law()(3.0) == 150.0 and free.breakpoints == ()
    custom = TorqueLaw(lambda t: 80.0 * t - 10.0, breakpoints=(0.5,), max_torque=60.0)
    tc = custom.torque_law()
    assert [tc(0.0), tc(0.5), tc(2.0)] == [0.0, 30.0, 60.0]
    assert custom.duration == 0.5 and custom.capacity == 60.0
    with pytest.raises(ParameterError, match="clutch_torque"):
        TorqueLaw(5.0)


def test_pedal_release_takes_clamp_force_and_torque_from_the_clutch_system():
    system = ex.example_4_5_9_clutch()
    rel = PedalRelease(system, 2.0, max_torque=110.0)
    law = rel.torque_law()
    for t in np.linspace(0.0, 2.5, 26):
        x_p = clutch_linkage.linear_pedal_release(t, 2.0, system.actuation.max_pedal_travel)
        f = float(system.clamp_force_from_pedal_travel(x_p))
        assert law(t) == pytest.approx(min(float(system.plate.torque_capacity(f)), 110.0),
                                       rel=1e-12, abs=1e-12)
    # no force before the plates touch, the set load at the end of the travel
    t_c = rel.contact_time
    assert rel.breakpoints == (t_c, 2.0)
    assert rel.clamp_force(t_c - 1e-6) == 0.0 < rel.clamp_force(t_c + 1e-3)
    assert_allclose(rel.clamp_force(2.0), system.set_load)
    assert_allclose(t_c, 1.087, rtol=1e-12)  # the Example 4.5.8 calibration
    assert rel.static_capacity_ratio == 1.0  # Table 4.12 plate: no µs given
    # one clutch for Examples 4.5.7-4.5.9
    assert ex.example_4_5_8_system() == system
    plate = replace(system.plate, friction_coefficient=0.3,
                    static_friction_coefficient=0.4)
    s48 = PedalRelease(replace(system, plate=plate), 2.0)
    assert_allclose(s48.static_capacity_ratio, 0.4 / 0.3)
    assert_allclose(s48.capacity, s48.system.plate.torque_capacity(s48.system.set_load))
    with pytest.raises(ParameterError, match="system"):
        PedalRelease("clutch", 2.0)


# -- the launch file reuses the clutch file's tables --------------------------------------
def _pedal_launch(clutch_tables):
    d = tomllib.loads((EXAMPLES / "launch_example_4_5_9.toml").read_text())
    for t in CLUTCH_TABLES:
        d[t] = dict(clutch_tables[t])
    return d


def test_pedal_launch_reads_the_clutch_tables_as_the_clutch_file():
    clutch_file = tomllib.loads((EXAMPLES / "clutch_example_4_5_8.toml").read_text())
    clutch_file["plate"].update(friction_coefficient=0.3, static_friction_coefficient=0.4)
    from_clutch = clutch_from_dict(clutch_file).system
    launch = launch_from_dict(_pedal_launch(clutch_file), "l.toml")
    assert launch.study.release.kind == "pedal"
    assert launch.study.release.system == from_clutch
    # the same tables with set_load_kgf instead of the force factor, both ways
    clutch_file["spring"].pop("force_factor")
    clutch_file["spring"]["set_load_kgf"] = 406.0
    a = clutch_from_dict(clutch_file).system
    b = launch_from_dict(_pedal_launch(clutch_file), "l.toml").study.release.system
    assert a == b
    assert_allclose(b.set_load, from_clutch.set_load, rtol=1e-12)
    # the plate's static coefficient sets the break-away ratio of the launch
    assert_allclose(launch.study.static_capacity_ratio, 0.4 / 0.3)


def test_example_4_5_9_file_is_the_book_clutch():
    inputs = load_launch(EXAMPLES / "launch_example_4_5_9.toml")
    got, book = inputs.study.release.system, ex.example_4_5_9_clutch()
    assert got.plate == book.plate
    for q in ("set_load", "gain", "cushion_deflection", "lift_off_bearing_travel"):
        assert_allclose(getattr(got, q), getattr(book, q), rtol=1e-9, err_msg=q)
    assert_allclose(got.actuation.linkage_ratio, book.actuation.linkage_ratio,
                    rtol=1e-12)
    r = inputs.study.run().results
    b = ex._runs()["4.5.9"]
    assert_allclose(r.lockup_time, b.lockup_time, rtol=1e-7)
    assert_allclose(r.efficiency, b.efficiency, rtol=1e-7)
    again = loads_launch(dumps_toml(inputs.data))
    assert again.data == inputs.data and again.study.release.system == got


@pytest.mark.parametrize(
    "table, key, value, words",
    [
        ("plate", "outer_radius_mmm", 170.0,
         ("plate.outer_radius_mmm is not a known key",)),
        ("plate", "inner_radius_mm", 200.0, ("plate", "inner_radius")),
        ("plate", "friction_coefficient", "high",
         ('plate.friction_coefficient = "high"',)),
        ("spring", "thickness_mm", -2.0, ("spring", "thickness")),
        ("spring", "set_load_kgf", 406.0, ("force_factor or set_load_kgf",)),
        ("actuation", "dead_zone_mm", 50.0, ("actuation", "dead_zone")),
        ("cushion", "deflection_mm", None, ("cushion.deflection_mm is missing",)),
        ("cushion", "deflection_mm", 5.0, ("cushion", "deflection")),
    ],
)
def test_bad_clutch_tables_in_a_launch_file_name_the_file_and_key(tmp_path, table, key,
                                                                  value, words):
    d = tomllib.loads((EXAMPLES / "launch_example_4_5_9.toml").read_text())
    if value is None:
        del d[table][key]
    else:
        d[table][key] = value
    p = tmp_path / "bad.toml"
    p.write_text(dumps_toml(d))
    with pytest.raises(InputFileError) as err:
        load_launch(p)
    msg = str(err.value)
    assert msg.startswith(f"{p}: ") and "\n" not in msg
    for w in words:
        assert w in msg, msg
    # the clutch file reports the same table in the same words
    clutch = tomllib.loads((EXAMPLES / "clutch_example_4_5_8.toml").read_text())
    clutch[table] = d[table]
    with pytest.raises(InputFileError) as same:
        clutch_from_dict(clutch, str(p))
    assert str(same.value) == msg


@pytest.mark.parametrize(
    "edit, match",
    [
        (lambda d: d.pop("cushion"), "needs the clutch tables [cushion]"),
        (lambda d: d["release"].update(kind="uniform"),
         "belong to a pedal release"),
        (lambda d: d["release"].update(torque_limit=True), "release.torque_limit = True"),
        (lambda d: d["release"].update(static_capacity_ratio=1.2),
         "plate.static_friction_coefficient"),
        (lambda d: d["release"].update(kind="torque"), "release.kind = 'torque'"),
        (lambda d: d.update(engine={"idle_speed_rpm": 800, "max_speed_rpm": 6000,
                                    "inertia_kg_m2": 0.2,
                                    "torque_polynomial_rpm": [100.0]}),
         "exactly one torque source"),
    ],
)
def test_launch_file_table_rules(edit, match):
    d = tomllib.loads((EXAMPLES / "launch_example_4_5_9.toml").read_text())
    edit(d)
    with pytest.raises(InputFileError, match=r"^f\.toml: ") as err:
        launch_from_dict(d, "f.toml")
    assert match in str(err.value)


def test_launch_file_uses_the_vehicle_file_road_and_gearbox():
    d = tomllib.loads((EXAMPLES / "launch_example_4_5_3.toml").read_text())
    d["road"] = {"grade_percent": 5.0}
    d["gearbox"].update(gear_ratios=[3.5, 2.1], gear_inertias_kg_m2=[0.01, 0.02])
    d["launch"]["gear"] = 2
    s = launch_from_dict(d, "g.toml").study
    assert_allclose(s.slope, math.atan(0.05))
    assert s.gear_ratio == 2.1 and s.clutch_inertia == pytest.approx(0.07)
    assert s.gearbox_output_inertia == 0.1
