"""The reference library: files, loader, errors, and the default car defined once."""

import json
import tomllib
from dataclasses import replace
from pathlib import Path

import pytest

from drivetrain import library
from drivetrain.cli import main
from drivetrain.components import ElectricMotor, Engine, Road, Vehicle
from drivetrain.components.clutch import DiaphragmSpring, DryClutch
from drivetrain.components.cycle import DrivingCycle, FuelMap
from drivetrain.components.gear_train import GearTrain
from drivetrain.components.powertrain import Powertrain
from drivetrain.components.shift_schedule import ShiftSchedule
from drivetrain.exceptions import InputFileError, ParameterError
from drivetrain.io.clutch import load_clutch
from drivetrain.io.gears import load_train
from drivetrain.io.vehicle import default_inputs, load_design, load_design_text
from drivetrain.schemas.fleet import FleetTable
from drivetrain.workflows.performance import PerformanceStudy
from drivetrain.workflows.ratio_design import GearRatioDesign

ROOT = Path(__file__).resolve().parents[1]
EXAMPLES = ROOT / "examples"
ENTRIES = library.entries()
from drivetrain.components.converter import TorqueConverter  # noqa: E402
from drivetrain.components.cvt import ContinuousTransmission  # noqa: E402

LOADERS = {
    "vehicles": (library.vehicle, Vehicle),
    "engines": (library.engine, (Engine, ElectricMotor)),
    "springs": (library.spring, DiaphragmSpring),
    "plates": (library.plate, DryClutch),
    "trains": (library.train, GearTrain),
    "schedules": (lambda name: library.schedule(name)[0], ShiftSchedule),
    "converters": (library.converter, TorqueConverter),
    "fleets": (library.fleet, FleetTable),
    "cycles": (library.cycle, DrivingCycle),
    "fuel_maps": (library.fuel_map, FuelMap),
    "cvts": (library.cvt, ContinuousTransmission),
}


def run(args, capsys):
    with pytest.raises(SystemExit) as exc:
        main(args)
    out = capsys.readouterr()
    return exc.value.code, out.out, out.err


def test_every_kind_has_entries_and_a_loader():
    assert set(LOADERS) == set(library.KINDS)
    for kind in library.KINDS:
        assert library.names(kind), kind
        assert library.names(kind[:-1]) == library.names(kind)  # singular accepted


@pytest.mark.parametrize("entry", ENTRIES, ids=lambda e: f"{e.kind}/{e.name}")
def test_every_entry_loads_and_states_its_source(entry):
    loader, cls = LOADERS[entry.kind]
    assert isinstance(loader(entry.name), cls)
    assert entry.title and entry.source
    first = library.text(entry.kind, entry.name).splitlines()[0]
    assert first.startswith("# title: ")
    suffix = ".csv" if entry.kind in ("cycles", "fuel_maps", "fleets") else ".toml"
    assert Path(entry.path).is_file() and Path(entry.path).suffix == suffix


@pytest.mark.parametrize("name", library.names("vehicles"))
def test_vehicle_files_are_design_files_the_readers_accept(name):
    """One parser: the CLI's file reader and the loader give the same objects."""
    path = library.path("vehicles", name)
    data = library.read("vehicles", name)
    if "engine" in data or "motor" in data:
        from_file = load_design(path)
        assert from_file == library.design_inputs(name)
        assert from_file.vehicle == library.vehicle(name)
        assert from_file.road == library.road(name)
    else:  # a vehicle without a torque source is not a complete design
        with pytest.raises(InputFileError, match="exactly one torque source"):
            load_design(path)


def test_package_data_glob_covers_every_file():
    cfg = tomllib.loads((ROOT / "pyproject.toml").read_text())
    globs = cfg["tool"]["setuptools"]["package-data"]["drivetrain"]
    assert "library/*/*.toml" in globs and "library/*/*.csv" in globs
    folder = ROOT / "src/drivetrain/library"
    on_disk = {p.relative_to(folder).as_posix() for p in folder.rglob("*")
               if p.is_file() and "__pycache__" not in p.parts and p.suffix != ".py"}
    assert "library/*/*.csv" in globs
    assert on_disk == {Path(e.path).relative_to(folder).as_posix() for e in ENTRIES}


def test_unknown_names_and_kinds_list_the_known_ones():
    with pytest.raises(ParameterError, match="not in the library") as exc:
        library.vehicle("example_9_9_9")
    assert "example_4_3_1" in str(exc.value) and exc.value.field == "name"
    with pytest.raises(ParameterError, match="zf_6hp26"):
        library.train("zf_9hp")
    with pytest.raises(ParameterError, match="not a library kind") as exc:
        library.names("gearboxes")
    assert "springs" in str(exc.value)


def test_spring_fields_can_be_replaced():
    s = library.spring("table_4_14", force_factor=2.0)
    assert s.force_factor == 2.0
    assert s.set_load == pytest.approx(2.0 * library.spring("table_4_14").set_load)
    with pytest.raises(ParameterError):
        library.spring("table_4_14", thickness=-1.0)


def test_library_data_agree_with_the_example_files():
    """The user examples restate some entries; they must not disagree."""
    for example, name in (("train_simpson3.toml", "simpson_3speed"),
                          ("train_ravigneaux4.toml", "ravigneaux_4speed"),
                          ("train_zf6hp.toml", "zf_6hp26")):
        assert load_train(EXAMPLES / example) == library.train(name)
    assert load_clutch(EXAMPLES / "clutch_example_4_5_2.toml").system.spring == (
        library.spring("table_4_10"))
    ex_4_5_8 = load_clutch(EXAMPLES / "clutch_example_4_5_8.toml").system
    assert ex_4_5_8.plate == library.plate("table_4_12")
    assert ex_4_5_8.spring == replace(library.spring("table_4_14"),
                                      force_factor=ex_4_5_8.spring.force_factor)
    fwd = load_design(EXAMPLES / "vehicle_fwd_example_4_3.toml")
    assert fwd == library.design_inputs(library.DEFAULT_VEHICLE)


def test_engine_reference_in_a_user_file(tmp_path, capsys):
    text = library.text("vehicles", library.DEFAULT_VEHICLE)
    assert load_design_text(text, "car.toml") == library.design_inputs("example_4_3_1")
    bad = tmp_path / "car.toml"
    bad.write_text(text.replace('engine = "example_4_3_3"', 'engine = "v12"'))
    with pytest.raises(InputFileError, match=r'car\.toml: engine = "v12": not a library'):
        load_design(bad)
    code, _, err = run(["simulate", "accel", str(bad), "--json"], capsys)
    assert code == 2 and len(err.strip().splitlines()) == 1
    assert "example_4_3_3" in err and "Traceback" not in err


def test_default_car_is_one_object():
    """The Python defaults and the CLI default read the same library file."""
    inputs = default_inputs()
    assert inputs == library.design_inputs(library.DEFAULT_VEHICLE)
    assert library.default_vehicle() == inputs.vehicle
    assert library.default_engine() == inputs.engine
    assert library.default_road() == inputs.road
    rwd = library.default_vehicle("rwd")
    assert rwd.drive == "rwd" and rwd == replace(inputs.vehicle, drive="rwd")
    assert default_inputs("rwd").vehicle == rwd


def test_library_default_and_cli_default_give_the_same_0_100(capsys):
    """Issue 9: one gearbox, two front doors, one 0–100 km/h time."""
    veh, eng, road = (library.default_vehicle(), library.default_engine(),
                      library.default_road())
    options = library.design_inputs(library.DEFAULT_VEHICLE).design
    gearbox = GearRatioDesign(veh, eng, road, **options).run().results.gearbox()
    study = PerformanceStudy(veh, Powertrain(eng, gearbox), road)
    study.run()
    python_time = study.results.time_0_100
    code, out, err = run(["simulate", "accel", "--json"], capsys)
    assert code == 0, err
    cli = json.loads(out)
    assert cli["overall_ratios"] == pytest.approx(list(gearbox.overall_ratios),
                                                  rel=1e-12)
    assert python_time is not None
    assert cli["time_0_100"] == pytest.approx(python_time, rel=1e-12)
    # the wheel inertia matters: the 3.2 kg·m² of the old CLI file is slower
    heavy = PerformanceStudy(replace(veh, wheel_inertia=3.2), Powertrain(eng, gearbox),
                             road)
    heavy.run()
    assert heavy.results.time_0_100 > python_time * 1.01


def test_cli_library_lists_entries(capsys):
    code, out, _ = run(["library", "--json"], capsys)
    assert code == 0
    listed = json.loads(out)
    assert [(e["kind"], e["name"]) for e in listed] == [
        (e.kind, e.name) for e in ENTRIES]
    assert all(Path(e["path"]).is_file() and e["title"] and e["source"]
               for e in listed)
    code, out, _ = run(["library", "springs", "--json"], capsys)
    assert code == 0
    assert [e["name"] for e in json.loads(out)] == list(library.names("springs"))
    code, out, _ = run(["library", "trains"], capsys)
    assert code == 0
    for name in library.names("trains"):
        assert name in out
    assert "vehicles" not in out


def test_cli_library_bad_kind_exits_2_one_line(capsys):
    code, out, err = run(["library", "gearboxes"], capsys)
    assert code == 2 and out == ""
    assert len(err.strip().splitlines()) == 1
    assert "cycles" in err and "vehicles" in err and "Traceback" not in err


def test_library_import_is_light():
    import subprocess
    import sys

    code = (
        "import sys, drivetrain.library as L; L.entries();"
        "print([m for m in ('pydantic', 'matplotlib', 'scipy') if m in sys.modules])"
    )
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip() == "[]"


def test_road_and_table_4_11_vehicle():
    assert library.road("example_4_3_1") == Road(slope=0.0, adhesion_coefficient=0.9)
    v = library.vehicle("table_4_11")
    assert (v.mass, v.wheel_radius, v.wheel_inertia) == (1000.0, 0.30, 2.0)
