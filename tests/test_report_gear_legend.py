"""The per-gear table's "N/P" cells are explained where they show."""

from __future__ import annotations

from click.testing import CliRunner

from drivetrain.cli import cli
from drivetrain.components import Gearbox, Road
from drivetrain.components.powertrain import Powertrain
from drivetrain.library import default_engine, default_road, default_vehicle
from drivetrain.report.performance import gear_legend, gear_rows
from drivetrain.workflows.performance import PerformanceStudy


def _result(gearbox, road):
    return PerformanceStudy(default_vehicle(), Powertrain(default_engine(), gearbox),
                            road).run().results


def test_the_legend_explains_each_kind_of_not_possible_cell():
    # the default car: the low gears cannot reach 120 km/h (passing N/P)
    r = _result(Gearbox((3.58, 2.02, 1.35, 0.98, 0.81), final_drive_ratio=4.06),
                default_road())
    rows = gear_rows(r)
    assert any(row[5] == "N/P" for row in rows)
    assert all(row[3] != "N/P" for row in rows)
    legend = gear_legend(r)
    assert legend.startswith("N/P = not possible.")
    assert "80–120 km/h" in legend and "top speed" not in legend
    # a steep road: the top gears cannot hold it (top speed N/P)
    steep = _result(Gearbox((3.58, 2.02, 1.35, 0.98, 0.81), final_drive_ratio=4.06),
                    Road(slope=0.2))
    assert any(row[3] == "N/P" for row in gear_rows(steep))
    assert "top speed: no speed" in gear_legend(steep)


def test_no_legend_without_a_not_possible_cell():
    # a close-ratio box in which every gear passes 80-120 km/h on the level
    r = _result(Gearbox((1.3, 1.15, 1.0, 0.9, 0.81), final_drive_ratio=3.0),
                default_road())
    assert all("N/P" not in row for row in gear_rows(r))
    assert gear_legend(r) is None


def test_the_command_line_prints_the_legend_under_the_table():
    out = CliRunner().invoke(cli, ["simulate", "accel"])
    assert out.exit_code == 0, out.output
    table_end = out.output.index("Per gear")
    assert "N/P = not possible." in out.output[table_end:]
