"""Bad-input messages show the value as the file wrote it (schemas._source).

Every test writes a file, reads it with the package's reader and checks the
one-line message: the key path, then the token exactly as written in the file
(``1e12``, ``1_000``, ``0x10``, ``1.50``, ``-0.0``, ``inf``, ``"1200"``), the
rule; a relation names every key involved. Input given as a Python dict has
no text: its message shows the dict's value.
"""

import csv
import io
import re
import tomllib
import warnings
from pathlib import Path

import pytest

from drivetrain.exceptions import InputFileError, ParameterError, RangeWarning
from drivetrain.io.converter import load_converter
from drivetrain.io.cvt import load_cvt
from drivetrain.io.vehicle import load_design, load_design_text
from drivetrain.schemas._source import (
    as_written,
    csv_cell,
    json_tokens,
    remember,
    toml_tokens,
)

ROOT = Path(__file__).resolve().parents[1]
EXAMPLES = ROOT / "examples"
DESIGN = (EXAMPLES / "vehicle_fwd_example_4_3.toml").read_text()


def _design_error(tmp_path, old, new, name="car.toml"):
    assert old in DESIGN
    path = tmp_path / name
    path.write_text(DESIGN.replace(old, new, 1))
    with pytest.raises(InputFileError) as exc:
        load_design(path)
    msg = str(exc.value)
    assert "\n" not in msg and msg.startswith(f"{path}: ")
    return msg.removeprefix(f"{path}: ")


@pytest.mark.parametrize("token, rule", [
    ("1e12", "must be in [50, 100000] kg"),
    ("1_000_000", "must be in [50, 100000] kg"),
    ("0x10", "must be in [50, 100000] kg"),
    ("0o777777", "must be in [50, 100000] kg"),
    ("12.0e5", "must be in [50, 100000] kg"),
    ("-0.0", "must be in [50, 100000] kg"),
    ("inf", "finite"),
    ("-inf", "finite"),
    ("nan", "finite"),
    ('"1200"', "must be a number in [50, 100000] kg (written without quotes)"),
    ("'1200'", "must be a number in [50, 100000] kg (written without quotes)"),
    ("true", "must be a number in [50, 100000] kg"),
])
def test_a_number_is_shown_as_written(tmp_path, token, rule):
    msg = _design_error(tmp_path, "mass_kg = 1200", f"mass_kg = {token}  # comment")
    assert msg.startswith(f"vehicle.mass_kg = {token}: "), msg
    assert rule in msg


def test_a_trailing_zero_is_kept(tmp_path):
    msg = _design_error(tmp_path, "driveline_efficiency = 0.85",
                        "driveline_efficiency = 1.50")
    assert msg == "vehicle.driveline_efficiency = 1.50: must be in [0.5, 1]"


def test_a_string_keeps_its_quotes(tmp_path):
    msg = _design_error(tmp_path, 'drive = "fwd"', 'drive = "front"')
    assert msg.startswith('vehicle.drive = "front": ')
    msg = _design_error(tmp_path, 'drive = "fwd"', "drive = 'front'")
    assert msg.startswith("vehicle.drive = 'front': ")


def test_an_array_element_is_shown_as_written(tmp_path):
    old = "torque_polynomial_rpm = [-4.45e-6, 0.0317, 55.24]"
    msg = _design_error(tmp_path, old, 'torque_polynomial_rpm = [-4.45e-6, "0.0317", 55.24]')
    assert msg.startswith('engine.torque_polynomial_rpm[1] = "0.0317": ')
    msg = _design_error(tmp_path, old, "torque_polynomial_rpm = [-4.45e-6, nan, 55.24]")
    assert msg.startswith("engine.torque_polynomial_rpm[1] = nan: ")


def test_a_whole_array_is_shown_on_one_line(tmp_path):
    coefficients = ", ".join(["1.0"] * 8)
    msg = _design_error(tmp_path, "torque_polynomial_rpm = [-4.45e-6, 0.0317, 55.24]",
                        "torque_polynomial_rpm = [\n  -4.45e-6,  # a\n  0.0317,\n  "
                        f"{coefficients},\n]")
    assert msg.startswith(
        f"engine.torque_polynomial_rpm = [-4.45e-6, 0.0317, {coefficients}]: "
        "needs 1 to 8 coefficients, got 10"), msg


def test_an_inline_table_key_is_shown_as_written(tmp_path):
    table = DESIGN.split("[vehicle]\n", 1)[1].split("\n\n", 1)[0]
    inline = "vehicle = {" + ", ".join(table.splitlines()) + "}"
    text = DESIGN.replace(f"[vehicle]\n{table}", inline.replace("mass_kg = 1200",
                                                               "mass_kg = 12.0e5"))
    path = tmp_path / "inline.toml"
    path.write_text(text)
    with pytest.raises(InputFileError, match=re.escape(
            "vehicle.mass_kg = 12.0e5: must be in [50, 100000] kg")):
        load_design(path)


def test_a_range_warning_shows_the_value_as_written(tmp_path):
    path = tmp_path / "car.toml"
    path.write_text(DESIGN.replace("mass_kg = 1200", "mass_kg = 45_000"))
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always", RangeWarning)
        try:
            load_design(path)
        except InputFileError:
            pass
    texts = [str(w.message) for w in caught if issubclass(w.category, RangeWarning)]
    assert any("vehicle.mass_kg = 45_000 is unusual" in t for t in texts), texts


def test_dict_input_shows_the_dicts_value():
    from drivetrain.schemas.vehicle import inputs_from_dict

    data = tomllib.loads(DESIGN)
    data["vehicle"]["mass_kg"] = -5
    with pytest.raises(InputFileError) as exc:
        inputs_from_dict(data, "<dict>")
    assert str(exc.value) == "<dict>: vehicle.mass_kg = -5: must be in [50, 100000] kg"


def test_a_stale_text_never_names_a_wrong_value():
    """Text kept under a name, then a dict validated under it: the dict's value."""
    from drivetrain.schemas.vehicle import inputs_from_dict

    remember("same-name", DESIGN.replace("mass_kg = 1200", "mass_kg = 1e12"))
    data = tomllib.loads(DESIGN)
    data["vehicle"]["mass_kg"] = 3e5
    with pytest.raises(InputFileError) as exc:
        inputs_from_dict(data, "same-name")
    assert "vehicle.mass_kg = 300000.0: " in str(exc.value)


def test_text_read_as_a_string_is_looked_up_too():
    text = DESIGN.replace("mass_kg = 1200", "mass_kg = 1E+12")
    with pytest.raises(InputFileError, match=re.escape("text.toml: vehicle.mass_kg = 1E+12:")):
        load_design_text(text, "text.toml")


# -- relations between keys -----------------------------------------------------------
@pytest.mark.filterwarnings("ignore::drivetrain.exceptions.RangeWarning")
def test_engine_speeds_name_both_keys(tmp_path):
    msg = _design_error(tmp_path, "max_speed_rpm = 6000", "max_speed_rpm = 9_00")
    assert msg.startswith("engine.idle_speed_rpm = 1000 must be below "
                          "engine.max_speed_rpm = 9_00"), msg


def test_gear_ratios_name_both_elements(tmp_path):
    path = tmp_path / "car.toml"
    path.write_text(DESIGN + "\n[gearbox]\ngear_ratios = [3.50, 2.0, 2.00, 1.0]\n"
                    "final_drive_ratio = 3.5\n")
    with pytest.raises(InputFileError) as exc:
        load_design(path)
    assert "gearbox.gear_ratios[2] = 2.00 must be below gearbox.gear_ratios[1] = 2.0" \
        in str(exc.value)


def _cvt_error(tmp_path, example, edits):
    text = (EXAMPLES / example).read_text()
    for old, new in edits:
        assert old in text
        text = text.replace(old, new, 1)
    path = tmp_path / example
    path.write_text(text)
    with pytest.raises(InputFileError) as exc:
        load_cvt(path)
    return str(exc.value).removeprefix(f"{path}: ")


def test_cvt_ratio_limits_name_both_keys(tmp_path):
    msg = _cvt_error(tmp_path, "cvt_electric.toml",
                     [("min_ratio = 0.5", "min_ratio = 2.50"),
                      ("max_ratio = 2.5", "max_ratio = 2.0")])
    assert msg == ("electric.min_ratio = 2.50 must be below electric.max_ratio = 2.0 "
                   "(ratio range inverted)")


def test_belt_centre_distance_names_the_radius(tmp_path):
    msg = _cvt_error(tmp_path, "cvt_belt.toml",
                     [("centre_distance_mm = 180", "centre_distance_mm = 1.4e2")])
    assert msg.startswith("belt.centre_distance_mm = 1.4e2 must exceed twice "
                          "belt.outer_radius_mm = 75, 150 mm")


def test_converter_table_names_both_entries(tmp_path):
    text = (EXAMPLES / "converter_passenger_car.toml").read_text()
    text = text.replace("0.40, 0.45", "0.40, 0.400", 1)
    path = tmp_path / "tc.toml"
    path.write_text(text)
    with pytest.raises(InputFileError) as exc:
        load_converter(path)
    assert str(exc.value) == (
        f"{path}: converter.speed_ratio[16] = 0.40 must be below "
        "converter.speed_ratio[17] = 0.400 (ν strictly increases)")


def _schedule_error(tmp_path, old, new):
    text = (EXAMPLES / "schedule_zf6hp26.toml").read_text()
    assert old in text
    path = tmp_path / "s.toml"
    path.write_text(text.replace(old, new, 1))
    from drivetrain import library
    from drivetrain.schemas.schedule import schedule_from_dict

    data = tomllib.loads(path.read_text())
    remember(str(path), path.read_text())
    with pytest.raises(InputFileError) as exc:
        schedule_from_dict(data, str(path), library.train)
    return str(exc.value).removeprefix(f"{path}: ")


def test_schedule_relations_name_both_entries(tmp_path):
    msg = _schedule_error(tmp_path, "downshift_kph = [10, 20, 40]",
                          "downshift_kph = [10, 3.5e1, 40]")
    assert msg == ("schedule.pairs[0].downshift_kph[1] = 3.5e1 must be below "
                   "schedule.pairs[0].upshift_kph[1] = 30 at schedule.throttle[1] = 0.5 "
                   "(hysteresis: the downshift line is left of the upshift line)")
    msg = _schedule_error(tmp_path, "unlock_kph = [35, 52, 95]",
                          "unlock_kph = [35, 60.0, 95]")
    assert msg == ("schedule.lockup[0].unlock_kph[1] = 60.0 must be below "
                   "schedule.lockup[0].lock_kph[1] = 60 at schedule.throttle[1] = 0.5 "
                   "(hysteresis)")
    msg = _schedule_error(tmp_path, "upshift_kph = [35, 70, 135]\ndownshift_kph = [25, 50",
                          "upshift_kph = [35, 5e1, 135]\ndownshift_kph = [25, 40")
    assert msg == ("schedule.pairs[1].upshift_kph[1] = 50 must be below "
                   "schedule.pairs[2].upshift_kph[1] = 5e1 at schedule.throttle[1] = 0.5 "
                   "(the lines increase from gear to gear, otherwise a gear is skipped "
                   "unintentionally)")


def test_a_model_rule_lists_its_keys_with_their_values(tmp_path):
    msg = _design_error(tmp_path, "slope_deg = 0", "slope_deg = 0\ngrade_percent = 1.0")
    assert msg == ("road: give slope_deg or grade_percent, not both "
                   "(road.slope_deg = 0, road.grade_percent = 1.0)")


def test_an_ignored_key_names_the_option_that_ignores_it(tmp_path):
    msg = _design_error(tmp_path, 'spacing = "geometric"',
                        'spacing = "geometric"\nprogression_factor = 0.850')
    assert msg == ("design.progression_factor = 0.850: only used with spacing = "
                   "'progressive', not design.spacing = \"geometric\" (remove it)")


# -- CSV cells ------------------------------------------------------------------------
def test_a_cycle_cell_is_shown_as_written(tmp_path):
    from drivetrain.io.cycle import load_cycle

    path = tmp_path / "c.csv"
    path.write_text('# title: t\ntime_s,speed_kph\n0,0\n1,"1e400"\n')
    with pytest.raises(ParameterError) as exc:
        load_cycle(path)
    assert str(exc.value) == (f"{path}: row 4, column 'speed_kph': value "
                              "'\"1e400\"' must be finite")
    path.write_text("# title: t\ntime_s,speed_kph\n0,0\n1,5.0e3\n")
    with pytest.raises(ParameterError, match=re.escape("value '5.0e3' (5000 km/h)")):
        load_cycle(path)


def test_a_fleet_cell_is_shown_as_written(tmp_path):
    from drivetrain import library
    from drivetrain.io.fleet import load_fleet

    text = library.path("fleets", "eurosegment_cars").read_text(encoding="utf-8")
    lines = text.splitlines(keepends=True)
    head = next(i for i, ln in enumerate(lines) if not ln.startswith("#"))
    header = next(csv.reader([lines[head]]))
    column = header.index("Fuel Engine-Max torque")
    row = next(csv.reader([lines[head + 1]]))
    row[column] = "2.5e4"
    buf = io.StringIO()
    csv.writer(buf, quoting=csv.QUOTE_ALL, lineterminator="\n").writerow(row)
    lines[head + 1] = buf.getvalue()
    path = tmp_path / "fleet.csv"
    path.write_text("".join(lines), encoding="utf-8")
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always", RangeWarning)
        table = load_fleet(path)
    assert table.skipped and table.skipped[0].startswith(
        f"{path}: row 1 (line {head + 2}, ")
    assert "Fuel Engine-Max torque = '\"2.5e4\"': must be in [20, 2500]" in \
        table.skipped[0]
    assert any(table.skipped[0] == str(w.message) for w in caught)


def test_csv_cell_falls_back_to_the_parsed_text():
    remember("cells.csv", "a,b\n1,2\n", "csv")
    assert csv_cell("cells.csv", 2, "b", "2") == "'2'"
    assert csv_cell("cells.csv", 2, "b", "3") == "'3'"  # not what the file has
    assert csv_cell("cells.csv", 9, "b", "x") == "'x'"  # no such line
    assert csv_cell("nowhere.csv", 2, "b", "2") == "'2'"


# -- the scanner ----------------------------------------------------------------------
def _walk(obj, path=()):
    yield path, obj
    if isinstance(obj, dict):
        for k, v in obj.items():
            yield from _walk(v, (*path, k))
    elif isinstance(obj, list):
        for i, v in enumerate(obj):
            yield from _walk(v, (*path, i))


def _same(a, b):
    if isinstance(a, float) and a != a:
        return isinstance(b, float) and b != b
    return type(a) is type(b) and a == b


TRICKY = '''\
a = 1_000
b.c = 0x10
"q.k" = "str # not a comment"
'lit' = 'x'
ml = """two
lines"""
arr = [
  1, # c
  [2, 3], {x = 1.50, y.z = -0.0},
]
when = 1979-05-27 07:32:00Z
[[t]]
v = inf
[t.sub]
w = nan
[[t]]
v = +inf
[[t.u]]
k = 'a'
'''


@pytest.mark.parametrize("path", [
    *sorted([*EXAMPLES.glob("*.toml"), *(ROOT / "src/drivetrain/library").rglob("*.toml")]),
    "tricky"], ids=lambda p: getattr(p, "name", p))
def test_every_token_parses_to_the_value_tomllib_reads(path):
    text = TRICKY if path == "tricky" else path.read_text(encoding="utf-8")
    data = tomllib.loads(text)
    tokens = toml_tokens(text)
    values = dict(_walk(data))
    for key, token in tokens.items():
        assert key in values, key
        assert _same(tomllib.loads(f"v = {token}")["v"], values[key]), (key, token)
    for key, value in values.items():
        if key and not isinstance(value, (dict, list)):
            assert key in tokens, key  # every scalar has its token


def test_tricky_tokens():
    t = toml_tokens(TRICKY)
    assert t[("a",)] == "1_000" and t[("b", "c")] == "0x10"
    assert t[("q.k",)] == '"str # not a comment"'
    assert t[("arr", 2, "x")] == "1.50" and t[("arr", 2, "y", "z")] == "-0.0"
    assert t[("t", 1, "v")] == "+inf" and t[("t", 0, "sub", "w")] == "nan"
    assert t[("t", 1, "u", 0, "k")] == "'a'"
    assert t[("when",)] == "1979-05-27 07:32:00Z"
    remember("tricky.toml", TRICKY)
    assert as_written("tricky.toml", "arr", [1, [2, 3], {"x": 1.5, "y": {"z": -0.0}}]) \
        == "[1, [2, 3], {x = 1.50, y.z = -0.0}]"
    assert as_written("tricky.toml", "ml", "two\nlines") == '"""two\\nlines"""'
    assert as_written("tricky.toml", "t[1].v", float("inf")) == "+inf"
    assert as_written("tricky.toml", "t[1].v", 5.0) == "5.0"  # not the file's value


def test_a_json_file_shows_its_values_as_written(tmp_path):
    import json

    text = json.dumps(tomllib.loads(DESIGN), indent=2)
    path = tmp_path / "car.json"
    path.write_text(text.replace('"mass_kg": 1200', '"mass_kg": 1.2e12'))
    with pytest.raises(InputFileError, match=re.escape(
            "vehicle.mass_kg = 1.2e12: must be in [50, 100000] kg")):
        load_design(path)
    path.write_text(text.replace('"drive": "fwd"', '"drive": "front"'))
    with pytest.raises(InputFileError, match=re.escape('vehicle.drive = "front": ')):
        load_design(path)


@pytest.mark.parametrize("path", sorted(EXAMPLES.glob("*.toml")), ids=lambda p: p.name)
def test_every_json_token_parses_to_the_value_json_reads(path):
    import json

    data = tomllib.loads(path.read_text(encoding="utf-8"))
    for indent in (None, 2):
        text = json.dumps(data, indent=indent, default=str)
        values = dict(_walk(json.loads(text)))
        tokens = json_tokens(text)
        assert set(tokens) == set(values) - {()}
        for key, token in tokens.items():
            assert json.loads(token) == values[key], (key, token)


# -- the last call sites: shift, fleet, schedule [automatic], the design page -----------
def _shift_error(tmp_path, edits, example="shift_dct_upshift.toml"):
    from drivetrain.io.shift import load_shift

    text = (EXAMPLES / example).read_text()
    for old, new in edits:
        assert old in text
        text = text.replace(old, new, 1)
    path = tmp_path / "shift.toml"
    path.write_text(text)
    with pytest.raises(InputFileError) as exc:
        load_shift(path)
    msg = str(exc.value)
    assert "\n" not in msg and msg.startswith(f"{path}: ")
    return msg.removeprefix(f"{path}: ")


def test_shift_friction_names_both_coefficients(tmp_path):
    msg = _shift_error(tmp_path, [("static_friction = 0.4", "static_friction = 0.40"),
                                  ("kinetic_friction = 0.3", "kinetic_friction = 4.5e-1")])
    assert msg == ("transmission.kinetic_friction = 4.5e-1 must not exceed "
                   "transmission.static_friction = 0.40 (the kinetic friction "
                   "coefficient is at most the static one)")


def test_shift_friction_against_the_default_static_coefficient(tmp_path):
    msg = _shift_error(tmp_path, [("static_friction = 0.4\n", ""),
                                  ("kinetic_friction = 0.3", "kinetic_friction = 0.5")])
    # the static coefficient is not in the file: its default, as the check saw it
    assert msg.startswith("transmission.kinetic_friction = 0.5 must not exceed "
                          "transmission.static_friction = 0.4 ("), msg


def test_shift_friction_equal_coefficients_are_accepted(tmp_path):
    from drivetrain.io.shift import load_shift

    text = (EXAMPLES / "shift_dct_upshift.toml").read_text()
    path = tmp_path / "shift.toml"
    path.write_text(text.replace("kinetic_friction = 0.3", "kinetic_friction = 0.4"))
    load_shift(path)  # kinetic == static: allowed (<=)


def test_shift_gears_name_both_keys(tmp_path):
    msg = _shift_error(tmp_path, [("to_gear = 2", "to_gear = 0x1")])
    assert msg == ("transmission.to_gear = 0x1 must differ from "
                   "transmission.from_gear = 1")


def _fleet_row_edit(tmp_path, edits):
    """The bundled fleet table with cells of its first data row replaced."""
    from drivetrain import library
    from drivetrain.io.fleet import load_fleet

    text = library.path("fleets", "eurosegment_cars").read_text(encoding="utf-8")
    lines = text.splitlines(keepends=True)
    head = next(i for i, ln in enumerate(lines) if not ln.startswith("#"))
    header = next(csv.reader([lines[head]]))
    row = next(csv.reader([lines[head + 1]]))
    for column, cell in edits.items():
        row[header.index(column)] = cell
    buf = io.StringIO()
    csv.writer(buf, quoting=csv.QUOTE_ALL, lineterminator="\n").writerow(row)
    lines[head + 1] = buf.getvalue()
    path = tmp_path / "fleet.csv"
    path.write_text("".join(lines), encoding="utf-8")
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always", RangeWarning)
        table = load_fleet(path)
    assert table.skipped, "the edited row was not skipped"
    assert table.skipped[0].startswith(f"{path}: row 1 (line {head + 2}, ")
    assert any(table.skipped[0] == str(w.message) for w in caught)
    return table.skipped[0]


def test_fleet_torque_speed_names_both_cells_as_written(tmp_path):
    msg = _fleet_row_edit(tmp_path, {"Fuel Engine-Max torque RPM": "4.5e3",
                                     "Fuel Engine-Max power RPM": "4500.0"})
    assert msg.endswith(
        "): Fuel Engine-Max torque RPM = '\"4.5e3\"' must be below "
        "Fuel Engine-Max power RPM = '\"4500.0\"': row skipped"), msg


def test_fleet_torque_speed_above_the_power_speed(tmp_path):
    msg = _fleet_row_edit(tmp_path, {"Fuel Engine-Max torque RPM": " 6000 ",
                                     "Fuel Engine-Max power RPM": "5_500"})
    # '5_500' parses (Python's float) but is not below 6000; both cells are named
    assert "Fuel Engine-Max torque RPM = '\" 6000 \"' must be below " \
           "Fuel Engine-Max power RPM = '\"5_500\"'" in msg, msg


def _schedule_file_error(tmp_path, old, new):
    from drivetrain.io.schedule import load_schedule

    text = (EXAMPLES / "schedule_zf6hp26.toml").read_text()
    assert old in text
    path = tmp_path / "s.toml"
    path.write_text(text.replace(old, new, 1))
    with pytest.raises(InputFileError) as exc:
        load_schedule(path)
    msg = str(exc.value)
    assert "\n" not in msg and msg.startswith(f"{path}: ")
    return msg.removeprefix(f"{path}: ")


def test_schedule_train_is_shown_as_written(tmp_path):
    msg = _schedule_file_error(tmp_path, 'train = "zf_6hp26"', "train = 'zf_6hp2'")
    assert msg.startswith("automatic.train = 'zf_6hp2': "), msg
    assert "not in the library" in msg
    msg = _schedule_file_error(tmp_path, 'train = "zf_6hp26"', 'train = "zf 6"')
    assert msg.startswith('automatic.train = "zf 6": '), msg


def test_schedule_elements_are_shown_as_written(tmp_path):
    msg = _schedule_file_error(tmp_path, '"3" = ["A", "B"]', "\"3\" = ['A',  \"F\"]")
    assert msg == ("automatic.elements.3 = ['A',  \"F\"]: shift element 'F' is not in "
                   "train zf_6hp26 (elements ['A', 'B', 'E', 'C', 'D'])"), msg


def test_schedule_dict_input_shows_the_dicts_value():
    from drivetrain import library
    from drivetrain.schemas.schedule import schedule_from_dict

    data = tomllib.loads((EXAMPLES / "schedule_zf6hp26.toml").read_text())
    data["automatic"]["elements"]["3"] = ["A", "F"]
    with pytest.raises(InputFileError) as exc:
        schedule_from_dict(data, "<schedule dict>", library.train)
    assert str(exc.value).startswith(
        "<schedule dict>: automatic.elements.3 = ['A', 'F']: shift element 'F'")


@pytest.fixture
def form_values():
    from drivetrain.io.vehicle import default_inputs, inputs_to_dict
    from drivetrain.serve import form

    return form.form_values(inputs_to_dict(default_inputs()))


@pytest.mark.parametrize("typed, shown", [(5, "5"), (5.0, "5.0"), (7.25, "7.25")])
def test_a_ratio_override_is_shown_as_given(form_values, typed, shown):
    from drivetrain.serve import model

    values, kind = form_values
    with pytest.raises(InputFileError) as exc:
        model.evaluate(values, kind, [None, typed])
    designed = model.evaluate(values, kind).project.ratio_design.gearbox_ratios[0]
    assert str(exc.value) == (
        f"form: gearbox.gear_ratios[1] = {shown} must be below "
        f"gearbox.gear_ratios[0] = {float(f'{designed:.6g}')!r} "
        "(the gear before it; gear 1 as designed)")


def test_two_ratio_overrides_name_both_as_given(form_values):
    from drivetrain.serve import model

    values, kind = form_values
    with pytest.raises(InputFileError) as exc:
        model.evaluate(values, kind, [3, 3.0])
    assert str(exc.value) == ("form: gearbox.gear_ratios[1] = 3.0 must be below "
                              "gearbox.gear_ratios[0] = 3 (the gear before it)")


def test_a_ratio_override_that_is_no_number(form_values):
    from drivetrain.serve import model

    values, kind = form_values
    with pytest.raises(InputFileError) as exc:
        model.evaluate(values, kind, [None, "2,5"])
    assert str(exc.value) == "form: gearbox.gear_ratios[1] = '2,5': must be a number"
