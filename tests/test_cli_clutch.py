"""Tests of ``drivetrain clutch``, the clutch file schema, plots and report sections."""

import json
import tomllib
from pathlib import Path

import pytest
from click.testing import CliRunner

from drivetrain.cli import cli, main
from drivetrain.exceptions import InputFileError
from drivetrain.io.clutch import (
    clutch_from_dict,
    clutch_to_dict,
    default_clutch,
    dumps_clutch,
    load_clutch,
)
from drivetrain.units import KGF

ROOT = Path(__file__).resolve().parents[1]
EXAMPLE = ROOT / "examples" / "clutch_example_4_5_2.toml"


def _run(args):
    return CliRunner().invoke(cli, args, catch_exceptions=False)


def test_default_clutch_tables():
    out = _run(["clutch"])
    assert out.exit_code == 0
    assert "Clutch summary" in out.output and "Pedal map" in out.output
    assert "406" in out.output and "5.456" in out.output and "1.087" in out.output


def test_json_output_is_strict_and_complete():
    out = _run(["clutch", "--json"])
    data = json.loads(out.output)
    res = data["results"]
    assert res["set_load"] == pytest.approx(406 * KGF, rel=1e-9)
    assert res["contact_time"] == pytest.approx(1.087, rel=1e-9)
    assert len(res["pedal_clamp_force"]) == 201
    # inputs round-trip to the same system
    again = clutch_from_dict(data["inputs"])
    assert clutch_to_dict(again) == data["inputs"]


def test_example_file_and_html_report(tmp_path, mplcleanup):
    report = tmp_path / "clutch.html"
    out = _run(["clutch", str(EXAMPLE), "-o", str(report)])
    assert out.exit_code == 0, out.output
    text = report.read_text()
    assert text.count("<img") >= 5 and "Clamp load against bearing travel" in text
    inputs = load_clutch(EXAMPLE)
    assert inputs.system.spring.seesaw_gain == pytest.approx(109.3 / 34.7)


def test_toml_round_trip():
    d = default_clutch()
    text = dumps_clutch(d)
    back = clutch_from_dict(tomllib.loads(text))
    assert clutch_to_dict(back) == clutch_to_dict(d)
    assert back.system.set_load == pytest.approx(d.system.set_load, rel=1e-9)


def test_set_load_calibration_key():
    data = tomllib.loads(EXAMPLE.read_text())
    del data["spring"]["force_factor"]
    data["spring"]["set_load_kgf"] = 350.0
    s = clutch_from_dict(data).system
    assert s.set_load == pytest.approx(350.0 * KGF, rel=1e-12)
    data["spring"]["force_factor"] = 1.0
    with pytest.raises(InputFileError, match="not both"):
        clutch_from_dict(data)


@pytest.mark.parametrize(
    "section, key, value, match",
    [("plate", "inner_radius_mm", 120.0,
      "inner_radius_mm = 120.0 must be below plate.outer_radius_mm = "),
     ("plate", "friction_coefficient", 1.5, "friction_coefficient"),
     ("spring", "height_mm", 7.0, "h/t"),
     ("spring", "thickness_mm", -1.0, "thickness"),
     ("cushion", "deflection_mm", 3.0, "would not release"),
     ("spring", "outer_radius_mm", 3.0, "not a known key")],
)
def test_bad_files_name_the_field(tmp_path, capsys, section, key, value, match):
    data = tomllib.loads(EXAMPLE.read_text())
    data[section][key] = value
    with pytest.raises(InputFileError, match=match):
        clutch_from_dict(data, "bad.toml")
    # the CLI: exit status 2, one line on stderr, no report file
    import tomli_w

    f = tmp_path / "bad.toml"
    f.write_text(tomli_w.dumps(data))
    report = tmp_path / "r.html"
    with pytest.raises(SystemExit) as exc:
        main(["clutch", str(f), "-o", str(report)])
    assert exc.value.code == 2
    err = capsys.readouterr().err.strip()
    assert err.startswith("error:") and "\n" not in err and "Traceback" not in err
    assert not report.exists()


def test_missing_file_exit_2(capsys):
    with pytest.raises(SystemExit) as exc:
        main(["clutch", "/nonexistent/clutch.toml"])
    assert exc.value.code == 2


def test_clutch_section_for_an_engine(mplcleanup):
    from drivetrain.report.clutch import clutch_section
    from drivetrain.workflows.clutch_design import ClutchSizing

    sec = clutch_section(ClutchSizing(150.0).run().results)
    html = "".join(sec.blocks)
    assert sec.title == "Clutch sizing" and "<img" in html
    assert "195" in html  # design torque 150 x 1.3
    bad = ClutchSizing(600.0, max_outer_radius=0.08).run().results
    assert "Not feasible" in "".join(clutch_section(bad, figures=False).blocks)


def test_plots_return_figures(mplcleanup):
    from drivetrain.plotting import clutch as pc
    from drivetrain.workflows.clutch_design import ClutchStudy

    r = ClutchStudy(default_clutch().system, points=51).run().results
    figs = [pc.plot_spring_forces(r), pc.plot_clamp_load_vs_bearing_travel(r),
            pc.plot_clamp_load_vs_plate_travel(r), pc.plot_pedal_release(r),
            pc.plot_friction_coefficient(alpha=0.1),
            pc.plot_torque_vs_radius_ratio(4000.0, 0.1, 0.3, 2e5),
            pc.plot_torque_ratio()]
    for fig in figs:
        assert fig.axes and fig.axes[0].lines


def test_example_4_5_8_file_is_the_builtin_clutch():
    from_file = load_clutch(ROOT / "examples" / "clutch_example_4_5_8.toml")
    assert clutch_to_dict(from_file) == clutch_to_dict(default_clutch())
    r = from_file.study().run().results
    assert r.contact_time == pytest.approx(1.087, rel=1e-6)
