"""``drivetrain cvt`` and ``simulate accel --transmission cvt``: JSON, report, errors."""

import json
from pathlib import Path

import pytest
import tomli_w

from drivetrain.cli import main
from drivetrain.io.cvt import cvt_inputs

EXAMPLES = Path(__file__).resolve().parents[1] / "examples"
CVT_FILES = sorted(EXAMPLES.glob("cvt_*.toml"))


def _run(argv, capsys):
    with pytest.raises(SystemExit) as exc:
        main([str(a) for a in argv])
    out = capsys.readouterr()
    return exc.value.code, out.out, out.err


def _one_error(code, out, err, *parts):
    errors = [x for x in err.splitlines() if x.startswith("error:")]
    assert code == 2 and len(errors) == 1 and out == "", err
    assert "Traceback" not in err
    for p in parts:
        assert p in errors[0], errors[0]


def test_one_example_per_variator_type():
    from drivetrain.components.cvt import VARIATORS

    kinds = {cvt_inputs(f)[0].variator.kind for f in CVT_FILES}
    assert kinds == set(VARIATORS)


@pytest.mark.parametrize("path", CVT_FILES, ids=lambda p: p.stem)
def test_json_of_every_example(path, capsys):
    code, out, _ = _run(["cvt", path, "--json"], capsys)
    assert code == 0
    d = json.loads(out)
    cvt = cvt_inputs(path)[0]
    assert d["geometry"]["kind"] == cvt.variator.kind
    assert d["geometry"]["min_overall_ratio"] == pytest.approx(cvt.min_ratio, rel=1e-12)
    t = d["terms"]
    assert t["difference"] == pytest.approx(d["run"]["time_0_100"]
                                            - d["stepped"]["time_0_100"])
    assert d["lossless_run"]["time_0_100"] <= d["stepped"]["time_0_100"]


def test_default_text_and_report(tmp_path, capsys):
    report = tmp_path / "cvt.html"
    code, out, _ = _run(["cvt", "-o", report], capsys)
    assert code == 0 and "0–100 km/h" in out and "report written" in out
    html = report.read_text()
    assert "CVT — push-belt CVT" in html and html.count("<img") == 2


def _write(tmp_path, example, table, key, value):
    import tomllib

    data = tomllib.loads((EXAMPLES / example).read_text())
    data[table][key] = value
    p = tmp_path / example
    p.write_text(tomli_w.dumps(data))
    return p


@pytest.mark.parametrize("example, table, key, value, parts", [
    ("cvt_belt.toml", "belt", "centre_distance_mm", 140.0,
     ["belt.centre_distance_mm = 140.0",
      "must exceed twice belt.outer_radius_mm = 75, 150 mm"]),
    ("cvt_belt.toml", "belt", "outer_radius_mm", 25.0,
     ["belt.outer_radius_mm = 25.0", "ratio range inverted"]),
    ("cvt_ratchet.toml", "ratchet", "crank_mm", 50.0,
     ["ratchet.crank_mm = 50.0", "must close at every crank angle"]),
    ("cvt_electric.toml", "electric", "max_ratio", 0.3,
     ["electric.max_ratio = 0.3", "ratio range inverted"]),
    ("cvt_power_split.toml", "power_split", "variator_max_ratio", 0.2,
     ["power_split.variator_max_ratio = 0.2", "inverted"]),
    ("cvt_belt.toml", "belt", "sheave_angle_deg", 60.0,
     ["belt.sheave_angle_deg = 60.0", "must be in (0, 45) °"]),
    ("cvt_belt.toml", "cvt", "type", "cone", ["[cone] is missing"]),
    ("cvt_belt.toml", "cvt", "type", "gearbox", ['cvt.type = "gearbox"', "one of"]),
    ("cvt_belt.toml", "belt", "inner_radius_m", 0.03, ["belt.inner_radius_m",
                                                       "not a known key"]),
])
def test_bad_cvt_file_is_one_line_exit_2(tmp_path, capsys, example, table, key, value,
                                         parts):
    p = _write(tmp_path, example, table, key, value)
    code, out, err = _run(["cvt", p], capsys)
    _one_error(code, out, err, str(p), *parts)


def test_two_variator_tables_are_refused(tmp_path, capsys):
    p = tmp_path / "two.toml"
    p.write_text((EXAMPLES / "cvt_belt.toml").read_text()
                 + "\n[electric]\nmin_ratio = 0.5\nmax_ratio = 2\n")
    code, out, err = _run(["cvt", p], capsys)
    _one_error(code, out, err, "[electric]", "ignored")


def test_accel_transmission_cvt_beside_the_manual(tmp_path, capsys):
    report = tmp_path / "accel.html"
    code, out, _ = _run(["simulate", "accel", "--transmission", "cvt", "--cvt",
                         EXAMPLES / "cvt_toroidal_half.toml", "--json", "-o", report],
                        capsys)
    assert code == 0
    d = json.loads(out)
    manual, cvt = d["time_0_100"], d["cvt"]
    assert cvt["vehicle_box"]["time_0_100"] == pytest.approx(manual, rel=2e-3)
    assert cvt["geometry"]["kind"] == "toroidal"
    assert "CVT — half toroidal CVT" in report.read_text()
    code, out, _ = _run(["simulate", "accel", "--transmission", "cvt", "--cvt",
                         "power_split_ivt"], capsys)
    assert code == 0 and "The manual above; the CVT" in out and "geared_neutral" in out


@pytest.mark.parametrize("args, part", [
    (["--cvt", "power_split_ivt"], "--cvt needs --transmission cvt"),
    (["--transmission", "cvt", "--cvt", "nosuch"], "not a library CVT"),
    (["--transmission", "cvt", "--sweep", "5"], "--sweep does not apply"),
    (["examples/vehicle_ev_two_speed.toml", "--transmission", "cvt"],
     "needs a launch clutch"),
])
def test_accel_cvt_option_errors(capsys, args, part):
    argv = ["simulate", "accel", *[EXAMPLES.parent / a if a.startswith("examples/")
                                   else a for a in args]]
    code, out, err = _run(argv, capsys)
    _one_error(code, out, err, part)
