"""Regression tests of issue 11 (hardening): one test per reported failure.

Each bad input must exit 2 with one line naming the file, the key (in the
file's own units) and the rule, print nothing on standard output and write
no file; each valid one must exit 0 with finite, plausible output.
"""

import json
import re
import tomllib
from pathlib import Path

import numpy as np
import pytest
import tomli_w

from drivetrain.cli import main
from drivetrain.exceptions import InfeasibleDesignError
from drivetrain.schemas._limits import CSV_KEYS, LIMITS, limits_markdown

ROOT = Path(__file__).resolve().parents[1]
EXAMPLES = ROOT / "examples"


def run(args, capsys):
    with pytest.raises(SystemExit) as exc:
        main([str(a) for a in args])
    out = capsys.readouterr()
    return exc.value.code, out.out, out.err


def mutate(tmp_path, example, edits, name=None):
    """A copy of `example` with `edits` {(table, key): value} (None deletes)."""
    data = tomllib.loads((EXAMPLES / example).read_text())
    for (table, key), value in edits.items():
        if value is None:
            data[table].pop(key, None)
        else:
            data.setdefault(table, {})[key] = value
    path = tmp_path / (name or example)
    path.write_text(tomli_w.dumps(data))
    return path


def assert_input_error(code, out, err, path, *parts):
    """Exit 2, one stderr line naming the file and every part, nothing on stdout."""
    lines = err.strip().splitlines()
    errors = [ln for ln in lines if ln.startswith("error: ")]
    assert code == 2, err
    assert len(errors) == 1 and all(
        ln.startswith(("error: ", "warning: ")) for ln in lines), err
    assert str(path) in errors[0], errors[0]
    for part in parts:
        assert part in errors[0], errors[0]
    assert out == ""
    return errors[0]


COMMANDS = [
    (["design", "{f}", "-o", "{o}"], "vehicle_rwd_sedan.toml"),
    (["simulate", "accel", "{f}", "-o", "{o}"], "vehicle_fwd_example_4_3.toml"),
    (["gears", "{f}"], "box_layshaft_5speed.toml"),
    (["planetary", "{f}"], "train_simpson3.toml"),
    (["clutch", "{f}", "-o", "{o}"], "clutch_example_4_5_8.toml"),
    (["simulate", "launch", "{f}", "-o", "{o}"], "launch_example_4_5_3.toml"),
]


def _argv(template, path, report):
    return [str(a).replace("{f}", str(path)).replace("{o}", str(report))
            for a in template]


# -- tracebacks ------------------------------------------------------------------
@pytest.mark.parametrize("template, example", COMMANDS, ids=lambda x: str(x)[:30])
def test_non_utf8_byte_names_the_offset(tmp_path, capsys, template, example):
    raw = (EXAMPLES / example).read_bytes()
    path = tmp_path / example
    path.write_bytes(raw[:40] + b"\xff" + raw[40:])
    report = tmp_path / "r.html"
    code, out, err = run(_argv(template, path, report), capsys)
    assert_input_error(code, out, err, path, "not UTF-8", "0xff", "offset 40")
    assert not report.exists()


@pytest.mark.parametrize("command", [["design", "--no-report"], ["simulate", "accel"]])
@pytest.mark.parametrize("key, value, rule", [
    ("slope_deg", 55.0, "must be in [-45, 45] °"),
    ("slope_deg", 42.0, "atan(road.adhesion_coefficient = 0.9) = 42.0°"),
    ("grade_percent", 1e6, "must be in [-100, 100] %"),
])
def test_steep_road_is_refused_in_its_units(tmp_path, capsys, command, key, value,
                                            rule):
    path = mutate(tmp_path, "vehicle_fwd_example_4_3.toml",
                  {("road", "slope_deg"): None, ("road", key): value})
    code, out, err = run([*command, path], capsys)
    assert_input_error(code, out, err, path, f"road.{key} = {value!r}", rule)


@pytest.mark.parametrize("table, key, value, rule", [
    ("vehicle", "mass_kg", 1e6, "must be in [50, 100000] kg"),
    ("design", "final_drive_ratio", 1e-300, "must be in [0.5, 25]"),
    ("vehicle", "wheel_radius_m", 30.0, "must be in [0.1, 1.5] m"),
    ("design", "number_of_gears", 1000, "must be in [2, 20]"),
    ("design", "overdrive", 5.0, "must be in [0, 0.6]"),
    ("vehicle", "wheel_inertia_kg_m2", 1e308, "must be in [0, 500] kg·m²"),
    ("design", "target_top_speed_kph", -5.0, "must be in [5, 500] km/h"),
])
@pytest.mark.parametrize("command", [["design", "--no-report"], ["simulate", "accel"]])
def test_out_of_range_vehicle_keys(tmp_path, capsys, command, table, key, value, rule):
    edits = {(table, key): value}
    if key == "target_top_speed_kph":
        edits[("design", "top_gear")] = "target_speed"
    path = mutate(tmp_path, "vehicle_fwd_example_4_3.toml", edits)
    code, out, err = run([*command, path], capsys)
    assert_input_error(code, out, err, path, f"{table}.{key} = {value!r}", rule)


def test_heavy_vehicle_with_a_small_engine_is_infeasible_not_a_huge_search(
        tmp_path, capsys):
    # mass 1e5 kg used to take 29 s and 7.5 GB in the report's tooth search
    path = mutate(tmp_path, "vehicle_fwd_example_4_3.toml",
                  {("vehicle", "mass_kg"): 1e5})
    report = tmp_path / "r.html"
    code, out, err = run(["design", path, "-o", report], capsys)
    assert_input_error(code, out, err, path, "gearbox ratio of", "above the 25")
    assert "mass_kg = 100000.0 is unusual" in err  # a warning line, then the error
    assert not report.exists()


def test_box_tooth_range_is_limited(tmp_path, capsys):
    path = mutate(tmp_path, "box_problem_4_16.toml", {("box", "max_teeth"): 100000})
    code, out, err = run(["gears", path], capsys)
    assert_input_error(code, out, err, path, "box.max_teeth = 100000", "[5, 500]")


def test_tooth_search_size_guard_and_override(tmp_path, capsys):
    path = EXAMPLES / "box_layshaft_5speed.toml"
    code, out, err = run(["--resource-factor", "0.01", "gears", path, "--json"], capsys)
    assert_input_error(code, out, err, path, "tooth search would examine",
                       "--resource-factor")
    code, out, _ = run(["gears", path, "--json"], capsys)
    assert code == 0 and json.loads(out)["candidates"]


def test_tooth_search_guard_in_the_workflow():
    from drivetrain.workflows.tooth_design import ToothNumberDesign, tooth_search_size

    d = ToothNumberDesign(gear_ratios=(3.5, 2.0), layout="transaxle", max_teeth=400)
    size = tooth_search_size("transaxle", 12, 400, 2)
    assert size == (2 * 388 + 1) * 389 * 2
    d.max_search_size = size - 1
    with pytest.raises(InfeasibleDesignError, match="tooth search would examine"):
        d.run()


@pytest.mark.parametrize("table, key, value, shown", [
    ("vehicle", "wheel_radius_m", 1e308, "vehicle.wheel_radius_m = 1e+308"),
    ("gearbox", "gear_ratios", [1e-300], "gearbox.gear_ratios[0] = 1e-300"),
    ("launch", "end_time_s", 1e308, "launch.end_time_s = 1e+308"),
    ("launch", "end_time_s", 1e6, "launch.end_time_s = 1000000.0"),
])
def test_launch_overflow_inputs(tmp_path, capsys, table, key, value, shown):
    path = mutate(tmp_path, "launch_example_4_5_3.toml", {(table, key): value})
    code, out, err = run(["simulate", "launch", path, "--json"], capsys)
    assert_input_error(code, out, err, path, shown)


def test_launch_steps_limit_and_override(tmp_path, capsys):
    path = mutate(tmp_path, "launch_example_4_5_3.toml",
                  {("launch", "end_time_s"): 150.0})
    code, out, err = run(["simulate", "launch", path, "--json", "--no-history"], capsys)
    assert_input_error(code, out, err, path, "launch.end_time_s = 150.0",
                       "steps of 2 ms", "above the limit 5e+04")
    path = EXAMPLES / "launch_example_4_5_3.toml"  # 2 s: 1000 steps
    code, out, err = run(["--resource-factor", "0.01", "simulate", "launch", path],
                         capsys)
    assert_input_error(code, out, err, path, "above the limit 500")
    code, out, _ = run(["simulate", "launch", path, "--json", "--no-history"], capsys)
    assert code == 0 and json.loads(out)["result"]["lockup_time"] > 0


def test_runaway_engine_speed_is_infeasible(tmp_path, capsys):
    # a constant 60 N·m and no drag: after 120 s the engine would turn > 25000 rpm
    path = mutate(tmp_path, "launch_example_4_5_3.toml",
                  {("launch", "end_time_s"): 120.0})
    code, out, err = run(["--resource-factor", "2", "simulate", "launch", path],
                         capsys)
    assert_input_error(code, out, err, path, "engine speed passes 25000 rpm")


@pytest.mark.parametrize("command", [["simulate", "accel"], ["design", "--no-report"]])
def test_markup_in_a_name_is_printed_literally(tmp_path, capsys, command):
    path = mutate(tmp_path, "vehicle_fwd_example_4_3.toml",
                  {("vehicle", "name"): "[/x] car [bold]"})
    code, out, err = run([*command, path], capsys)
    assert code == 0, err
    assert "[km/h]" in out  # units survive in the table headers
    if command[0] == "simulate":
        assert "[/x] car [bold]" in out


# -- accepted nonsense ---------------------------------------------------------------
def test_zero_frontal_area_is_refused(tmp_path, capsys):
    path = mutate(tmp_path, "vehicle_rwd_sedan.toml", {("vehicle", "frontal_area_m2"): 0})
    code, out, err = run(["design", path, "--no-report"], capsys)
    assert_input_error(code, out, err, path, "vehicle.frontal_area_m2 = 0")


def test_top_gear_that_holds_no_speed_is_infeasible(tmp_path, capsys):
    # a peaky engine and 10 % overdrive used to give "top speed 0.0 km/h at 0 rpm"
    path = mutate(tmp_path, "vehicle_awd_problem_4_6.toml", {
        ("engine", "torque_table_Nm"): [150, 190, 225, 240, 235, 2150, 185]})
    code, out, err = run(["design", path, "--no-report"], capsys)
    assert_input_error(code, out, err, path, "cannot hold any road speed")


def test_hot_clutch_is_warned(tmp_path, capsys):
    path = mutate(tmp_path, "launch_example_4_5_3.toml", {
        ("release", "release_time_s"): 8.0, ("launch", "end_time_s"): 10.0,
        ("launch", "thermal_mass_J_per_K"): 100.0})
    code, out, err = run(["simulate", "launch", path, "--json", "--no-history"], capsys)
    assert code == 0
    dt = json.loads(out)["result"]["temperature_rise"]
    assert dt > 300
    assert re.search(rf"warning: .*temperature rises by {dt:.4g} K", err)


def test_constant_torque_above_the_clutch_capacity_is_refused(tmp_path, capsys):
    path = mutate(tmp_path, "launch_example_4_5_3.toml",
                  {("constant_torque", "torque_Nm"): 500.0})
    code, out, err = run(["simulate", "launch", path], capsys)
    assert_input_error(code, out, err, path, "constant_torque.torque_Nm = 500.0",
                       "clutch capacity")


def test_infinite_module_is_refused(tmp_path, capsys):
    path = mutate(tmp_path, "box_layshaft_5speed.toml", {("box", "modules_mm"): [1e308]})
    code, out, err = run(["gears", path], capsys)
    assert_input_error(code, out, err, path, "box.modules_mm[0] = 1e+308")


@pytest.mark.parametrize("example, limit, ok", [
    ("clutch_example_4_5_2.toml", 100.0, False),
    ("clutch_example_4_5_2.toml", 400.0, True),
])
def test_max_pressure_is_checked(tmp_path, capsys, example, limit, ok):
    path = mutate(tmp_path, example, {("plate", "max_pressure_kPa"): limit})
    code, out, err = run(["clutch", path, "--json"], capsys)
    if ok:
        assert code == 0, err
        peak = json.loads(out)["results"]["peak_pressure"]
        assert peak <= limit * 1e3
    else:
        assert_input_error(code, out, err, path, "plate.max_pressure_kPa = 100.0",
                           "peak lining pressure")


@pytest.mark.parametrize("key, value", [("drag_coefficient", 0.3),
                                        ("frontal_area_m2", 2.2),
                                        ("air_density_kg_per_m3", 1.0)])
def test_drag_keys_beside_the_lumped_coefficient(tmp_path, capsys, key, value):
    path = mutate(tmp_path, "vehicle_fwd_example_4_3.toml", {("vehicle", key): value})
    code, out, err = run(["design", path, "--no-report"], capsys)
    assert_input_error(code, out, err, path, f"vehicle.{key} = {value!r}",
                       "not used beside aerodynamic_coefficient_kg_per_m")


@pytest.mark.parametrize("table, key, value, part", [
    ("design", "target_top_speed_kph", 150.0, "only used with top_gear = 'target_speed'"),
    ("design", "progression_factor", 0.85, "only used with spacing = 'progressive'"),
    ("vehicle", "front_torque_share", 0.4, 'not used with vehicle.drive = "fwd"'),
])
def test_ignored_design_keys(tmp_path, capsys, table, key, value, part):
    path = mutate(tmp_path, "vehicle_fwd_example_4_3.toml", {(table, key): value})
    code, out, err = run(["design", path, "--no-report"], capsys)
    assert_input_error(code, out, err, path, f"{table}.{key}", part)


def _train(tmp_path, edit):
    data = tomllib.loads((EXAMPLES / "train_simpson3.toml").read_text())
    edit(data["train"])
    path = tmp_path / "train.toml"
    path.write_text(tomli_w.dumps(data))
    return path


def test_train_member_typo_is_an_error(tmp_path, capsys):
    path = _train(tmp_path, lambda t: t["elements"][3].update(members=["C2x"]))
    code, out, err = run(["planetary", path], capsys)
    assert_input_error(code, out, err, path, 'train.elements[3].members[0] = "C2x"',
                       "is not a member")


def test_duplicate_gear_names(tmp_path, capsys):
    path = _train(tmp_path, lambda t: t["gears"][1].update(gear=t["gears"][0]["gear"]))
    code, out, err = run(["planetary", path, "--json"], capsys)
    assert_input_error(code, out, err, path, "train.gears[1].gear", "used twice")


def test_launch_dead_zone_longer_than_the_stroke(tmp_path, capsys):
    # the launch file's clutch tables are the clutch file's, with its rules
    path = mutate(tmp_path, "launch_example_4_5_9.toml",
                  {("actuation", "dead_zone_mm"): 6.0})
    code, out, err = run(["simulate", "launch", path], capsys)
    assert_input_error(code, out, err, path, "actuation.dead_zone_mm = 6.0",
                       "mm (max_pedal_travel_mm over the linkage ratio)")


def test_clutch_dead_zone_longer_than_the_stroke(tmp_path, capsys):
    path = mutate(tmp_path, "clutch_example_4_5_8.toml",
                  {("actuation", "dead_zone_mm"): 6.0})
    code, out, err = run(["clutch", path], capsys)
    assert_input_error(code, out, err, path, "actuation.dead_zone_mm = 6.0",
                       "mm (max_pedal_travel_mm over the linkage ratio)")


def test_empty_module_list(tmp_path, capsys):
    path = mutate(tmp_path, "box_layshaft_5speed.toml", {("box", "modules_mm"): []})
    code, out, err = run(["gears", path], capsys)
    assert_input_error(code, out, err, path, "box.modules_mm = []", "at least one")


def test_negative_planetary_max_error(capsys):
    code, out, err = run(["planetary", "--design", "2.5", "--max-error", "-1"], capsys)
    assert code == 2 and out == "" and len(err.strip().splitlines()) == 1
    assert "--max-error" in err


# -- messages ------------------------------------------------------------------------
def test_accel_names_the_file_and_the_key_in_its_units(tmp_path, capsys):
    path = mutate(tmp_path, "vehicle_fwd_example_4_3.toml", {
        ("design", "top_gear"): "target_speed",
        ("design", "target_top_speed_kph"): 600.0})
    code, out, err = run(["simulate", "accel", path], capsys)
    msg = assert_input_error(code, out, err, path,
                             "design.target_top_speed_kph = 600.0", "km/h")
    assert "m/s" not in msg


@pytest.mark.parametrize("example, table, key, value, rule", [
    ("clutch_example_4_5_8.toml", "plate", "groove_angle_deg", 200.0, "[0, 180) °"),
    ("box_layshaft_5speed.toml", "box", "pressure_angle_deg", 50.0, "[10, 35] °"),
    ("clutch_example_4_5_8.toml", "spring", "thickness_mm", 50.0, "[0.2, 20] mm"),
    ("clutch_example_4_5_8.toml", "plate", "inner_radius_mm", 200.0,
     "must be below plate.outer_radius_mm = 170.0"),
])
def test_rules_in_the_keys_units(tmp_path, capsys, example, table, key, value, rule):
    path = mutate(tmp_path, example, {(table, key): value})
    command = ["clutch"] if example.startswith("clutch") else ["gears"]
    code, out, err = run([*command, path], capsys)
    assert_input_error(code, out, err, path, f"{table}.{key} = {value!r}", rule)


def test_launch_errors_use_file_keys(tmp_path, capsys):
    path = mutate(tmp_path, "launch_example_4_5_9.toml",
                  {("plate", "inner_radius_mm"): 200.0})
    code, out, err = run(["simulate", "launch", path], capsys)
    assert_input_error(code, out, err, path, "plate.inner_radius_mm = 200.0",
                       "must be below plate.outer_radius_mm = 170.0")


def test_cross_key_errors_do_not_dump_the_table(tmp_path, capsys):
    path = mutate(tmp_path, "clutch_example_4_5_8.toml",
                  {("spring", "set_load_kgf"): 400.0})
    code, out, err = run(["clutch", path], capsys)
    msg = assert_input_error(code, out, err, path, "force_factor or set_load_kgf")
    assert "{" not in msg and len(msg) - len(str(path)) < 200


@pytest.mark.parametrize("example, command, table, key, value", [
    ("vehicle_fwd_example_4_3.toml", ["simulate", "accel", "--json"], "engine",
     "torque_polynomial_rpm", [1.0] * 10_000),
    ("clutch_example_4_5_2.toml", ["clutch"], "actuation", "release_lever_ratio", 1e308),
])
def test_no_runtime_warning_reaches_stderr(tmp_path, capsys, example, command, table,
                                           key, value):
    path = mutate(tmp_path, example, {(table, key): value})
    code, out, err = run([*command, path], capsys)  # RuntimeWarnings are errors here
    assert_input_error(code, out, err, path, f"{table}.{key}")
    assert "RuntimeWarning" not in err


@pytest.mark.parametrize("command", [["clutch"], ["simulate", "accel"],
                                     ["simulate", "launch"], ["design"]])
def test_bad_report_path_fails_before_any_output(tmp_path, capsys, command):
    report = tmp_path / "missing" / "r.html"
    code, out, err = run([*command, "-o", report], capsys)
    assert code == 2 and out == "" and len(err.strip().splitlines()) == 1
    assert "does not exist" in err and not report.parent.exists()


# -- also ---------------------------------------------------------------------------
def test_design_json_writes_no_report_unless_asked(tmp_path, capsys, monkeypatch):
    monkeypatch.chdir(tmp_path)
    code, out, _ = run(["design", "--json"], capsys)
    assert code == 0 and json.loads(out)["ratio_design"]["top_speed"] > 0
    assert list(tmp_path.iterdir()) == []
    code, _, _ = run(["design", "--json", "-o", tmp_path / "r.html"], capsys)
    assert code == 0 and (tmp_path / "r.html").exists()


@pytest.mark.parametrize("flag", ["-o", "--output", "--report"])
def test_accel_report_option_names(tmp_path, capsys, flag):
    report = tmp_path / "r.html"
    code, out, _ = run(["simulate", "accel", flag, report], capsys)
    assert code == 0 and report.read_text().startswith("<!DOCTYPE html>")
    assert f"report written to {report}" in out


def test_launch_report_echoes_inputs_as_written(tmp_path, capsys):
    report = tmp_path / "r.html"
    code, _, err = run(["simulate", "launch", EXAMPLES / "launch_example_4_5_9.toml",
                        "-o", report], capsys)
    assert code == 0, err
    html = report.read_text()
    assert "True" not in html and "<td>true</td>" in html
    assert "<td>1.657647945</td>" in html  # ten significant digits, as written
    assert "<td>0.830221333</td>" in html


def test_throttle_plot_of_a_constant_torque_launch(mplcleanup):
    from drivetrain.io.launch import default_launch_dict, launch_from_dict
    from drivetrain.plotting.engagement import plot_throttle_turns

    r = launch_from_dict(default_launch_dict()).study.run().results
    fig = plot_throttle_turns(r)
    throttle_ax = fig.axes[0]
    assert all(len(ln.get_xdata()) <= 2 for ln in throttle_ax.lines)  # no 0 % line
    assert "no throttle" in throttle_ax.texts[0].get_text()


def test_clutch_report_friction_plot_uses_the_plate(tmp_path, capsys):
    report = tmp_path / "r.html"
    path = mutate(tmp_path, "clutch_example_4_5_8.toml",
                  {("plate", "friction_coefficient"): 0.3,
                   ("plate", "static_friction_coefficient"): 0.4})
    code, _, err = run(["clutch", path, "-o", report], capsys)
    assert code == 0, err
    assert "μs = 0.4, μk = 0.3" in report.read_text()


def test_friction_plot_settles_at_the_kinetic_coefficient(mplcleanup):
    from drivetrain.plotting.clutch import plot_friction_coefficient

    fig = plot_friction_coefficient(static_friction_coefficient=0.4,
                                    kinetic_friction_coefficient=0.3)
    y = fig.axes[0].lines[0].get_ydata()
    assert abs(y[-1] - 0.3) < 1e-3


def test_ev_report_sizes_no_clutch(tmp_path, capsys):
    report = tmp_path / "r.html"
    code, _, err = run(["design", EXAMPLES / "vehicle_ev_two_speed.toml", "-o", report],
                       capsys)
    assert code == 0, err
    html = report.read_text()
    assert "Clutch sizing" not in html and "held at 0 rpm" not in html
    assert "motor drives from standstill" in html


def test_linear_torque_curve_runs(tmp_path, capsys):
    # the closed-form integrals used to fail with a numpy broadcast error
    path = mutate(tmp_path, "vehicle_fwd_example_4_3.toml",
                  {("engine", "torque_polynomial_rpm"): [0.0317, 55.24]})
    code, out, err = run(["simulate", "accel", path, "--json"], capsys)
    assert code == 0, err
    data = json.loads(out)
    assert 0 < data["time_0_100"] < 60 and 0 < data["top_speed"] < 150


def test_readme_states_the_python_version():
    assert "Python ≥ 3.11" in (ROOT / "README.md").read_text()


# -- the limit table -----------------------------------------------------------------
def _schema_keys():
    from drivetrain.io import clutch, gears, launch, schedule, vehicle
    from drivetrain.schemas import cvt as cvt_schema
    from drivetrain.schemas import shift as shift_schema
    from drivetrain.schemas import synchronizer as sync_schema

    keys = set()

    def walk(model, prefix):
        for name, f in model.model_fields.items():
            ann = f.annotation
            inner = getattr(ann, "__args__", ())
            sub = [a for a in (ann, *inner) if hasattr(a, "model_fields")]
            lists = [a for a in inner if hasattr(a, "model_fields")]
            if sub:
                walk(sub[0], f"{prefix}{name}.")
            elif lists:
                walk(lists[0], f"{prefix}{name}.")
            else:
                types = {ann, *inner}
                for t in list(types):
                    types |= set(getattr(t, "__args__", ()))
                if types & {int, float} and bool not in types:
                    keys.add(f"{prefix}{name}")

    from drivetrain.schemas.converter import ConverterFileSchema

    for schema in (vehicle.DesignFileSchema, launch.LaunchFileSchema,
                   clutch.ClutchFileSchema, gears.BoxFile, gears.TrainFile,
                   schedule.ScheduleFile, ConverterFileSchema,
                   sync_schema.SynchronizerFile, cvt_schema.CVTFileSchema,
                   shift_schema.ShiftFile):
        walk(schema, "")
    return keys


def test_every_numeric_key_has_a_limit_and_every_limit_a_key():
    keys = _schema_keys()
    assert keys, "no schema keys found"
    assert sorted(keys - set(LIMITS)) == []
    assert sorted(set(LIMITS) - keys - CSV_KEYS) == []
    assert CSV_KEYS <= set(LIMITS) and not CSV_KEYS & keys


def test_limits_document_is_current():
    doc = (ROOT / "docs" / "input-limits.md").read_text()
    assert limits_markdown() in doc


def test_every_example_is_within_its_limits(recwarn):
    from drivetrain.io.clutch import load_clutch
    from drivetrain.io.converter import load_converter
    from drivetrain.io.cvt import load_cvt
    from drivetrain.io.gears import load_box, load_train
    from drivetrain.io.launch import load_launch
    from drivetrain.io.schedule import load_schedule
    from drivetrain.io.shift import load_shift
    from drivetrain.io.vehicle import load_design

    def load_synchronizer(path):
        from drivetrain.io._base import load_file
        from drivetrain.schemas.synchronizer import synchronizer_box_from_dict

        return synchronizer_box_from_dict(load_file(path), str(path))

    readers = {"vehicle": load_design, "box": load_box, "train": load_train,
               "clutch": load_clutch, "launch": load_launch, "schedule": load_schedule,
               "converter": load_converter, "synchronizer": load_synchronizer,
               "cvt": load_cvt, "shift": load_shift}
    for path in sorted(EXAMPLES.glob("*.toml")):
        readers[path.name.split("_")[0]](path)
    assert not [w for w in recwarn if "unusual" in str(w.message)]


def test_limit_rules_read_as_ranges():
    lim = LIMITS["vehicle.mass_kg"]
    assert lim.rule() == "must be in [50, 100000] kg"
    assert lim.contains(50) and not lim.contains(49.9) and not lim.contains(np.nan)
    assert LIMITS["plate.groove_angle_deg"].rule() == "must be in [0, 180) °"


def test_readme_vehicle_sample_is_a_valid_design_file():
    from drivetrain.io.vehicle import load_design_text

    text = (ROOT / "README.md").read_text()
    sample = text.split("```toml\n")[1].split("\n```")[0]
    inputs = load_design_text(sample, "README.md")
    assert inputs.vehicle.mass == 1200


# -- found by the fuzz suite -------------------------------------------------------------
def test_power_per_kilogram_is_limited(tmp_path, capsys):
    path = mutate(tmp_path, "vehicle_rwd_sedan.toml",
                  {("engine", "torque_table_Nm"): [20000.0] * 8})
    code, out, err = run(["simulate", "accel", path], capsys)
    assert_input_error(code, out, err, path, "engine.torque_table_Nm",
                       "kW per kg of vehicle: must be at most 2 kW/kg")


def test_gearbox_table_with_road_speeds_of_no_road_vehicle(tmp_path, capsys):
    path = mutate(tmp_path, "vehicle_fwd_example_4_3.toml", {
        ("gearbox", "gear_ratios"): [0.5, 0.3], ("gearbox", "final_drive_ratio"): 0.5})
    code, out, err = run(["simulate", "accel", path], capsys)
    assert_input_error(code, out, err, path, "gearbox.gear_ratios[0] = 0.5",
                       "km/h at idle in first gear")


def test_progression_factor_above_one_is_refused(tmp_path, capsys):
    path = mutate(tmp_path, "vehicle_rwd_sedan.toml",
                  {("design", "progression_factor"): 1.2})
    code, out, err = run(["design", path, "--no-report"], capsys)
    assert_input_error(code, out, err, path, "design.progression_factor = 1.2",
                       "(0.5, 1]")


def test_spacing_that_does_not_decrease_is_infeasible():
    from drivetrain.library import default_engine, default_vehicle
    from drivetrain.workflows.ratio_design import GearRatioDesign

    d = GearRatioDesign(default_vehicle("rwd"), default_engine(), number_of_gears=6,
                        spacing="progressive", progression_factor=1.2)
    with pytest.raises(InfeasibleDesignError, match="do not decrease"):
        d.run()


@pytest.mark.parametrize("text, part", [
    ("[vehicle]\nmass_kg = " + "[" * 5000 + "]" * 5000 + "\n", "nested too deeply"),
    ("a" * (9 * 2**20), "larger than the 8 MiB"),
])
def test_pathological_files(tmp_path, capsys, text, part):
    path = tmp_path / "car.toml"
    path.write_text(text)
    code, out, err = run(["design", path, "--no-report"], capsys)
    assert_input_error(code, out, err, path, part)


def test_shaft_member_typo(tmp_path, capsys):
    path = _train(tmp_path, lambda t: t["shafts"][0].__setitem__(2, "outptu"))
    code, out, err = run(["planetary", path], capsys)
    assert_input_error(code, out, err, path, 'train.shafts[0][2] = "outptu"',
                       "output_member ('output')")


def test_line_break_in_a_name_keeps_the_error_on_one_line(tmp_path, capsys):
    path = _train(tmp_path, lambda t: t["sets"][0].update(name="a\nb", ring_teeth=30))
    code, out, err = run(["planetary", path], capsys)
    assert_input_error(code, out, err, path, "set a\\nb")


def test_readme_lists_every_option():
    import click

    from drivetrain.cli import cli

    readme = (ROOT / "README.md").read_text()
    ctx = click.Context(cli)
    missing = []

    def walk(group, path):
        for name in group.list_commands(ctx):
            cmd = group.get_command(ctx, name)
            if isinstance(cmd, click.Group):
                walk(cmd, f"{path} {name}")
                continue
            for p in cmd.params:
                if isinstance(p, click.Option) and not any(
                        re.search(rf"{re.escape(o)}\b", readme) for o in p.opts):
                    missing.append(f"{path} {name} {p.opts[0]}")

    walk(cli, "drivetrain")
    for p in cli.params:
        if isinstance(p, click.Option) and not any(o in readme for o in p.opts):
            missing.append(f"drivetrain {p.opts[0]}")
    assert missing == []


# -- the new-user review of this session ------------------------------------------------
@pytest.mark.parametrize("args, part", [
    (["simulate", "accel", "--shift", "9000"], "--shift 9000 rpm must lie above idle"),
    (["simulate", "accel", "--sweep", "10", "-o", "sweep.html"], "--sweep prints"),
    (["simulate", "accel", "examples/vehicle_ev_two_speed.toml", "--launch-rpm", "3000"],
     "electric motor starts in gear"),
    (["examples", "--only", "9.9"], "no example number starts with it"),
])
def test_cli_options_are_checked_in_their_own_terms(tmp_path, capsys, monkeypatch, args,
                                                    part):
    monkeypatch.chdir(ROOT)
    code, out, err = run(args, capsys)
    assert code == 2 and out == "" and part in err, err
    assert not (ROOT / "sweep.html").exists()


def test_resource_factor_reaches_the_tooth_search_of_the_design_report(tmp_path, capsys):
    report = tmp_path / "r.html"
    code, _, err = run(["--resource-factor", "1e-6", "design", "-o", report], capsys)
    assert code == 0, err
    assert "tooth search would examine" in report.read_text()
