"""One result base: to_dict (strict JSON), to_dataframe, a short repr, `.results`."""

import dataclasses
import importlib
import json
import pkgutil
import sys

import numpy as np
import pytest

import drivetrain.dynamics
import drivetrain.workflows
from drivetrain import performance as perf
from drivetrain._results import PANDAS_MISSING, Result, jsonable
from drivetrain.components import ConstantTorque, Gearbox
from drivetrain.components.launch import LaunchScenario, UniformRelease
from drivetrain.components.powertrain import Powertrain
from drivetrain.dynamics.batch import simulate_engagement_batch
from drivetrain.dynamics.clutch_engagement import LoadModel, simulate_engagement
from drivetrain.exceptions import DrivetrainError
from drivetrain.library import default_engine, default_road, default_vehicle
from drivetrain.units import RPM
from drivetrain.workflows.clutch_design import (
    ClutchSizing,
    ClutchStudy,
    example_4_5_8_system,
)
from drivetrain.workflows.engagement import (
    ClutchEngagementStudy,
    launch_quality_map,
    table_4_11_vehicle,
)
from drivetrain.workflows.performance import PerformanceStudy
from drivetrain.workflows.project import DesignProject, performance_sweep, tooth_numbers
from drivetrain.workflows.ratio_design import (
    GearRatioDesign,
    adhesion_study,
    design_sweep,
    gearbox_need,
)
from drivetrain.workflows.tooth_design import ToothNumberDesign

VEH, ENG = default_vehicle(), default_engine()
GEARBOX = Gearbox((3.58, 2.02, 1.35, 0.98, 0.81), final_drive_ratio=4.06)
LAUNCH_VEH = table_4_11_vehicle()
LOAD = LoadModel.from_vehicle(1000, 0.30, 14.0, 0.02)


LAUNCH_PT = Powertrain(ConstantTorque(60.0, inertia=0.25), Gearbox((3.5,), 4.0))


def _launch():
    return ClutchEngagementStudy(
        LAUNCH_VEH, LAUNCH_PT, UniformRelease(release_time=1.0, max_torque=110.0),
        LaunchScenario(initial_engine_speed=1000 * RPM)).run().results


def _batch_engagement():
    return simulate_engagement_batch(
        0.25, 1.2, np.array([60.0, 10.0]), lambda t, rows: np.minimum(110.0 * t, 110.0),
        LOAD.grade_torque, LOAD.rolling_torque, 0.0, 1000 * RPM, t_end=3.0,
        breakpoints=1.0, stall_speed=500 * RPM)


#: name → (builder, expected table rows or None for a one-row scalar result)
BUILDERS = {
    "ratio_design": (lambda: GearRatioDesign(VEH, ENG).run().results, 5),
    "ratio_sweep": (lambda: design_sweep(1200.0, 0.3, 120.0, 60e3, 550.0,
                                         np.array([0.05, 0.9, 1.0]), 0.58, 0.3, 0.02,
                                         0.35, 0.85), 3),
    "adhesion": (lambda: adhesion_study(VEH, ENG.max_torque,
                                        np.linspace(0.5, 1.0, 4)), 12),
    "gearbox_need": (lambda: gearbox_need(VEH, ENG), None),
    "tooth_design": (lambda: ToothNumberDesign(min_centre_distance=0.065,
                                               max_candidates=4).run().results, 4),
    "clutch_sizing": (lambda: ClutchSizing(150.0).run().results, None),
    "clutch_study": (lambda: ClutchStudy(example_4_5_8_system(), points=21)
                     .run().results, 21),
    "engagement": (_launch, "time"),
    "launch_map": (lambda: launch_quality_map(
        LAUNCH_VEH, LAUNCH_PT, 1000 * RPM, 110.0, np.array([[0.8], [1.2]]),
        np.array([50.0, 60.0, 70.0]), 0.0, 3.5), 6),
    "performance": (lambda: PerformanceStudy(VEH, Powertrain(ENG, GEARBOX),
                                             default_road()).run().results, "time"),
    "batch_performance": (lambda: PerformanceStudy.batch(
        VEH, Powertrain(ENG, GEARBOX),
        np.array([GEARBOX.overall_ratios, [40.0, 5.0, 1.0, 0.5, 0.2]])), 2),
    "hybrid_solution": (lambda: simulate_engagement(
        0.25, 1.2, lambda t, w: 60.0, lambda t: min(110.0 * t, 110.0), LOAD,
        1000 * RPM, t_end=2.0, breakpoints=[1.0]), "t"),
    "batch_engagement": (_batch_engagement, 2),
    "tooth_numbers_run": (lambda: tooth_numbers([3.5, 2.1, 1.4, 1.0, 0.8]), None),
}


@pytest.fixture(scope="module")
def results():
    return {name: build() for name, (build, _) in BUILDERS.items()}


def _all_result_classes():
    for pkg in (drivetrain.workflows, drivetrain.dynamics):
        for m in pkgutil.iter_modules(pkg.__path__):
            importlib.import_module(f"{pkg.__name__}.{m.name}")
    seen, todo = set(), [Result]
    while todo:
        for sub in todo.pop().__subclasses__():
            if sub not in seen and sub.__module__.startswith("drivetrain."):
                seen.add(sub)
                todo.append(sub)
    return sorted(seen, key=lambda c: c.__name__)


def test_every_result_class_of_workflows_and_dynamics_uses_the_base():
    classes = {c.__name__ for c in _all_result_classes()}
    for pkg in (drivetrain.workflows, drivetrain.dynamics):
        for m in pkgutil.iter_modules(pkg.__path__):
            mod = importlib.import_module(f"{pkg.__name__}.{m.name}")
            for name, obj in vars(mod).items():
                if (isinstance(obj, type) and obj.__module__ == mod.__name__
                        and name.endswith(("Result", "Solution", "Run"))):
                    assert name in classes, f"{mod.__name__}.{name} is not a Result"


@pytest.mark.parametrize("cls", _all_result_classes(), ids=lambda c: c.__name__)
def test_result_classes_are_frozen_dataclasses_with_the_summary_repr(cls):
    assert dataclasses.is_dataclass(cls) and cls.__dataclass_params__.frozen
    assert cls.__repr__ is Result.__repr__, "declare it @dataclass(repr=False)"


@pytest.mark.parametrize("name", BUILDERS)
def test_to_dict_is_strict_json_and_round_trips(results, name):
    d = results[name].to_dict()
    text = json.dumps(d, allow_nan=False)
    assert json.loads(text) == d


@pytest.mark.parametrize("name", BUILDERS)
def test_repr_is_one_short_line(results, name):
    r = results[name]
    text = repr(r)
    assert text.startswith(type(r).__name__ + "(") and text.endswith(")")
    assert "\n" not in text and len(text) < 400, text
    assert "array(" not in text  # arrays appear as their shape


@pytest.mark.parametrize("name", BUILDERS)
def test_to_dataframe_shape(results, name):
    pytest.importorskip("pandas")
    r = results[name]
    rows = BUILDERS[name][1]
    df = r.to_dataframe()
    if rows is None:  # scalar result: one row of its scalar fields
        assert len(df) == 1
        scalars = [f.name for f in dataclasses.fields(r)
                   if isinstance(getattr(r, f.name), (int, float, str, bool))]
        assert set(scalars) <= set(df.columns)
    else:
        n = np.size(getattr(r, rows)) if isinstance(rows, str) else rows
        assert len(df) == n
    assert isinstance(df.attrs["units"], dict)


def test_dataframe_columns_per_gear_and_per_design(results):
    pytest.importorskip("pandas")
    r = results["ratio_design"]
    df = r.to_dataframe()
    assert df.index.name == "gear" and list(df.index) == [1, 2, 3, 4, 5]
    np.testing.assert_array_equal(df["overall_ratios"], r.overall_ratios)
    np.testing.assert_array_equal(df["steps"].iloc[:4], r.steps)
    assert np.isnan(df["steps"].iloc[4])  # no step after the top gear
    s = results["ratio_sweep"].to_dataframe()
    assert [f"overall_ratios_{i}" for i in range(1, 6)] == list(s.columns[:5])
    assert s.index.name == "design" and s["reason"].tolist()[1:] == ["", ""]
    assert "adhesion" in s["reason"].iloc[0] and not s["feasible"].iloc[0]
    b = results["batch_performance"].to_dataframe()
    assert b["reason"].tolist() == results["batch_performance"].reason.tolist()
    t = results["tooth_design"].to_dataframe()
    assert t["rank"].tolist() == [1, 2, 3, 4]
    m = results["launch_map"]
    mdf = m.to_dataframe()
    np.testing.assert_array_equal(mdf["lockup_time"], m.lockup_time.ravel())


def test_missing_pandas_is_a_clear_error(results, monkeypatch):
    monkeypatch.setitem(sys.modules, "pandas", None)
    with pytest.raises(DrivetrainError) as exc:
        results["ratio_design"].to_dataframe()
    assert str(exc.value) == PANDAS_MISSING
    assert "pip install 'drivetrain[pandas]'" in str(exc.value)


def test_jsonable_cleans_numpy_and_non_finite_values():
    d = jsonable({"a": np.array([1.0, np.inf, np.nan]), "b": np.float32(2.5),
                  "c": (np.int64(3), np.bool_(False)), 4: None})
    assert d == {"a": [1.0, None, None], "b": 2.5, "c": [3, False], "4": None}
    json.dumps(d, allow_nan=False)


def test_nested_results_recurse():
    project = DesignProject(VEH, ENG, full=False).run().results
    d = project.to_dict()
    assert d["ratio_design"] == project.ratio_design.to_dict()
    assert d["gearbox_need"]["needs_gearbox"] is project.gearbox_need.needs_gearbox
    json.dumps(d, allow_nan=False)


def test_batch_reasons_are_strings_with_codes_kept(results):
    b = results["batch_performance"]
    assert b.reason.dtype.kind == "U" and not b.feasible[1]
    assert set(b.reason) <= set(perf.REASONS.values())
    assert b.feasible[0] and b.reason[1] == perf.REASONS[2]  # below idle after a shift
    # the batch engine's integer codes, given back by reason_code
    codes = b.reason_code
    assert codes.dtype.kind == "i" and codes[1] == 2
    assert [perf.REASONS[int(c)] for c in codes] == b.reason.tolist()
    again = type(b)(**{f.name: (codes if f.name == "reason" else getattr(b, f.name))
                       for f in dataclasses.fields(b)})
    assert again.reason.tolist() == b.reason.tolist()
    assert b.to_dict()["reason"] == b.reason.tolist()


def test_feasibility_reasons_are_strings_everywhere(results):
    assert isinstance(results["performance"].reason, str)
    assert isinstance(results["clutch_sizing"].reason, str)
    for name in ("ratio_sweep", "launch_map", "batch_performance"):
        assert np.asarray(results[name].reason).dtype.kind == "U", name


WORKFLOWS = {
    "GearRatioDesign": lambda: GearRatioDesign(VEH, ENG),
    "ToothNumberDesign": lambda: ToothNumberDesign(min_centre_distance=0.065),
    "ClutchSizing": lambda: ClutchSizing(150.0),
    "ClutchStudy": lambda: ClutchStudy(example_4_5_8_system(), points=11),
    "ClutchEngagementStudy": lambda: ClutchEngagementStudy(
        LAUNCH_VEH, LAUNCH_PT, UniformRelease(release_time=1.0, max_torque=110.0),
        LaunchScenario(initial_engine_speed=1000 * RPM)),
    "DesignProject": lambda: DesignProject(VEH, ENG, full=False),
}


@pytest.mark.parametrize("name", WORKFLOWS)
def test_every_workflow_stores_its_output_in_results(name):
    w = WORKFLOWS[name]()
    assert w.results is None
    assert w.run() is w and isinstance(w.results, Result)


@pytest.mark.parametrize("name", ["ToothNumberDesign", "ClutchSizing", "ClutchStudy"])
def test_old_result_attribute_is_a_deprecated_alias(name):
    w = WORKFLOWS[name]().run()
    with pytest.warns(DeprecationWarning, match=r"\.results"):
        assert w.result is w.results


def test_sweep_bundle_summary_matches_its_batch():
    s = performance_sweep(VEH, Powertrain(ENG, GEARBOX), None, 6, seed=3)
    t = np.where(s.batch.reached_100, s.batch.time_0_100, np.inf)
    assert s.best == int(np.argmin(t)) and s.designs == 6
    assert s.summary()["best_time_0_100_s"] == pytest.approx(t.min())
    assert s.to_dict()["results"]["reason"] == s.batch.reason.tolist()
    assert np.all(s.overall_ratios[:, 0] >= 0.8 * GEARBOX.overall_ratios[0] - 1e-12)
    assert s.batch.overall_ratios.shape == (6, 5)
    assert s.summary()["designs"] == 6
