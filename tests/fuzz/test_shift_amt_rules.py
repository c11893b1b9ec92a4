"""The fuzz suite's AMT shift files: their bad cases (delay, rate, travel) and labels."""

import tomllib

import pytest

from drivetrain.cli import main
from fuzz.generator import (
    EXAMPLES,
    _dumps,
    _op_rule,
    _rule_broken,
    example_files,
    generate,
)
from fuzz.test_synchronizer_rules import _Pick  # a seeded rng, a fixed first pick

EXAMPLE = EXAMPLES / "shift_amt_upshift.toml"


def _data():
    return tomllib.loads(EXAMPLE.read_text())


def test_the_amt_example_is_a_shift_kind_example():
    assert EXAMPLE in example_files()["shift"]


@pytest.mark.parametrize(("pick", "key", "words"), [
    ("delay", "dead_time_s", "must be in [0, "), ("rate", "rate_limit_per_s", "must be in (0, "),
    ("travel", "free_travel", "must be < 1")])
def test_each_bad_case_is_one_line_exit_2(tmp_path, capsys, pick, key, words):
    data = _data()
    desc, label, keys, path = _op_rule(_Pick(pick), data, "shift")
    assert label == "invalid" and keys == [key] and path[-1] == key
    if pick == "travel":
        assert _rule_broken(data, "shift", desc)
    f = tmp_path / "shift_bad.toml"
    f.write_bytes(_dumps(data))
    with pytest.raises(SystemExit) as exc:
        main(["simulate", "shift", str(f)])
    err = capsys.readouterr().err
    errors = [ln for ln in err.splitlines() if ln.strip()]
    assert exc.value.code == 2 and len(errors) == 1, err
    assert ".".join(path) in errors[0] and words in errors[0] and "Traceback" not in err


def test_a_later_edit_that_restores_the_travel_relabels_the_case():
    data = _data()
    desc, *_ = _op_rule(_Pick("travel"), data, "shift")
    data["amt"]["neutral_travel"] = 0.05
    data["amt"]["free_travel"] = 0.1
    assert not _rule_broken(data, "shift", desc)


def test_campaign_draws_amt_cases():
    cases = [c for c in generate(800, seed=11) if c.example == EXAMPLE.name]
    assert cases
    assert any(c.expect == "invalid" for c in cases)
