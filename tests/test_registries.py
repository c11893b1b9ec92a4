"""Model choices in one registry each: functions, file schemas and CLI read the same names."""

import typing

import numpy as np
import pytest
from numpy.testing import assert_allclose

from drivetrain import friction, progression, ratios, throttle, tooth_search
from drivetrain.cli.design import command as design_command
from drivetrain.exceptions import ParameterError
from drivetrain.io.gears import BoxSchema
from drivetrain.io.launch import LaunchSchema
from drivetrain.io.vehicle import DesignSchema
from drivetrain.library import default_engine, default_vehicle
from drivetrain.workflows.engagement import ClutchEngagementStudy, table_4_11_vehicle
from drivetrain.workflows.ratio_design import (
    TOP_GEAR_RULES,
    GearRatioDesign,
    design_sweep,
)
from drivetrain.workflows.tooth_design import ToothNumberDesign

VEH, ENG = default_vehicle(), default_engine()


def design(**kw):
    return GearRatioDesign(VEH, ENG, **kw).run().results


def geometric(lowest, highest, n):
    return np.geomspace(lowest, highest, n, axis=-1)


def test_callable_spacing_is_used_as_a_model():
    ref = design(spacing="geometric")
    got = design(spacing=geometric)
    assert_allclose(got.overall_ratios, ref.overall_ratios, rtol=1e-12)

    def halfway(lowest, highest, n):  # arithmetic steps: not a registered method
        return np.linspace(lowest, highest, n)

    r = design(spacing=halfway, number_of_gears=4)
    assert_allclose(np.diff(r.overall_ratios), np.diff(r.overall_ratios)[0])
    assert r.overall_ratios[0] == pytest.approx(ref.overall_ratios[0])


def test_callable_spacing_in_the_vectorized_sweep():
    args = (1200.0, 0.3, 120.0, 60e3, 550.0, np.array([0.7, 0.9]), 0.58, 0.3, 0.02,
            0.35, 0.85)
    a = design_sweep(*args, spacing="geometric")
    b = design_sweep(*args, spacing=geometric)
    assert_allclose(b.overall_ratios, a.overall_ratios, rtol=1e-12)


@pytest.mark.parametrize("bad", [lambda lo, hi, n: np.ones(n),
                                 lambda lo, hi, n: np.geomspace(lo, hi, n + 1)])
def test_a_callable_spacing_must_give_decreasing_ratios(bad):
    with pytest.raises(ParameterError, match="spacing"):
        progression.spaced_ratios(16.0, 1.0, 5, bad)


@pytest.mark.parametrize("name", progression.SPACINGS.names())
def test_registered_spacings_dispatch_to_their_functions(name):
    opts = dict(progression_factor=0.85, two_level_speed_ratio=1.2,
                relative_low_speeds=[1.0, 1.1, 1.2, 1.3], locus_slope=0.05)
    got = progression.spaced_ratios(16.0, 1.0, 5, name, **opts)
    want = {
        "geometric": lambda: progression.geometric_ratios(16.0, 1.0, 5),
        "progressive": lambda: progression.progressive_ratios(16.0, 1.0, 5, 0.85),
        "equal_dv": lambda: progression.equal_dv_ratios(16.0, 1.0, 5),
        "two_level": lambda: progression.two_level_ratios(16.0, 1.0, 5, 1.2),
        "linear_locus": lambda: progression.linear_locus_ratios(16.0, 1.0, 5, 0.05),
        "shift_speeds": lambda: progression.shift_speed_ratios(
            16.0, 1.0, 5, [1.0, 1.1, 1.2, 1.3]),
    }[name]()
    assert_allclose(got, want, rtol=0, atol=0)


@pytest.mark.parametrize("call, registry", [
    (lambda: GearRatioDesign(VEH, ENG, spacing="harmonic"), progression.SPACINGS),
    (lambda: GearRatioDesign(VEH, ENG, top_gear="fastest"), TOP_GEAR_RULES),
    (lambda: GearRatioDesign(VEH, ENG, top_gear_method="guess"),
     ratios.TOP_GEAR_METHODS),
    (lambda: friction.friction_coefficient(1.0, 0.4, 0.3, method="stribeck"),
     friction.FRICTION_MODELS),
    (lambda: throttle.part_throttle_torque(100.0, 0.5, 200.0, method="cubic"),
     throttle.PART_THROTTLE_MODELS),
    (lambda: ToothNumberDesign(layout="planetary").run(), tooth_search.LAYOUTS),
])
def test_unknown_name_error_lists_the_choices(call, registry):
    with pytest.raises(ParameterError) as exc:
        call()
    msg = str(exc.value)
    assert "must be one of" in msg and "\n" not in msg
    for name in registry.names():
        assert repr(name) in msg


def _literal(schema, field):
    return typing.get_args(schema.model_fields[field].annotation)


def test_file_schemas_take_the_registry_names():
    assert _literal(DesignSchema, "spacing") == progression.SPACINGS.names()
    assert _literal(DesignSchema, "top_gear") == TOP_GEAR_RULES.names()
    assert _literal(DesignSchema, "top_gear_method") == ratios.TOP_GEAR_METHODS.names()
    assert _literal(BoxSchema, "layout") == tooth_search.LAYOUTS.names()
    assert (_literal(LaunchSchema, "part_throttle_model")
            == throttle.PART_THROTTLE_MODELS.names())


def test_cli_choices_equal_the_registry_names():
    (spacing,) = [p for p in design_command.params if p.name == "spacing"]
    assert tuple(spacing.type.choices) == progression.SPACINGS.names()


def test_callable_friction_model_takes_its_constants_by_name():
    def exponential_again(slip_speed, mu_s, mu_k, beta):
        return mu_k + (mu_s - mu_k) * np.exp(-beta * np.abs(slip_speed))

    w = np.linspace(0.0, 10.0, 11)
    assert_allclose(friction.friction_coefficient(w, 0.4, 0.25, exponential_again,
                                                  beta=2.0),
                    friction.friction_coefficient(w, 0.4, 0.25, "exponential",
                                                  beta=2.0), rtol=1e-15)
    with pytest.raises(ParameterError, match="needs beta"):
        friction.friction_coefficient(w, 0.4, 0.25, exponential_again)


def test_callable_top_gear_method():
    calls = []

    def fixed(target_speed, *args):
        calls.append(target_speed)
        return 3.0

    r = design(top_gear="target_speed", target_top_speed=45.0, top_gear_method=fixed)
    assert calls == [45.0] and r.overall_ratios[-1] == pytest.approx(3.0)
    power = design(top_gear="target_speed", target_top_speed=45.0)
    it = design(top_gear="target_speed", target_top_speed=45.0,
                top_gear_method="iterative")
    assert it.top_speed == pytest.approx(power.top_speed, rel=1e-3)


def test_callable_part_throttle_model_in_the_launch_study():
    def linear(t_wot, theta, speed, w_p):
        return theta * t_wot

    from dataclasses import replace

    from drivetrain.components.launch import LaunchScenario, UniformRelease
    from drivetrain.workflows.engagement import table_4_11_powertrain

    pt = table_4_11_powertrain(replace(ENG, inertia=0.25))
    release = UniformRelease(release_time=1.0, max_torque=110.0)

    def run(model):
        scenario = LaunchScenario(initial_engine_speed=1500 * 2 * np.pi / 60,
                                  throttle_scenario="sudden", throttle=0.5,
                                  part_throttle_model=model)
        return ClutchEngagementStudy(table_4_11_vehicle(), pt, release, scenario).run()

    named, custom = run("linear"), run(linear)
    assert custom.results.lockup_time == pytest.approx(named.results.lockup_time,
                                                       rel=1e-12)
