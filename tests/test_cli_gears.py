"""CLI commands ``drivetrain gears`` and ``drivetrain planetary``, io round trips."""

import json
from pathlib import Path

import pytest

from drivetrain.cli import main
from drivetrain.exceptions import InputFileError
from drivetrain.io.gears import (
    box_from_dict,
    box_to_dict,
    load_box,
    load_train,
    to_toml,
    train_from_dict,
    train_to_dict,
)
from drivetrain.library import BUILTIN_TRAINS
from drivetrain.report.gears import tooth_section

EXAMPLES = Path(__file__).resolve().parents[1] / "examples"


def _run(capsys, *args):
    with pytest.raises(SystemExit) as exc:
        main(list(args))
    out = capsys.readouterr()
    return exc.value.code, out.out, out.err


def test_gears_default_box(capsys):
    code, out, _ = _run(capsys, "gears")
    assert code == 0 and "layshaft box" in out


def test_gears_problem_4_16_json(capsys):
    code, out, _ = _run(capsys, "gears", str(EXAMPLES / "box_problem_4_16.toml"),
                        "--json")
    assert code == 0
    data = json.loads(out)
    best = data["candidates"][0]
    assert best["centre_distance_mm"] == pytest.approx(102.375)
    assert best["pairs"] == [[40, 77], [39, 78]]


def test_gears_layshaft_example_file(capsys):
    code, out, _ = _run(capsys, "gears", str(EXAMPLES / "box_layshaft_5speed.toml"),
                        "--json")
    assert code == 0
    best = json.loads(out)["candidates"][0]
    assert best["pairs"][3] is None  # direct 4th
    assert best["centre_distance_mm"] >= 65.0


def test_gears_infeasible_is_one_line_exit_2(capsys, tmp_path):
    f = tmp_path / "box.toml"
    f.write_text('[box]\nlayout = "transaxle"\ngear_ratios = [9.0]\n')
    code, _, err = _run(capsys, "gears", str(f))
    assert code == 2 and "tooth-count limit" in err
    assert len(err.strip().splitlines()) == 1 and "Traceback" not in err


def test_gears_bad_key_names_field(capsys, tmp_path):
    f = tmp_path / "box.toml"
    f.write_text('[box]\ngear_ratios = [3.0]\nhelix_angle = 25\n')
    code, _, err = _run(capsys, "gears", str(f))
    assert code == 2 and "helix_angle" in err


@pytest.mark.parametrize("name", sorted(BUILTIN_TRAINS))
def test_planetary_builtin_json(capsys, name):
    code, out, _ = _run(capsys, "planetary", name, "--json")
    assert code == 0
    data = json.loads(out)
    for g in data["gears"]:
        assert g["status"] == "ok"
        assert g["ratio"] == pytest.approx(g["published_ratio"], abs=0.006)


def test_planetary_file_and_table(capsys):
    code, out, _ = _run(capsys, "planetary", str(EXAMPLES / "train_zf6hp.toml"),
                        "--all-pairs")
    assert code == 0 and "4.1708" in out and "locked" in out


def test_planetary_unknown_name(capsys):
    code, _, err = _run(capsys, "planetary", "nope")
    assert code == 2 and "simpson_3speed" in err


@pytest.mark.parametrize("name", sorted(BUILTIN_TRAINS))
def test_train_round_trip(name):
    t = BUILTIN_TRAINS[name]()
    d = train_to_dict(t)
    import tomllib

    t2 = train_from_dict(tomllib.loads(to_toml(d)))
    assert t2 == t
    assert t2.ratios() == pytest.approx(t.ratios())


def test_example_train_files_match_builtins():
    for f, name in (("train_zf6hp.toml", "zf_6hp26"),
                    ("train_simpson3.toml", "simpson_3speed"),
                    ("train_ravigneaux4.toml", "ravigneaux_4speed")):
        assert load_train(EXAMPLES / f) == BUILTIN_TRAINS[name]()


def test_box_round_trip():
    d = load_box(EXAMPLES / "box_layshaft_5speed.toml")
    d2 = box_from_dict(box_to_dict(d))
    assert d2.gear_ratios == d.gear_ratios and d2.modules == pytest.approx(d.modules)
    assert d2.helix_angle == pytest.approx(d.helix_angle)


def test_bad_train_file(tmp_path):
    f = tmp_path / "t.toml"
    f.write_text('[train]\nname="x"\ninput_member="i"\noutput_member="o"\n'
                 '[[train.sets]]\nname="p"\nsun="S"\nring="R"\ncarrier="C"\n'
                 'sun_teeth=30\nring_teeth=70\nplanet_teeth=21\n')
    with pytest.raises(InputFileError, match="ring_teeth"):
        load_train(f)


def test_tooth_section():
    from drivetrain.workflows.project import tooth_numbers

    s = tooth_section(tooth_numbers([3.5, 2.1, 1.4, 1.0, 0.8], min_centre_distance=0.065))
    assert s.title.startswith("Tooth numbers") and "<table>" in s.blocks[-1]
    infeasible = tooth_numbers([30.0], layout="transaxle")
    assert infeasible.results is None and "limit" in infeasible.error
    assert "limit" in tooth_section(infeasible).blocks[-1]


def test_plots(mplcleanup):
    from drivetrain.plotting.gears import plot_tooth_candidates, plot_train_speeds
    from drivetrain.workflows.tooth_design import ToothNumberDesign

    res = ToothNumberDesign(min_centre_distance=0.065).run().results
    fig = plot_tooth_candidates(res)
    assert fig.axes[0].get_xlabel() == "centre distance [mm]"
    fig = plot_train_speeds(BUILTIN_TRAINS["zf_6hp26"]())
    assert len(fig.axes[0].lines) == 8  # 7 gears + zero line


def test_gears_tables_and_planetary_design(capsys):
    code, out, _ = _run(capsys, "gears", "--tables", "--json")
    data = json.loads(out)
    assert code == 0 and data["table_4_5"][5]["max_gear_teeth_20deg"] == 45
    code, out, _ = _run(capsys, "planetary", "--design", "3.4", "--json")
    assert code == 0 and json.loads(out)["ring_teeth"][0] == 72
    code, _, err = _run(capsys, "planetary", "--design", "1.5")
    assert code == 2 and "lies in" in err


def test_planetary_text_shows_member_speeds():
    from click.testing import CliRunner

    from drivetrain.cli.planetary import command as planetary

    res = CliRunner().invoke(planetary, ["simpson_3speed"])
    assert res.exit_code == 0, res.output
    assert "member speeds per unit input speed" in res.output
    speeds = res.output.split("member speeds per unit input speed")[1]
    third = next(line for line in speeds.splitlines() if line.startswith("│    3 "))
    # third gear is direct drive: every member turns with the input
    assert third.count("1.0000") == 5
