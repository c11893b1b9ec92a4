"""One powertrain model: the batch engine and the time-domain model agree.

Both take their upshifts from the one shift-rule definition
(:mod:`drivetrain.shifting.rules`); a custom rule — a callable, registered
or passed directly — runs through both.
"""

import numpy as np
import pytest
from hypothesis import given, settings
from hypothesis import strategies as st

from drivetrain.components import ElectricMotor, Engine, Gearbox, Road
from drivetrain.components.powertrain import (
    COUPLINGS,
    DirectCoupling,
    Powertrain,
    ShiftLogic,
    SlippingClutch,
)
from drivetrain.exceptions import ParameterError
from drivetrain.library import default_engine, default_road, default_vehicle
from drivetrain.shifting import rules
from drivetrain.units import KPH, RPM
from drivetrain.workflows.performance import PerformanceStudy

TOL = 2e-3
GEARBOX = Gearbox((3.58, 2.02, 1.35, 0.98, 0.81), final_drive_ratio=4.06)


def ninety_percent(ctx):
    """Upshift at 90 % of the maximum engine speed."""
    return 0.9 * np.broadcast_to(ctx.max_speed, ctx.upshift_shape)


def _agree(study):
    """Measures of the batch engine against the time-domain model's run."""
    res = study.run().results
    run = study.reference_run(end_time=600.0)
    assert (res.time_0_100 is None) == np.isinf(run.time_to_speed)
    if res.time_0_100 is not None:
        assert res.time_0_100 == pytest.approx(run.time_to_speed, rel=TOL)
    if res.time_400m is not None:
        assert res.time_400m == pytest.approx(run.time_to_distance, rel=TOL)
        assert res.exit_speed_400m == pytest.approx(run.distance_exit_speed, rel=TOL)
    assert res.max_speed_attained == pytest.approx(run.max_speed_attained, rel=TOL)
    return res, run


@pytest.fixture
def registered_rule():
    rules.SHIFT_RULES.register("ninety_percent_test", ninety_percent)
    yield "ninety_percent_test"
    rules.SHIFT_RULES._entries.pop("ninety_percent_test")


@pytest.mark.parametrize("how", ["callable", "registered"])
def test_custom_shift_rule_runs_through_both_paths(how, registered_rule):
    rule = ninety_percent if how == "callable" else registered_rule
    pt = Powertrain(default_engine(), GEARBOX, shift=ShiftLogic(rule, 0.4))
    study = PerformanceStudy(default_vehicle(), pt, default_road())
    res, run = _agree(study)
    e, r = default_engine(), default_vehicle().wheel_radius
    expected = 0.9 * e.max_speed * r / GEARBOX.overall_ratios[:-1]
    assert np.allclose(res.upshift_speeds, expected, rtol=1e-12)
    # the time-domain run shifts where the rule says: the engine reaches 90 %
    # of its maximum speed at every upshift and never more in gears 1-4
    sel = (run.gear >= 1) & (run.gear <= 4)
    assert run.engine_speed[sel].max() == pytest.approx(0.9 * e.max_speed, rel=1e-6)
    ups = [t for t, name in run.events if name.startswith("upshift")]
    assert len(ups) >= 3
    # and it differs from the default rule
    default = PerformanceStudy(default_vehicle(), Powertrain(e, GEARBOX)).run().results
    assert res.time_0_100 != pytest.approx(default.time_0_100, rel=1e-3)


def test_custom_rule_in_the_batch_engine_sweeps():
    n = np.geomspace(np.linspace(13, 17, 6), np.linspace(3.0, 3.6, 6), 5).T
    pt = Powertrain(default_engine(), GEARBOX, shift=ShiftLogic(ninety_percent, 0.4))
    batch = PerformanceStudy.batch(default_vehicle(), pt, n, default_road())
    for i in (0, 5):
        one = PerformanceStudy(default_vehicle(),
                               pt.with_gearbox(Gearbox.from_overall_ratios(n[i])),
                               default_road()).run().results
        assert batch.time_0_100[i] == pytest.approx(one.time_0_100, rel=TOL)


@pytest.mark.parametrize("bad, match", [
    (lambda ctx: np.full(ctx.upshift_shape, 1e9), "at most max_speed"),
    (lambda ctx: np.full(ctx.upshift_shape, np.nan), "non-finite"),
    (lambda ctx: np.ones((7, 7)), "shape"),
])
def test_a_custom_rule_that_breaks_the_engine_limits_is_refused(bad, match):
    pt = Powertrain(default_engine(), GEARBOX, shift=ShiftLogic(bad))
    with pytest.raises(ParameterError, match=match):
        PerformanceStudy(default_vehicle(), pt).run()


def _table_engine():
    """A 13-point table like a turbo-diesel's (500 N·m plateau, 150 kW)."""
    rpm = np.array([800, 1000, 1250, 1600, 2000, 2400, 2800, 3200, 3600, 4000,
                    4200, 4500, 4800.0])
    tq = np.array([260, 330, 420, 500, 500, 500, 480, 440, 390, 355, 341, 300, 240.0])
    return Engine.from_table(rpm * RPM, tq, idle_speed=800 * RPM,
                             max_speed=4800 * RPM, inertia=0.25, name="table")


def _motor():
    return ElectricMotor(250.0, 4000 * RPM, 12000 * RPM, inertia=0.04)


@pytest.mark.parametrize("seed", range(6))
def test_random_stepped_designs_agree_on_tables_and_motors(seed):
    rng = np.random.default_rng(seed)
    kind = ("table", "poly", "motor")[seed % 3]
    ng = int(rng.integers(2, 8)) if kind != "motor" else 2
    if kind == "motor":
        source = _motor()
        ratios = np.geomspace(rng.uniform(2.0, 3.0), 1.0, ng)
        final = rng.uniform(3.0, 4.5)
    else:
        source = _table_engine() if kind == "table" else default_engine()
        ratios = np.geomspace(rng.uniform(3.3, 4.5), rng.uniform(0.7, 0.9), ng)
        final = rng.uniform(2.5, 4.2)
    gb = Gearbox(tuple(ratios), final)
    rule = ("max_speed", "optimal", ninety_percent)[int(rng.integers(3))]
    if kind == "motor" and rule is ninety_percent:
        rule = "optimal"
    from dataclasses import replace

    veh = replace(default_vehicle(), mass=float(rng.uniform(900, 2200)),
                  drive=str(rng.choice(["fwd", "rwd", "awd"])),
                  wheel_inertia=float(rng.uniform(0, 4)))
    road = Road(slope=float(rng.uniform(0, 0.06)),
                adhesion_coefficient=float(rng.uniform(0.4, 1.0)))
    pt = Powertrain(source, gb, shift=ShiftLogic(rule, float(rng.uniform(0, 0.8))))
    _agree(PerformanceStudy(veh, pt, road))


def test_optimal_upshift_speeds_converge_and_increase_on_a_real_car():
    """Car 18767 of the shipped table (150 kW at 4200 rpm, 500 N·m at 1600 rpm,
    7 gears, 1,560 kg): the crossing root finder stopped after 12 iterations
    and gave a 4→5 upshift at 60.6 km/h, below the 3→4 one. The rule's
    crossings are converged: F_i = F_{i+1} there to rounding."""
    gb = Gearbox((4.38, 2.86, 1.92, 1.37, 1.0, 0.82, 0.73), 2.47)
    e = _table_engine()
    r = 0.3093
    ctx = rules.ShiftContext.from_arrays(gb.overall_ratios, e.torque, e.idle_speed,
                                         e.max_speed, r)
    w = rules.upshift_engine_speeds(ctx, "optimal")[0]
    v = w * r / gb.overall_ratios[:-1]
    assert np.all(np.diff(v[:5]) > 0) and v[3] > 35.0     # the 4→5 shift
    for i, vi in enumerate(v):
        f = ctx.tractive_force(np.array([[vi]]))[0]
        if w[i] < e.max_speed * (1 - 1e-9):      # an interior crossing
            assert f[i] == pytest.approx(f[i + 1], rel=1e-8)
    from dataclasses import replace

    veh = replace(default_vehicle(), mass=1560.0, wheel_radius=r, drive="rwd",
                  driveline_efficiency=0.92)
    study = PerformanceStudy(veh, Powertrain(e, gb, shift=ShiftLogic("optimal", 0.3)))
    res, _ = _agree(study)
    assert np.all(np.diff(res.upshift_speeds[:4]) > 0)
    assert 5.0 < res.time_0_100 < 10.0


def test_couplings_registry_and_defaults():
    assert set(COUPLINGS.names()) >= {"none", "slipping_clutch", "engaging_clutch"}
    assert isinstance(Powertrain(_motor(), Gearbox((9.0,))).coupling, DirectCoupling)
    assert isinstance(Powertrain(default_engine(), GEARBOX).coupling, SlippingClutch)
    pt = Powertrain(default_engine(), GEARBOX, coupling="engaging_clutch")
    assert pt.coupling.kind == "engaging_clutch"
    with pytest.raises(ParameterError, match="coupling"):
        Powertrain(default_engine(), GEARBOX, coupling="fluid")


def test_shift_rule_registry_lists_the_chapter_rules():
    assert rules.SHIFT_RULES.names()[:2] == ("max_speed", "optimal")
    with pytest.raises(ParameterError, match="shift"):
        ShiftLogic("fastest")


def test_time_domain_model_balances_energy():
    """Work of the tyre force = kinetic energy of the vehicle and wheels + road
    losses, along the time-domain run (trapezoidal quadrature)."""
    veh, e = default_vehicle(), default_engine()
    pt = Powertrain(e, GEARBOX, shift=ShiftLogic("max_speed", 0.0))
    study = PerformanceStudy(veh, pt, default_road())
    run = study.reference_run(samples=400)
    t, v, a = run.time, run.speed, run.acceleration
    sel = run.gear >= 1
    # in gear: m_eff a = F_engine - F_R (or m a = F_grip - F_R on the limit)
    model = study.model_parameters()
    assert np.all(a[sel] > 0)
    ke = 0.5 * veh.mass * v[-1] ** 2
    f_r = np.asarray(veh.resistive_force(v, 0.0))
    work = np.trapezoid((veh.mass * a + f_r) * v, t)
    loss = np.trapezoid(f_r * v, t)
    assert work == pytest.approx(ke + loss, rel=2e-3)
    assert model["wheel_inertia"] == veh.wheel_inertia
    assert run.time_to_speed == pytest.approx(
        PerformanceStudy(veh, pt).run().results.time_0_100, rel=TOL)
    assert v.max() < 250 * KPH


@pytest.mark.parametrize("seed", range(6))
def test_speed_domain_history_matches_the_time_domain_reference(seed):
    """The study's history comes from the batch engine's segments (speed
    domain); within each gear t(v) and x(v) agree with the solve_ivp run of
    the time-domain model, and the events (lock-up, upshifts, end) match."""
    rng = np.random.default_rng(100 + seed)
    kind = ("table", "poly", "motor")[seed % 3]
    from dataclasses import replace

    if kind == "motor":
        source, gb = _motor(), Gearbox((2.5, 1.0), 3.5)
    else:
        source = _table_engine() if kind == "table" else default_engine()
        ng = int(rng.integers(3, 7))
        gb = Gearbox(tuple(np.geomspace(rng.uniform(3.3, 4.5), rng.uniform(0.7, 0.9),
                                        ng)), rng.uniform(2.8, 4.2))
    veh = replace(default_vehicle(), mass=float(rng.uniform(900, 2000)),
                  wheel_inertia=float(rng.uniform(0, 4)))
    road = Road(slope=float(rng.uniform(0, 0.05)),
                adhesion_coefficient=float(rng.uniform(0.5, 1.0)))
    pt = Powertrain(source, gb, shift=ShiftLogic(("max_speed", "optimal")[seed % 2],
                                                 float(rng.uniform(0.1, 0.8))))
    study = PerformanceStudy(veh, pt, road)
    hist = study.history()
    ref = study.reference_run(samples=600)
    assert np.all(np.diff(hist.time) >= 0) and np.all(np.diff(hist.distance) >= 0)
    for g in np.unique(hist.gear[hist.gear >= 1]):
        h, r = hist.gear == g, ref.gear == g
        v = hist.speed[h]
        inside = (v > ref.speed[r].min()) & (v < ref.speed[r].max())
        t_ref = np.interp(v[inside], ref.speed[r], ref.time[r])
        x_ref = np.interp(v[inside], ref.speed[r], ref.distance[r])
        scale_t, scale_x = max(hist.time.max(), 1.0), max(hist.distance.max(), 1.0)
        assert np.max(np.abs(t_ref - hist.time[h][inside]), initial=0) < TOL * scale_t
        assert np.max(np.abs(x_ref - hist.distance[h][inside]), initial=0) < TOL * scale_x
    names = [n for _, n in hist.events if n.startswith(("upshift", "clutch"))]
    ref_names = [n for _, n in ref.events if n.startswith(("upshift", "clutch"))]
    assert names == ref_names[:len(names)]
    res = study.run().results
    assert res.time.size == hist.time.size
    # the history passes the measured 0-100 km/h time at 100 km/h
    if res.time_0_100 is not None:
        fine = study.history(samples=600)
        g = fine.gear[np.argmax(fine.speed >= 100 / 3.6)]
        sel = fine.gear == g
        t_100 = np.interp(100 / 3.6, fine.speed[sel], fine.time[sel])
        assert t_100 == pytest.approx(res.time_0_100, rel=TOL)


def test_engaging_clutch_history_and_measures_tell_one_story():
    """With the two-inertia engagement launch, the history shows that launch
    up to lock-up and the gears after it: 100 km/h is crossed at the measured
    0-100 time, the lock-up event at the engagement's lock-up."""
    pt = Powertrain(default_engine(), GEARBOX, coupling="engaging_clutch")
    study = PerformanceStudy(default_vehicle(), pt, default_road())
    r = study.run().results
    lock = [t for t, name in r.events if name == "clutch lock-up"]
    e = study.engagement_study().run().results
    assert lock == [pytest.approx(e.lockup_time, rel=1e-9)]
    g = r.gear[np.argmax(r.speed >= 100 / 3.6)]
    t_100 = np.interp(100 / 3.6, r.speed[r.gear == g], r.time[r.gear == g])
    assert t_100 == pytest.approx(r.time_0_100, rel=1e-3)
    assert r.lockup_speed == pytest.approx(r.speed[r.gear == 0][-1], rel=1e-9)


def test_a_rigid_coupling_needs_a_source_that_starts_from_standstill():
    with pytest.raises(ParameterError, match="standstill"):
        Powertrain(default_engine(), GEARBOX, coupling="none")
    ev = Powertrain(_motor(), Gearbox((9.0,)), coupling="none")
    assert ev.launch_speed == 0.0


@st.composite
def real_looking_cars(draw):
    """Cars like the shipped table's: power 40–250 kW at 4,000–6,500 rpm (or a
    diesel's 3,600–4,400), torque peak at 1,500–4,500 rpm, 5–8 gears from a
    first of 3.3–4.6 to a top of 0.65–0.95, final drive 2.5–4.5, 900–2,200 kg."""
    diesel = draw(st.booleans())
    p_max = draw(st.floats(40e3, 250e3))
    w_p = draw(st.floats(3600, 4400) if diesel else st.floats(4000, 6500)) * RPM
    w_t = draw(st.floats(1500, 2500) if diesel else st.floats(2500, 4500)) * RPM
    t_p = p_max / w_p
    t_max = t_p * draw(st.floats(1.05, 1.6))
    idle, top = 800 * RPM, w_p * 1.12
    speeds = np.linspace(idle, top, 13)
    # rises to the torque peak, plateaus a little, falls to the power peak and beyond
    torque = np.interp(speeds, [idle, w_t, 0.5 * (w_t + w_p), w_p, top],
                       [0.55 * t_max, t_max, 0.5 * (t_max + t_p), t_p, 0.8 * t_p])
    engine = Engine.from_table(speeds, torque, idle_speed=idle, max_speed=top,
                               inertia=draw(st.floats(0.1, 0.4)))
    ng = draw(st.integers(5, 8))
    ratios = np.geomspace(draw(st.floats(3.3, 4.6)), draw(st.floats(0.65, 0.95)), ng)
    gb = Gearbox(tuple(ratios), draw(st.floats(2.5, 4.5)))
    from dataclasses import replace

    veh = replace(default_vehicle(), mass=draw(st.floats(900, 2200)),
                  wheel_radius=draw(st.floats(0.28, 0.34)),
                  drive=draw(st.sampled_from(["fwd", "rwd", "awd"])))
    rule = draw(st.sampled_from(["max_speed", "optimal"]))
    return veh, Powertrain(engine, gb, shift=ShiftLogic(rule, draw(st.floats(0.1, 0.6))))


@settings(max_examples=12)
@given(real_looking_cars())
def test_property_batch_and_reference_agree_on_real_looking_cars(car):
    veh, pt = car
    res, _ = _agree(PerformanceStudy(veh, pt, default_road()))
    assert np.all(np.diff(res.upshift_speeds[:3]) > 0)
