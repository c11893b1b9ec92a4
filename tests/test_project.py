"""The design project: one workflow computes what the report shows; report/CLI format it."""

import dataclasses
import json

import numpy as np
import pytest

from drivetrain.cli import main
from drivetrain.exceptions import InputFileError
from drivetrain.io.vehicle import default_inputs, load_design_text, project_from_inputs
from drivetrain.library import default_engine, default_vehicle
from drivetrain.workflows import clutch_design, performance, ratio_design, tooth_design
from drivetrain.workflows.clutch_design import ClutchSizing
from drivetrain.workflows.project import (
    CLUTCH_SIZING_OPTIONS,
    DesignProject,
    DesignProjectResult,
    tooth_search_options,
)
from drivetrain.workflows.ratio_design import GearRatioDesign


@pytest.fixture(scope="module")
def project():
    inputs = default_inputs()
    return project_from_inputs(inputs, "default_vehicle.toml").run().results


def test_bundle_holds_every_report_step(project):
    assert isinstance(project, DesignProjectResult)
    inputs = default_inputs()
    alone = GearRatioDesign(inputs.vehicle, inputs.engine, inputs.road,
                            **inputs.design).run().results
    np.testing.assert_array_equal(project.ratio_design.overall_ratios,
                                  alone.overall_ratios)
    assert project.gearbox_need.final_drive_ratio == alone.final_drive_ratio
    perf = project.performance.results
    np.testing.assert_allclose(perf.overall_ratios, alone.gearbox().overall_ratios)
    assert project.tooth_numbers.layout == "transaxle"  # the default car is FWD
    assert project.tooth_numbers.gear_ratios == tuple(alone.gearbox_ratios.tolist())
    sized = ClutchSizing(inputs.engine.max_torque, **CLUTCH_SIZING_OPTIONS).run().results
    assert project.clutch_sizing.to_dict() == sized.to_dict()
    assert project.inputs["vehicle"]["mass_kg"] == inputs.vehicle.mass
    with pytest.raises(dataclasses.FrozenInstanceError):
        project.source = "elsewhere"


def test_report_only_formats_the_bundle(project, monkeypatch, mplcleanup):
    from drivetrain.report.design import design_report

    def no_computing(*args, **kwargs):
        raise AssertionError("the report ran a workflow")

    for cls in (ratio_design.GearRatioDesign, performance.PerformanceStudy,
                tooth_design.ToothNumberDesign, clutch_design.ClutchSizing):
        monkeypatch.setattr(cls, "run", no_computing)
    monkeypatch.setattr(ratio_design, "adhesion_study", no_computing)
    monkeypatch.setattr(ratio_design, "gearbox_need", no_computing)
    html = design_report(project)
    for title in ("The need for a gearbox", "Gear-ratio design", "Full-throttle "
                  "performance", "Tooth numbers (transaxle box)", "Clutch sizing"):
        assert title in html
    assert f"{project.performance.results.top_speed * 3.6:.1f}" in html
    assert html.count("data:image/svg+xml;base64,") == 8


def test_layout_follows_the_drive_and_tooth_range_the_first_gear():
    assert tooth_search_options([3.5, 1.0], "fwd") == {"layout": "transaxle",
                                                      "max_teeth": 80}
    assert tooth_search_options([3.5, 1.0], "rwd") == {"layout": "layshaft",
                                                      "max_teeth": 60}
    assert tooth_search_options([5.0, 1.0], "awd")["max_teeth"] == 73  # 14·5·1.02 + 1


def test_summary_only_project_skips_the_report_steps():
    r = DesignProject(default_vehicle("rwd"), default_engine(), full=False).run().results
    assert r.performance is None and r.tooth_numbers is None and r.clutch_sizing is None
    assert r.ratio_design.number_of_gears == 5


CAR = """
[vehicle]
mass_kg = 1200
wheel_radius_m = 0.30
aerodynamic_coefficient_kg_per_m = 0.35
[engine]
idle_speed_rpm = 1000
max_speed_rpm = 6000
torque_polynomial_rpm = [-4.45e-6, 0.0317, 55.24]
[design]
overdrive = -0.1
"""


def test_bad_design_option_names_the_file_key():
    with pytest.raises(InputFileError, match=r"^car.toml: design.overdrive = -0.1: "):
        project_from_inputs(load_design_text(CAR, "car.toml"), "car.toml")


def test_cli_design_spacing_option(capsys, tmp_path):
    with pytest.raises(SystemExit) as exc:
        main(["design", "--json", "--no-report", "--spacing", "progressive"])
    assert exc.value.code == 0
    got = json.loads(capsys.readouterr().out)["ratio_design"]
    inputs = default_inputs()
    want = GearRatioDesign(inputs.vehicle, inputs.engine, inputs.road,
                           **{**inputs.design, "spacing": "progressive"}).run().results
    np.testing.assert_allclose(got["overall_ratios"], want.overall_ratios, rtol=1e-12)
    assert got["inputs"]["design"]["spacing"] == "progressive"
    with pytest.raises(SystemExit) as exc:
        main(["design", "--no-report", "--spacing", "harmonic"])
    assert exc.value.code == 2
    assert "harmonic" in capsys.readouterr().err
