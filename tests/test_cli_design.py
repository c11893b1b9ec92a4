import json
import re
import subprocess
import sys
from pathlib import Path

import pytest

from drivetrain import library
from drivetrain.cli import main

ROOT = Path(__file__).resolve().parents[1]


def default_design_text() -> str:
    """The default car's file with its library engine written out as a table."""
    car = library.text("vehicles", library.DEFAULT_VEHICLE)
    lines = [ln for ln in car.splitlines() if not ln.startswith("engine = ")]
    assert len(lines) == len(car.splitlines()) - 1
    return "\n".join(lines) + "\n\n" + library.text("engines", "example_4_3_3")


def run(args, capsys):
    with pytest.raises(SystemExit) as exc:
        main(args)
    out = capsys.readouterr()
    return exc.value.code, out.out, out.err


def test_default_design_writes_report_and_summary(tmp_path, capsys):
    report = tmp_path / "r.html"
    code, out, err = run(["design", "-o", str(report)], capsys)
    assert code == 0, err
    assert "Gear ratios" in out and "top speed" in out
    html = report.read_text()
    assert html.startswith("<!DOCTYPE html>") and "data:image/svg+xml;base64," in html
    text = re.sub(r"data:image/svg\+xml;base64,[A-Za-z0-9+/=]+", "", html)
    assert not re.search(r"\bnan\b|\binf\b", text, re.IGNORECASE)
    assert "mass_kg" in html  # inputs echoed with units


def test_json_output_is_strict_and_complete(tmp_path, capsys):
    code, out, _ = run(["design", "--json", "--no-report"], capsys)
    assert code == 0
    data = json.loads(out)  # strict JSON: NaN would not parse with allow_nan=False
    rd = data["ratio_design"]
    assert len(rd["overall_ratios"]) == 5
    assert rd["units"]["top_speed"] == "m/s"


@pytest.mark.parametrize(
    "path", sorted((ROOT / "examples").glob("vehicle_*.toml")), ids=lambda p: p.name
)
def test_examples_design(path, tmp_path, capsys):
    code, out, err = run(
        ["design", str(path), "--json", "-o", str(tmp_path / "x.html")], capsys
    )
    assert code == 0, err
    assert json.loads(out)["ratio_design"]["top_speed"] > 0


def test_save_inputs_round_trip(tmp_path, capsys):
    saved = tmp_path / "saved.toml"
    code, out1, _ = run(
        ["design", "--json", "--no-report", "--save-inputs", str(saved)], capsys
    )
    assert code == 0
    code, out2, _ = run(["design", str(saved), "--json", "--no-report"], capsys)
    assert code == 0
    a, b = json.loads(out1)["ratio_design"], json.loads(out2)["ratio_design"]
    assert a["overall_ratios"] == pytest.approx(b["overall_ratios"], rel=1e-12)


BAD = {
    "negative mass": ("mass_kg = 1200", "mass_kg = -1", "vehicle.mass_kg = -1"),
    "zero radius": (
        "wheel_radius_m = 0.30",
        "wheel_radius_m = 0",
        "wheel_radius_m = 0",
    ),
    "mu zero": (
        "adhesion_coefficient = 0.9",
        "adhesion_coefficient = 0",
        "road.adhesion_coefficient = 0",
    ),
    "layout": ('drive = "fwd"', 'drive = "front"', 'vehicle.drive = "front"'),
    "malformed": ("mass_kg = 1200", "mass_kg = 12 00", "malformed TOML"),
    "non-numeric": ("mass_kg = 1200", 'mass_kg = "1.2 t"', 'vehicle.mass_kg = "1.2 t"'),
    "table order": (
        "torque_polynomial_rpm = [-4.45e-6, 0.0317, 55.24]",
        "torque_table_speed_rpm = [1000, 3000, 2000, 6000]\n"
        "torque_table_Nm = [100, 120, 115, 90]",
        "engine.torque_table_speed_rpm",
    ),
    "unreachable top speed": (
        'top_gear = "max_speed"',
        'top_gear = "target_speed"\ntarget_top_speed_kph = 250',
        "needs",
    ),
}


@pytest.mark.parametrize("name", list(BAD))
def test_bad_input_exit_2_one_line_no_report(name, tmp_path, capsys):
    old, new, expect = BAD[name]
    text = default_design_text()
    assert old in text
    bad = tmp_path / "bad.toml"
    bad.write_text(text.replace(old, new))
    report = tmp_path / "r.html"
    code, _, err = run(["design", str(bad), "-o", str(report)], capsys)
    message = err.strip()
    assert code == 2
    assert expect in message
    assert len(message.splitlines()) == 1 and "Traceback" not in message
    assert not report.exists() and list(tmp_path.iterdir()) == [bad]
    if name == "unreachable top speed":
        assert "kW" in message and "maximum power" in message


def test_missing_file_and_bad_option_exit_2(capsys):
    code, _, err = run(["design", "/no/such/file.toml"], capsys)
    assert code == 2 and "not found" in err
    code, _, err = run(["design", "--bogus"], capsys)
    assert code == 2


def test_console_script_end_to_end(tmp_path):
    out = subprocess.run(
        [sys.executable, "-m", "drivetrain", "design", "--no-report"],
        capture_output=True,
        text=True,
        cwd=tmp_path,
    )
    assert out.returncode == 0, out.stderr
    bad = subprocess.run(
        [sys.executable, "-m", "drivetrain", "design", "nofile.toml"],
        capture_output=True,
        text=True,
        cwd=tmp_path,
    )
    assert bad.returncode == 2 and "Traceback" not in bad.stderr


def test_examples_command_json(capsys):
    code, out, _ = run(["examples", "--json", "--only", "4.3"], capsys)
    assert code == 0
    recs = json.loads(out)
    assert {"example", "quantity", "value", "book", "unit", "rel_diff"} <= set(recs[0])
    assert any(r["example"] == "4.3.2" and r["book"] == 29.5 for r in recs)


def test_default_report_has_tooth_candidates_and_every_section(tmp_path, capsys):
    report = tmp_path / "r.html"
    code, _, _ = run(["design", "-o", str(report)], capsys)
    assert code == 0
    html = report.read_text()
    for title in (
        "Gear-ratio design",
        "Full-throttle performance",
        "Tooth numbers",
        "Clutch sizing",
        "The need for a gearbox",
    ):
        assert title in html
    assert "No tooth numbers found" not in html


def test_output_to_a_device_is_written_not_replaced(capsys):
    import os
    import stat

    code, _, _ = run(["design", "-o", os.devnull], capsys)
    assert code == 0
    assert stat.S_ISCHR(os.stat(os.devnull).st_mode)


def test_output_through_a_symlink_keeps_the_link(tmp_path, capsys):
    target = tmp_path / "target.html"
    link = tmp_path / "link.html"
    link.symlink_to(target)
    code, _, _ = run(["design", "-o", str(link)], capsys)
    assert code == 0 and link.is_symlink() and target.stat().st_size > 0


def test_design_option_errors_name_the_file_key(tmp_path, capsys):
    text = default_design_text()
    bad = tmp_path / "bad.toml"
    bad.write_text(
        text.replace(
            'top_gear = "max_speed"',
            'top_gear = "target_speed"\ntarget_top_speed_kph = -10',
        )
    )
    code, _, err = run(["design", str(bad), "--no-report"], capsys)
    assert code == 2 and "design.target_top_speed_kph = -10" in err


def test_help_lists_the_commands_alphabetically():
    """``drivetrain --help`` lists every command once, in alphabetical order."""
    from click.testing import CliRunner

    from drivetrain.cli import COMMANDS, cli

    res = CliRunner().invoke(cli, ["--help"])
    assert res.exit_code == 0
    lines = res.output.split("Commands:")[1].splitlines()
    names = [line.split()[0] for line in lines if line.startswith("  ") and
             not line.startswith("   ")]
    assert names == sorted(name for _, name in COMMANDS)
