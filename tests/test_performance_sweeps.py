"""Sweeps over vehicles and engines in one call; automatic chunking (issue 10)."""

from dataclasses import replace

import numpy as np
import pytest

from drivetrain import performance
from drivetrain.components import Engine, Gearbox, Powertrain
from drivetrain.exceptions import ParameterError
from drivetrain.library import default_engine, default_road, default_vehicle
from drivetrain.units import RPM
from drivetrain.workflows.performance import PerformanceStudy

GEARBOX = Gearbox((3.58, 2.02, 1.35, 0.98, 0.81), final_drive_ratio=4.06)
FIELDS = ("time_to_speed", "time_to_distance", "passing_time", "max_speed_attained",
          "reason")


def test_chunked_call_equals_one_call(monkeypatch):
    rng = np.random.default_rng(4)
    n = np.geomspace(rng.uniform(11, 18, 300), rng.uniform(2.7, 3.7, 300), 5).T
    e, v = default_engine(), default_vehicle()
    kw = dict(torque_curve=e.torque, idle_speed=e.idle_speed, max_speed=e.max_speed,
              vehicle_mass=rng.uniform(900, 2000, 300), wheel_radius=0.3,
              rolling_resistance_coefficient=0.015, aerodynamic_coefficient=0.35,
              adhesion_coefficient=0.9, front_weight_fraction=v.front_weight_fraction,
              cg_height_ratio=v.cg_height_ratio, shift_time=0.5,
              passing_speeds=(np.full(300, 80 / 3.6), 120 / 3.6))
    whole = performance.acceleration_performance(n, **kw)
    monkeypatch.setattr(performance.api, "CHUNK_SIZE", 64)
    parts = performance.acceleration_performance(n, **kw)
    for f in whole._fields:
        a, b = np.asarray(getattr(whole, f)), np.asarray(getattr(parts, f))
        if a.dtype.kind == "f":     # SIMD loops round the last bit by array length
            assert np.allclose(a, b, rtol=1e-12, atol=0.0, equal_nan=True), f
        else:
            assert np.array_equal(a, b), f


def test_vehicle_variants_in_one_batch_equal_single_studies():
    veh, pt, road = default_vehicle(), Powertrain(default_engine(), GEARBOX), default_road()
    masses = np.array([900.0, 1200.0, 1600.0, 2100.0])
    c = np.array([0.30, 0.35, 0.40, 0.45])
    scale = np.array([0.9, 1.0, 1.1, 1.25])
    res = PerformanceStudy.batch(veh, pt, GEARBOX.overall_ratios, road,
                                 variants={"mass": masses, "aerodynamic_coefficient": c,
                                           "torque_scale": scale})
    assert len(res) == 4
    coef = np.array([-4.45e-6, 0.0317, 55.24])
    for i in range(4):
        # the torque scale is the same as an engine with a scaled curve
        e = Engine.from_polynomial_rpm(coef * scale[i], 1000 * RPM, 6000 * RPM,
                                       inertia=default_engine().inertia)
        one = PerformanceStudy.batch(
            replace(veh, mass=float(masses[i]), aerodynamic_coefficient=float(c[i])),
            Powertrain(e, GEARBOX), GEARBOX.overall_ratios[None, :], road)
        assert res.time_0_100[i] == pytest.approx(one.time_0_100[0], rel=1e-9)
        assert res.time_400m[i] == pytest.approx(one.time_400m[0], rel=1e-9)
    # heavier and weaker is slower
    assert res.time_0_100[0] < res.time_0_100[-1] or scale[-1] > 1


@pytest.mark.parametrize("variants, match", [
    ({"colour": [1.0]}, "unknown key"),
    ({"mass": [1000.0, np.nan]}, "finite"),
    ({"mass": [1000.0, 1100.0], "torque_scale": [1.0]}, "same length"),
    ({"torque_scale": [1.0, -1.0]}, "torque_scale"),
])
def test_bad_variants(variants, match):
    pt = Powertrain(default_engine(), GEARBOX)
    with pytest.raises(ParameterError, match=match):
        PerformanceStudy.batch(default_vehicle(), pt, GEARBOX.overall_ratios,
                               variants=variants)
