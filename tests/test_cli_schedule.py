"""``drivetrain schedule``: lines, checks, gear set; bad files exit 2 on one line."""

import json
import tomllib
from pathlib import Path

import pytest
import tomli_w

from drivetrain.cli import main

EXAMPLE = Path(__file__).resolve().parents[1] / "examples" / "schedule_zf6hp26.toml"


def run(args, capsys):
    with pytest.raises(SystemExit) as exc:
        main(args)
    out = capsys.readouterr()
    return exc.value.code, out.out, out.err


def test_default_and_example(capsys):
    code, out, _ = run(["schedule"], capsys)
    assert code == 0 and "1→2 up" in out and "gear 3 lock" in out
    code, out, _ = run(["schedule", str(EXAMPLE), "--json"], capsys)
    data = json.loads(out)["results"]
    assert code == 0
    assert [round(r, 2) for r in data["automatic"]["gear_ratios"]] == [
        4.17, 2.34, 1.52, 1.14, 0.87, 0.69]
    assert all(c["kind"] == "single" for c in data["automatic"]["changes"])


def test_generate_matches_library_file_and_writes_report(capsys, tmp_path):
    out_file = tmp_path / "r.html"
    code, out, _ = run(["schedule", "--generate", "automatic_passenger_car",
                        "--lockup-from-gear", "3", "--json", "-o", str(out_file)], capsys)
    gen = json.loads(out)["results"]["schedule"]
    code2, out2, _ = run(["schedule", "passenger_car_4speed", "--json"], capsys)
    lib = json.loads(out2)["results"]["schedule"]
    assert code == code2 == 0 and out_file.is_file()
    for key in ("upshift_m_per_s", "downshift_m_per_s"):
        for a, b in zip(gen[key], lib[key], strict=True):
            # the library file holds the generated lines rounded to 0.1 km/h
            assert max(abs(x - y) * 3.6 for x, y in zip(a, b, strict=True)) <= 0.11


def _mutate(tmp_path, edit):
    data = tomllib.loads(EXAMPLE.read_text())
    edit(data)
    p = tmp_path / "bad.toml"
    p.write_text(tomli_w.dumps(data))
    return p


@pytest.mark.parametrize(("edit", "match"), [
    (lambda d: d["schedule"]["pairs"][1]["downshift_kph"].__setitem__(2, 100),
     "schedule.pairs[1].downshift_kph[2] = 100 must be below "
     "schedule.pairs[1].upshift_kph[2] = 95 at schedule.throttle[2] = 1.0 (hysteresis"),
    (lambda d: d["schedule"]["pairs"][1]["upshift_kph"].__setitem__(1, 20),
     "must not decrease with throttle"),
    (lambda d: d["schedule"]["pairs"].__setitem__(
        2, {"upshift_kph": [24, 49, 94], "downshift_kph": [17, 34, 74]}),
     "skipped unintentionally"),
    (lambda d: d["automatic"]["elements"].__setitem__("3", ["A", "F"]),
     'automatic.elements.3 = ["A", "F"]: shift element \'F\' is not in train zf_6hp26'),
    (lambda d: d["schedule"].__setitem__("throttle", [0.0, 0.7, 0.5]),
     "schedule.throttle[1] = 0.7 must be below schedule.throttle[2] = 0.5 (the "
     "throttle points increase strictly from 0 to 1)"),
    (lambda d: d["schedule"]["pairs"][0].__setitem__("upshift_kph", [15, 30]),
     "needs 3 speeds"),
])
def test_bad_files_exit_2_on_one_line(tmp_path, capsys, edit, match):
    path = _mutate(tmp_path, edit)
    code, out, err = run(["schedule", str(path)], capsys)
    assert code == 2 and out == ""
    assert len(err.strip().splitlines()) == 1 and "bad.toml" in err
    assert match in err


def test_generate_for_a_design_only_vehicle(capsys):
    # example_4_3_1 has a [design] table and no [gearbox]: the designed box is used
    code, out, _ = run(["schedule", "--generate", "example_4_3_1", "--json"], capsys)
    assert code == 0
    d = json.loads(out)
    assert len(d["results"]["schedule"]["upshift_m_per_s"]) == 4   # the designed 5-speed
    assert len(d["results"]["overall_ratios"]) == 5
