"""``simulate launch`` command, launch files, plots and report section."""

import json
from pathlib import Path

import pytest
from click.testing import CliRunner

from drivetrain.cli.simulate_launch import command, run_launch
from drivetrain.exceptions import InputFileError
from drivetrain.io.launch import (
    default_launch_dict,
    dumps_toml,
    load_launch,
    loads_launch,
)

ROOT = Path(__file__).resolve().parents[1]


def _invoke(args):
    return CliRunner().invoke(command, args, standalone_mode=False, catch_exceptions=True)


def test_default_scenario_json():
    res = _invoke(["--json", "--no-history"])
    assert res.exit_code == 0, res.output
    d = json.loads(res.output)
    assert d["result"]["lockup_time"] > 1.0
    assert "history" not in d["result"]
    assert d["result"]["events"][-1]["event"] == "lockup"


def test_example_files_run_and_report(tmp_path, mplcleanup):
    out = tmp_path / "launch.html"
    for name in ("launch_example_4_5_3.toml", "launch_example_4_5_9.toml"):
        res = _invoke([str(ROOT / "examples" / name), "-o", str(out)])
        assert res.exit_code == 0, res.output
        assert "locks up" in res.output
        assert out.read_text().count("<img") == 4


def test_round_trip():
    inputs = load_launch(ROOT / "examples" / "launch_example_4_5_3.toml")
    again = loads_launch(dumps_toml(inputs.data))
    assert again.data == inputs.data


@pytest.mark.parametrize(
    "table, key, value, match",
    [
        ("release", "release_time_s", 0.0, "release.release_time_s"),
        ("release", "release_time_s", -1.0, "release.release_time_s"),
        ("launch", "throttle_percent", 120.0, "launch.throttle_percent"),
        ("road", "slope_deg", 95.0, "road.slope_deg"),
        ("launch", "release_s", 1.0, "not a known key"),
        ("launch", "gear", 2, "launch.gear = 2"),
        ("constant_torque", "inertia_kg_m2", 0.0, "constant_torque.inertia_kg_m2"),
        ("constant_torque", "torque_Nm", -5.0, "constant_torque.torque_Nm"),
        ("gearbox", "output_inertia_kg_m2", -0.1, "gearbox.output_inertia_kg_m2"),
    ],
)
def test_bad_files_give_one_line_errors(tmp_path, table, key, value, match):
    d = default_launch_dict()
    d.setdefault(table, {})[key] = value
    p = tmp_path / "bad.toml"
    p.write_text(dumps_toml(d))
    out = tmp_path / "r.html"
    res = _invoke([str(p), "-o", str(out)])
    assert isinstance(res.exception, InputFileError)
    assert match in str(res.exception)
    assert not out.exists()


def test_slope_the_vehicle_cannot_hold(tmp_path):
    from drivetrain.exceptions import InfeasibleDesignError

    d = default_launch_dict()
    d["road"] = {"slope_deg": 45.0}
    p = tmp_path / "steep.toml"
    p.write_text(dumps_toml(d))
    with pytest.raises(InfeasibleDesignError, match="cannot be held"):
        run_launch(p)


def test_throttle_needs_engine_table():
    d = default_launch_dict()
    d["launch"]["throttle_scenario"] = "sudden"
    with pytest.raises(InputFileError, match="engine"):
        from drivetrain.io.launch import launch_from_dict

        launch_from_dict(d)


def test_engine_table_with_throttle_runs():
    from drivetrain.io.launch import launch_from_dict

    d = default_launch_dict()
    del d["constant_torque"]
    d["engine"] = {"idle_speed_rpm": 1000, "max_speed_rpm": 6000, "inertia_kg_m2": 0.25,
                   "torque_polynomial_rpm": [-4.45e-6, 0.0317, 55.24]}
    d["launch"].update(throttle_scenario="sudden", throttle_percent=35)
    r = launch_from_dict(d).study.run().results
    assert r.locked and r.energy_balance_error < 1e-3
    # the engine's inertia is the engine side of the two-inertia model: > 0
    d["engine"]["inertia_kg_m2"] = 0.0
    with pytest.raises(InputFileError, match=r"engine\.inertia_kg_m2 = 0\.0: must be > 0"):
        launch_from_dict(d, "x.toml")


def test_plots_return_figures(mplcleanup):
    import numpy as np

    from drivetrain.plotting import engagement as ep
    from drivetrain.units import RPM
    from drivetrain.workflows.engagement import (
        launch_quality_map,
        table_4_11_powertrain,
        table_4_11_vehicle,
    )

    _, r = run_launch()
    for f in (ep.plot_speeds_torques, ep.plot_powers, ep.plot_vehicle_motion,
              ep.plot_throttle_turns):
        fig = f(r)
        assert fig.axes
    m = launch_quality_map(table_4_11_vehicle(), table_4_11_powertrain(), 1000 * RPM,
                           110.0, np.linspace(0.5, 2, 5), np.array([[40.0], [60.0]]))
    assert ep.plot_launch_map(m, "friction_loss").axes


def test_text_output_names_events_and_no_stall_in_words():
    res = CliRunner().invoke(command, [])
    assert res.exit_code == 0, res.output
    assert "clutch locks up" in res.output and "vehicle starts moving" in res.output
    assert "breakpoint" not in res.output and "vehicle_starts" not in res.output
    stall = next(line for line in res.output.splitlines() if "engine stall" in line)
    cells = [c.strip() for c in stall.split("│")[1:-1]]
    assert cells == ["engine stall", "none", ""]
