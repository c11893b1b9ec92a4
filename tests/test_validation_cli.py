"""``drivetrain validate`` end to end."""

from __future__ import annotations

import json

import pytest

from drivetrain import library
from drivetrain.cli import main
from drivetrain.schemas.fleet import COLUMNS


def run(args, capsys):
    with pytest.raises(SystemExit) as exc:
        main(args)
    out = capsys.readouterr()
    return exc.value.code, out.out, out.err


def test_validate_bundled_table_json(capsys):
    code, out, _ = run(["validate", "--json"], capsys)
    assert code == 0
    data = json.loads(out)
    assert len(data["rows"]) == 101
    assert data["aggregate"]["all"]["cars"] == 101
    assert data["assumptions"] and data["power_law"]["a"] > 0


def test_validate_text_and_report(tmp_path, capsys):
    report = tmp_path / "r.html"
    code, out, _ = run(["validate", "-o", str(report)], capsys)
    assert code == 0 and "worst ten" in out and "power law" in out
    html = report.read_text()
    assert "Assumptions" in html and "<svg" not in html and "image/svg" in html


def test_validate_text_states_targets_and_full_group_names(tmp_path, capsys):
    report = tmp_path / "r.html"
    code, out, _ = run(["validate", "-o", str(report)], capsys)
    assert code == 0
    assert "transmission" in out and "converter" in out and "…" not in out
    assert "Validation targets (issue 16)" in out and "chosen on the table" in out
    data = json.loads(run(["validate", "--json"], capsys)[1])
    for w in data["worst"]:
        line = next(ln for ln in out.splitlines() if f"{w['error_0_100_pct']:+6.1f} %"
                    in ln and w["id"] in ln)
        assert line.count(w["id"]) == 1           # the id once, then the car
    html = report.read_text()
    assert "Validation targets (issue 16)" in html and "chosen on the table" in html
    assert html.count("<em>chosen on the table</em>") == len(data["chosen_on_table"])


def test_validate_own_table_with_a_bad_row(tmp_path, capsys):
    lines = [ln for ln in library.text("fleets", "eurosegment_cars").splitlines()
             if not ln.startswith("#")]
    header = lines[0].split(",")
    bad = lines[1].split(",")
    bad[header.index(COLUMNS["final_drive_ratio"][0])] = "abc"
    f = tmp_path / "mine.csv"
    f.write_text("\n".join([lines[0], ",".join(bad), *lines[2:6]]), encoding="utf-8")
    code, out, err = run(["validate", str(f), "--json"], capsys)
    assert code == 0
    assert len(json.loads(out)["rows"]) == 4
    assert "row 1" in err and "must be a number" in err and "'abc'" in err


def test_validate_no_usable_row_exits_2(tmp_path, capsys):
    f = tmp_path / "empty.csv"
    lines = library.text("fleets", "eurosegment_cars").splitlines()
    f.write_text("\n".join(ln for ln in lines if ln.startswith("#") or "Category" in ln))
    code, out, err = run(["validate", str(f)], capsys)
    assert code == 2 and out == ""
    assert err.count("\n") == 1 and "no usable row" in err
    code, _, err = run(["validate", str(tmp_path / "missing.csv")], capsys)
    assert code == 2 and "file not found" in err
