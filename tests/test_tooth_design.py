"""Tests of the tooth-number search (layer 1) and ToothNumberDesign (workflow)."""

import math

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from drivetrain.exceptions import InfeasibleDesignError, ParameterError
from drivetrain.gear_teeth import centre_distance, interference_free
from drivetrain.tooth_search import layshaft_tooth_search, transaxle_tooth_search
from drivetrain.units import DEG, MM
from drivetrain.workflows.tooth_design import MODULE_SERIES, ToothNumberDesign


def _brute_transaxle(ratios, lo, hi, phi):
    """Plain-Python reference: smallest tooth sum with exact ratios."""
    for s in range(2 * lo, 2 * hi + 1):
        ok = True
        for r in ratios:
            found = False
            for p in range(lo, hi + 1):
                g = s - p
                if lo <= g <= hi and abs(g / p / r - 1) < 1e-9 and interference_free(
                        p, g, phi):
                    found = True
            ok &= found
        if ok:
            return s
    return None


def test_transaxle_matches_brute_force():
    r = transaxle_tooth_search([1.5, 2.0], [1e-3], 12, 60, 0, math.inf, 0.0, 20 * DEG)
    assert r["tooth_sum"][0] == _brute_transaxle([1.5, 2.0], 12, 60, 20 * DEG)


def test_layshaft_matches_brute_force_small():
    lo, hi = 12, 30
    target = 2.5
    best = None
    for s in range(2 * lo, 2 * hi + 1):
        for p0 in range(lo, hi + 1):
            g0 = s - p0
            if not lo <= g0 <= hi:
                continue
            for p in range(lo, hi + 1):
                g = s - p
                if lo <= g <= hi and abs(g0 * g / (p0 * p) / target - 1) < 1e-9:
                    if interference_free(p0, g0, 20 * DEG) and interference_free(
                            p, g, 20 * DEG):
                        best = s if best is None else min(best, s)
    r = layshaft_tooth_search([target], [1e-3], lo, hi, 0, math.inf, 0.0, 20 * DEG)
    assert r["tooth_sum"][0] == best


def test_problem_4_16_both_options():
    mods = [(1.0 + 0.25 * i) * MM for i in range(17)]
    a = transaxle_tooth_search([1.75, 2.2], mods, 12, 200, 0.1 + 1e-9, math.inf,
                               0.0, 20 * DEG)
    b = transaxle_tooth_search([1.925, 2.0], mods, 12, 200, 0.1 + 1e-9, math.inf,
                               0.0, 20 * DEG)
    assert a["centre_distance"][0] == pytest.approx(0.110)
    assert a["pinion_teeth"][0].tolist() == [64, 55]
    assert a["gear_teeth"][0].tolist() == [112, 121]
    assert b["centre_distance"][0] == pytest.approx(0.102375)
    assert b["pinion_teeth"][0].tolist() == [40, 39]
    assert b["gear_teeth"][0].tolist() == [77, 78]


def test_example_4_4_1_exhaustive():
    d = ToothNumberDesign(gear_ratios=(4.0,), helix_angle=25 * DEG,
                          modules=(1 * MM,), min_teeth=14, max_teeth=80,
                          max_ratio_error=0.0).run()
    b = d.results.best
    assert b.tooth_sum == 42 and b.input_pair == (14, 28) and b.pairs == ((14, 28),)
    # the book's first alternative (28/35, 15/48) is among the exact candidates
    d2 = ToothNumberDesign(gear_ratios=(4.0,), helix_angle=25 * DEG,
                           modules=(1 * MM,), min_teeth=14, max_teeth=80,
                           max_ratio_error=0.0, max_candidates=500).run()
    found = [(c.input_pair, c.pairs[0]) for c in d2.results.candidates]
    assert ((28, 35), (15, 48)) in found


@settings(max_examples=25, deadline=None)
@given(st.lists(st.floats(1.1, 3.8), min_size=1, max_size=4),
       st.sampled_from(["layshaft", "transaxle"]),
       st.sampled_from([0.0, 15.0, 25.0]),
       st.floats(0.005, 0.05), st.booleans())
def test_every_candidate_respects_limits(ratios, layout, helix_deg, tol, hunting):
    d = ToothNumberDesign(gear_ratios=tuple(ratios), layout=layout,
                          prefer_hunting=hunting,
                          helix_angle=helix_deg * DEG, min_teeth=12, max_teeth=60,
                          max_ratio_error=tol, min_centre_distance=0.05,
                          max_candidates=30)
    try:
        d.run()
    except InfeasibleDesignError as exc:
        assert "limit" in str(exc)
        return
    for c in d.results.candidates:
        pairs = [p for p in c.pairs if p] + ([c.input_pair] if c.input_pair else [])
        for p, g in pairs:
            assert 12 <= p <= 60 and 12 <= g <= 60
            assert p + g == c.tooth_sum
            assert interference_free(p, g, 20 * DEG, helix_deg * DEG)
            assert centre_distance(p, g, c.module, helix_deg * DEG) == pytest.approx(
                c.centre_distance, rel=1e-12)
        assert c.centre_distance >= 0.05 - 1e-12
        for got, want in zip(c.ratios, ratios, strict=True):
            assert abs(got / want - 1) <= tol + 1e-9
    cd = [c.centre_distance for c in d.results.candidates]
    assert np.all(np.diff(cd) >= -1e-12)


def test_direct_drive_and_hunting_preference():
    d = ToothNumberDesign(gear_ratios=(3.2, 1.9, 1.3, 1.0), prefer_hunting=True,
                          max_ratio_error=0.02, min_centre_distance=0.06).run()
    b = d.results.best
    assert b.pairs[3] is None and b.ratios[3] == 1.0
    assert b.hunting_pairs >= 3
    assert d.results.to_dict()["candidates"][0]["rank"] == 1


def test_infeasible_requests_name_the_limit():
    with pytest.raises(InfeasibleDesignError, match="tooth-count limit"):
        ToothNumberDesign(gear_ratios=(8.0,), layout="transaxle").run()
    with pytest.raises(InfeasibleDesignError, match="ratio limit"):
        ToothNumberDesign(gear_ratios=(math.pi, math.e), layout="transaxle",
                          max_ratio_error=0.0, max_teeth=40).run()
    with pytest.raises(InfeasibleDesignError, match="centre-distance limit"):
        ToothNumberDesign(gear_ratios=(3.0, 2.0), modules=(1 * MM,),
                          max_teeth=40, min_centre_distance=0.5).run()
    with pytest.raises(ParameterError, match="reverse"):
        ToothNumberDesign(gear_ratios=(3.0, -3.0)).run()
    with pytest.raises(ParameterError, match="layout"):
        ToothNumberDesign(layout="planetary").run()


def test_module_series():
    assert MODULE_SERIES[0] == pytest.approx(1e-3)
    assert np.allclose(np.diff(MODULE_SERIES), 0.25e-3)
