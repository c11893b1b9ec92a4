"""``drivetrain simulate shift`` with an AMT (sec. 4.6.2): file, histories, report, errors."""

import json
from pathlib import Path

import numpy as np
import pytest

from drivetrain.cli import main
from drivetrain.dynamics.amt import AmtSystem, amt_shift_history, amt_shift_sequence
from drivetrain.exceptions import ParameterError
from drivetrain.io.shift import load_shift

EXAMPLES = Path(__file__).resolve().parents[1] / "examples"
AMT = EXAMPLES / "shift_amt_upshift.toml"
DCT = EXAMPLES / "shift_dct_upshift.toml"


def _run(argv, capsys):
    with pytest.raises(SystemExit) as exc:
        main(argv)
    out = capsys.readouterr()
    return exc.value.code, out.out, out.err


def test_example_runs_the_sequence_of_its_file():
    inp = load_shift(AMT)
    r = inp.study.run()
    assert r.transmission == "amt" and r.kind == "upshift"
    # the file's actuators reach the sequence: the same as AmtSystem's defaults here
    ratios = inp.study.powertrain.gearbox.gear_ratios
    direct = amt_shift_sequence(AmtSystem(), 1, 2, ratios, r.engine_speed / ratios[0],
                                inp.study.powertrain.source.inertia or 0.2)
    assert r.sequence.shift_time == pytest.approx(direct.shift_time, rel=1e-12)
    h = r.history
    lo = h.command_time + dict((n, b) for n, a, b in r.sequence.phases)["clutch open"]
    hi = h.command_time + dict((n, a) for n, a, b in r.sequence.phases)["clutch close"]
    inside = (h.time > lo) & (h.time < hi)
    # no torque flows while the clutch is open, all of it before the command
    assert np.all(h.output_torque[inside] == 0.0) and h.interruption_depth == 1.0
    assert np.all(h.clutch_position[inside] > 0.98)
    assert h.output_torque[0] == pytest.approx(h.pre_shift_torque)
    assert h.interruption_time == pytest.approx(hi - lo, rel=1e-12)
    # engine speed driven from the old gear's to the new gear's at the held road speed
    n_old, n_new = r.ratios
    assert h.engine_speed[0] == pytest.approx(r.engine_speed)
    assert h.engine_speed[-1] == pytest.approx(r.engine_speed * n_new / n_old, rel=1e-9)
    # the sleeve ends in the new gear, the torque restored to the new gear's
    assert h.engage_position[-1] == pytest.approx(1.0, abs=0.02)
    assert h.output_torque[-1] == pytest.approx(h.post_shift_torque)


def test_amt_interrupts_where_the_dct_keeps_the_torque():
    amt = load_shift(AMT).study.run()
    dct = load_shift(DCT).study.run()
    assert amt.engine_speed == pytest.approx(dct.engine_speed)
    assert dct.shift.min_output_torque > 0 and amt.history.output_torque.min() == 0.0
    assert amt.history.interruption_depth == 1.0 > 1.0 - dct.shift.torque_hole


def test_slower_actuators_lengthen_the_shift(tmp_path):
    base = AMT.read_text()
    runs = {}
    for name, old, new in (
            ("clutch", "rate_limit_per_s = 8           # strokes per second",
             "rate_limit_per_s = 2"),
            ("engage", "rate_limit_per_s = 8\ndead_time_s = 0.01",
             "rate_limit_per_s = 2\ndead_time_s = 0.01")):
        assert old in base
        path = tmp_path / f"shift_slow_{name}.toml"
        path.write_text(base.replace(old, new))
        runs[name] = load_shift(path).study.run().sequence
    a = load_shift(AMT).study.run().sequence
    # a slower clutch delays opening and closing alike: a longer shift, the same gap
    assert runs["clutch"].shift_time > a.shift_time
    assert runs["clutch"].interruption_time == pytest.approx(a.interruption_time)
    # a slower sleeve keeps the clutch open longer: a longer interruption
    assert runs["engage"].interruption_time > a.interruption_time + 0.05


def test_cli_json_report_and_no_history(tmp_path, capsys):
    code, out, _ = _run(["simulate", "shift", str(AMT), "--json"], capsys)
    assert code == 0
    d = json.loads(out)["result"]
    assert d["transmission"] == "amt" and len(d["history"]["time"]) > 100
    assert d["sequence"]["interruption_time"] > 0
    code, out, _ = _run(["simulate", "shift", str(AMT), "--json", "--no-history"], capsys)
    assert code == 0 and "history" not in json.loads(out)["result"]
    report = tmp_path / "amt.html"
    code, out, _ = _run(["simulate", "shift", str(AMT), "-o", str(report)], capsys)
    assert code == 0 and "interruption" in out
    html = report.read_text()
    assert "AMT shift" in html and "<img" in html and "clutch close" in html


BAD = [
    ("dead_time_s = 0.02", "dead_time_s = -0.01", "amt.clutch.dead_time_s"),
    ("rate_limit_per_s = 10", "rate_limit_per_s = 0", "amt.select.rate_limit_per_s"),
    ("time_constant_s = 0.015\nrate_limit_per_s = 8",
     "time_constant_s = 0\nrate_limit_per_s = 8", "amt.engage.time_constant_s"),
    ("free_travel = 0.2 ", "free_travel = 0.7 ", "amt.free_travel"),
    ("cone_angle_deg = 6.5", "cone_angle_deg = 95", "amt.cone_angle_deg"),
    ("[amt]\n", "[clamp]\nstart_s = 0.1\n\n[amt]\n", "clamp"),
    ("throttle_percent = 100\n", "throttle_percent = 100\ncapacity_factors_m = [0.2, 0.2]\n",
     "transmission.capacity_factors_m"),
    ("kind = \"amt\"", "kind = \"dct\"", "amt"),
    ("to_gear = 2", "to_gear = 9", "to_gear"),
]


@pytest.mark.parametrize(("old", "new", "key"), BAD, ids=[b[2] for b in BAD])
def test_bad_amt_file_is_one_line_exit_2(tmp_path, capsys, old, new, key):
    text = AMT.read_text()
    assert old in text
    path = tmp_path / "shift_bad.toml"
    path.write_text(text.replace(old, new, 1))
    code, _, err = _run(["simulate", "shift", str(path)], capsys)
    assert code == 2, err
    lines = [ln for ln in err.strip().splitlines() if ln]
    assert len(lines) == 1 and key in lines[0] and "Traceback" not in err, err


def test_map_is_refused_for_an_amt(capsys):
    code, _, err = _run(["simulate", "shift", str(AMT), "--map"], capsys)
    assert code == 2 and "AMT" in err


def test_history_refuses_bad_times():
    s = AmtSystem()
    seq = amt_shift_sequence(s, 2, 1, [3.5, 2.1, 1.4], 100.0, 0.2)
    with pytest.raises(ParameterError, match="times"):
        amt_shift_history(seq, s, 2, 1, 100.0, 200.0, [0.0, 0.0])
    h = amt_shift_history(seq, s, 2, 1, 100.0, 200.0, np.linspace(0, 1.5, 301), 0.1)
    # a downshift: the engine is driven up to the lower gear's speed
    assert h.engine_speed[0] == pytest.approx(2.1 * 100.0)
    assert h.engine_speed[-1] == pytest.approx(3.5 * 100.0)
    assert np.all(np.diff(h.engine_speed) >= 0)
