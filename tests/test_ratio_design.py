import numpy as np
import pytest
from numpy.testing import assert_allclose

from drivetrain import progression
from drivetrain.components import Road, Vehicle
from drivetrain.exceptions import InfeasibleDesignError, ParameterError
from drivetrain.library import default_engine, default_vehicle
from drivetrain.units import KPH
from drivetrain.workflows.ratio_design import (
    GearRatioDesign,
    adhesion_study,
    design_sweep,
)

CAR_4_3_3 = dict(
    mass=1000.0,
    wheel_radius=0.3,
    rolling_resistance_coefficient=0.02,
    aerodynamic_coefficient=0.35,
    front_weight_fraction=0.58,
    cg_height_ratio=0.3,
)


@pytest.mark.parametrize(
    "spacing", ["geometric", "progressive", "equal_dv", "two_level", "linear_locus"]
)
@pytest.mark.parametrize("n", [2, 4, 5, 6, 7])
def test_every_spacing_gives_strictly_decreasing_ratios(spacing, n):
    # a progressive design of many gears needs k near 1 (see the test below)
    k = 0.9 if n <= 5 else 0.97
    r = (
        GearRatioDesign(
            default_vehicle(),
            default_engine(),
            number_of_gears=n,
            spacing=spacing,
            progression_factor=k,
        )
        .run()
        .results
    )
    assert r.overall_ratios.shape == (n,)
    assert np.all(np.diff(r.overall_ratios) < 0)
    assert_allclose(r.gearbox_ratios * r.final_drive_ratio, r.overall_ratios)
    assert np.all(np.isfinite(r.overall_ratios))


def test_target_speed_example_4_3_3_both_methods_agree():
    v = Vehicle(**CAR_4_3_3)
    res = {}
    for method in ("power", "iterative"):
        d = GearRatioDesign(
            v,
            default_engine(),
            top_gear="target_speed",
            target_top_speed=180 * KPH,
            top_gear_method=method,
        ).run()
        res[method] = d.results
    assert_allclose(res["power"].overall_ratios[-1], 3.13, rtol=5e-3)
    assert_allclose(
        res["power"].overall_ratios[-1], res["iterative"].overall_ratios[-1], rtol=1e-6
    )
    assert_allclose(res["power"].top_speed, 180 * KPH, rtol=1e-6)
    assert_allclose(res["power"].required_power_at_target, 53557, rtol=1e-4)


def test_max_speed_design_tops_out_at_max_power():
    v = Vehicle(**CAR_4_3_3)
    e = default_engine()
    r = GearRatioDesign(v, e).run().results
    assert_allclose(r.top_speed, r.max_top_speed, rtol=1e-6)
    assert_allclose(r.top_speed_engine_speed, e.max_power_speed, rtol=1e-6)
    assert_allclose(r.max_top_speed / KPH, 181.4, atol=0.1)


def test_unreachable_top_speed_explains_power():
    v = Vehicle(**CAR_4_3_3)
    with pytest.raises(
        InfeasibleDesignError, match=r"needs \d+\.\d+ kW.*maximum power is 54\.70 kW"
    ):
        GearRatioDesign(
            v, default_engine(), top_gear="target_speed", target_top_speed=200 * KPH
        ).run()


def test_low_adhesion_spread_impossible_is_explained():
    with pytest.raises(InfeasibleDesignError, match="adhesion-limited lowest ratio"):
        GearRatioDesign(
            default_vehicle(), default_engine(), road=Road(adhesion_coefficient=0.05)
        ).run()


def test_final_drive_split_and_margin():
    d = (
        GearRatioDesign(
            default_vehicle(),
            default_engine(),
            final_drive_ratio=4.0,
            lowest_gear_margin=0.15,
        )
        .run()
        .results
    )
    assert d.final_drive_ratio == 4.0
    assert_allclose(d.overall_ratios[0], 1.15 * d.adhesion_limited_lowest_ratio)
    d2 = GearRatioDesign(
        default_vehicle(), default_engine(), top_gearbox_ratio=0.8
    ).run()
    assert_allclose(d2.results.gearbox_ratios[-1], 0.8)


def test_overdrive_lowers_engine_speed_at_top_speed():
    base = GearRatioDesign(default_vehicle(), default_engine()).run().results
    od = (
        GearRatioDesign(default_vehicle(), default_engine(), overdrive=0.1)
        .run()
        .results
    )
    assert_allclose(od.overall_ratios[-1], base.overall_ratios[-1] / 1.1)
    assert od.top_speed_engine_speed < base.top_speed_engine_speed
    assert od.top_speed < base.top_speed


def test_progressive_outside_range_warning_recorded():
    r = (
        GearRatioDesign(
            default_vehicle(),
            default_engine(),
            spacing="progressive",
            progression_factor=1.05,
        )
        .run()
        .results
    )
    assert any("Eq. (4.58)" in w for w in r.warnings)


def test_reserve_power_larger_in_lower_gear():
    r = GearRatioDesign(default_vehicle(), default_engine()).run().results
    assert r.reserve_power[-2] > r.reserve_power[-1] > 0


def test_bad_options():
    with pytest.raises(ParameterError, match="spacing"):
        GearRatioDesign(default_vehicle(), default_engine(), spacing="linear")
    with pytest.raises(ParameterError, match="number_of_gears"):
        GearRatioDesign(default_vehicle(), default_engine(), number_of_gears=1)
    with pytest.raises(ParameterError, match="target_top_speed"):
        GearRatioDesign(default_vehicle(), default_engine(), top_gear="target_speed")


def test_preset():
    d = GearRatioDesign.with_preset(
        "passenger_car", default_vehicle(), default_engine()
    )
    r = d.run().results
    c = r.steps
    assert_allclose(c[1:] / c[:-1], 0.9, rtol=1e-9)


def test_design_sweep_matches_single_designs_and_flags_infeasible():
    rng = np.random.default_rng(1)
    n = 200
    mass = rng.uniform(900, 1800, n)
    mu = rng.uniform(0.6, 1.0, n)
    mu[0] = 0.02  # infeasible row
    e = default_engine()
    s = design_sweep(
        mass,
        0.3,
        e.max_torque,
        e.max_power,
        e.max_power_speed,
        mu,
        0.58,
        0.3,
        0.02,
        0.35,
        0.85,
        number_of_gears=5,
    )
    assert not s.feasible[0] and s.reason[0]
    assert s.feasible[1:].all()
    for i in (1, 50, 199):
        v = Vehicle(
            mass=mass[i],
            wheel_radius=0.3,
            rolling_resistance_coefficient=0.02,
            aerodynamic_coefficient=0.35,
            front_weight_fraction=0.58,
            cg_height_ratio=0.3,
            driveline_efficiency=0.85,
        )
        r = GearRatioDesign(v, e, road=Road(adhesion_coefficient=mu[i])).run().results
        assert_allclose(s.overall_ratios[i], r.overall_ratios, rtol=1e-9)
    assert_allclose(
        s.overall_ratios[1:],
        progression.geometric_ratios(s.lowest_ratio[1:], s.highest_ratio[1:], 5),
    )


def test_adhesion_study_shapes_and_trends():
    st = adhesion_study(default_vehicle(), 120.0)
    assert st.k_front.shape == (3, 51)
    assert np.all(np.diff(st.lowest_ratio_rwd, axis=1) > 0)
    assert np.all(st.gradeability_rwd[:, -1] > st.gradeability_fwd[:, -1])


def test_progressive_with_too_many_gears_is_explained():
    with pytest.raises(ParameterError, match="last step"):
        GearRatioDesign(
            default_vehicle(),
            default_engine(),
            number_of_gears=9,
            spacing="progressive",
            progression_factor=0.85,
        ).run()


def test_gearbox_need_section_4_2():
    from drivetrain.components import ElectricMotor
    from drivetrain.units import RPM
    from drivetrain.workflows.ratio_design import gearbox_need

    v = Vehicle(mass=1000, wheel_radius=0.3, aerodynamic_coefficient=0.3)
    ice = default_engine()
    need = gearbox_need(v, ice)
    assert_allclose(need.peak_wheel_torque, 2083.33, rtol=1e-5)
    assert_allclose(need.overall_ratio * ice.max_torque, need.peak_wheel_torque)
    assert need.needs_gearbox and need.speed_limit < 100 * KPH
    ev = ElectricMotor(400.0, 3000 * RPM, 12000 * RPM)
    assert not gearbox_need(v, ev).needs_gearbox  # a motor can use a single ratio
