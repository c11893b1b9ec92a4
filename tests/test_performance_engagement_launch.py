"""PerformanceStudy with the detailed clutch-engagement launch (issue 6 seam).

An :class:`EngagingClutch` coupling runs the two-inertia engagement of section 4.5.4
until lock-up and hands its time, distance and vehicle speed to the batch
engine; the default stays the fast slipping-clutch model.
"""

import numpy as np
import pytest

from drivetrain import performance as perf
from drivetrain.components import ElectricMotor, Gearbox
from drivetrain.components.powertrain import (
    CLUTCH_CAPACITY_FACTOR,
    EngagingClutch,
    Powertrain,
    SlippingClutch,
)
from drivetrain.exceptions import ParameterError
from drivetrain.library import default_engine, default_vehicle
from drivetrain.units import KPH, RPM
from drivetrain.workflows import engagement as eng_wf
from drivetrain.workflows.performance import PerformanceStudy

GEARBOX = Gearbox((3.58, 2.02, 1.35, 0.98, 0.81), final_drive_ratio=4.06,
                  gear_inertias=(0.01, 0.01, 0.008, 0.007, 0.006), input_inertia=0.01)


def study(coupling=None, **kw):
    coupling = coupling or SlippingClutch(3000 * RPM)
    return PerformanceStudy(default_vehicle(),
                            Powertrain(default_engine(), GEARBOX, coupling=coupling), **kw)


def engaging(**kw):
    return EngagingClutch(launch_speed=3000 * RPM, **kw)


def test_default_is_the_simple_launch_and_never_runs_the_engagement(monkeypatch):
    def boom(self):
        raise AssertionError("the engagement model must not run by default")

    monkeypatch.setattr(eng_wf.ClutchEngagementStudy, "run", boom)
    s = study()
    assert s.powertrain.coupling.kind == "slipping_clutch"
    a = s.run().results
    own = perf.slipping_clutch_launch(
        3000 * RPM, GEARBOX.overall_ratios, default_engine().torque,
        default_engine().idle_speed, default_engine().max_speed,
        default_vehicle().mass, default_vehicle().wheel_radius, 0.0, 0.0, 0.9,
        0.58, 0.3)
    assert a.lockup_speed == pytest.approx(float(own.speed[0]))   # r ω_L / n_1


def test_engagement_hands_over_lock_up_speed_and_energy():
    s = study(engaging(release_time=0.8))
    r = s.run().results
    e = s.engagement_study().run().results
    assert e.locked and not e.stalled
    v = e.vehicle_speed[-1]
    assert r.lockup_speed == pytest.approx(v, rel=1e-12)
    # at lock-up the engine and the plate turn together at n_1 v / r_w
    veh = default_vehicle()
    n1 = GEARBOX.overall_ratios[0]
    assert e.engine_speed[-1] == pytest.approx(e.clutch_speed[-1], rel=1e-9)
    assert e.clutch_speed[-1] == pytest.approx(n1 * v / veh.wheel_radius, rel=1e-12)
    # the kinetic energy handed over is that of the batch engine's first gear
    i_g = s.powertrain.gearbox_inertias()[0]
    m_eff = perf.equivalent_mass(veh.mass, veh.wheel_radius, n1,
                                 default_engine().inertia + i_g, veh.wheel_inertia)
    assert e.kinetic_energy == pytest.approx(0.5 * m_eff * v * v, rel=1e-9)
    # and the engagement's own energy balance closes
    assert e.input_energy == pytest.approx(e.friction_loss + e.load_work
                                           + e.kinetic_energy, rel=1e-6)
    # the measures start from that state: the time after lock-up is the batch
    # engine's from (t, x, v) = (0, 0, v_lock)
    kw = s.model_parameters()
    shift = dict(shift_speed=s.powertrain.shift.rule,
                 shift_time=s.powertrain.shift.shift_time)
    rest = perf.acceleration_performance(
        GEARBOX.overall_ratios, **kw, **shift,
        launch=perf.LaunchResult(np.zeros(1), np.zeros(1), np.array([v]),
                                 np.array([True])))
    assert r.time_0_100 == pytest.approx(e.lockup_time + rest.time_to_speed[0],
                                         rel=1e-12)
    assert r.time_400m == pytest.approx(
        perf.acceleration_performance(
            GEARBOX.overall_ratios, **kw, **shift, target_distance=400.0 - e.vehicle_distance[-1],
            launch=perf.LaunchResult(np.zeros(1), np.zeros(1), np.array([v]),
                                     np.array([True]))).time_to_distance[0]
        + e.lockup_time, rel=1e-9)


def test_slower_release_locks_later():
    quick = study(engaging(release_time=0.4))
    slow = study(engaging(release_time=1.5))
    t_q = quick.engagement_study().run().results.lockup_time
    t_s = slow.engagement_study().run().results.lockup_time
    assert t_s > t_q
    # (the longer slip lets the engine run up, so the 0-100 km/h time need
    # not grow); the kick-down test has no launch
    assert slow.run().results.time_80_120 == quick.run().results.time_80_120


def test_clutch_too_weak_to_lock_is_reported_not_nan():
    r = study(engaging(capacity=0.2 * default_engine().max_torque,
                       release_time=0.5)).run().results
    assert not r.feasible and r.time_0_100 is None and r.time_400m is None
    assert r.time_80_120 is not None


def test_default_capacity():
    s = study(engaging())
    cap = s.powertrain.clutch_capacity()
    assert cap == pytest.approx(CLUTCH_CAPACITY_FACTOR * default_engine().max_torque)
    assert s.engagement_study().release.max_torque == cap


@pytest.mark.parametrize("make", [
    lambda: Powertrain(default_engine(), GEARBOX, coupling="detailed"),
    lambda: engaging(release_time=0.0), lambda: engaging(capacity=-5.0),
    lambda: Powertrain(default_engine(), GEARBOX, coupling=3)])
def test_bad_engagement_options(make):
    with pytest.raises(ParameterError):
        make()


def test_engagement_needs_a_clutch():
    motor = ElectricMotor(250.0, 4000 * RPM, 12000 * RPM, inertia=0.04)
    with pytest.raises(ParameterError):
        Powertrain(motor, Gearbox((9.0,)), coupling="engaging_clutch")


def test_target_speed_unit_sanity():
    r = study(engaging()).run().results
    assert r.lockup_speed < 100 * KPH and r.time_0_100 > 0
