from pathlib import Path

import pytest

from drivetrain.exceptions import InputFileError
from drivetrain.io.vehicle import (
    default_inputs,
    dumps_toml,
    load_design,
    load_design_text,
)
from drivetrain.units import RPM

EXAMPLES = sorted((Path(__file__).parents[1] / "examples").glob("vehicle_*.toml"))

GOOD = """
[vehicle]
mass_kg = 1200
wheel_radius_m = 0.3
aerodynamic_coefficient_kg_per_m = 0.35
[engine]
idle_speed_rpm = 1000
max_speed_rpm = 6000
torque_polynomial_rpm = [-4.45e-6, 0.0317, 55.24]
"""


@pytest.mark.parametrize("path", EXAMPLES, ids=lambda p: p.name)
def test_examples_load_and_round_trip(path):
    inputs = load_design(path)
    again = load_design_text(dumps_toml(inputs))
    assert again == inputs


def test_every_drive_layout_has_an_example():
    drives = {load_design(p).vehicle.drive for p in EXAMPLES}
    assert drives == {"fwd", "rwd", "awd"}


def test_default_is_example_4_3_1_car():
    i = default_inputs()
    assert i.vehicle.mass == 1200 and i.vehicle.front_weight_fraction == 0.58
    assert i.engine.max_speed == pytest.approx(6000 * RPM)


@pytest.mark.parametrize(
    "text,match",
    [
        (
            GOOD.replace("mass_kg = 1200", "mass_kg = -5"),
            r"vehicle\.mass_kg = -5.*must be in \[50, 100000\] kg",
        ),
        (GOOD.replace("mass_kg = 1200\n", ""), r"vehicle\.mass_kg is missing"),
        (
            GOOD.replace("wheel_radius_m = 0.3", "wheel_radius_m = 0"),
            r"vehicle\.wheel_radius_m = 0.*must be in \[0.1, 1.5\] m",
        ),
        (
            GOOD.replace("mass_kg = 1200", 'mass_kg = "heavy"'),
            r'vehicle\.mass_kg = "heavy"',
        ),
        (
            GOOD + "[road]\nadhesion_coefficient = 0\n",
            r"road\.adhesion_coefficient = 0",
        ),
        (
            GOOD.replace("[vehicle]", '[vehicle]\ndrive = "6wd"'),
            r'vehicle\.drive = "6wd"',
        ),
        (GOOD.replace("mass_kg = 1200", "mass_kg = = 1200"), r"malformed TOML.*line 3"),
        (GOOD.replace("mass_kg", "weight_kg"), r"weight_kg is not a known key"),
        (
            GOOD.replace(
                "torque_polynomial_rpm = [-4.45e-6, 0.0317, 55.24]",
                "torque_table_speed_rpm = [1000, 3000, 2000]\n"
                "torque_table_Nm = [100, 120, 110]",
            ),
            r"torque_table_speed_rpm.*strictly increase",
        ),
        (GOOD.replace("max_speed_rpm = 6000", "max_speed_rpm = 900"), r"max_speed"),
    ],
)
def test_bad_input_named(text, match):
    with pytest.raises(InputFileError, match=match):
        load_design_text(text, "car.toml")


def test_missing_file():
    with pytest.raises(InputFileError, match="not found"):
        load_design("/nonexistent/car.toml")


def test_json_round_trip(tmp_path):
    import json

    from drivetrain.io.vehicle import inputs_to_dict

    inputs = load_design(EXAMPLES[0])
    p = tmp_path / "car.json"
    p.write_text(json.dumps(inputs_to_dict(inputs)))
    assert load_design(p) == inputs


def test_malformed_json_names_line(tmp_path):
    p = tmp_path / "car.json"
    p.write_text('{"vehicle": {\n "mass_kg": 1200,,\n}}')
    with pytest.raises(InputFileError, match="line 2"):
        load_design(p)
