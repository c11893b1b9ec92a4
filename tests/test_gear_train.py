"""Tests of the compound-train solver and the shipped trains."""

import math

import numpy as np
import pytest
from hypothesis import given
from hypothesis import strategies as st

from drivetrain.components.gear_train import GearTrain, PlanetarySet, ShiftElement
from drivetrain.exceptions import ParameterError
from drivetrain.gear_train import member_speeds, willis_constraint
from drivetrain.library import BUILTIN_TRAINS, builtin_train
from drivetrain.planetary import set_ratio


@pytest.mark.parametrize("name", sorted(BUILTIN_TRAINS))
def test_published_ratios_from_tooth_numbers(name):
    train = builtin_train(name)
    ratios = train.ratios()
    assert train.published_ratios
    for gear, published in train.published_ratios:
        assert ratios[gear] == pytest.approx(published, abs=0.006), gear


def test_zf_6hp26_ratios_to_three_decimals():
    r = builtin_train("zf_6hp26").ratios()
    assert [round(r[g], 3) for g in "123456R"] == [
        4.171, 2.34, 1.521, 1.143, 0.867, 0.691, -3.403]


@pytest.mark.parametrize("name", sorted(BUILTIN_TRAINS))
def test_every_gear_state_is_determined_and_consistent(name):
    train = builtin_train(name)
    for gear, state in train.shift_states():
        assert state.status == "ok", (gear, state.message)
        w = np.array([state.speeds[m] for m in train.members])
        assert np.all(np.isfinite(w))
        a = train.constraint_matrix(dict(train.shift_table)[gear])
        np.testing.assert_allclose(a @ w, 0.0, atol=1e-12)
        assert state.speeds[train.input_member] == pytest.approx(1.0)


def test_lock_up_and_free_dof_are_flagged():
    t = builtin_train("zf_6hp26")
    assert t.solve(("B", "C")).status == "locked"  # C1 held: input held
    assert t.solve(("E", "D")).status == "locked"
    single = t.solve(("A",))
    assert single.status == "free" and single.free_dof >= 1
    assert math.isnan(single.ratio)
    neutral = t.solve(())
    assert neutral.status == "free"
    states = {s.engaged: s.status for s in t.combinations(2)}
    assert states[("A", "D")] == "ok"


def test_single_set_matches_table_4_9():
    t = GearTrain(
        name="single",
        sets=(PlanetarySet("p", "S", "R", "C", 30, 72, 21),),
        elements=(ShiftElement("brake_R", "brake", ("R",)),
                  ShiftElement("brake_C", "brake", ("C",)),
                  ShiftElement("in_S", "clutch", ("input", "S")),
                  ShiftElement("lock", "clutch", ("S", "R"))),
        input_member="input", output_member="C",
        shift_table=(("1", ("in_S", "brake_R")), ("D", ("in_S", "lock"))),
    )
    assert t.ratios()["1"] == pytest.approx(set_ratio(30, 72))
    assert t.ratios()["D"] == pytest.approx(1.0)
    # carrier held while it is the output: output held
    assert t.solve(("in_S", "brake_C")).status == "output held"


@given(st.integers(12, 40), st.integers(12, 40),
       st.floats(0.5, 50) | st.floats(-50, -0.5), st.floats(-50, 50, allow_nan=False))
def test_solver_reproduces_willis_for_random_speeds(n_s, n_p, w_s, w_r):
    n_r = n_s + 2 * n_p
    i0 = -n_r / n_s
    # members S, R, C; impose the ring through a second "input" equation row
    a = np.vstack([willis_constraint(3, 0, 1, 2, i0)])
    # ring speed fixed as w_r/w_s times the sun: row w_R - (w_r/w_s) w_S = 0
    row = np.zeros(3)
    row[1], row[0] = 1.0, -w_r / w_s
    sol = member_speeds(np.vstack([a, row]), 0, w_s)
    assert sol["status"] == "ok"
    w_c = sol["speeds"][2]
    assert w_c == pytest.approx((n_s * w_s + n_r * w_r) / (n_s + n_r), abs=1e-7)


def test_component_validation():
    with pytest.raises(ParameterError, match="ring_teeth"):
        PlanetarySet("p", "S", "R", "C", 30, 70, 21)
    with pytest.raises(ParameterError, match="distinct"):
        ShiftElement("x", "clutch", ("A", "A"))
    with pytest.raises(ParameterError, match="kind"):
        ShiftElement("x", "band", ("A",))
    with pytest.raises(ParameterError, match="unknown element"):
        GearTrain("t", (PlanetarySet("p", "S", "R", "C", 30, 72),), (),
                  "S", "C", shift_table=(("1", ("nope",)),))
    with pytest.raises(ParameterError, match="not in the library"):
        builtin_train("nope")
    with pytest.raises(ParameterError):
        willis_constraint(3, 0, 0, 2, -2.0)
    with pytest.raises(ParameterError):
        member_speeds(np.zeros((1, 3)), 5)


def test_sweep_matches_single_solves():
    t = builtin_train("zf_6hp26")
    ring = np.arange(80, 91)
    sw = t.sweep_ratios("1", ring_teeth={"PG2_double": ring, "PG2_simple": ring})
    assert sw["ratio"].shape == ring.shape
    for r, got in zip(ring, sw["ratio"], strict=True):
        sets = tuple(
            PlanetarySet(s.name, s.sun, s.ring, s.carrier, s.sun_teeth,
                         int(r) if s.name.startswith("PG2") else s.ring_teeth,
                         s.planet_teeth, s.double_pinion) for s in t.sets)
        t2 = GearTrain(t.name, sets, t.elements, t.input_member, t.output_member,
                       t.shafts, t.fixed, t.shift_table)
        assert got == pytest.approx(t2.ratios()["1"])
    # published tooth numbers sit in the sweep
    assert sw["ratio"][ring == 85][0] == pytest.approx(t.ratios()["1"])


def test_sweep_grid_and_locked_state():
    t = builtin_train("simpson_3speed")
    s = np.arange(28, 36)[:, None]
    r = np.arange(66, 76)[None, :]
    sw = t.sweep_ratios("2", sun_teeth={"front": s}, ring_teeth={"front": r})
    np.testing.assert_allclose(sw["ratio"], 1 + s / r)
    lock = t.sweep_ratios(("direct", "band"), sun_teeth={"rear": s})
    assert np.all(lock["status"] == "locked") and np.all(np.isnan(lock["ratio"]))
    with pytest.raises(ParameterError, match="unknown set"):
        t.sweep_ratios("1", sun_teeth={"nope": 30})
