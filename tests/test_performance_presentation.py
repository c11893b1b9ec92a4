"""Plots, report section and the ``simulate accel`` command of the performance study."""

import json

import pytest
from click.testing import CliRunner

from drivetrain.cli.simulate_accel import command
from drivetrain.components import Gearbox
from drivetrain.components.powertrain import Powertrain, ShiftLogic, SlippingClutch
from drivetrain.exceptions import DrivetrainError
from drivetrain.library import default_engine, default_road, default_vehicle
from drivetrain.workflows.performance import PerformanceStudy
from drivetrain.workflows.project import performance_run

GEARBOX = Gearbox((3.58, 2.02, 1.35, 0.98, 0.81), final_drive_ratio=4.06)


def _study(vehicle, engine, gearbox, road=None, shift="max_speed", shift_time=0.5,
           launch_speed=None, **options):
    """A study of the engine and gearbox with a slipping-clutch launch."""
    pt = Powertrain(engine, gearbox, shift=ShiftLogic(shift, shift_time),
                    coupling=None if launch_speed is None else SlippingClutch(launch_speed))
    return PerformanceStudy(vehicle, pt, road, **options)


@pytest.fixture(scope="module")
def result():
    return _study(default_vehicle(), default_engine(), GEARBOX,
                            default_road()).run().results


def test_plots_return_figures(result, mplcleanup):
    from matplotlib.figure import Figure

    from drivetrain.plotting.performance import plot_acceleration, plot_traction_path

    fig = plot_acceleration(result)
    assert isinstance(fig, Figure) and len(fig.axes) == 2
    fig2 = plot_traction_path(result)
    assert isinstance(fig2, Figure)
    labels = [line.get_label() for line in fig2.axes[0].lines]
    assert "simulated path" in labels and "road load" in labels
    assert sum(lab.startswith("gear") for lab in labels) == 5
    import matplotlib.pyplot as plt

    _, ax = plt.subplots()
    assert plot_acceleration(result, ax=ax) is ax.figure


def test_report_section(mplcleanup):
    from drivetrain.report.performance import performance_section

    sec = performance_section(performance_run(
        default_vehicle(), Powertrain(default_engine(), GEARBOX), default_road()))
    html = "".join(sec.blocks)
    assert "0–100 km/h" in html and "N/P" in html
    assert html.count("<figure>") == 2 and html.count("<table>") == 2


def test_cli_default_table():
    out = CliRunner().invoke(command, [])
    assert out.exit_code == 0, out.output
    assert "0–100 km/h" in out.output and "Per gear" in out.output


def test_cli_json_is_strict(tmp_path):
    out = CliRunner().invoke(command, ["--json", "--shift", "optimal",
                                       "--shift-time", "0.3"])
    assert out.exit_code == 0
    data = json.loads(out.output)
    assert data["measures"]["time_0_100_s"] > 0
    assert "history" in data


def test_cli_vehicle_file_and_report(tmp_path):
    from pathlib import Path

    path = Path(__file__).resolve().parents[1] / "examples" / "vehicle_rwd_sedan.toml"
    report = tmp_path / "accel.html"
    out = CliRunner().invoke(command, [str(path), "--report", str(report)])
    assert out.exit_code == 0, out.output
    assert report.read_text().count("<figure>") == 2


def test_cli_sweep_json():
    out = CliRunner().invoke(command, ["--sweep", "200", "--json"])
    assert out.exit_code == 0
    data = json.loads(out.output)
    assert data["sweep"]["designs"] == 200
    assert len(data["results"]["time_0_100"]) == 200


@pytest.mark.parametrize("args", [["--shift", "fast"], ["--shift-time", "-1"],
                                  ["--launch-rpm", "200"], ["--sweep", "0"]])
def test_cli_bad_input_raises_drivetrain_error(args, tmp_path):
    report = tmp_path / "r.html"
    out = CliRunner().invoke(command, [*args, "--report", str(report)])
    assert isinstance(out.exception, DrivetrainError)
    assert not report.exists()


def test_cli_bad_file(tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text("[vehicle]\nmass_kg = -5\nwheel_radius_m = 0.3\n[engine]\n"
                   "idle_speed_rpm = 1000\nmax_speed_rpm = 6000\n"
                   "torque_polynomial_rpm = [100]\n")
    out = CliRunner().invoke(command, [str(bad)])
    assert isinstance(out.exception, DrivetrainError)


def test_wired_into_main_exit_status(tmp_path):
    from drivetrain.cli import simulate

    if ("simulate_accel", "accel") not in simulate.SIMULATIONS:
        pytest.skip("the lead has not wired `simulate accel` yet")
    from drivetrain.cli import main

    with pytest.raises(SystemExit) as exc:
        main(["simulate", "accel", "--shift", "fast"])
    assert exc.value.code == 2


def test_cli_steep_slope_table_shows_not_possible_and_true_max_speed(tmp_path):
    """On a 20° slope the sedan's upper gears cannot hold the road: their top
    speed is N/P, not 0.0; the run ends at a balance speed below the upshift
    speed and the not-reached note quotes that speed (the highest of the
    time history), not the start speed of a gear never shifted into."""
    from pathlib import Path

    src = Path(__file__).resolve().parents[1] / "examples" / "vehicle_rwd_sedan.toml"
    path = tmp_path / "steep.toml"
    path.write_text(src.read_text().replace("slope_deg = 0", "slope_deg = 20"))
    out = CliRunner().invoke(command, [str(path)])
    assert out.exit_code == 0, out.output
    cells = [c.strip() for ln in out.output.splitlines() for c in ln.split("│")]
    assert "N/P" in cells and "0.0" not in cells
    data = json.loads(CliRunner().invoke(command, [str(path), "--json"]).output)
    assert min(data["top_speed_per_gear"]) == 0.0   # gears that cannot hold it
    assert data["time_0_100"] is None
    v_hist = max(data["history"]["speed"])
    v_max = data["max_speed_attained"]
    assert v_max == pytest.approx(v_hist, rel=2e-3)
    assert f"not reached (max {v_max * 3.6:.1f} km/h)" in out.output
