"""drivetrain serve without a browser: the form, the model, the request guards, the CLI.

The page's form goes through the file reader's schema and the page's numbers
are those of ``drivetrain design`` (its ``--json`` output); the browser tests
(tests/test_serve_browser.py) check the same through a real page.
"""

import importlib.util
import json

import pytest

from drivetrain.cli import main
from drivetrain.exceptions import InputFileError
from drivetrain.io.vehicle import default_inputs, inputs_to_dict, load_design_text
from drivetrain.schemas.vehicle import inputs_from_dict
from drivetrain.serve import form, model


def run(args, capsys):
    with pytest.raises(SystemExit) as exc:
        main(args)
    out = capsys.readouterr()
    return exc.value.code, out.out, out.err


@pytest.fixture
def default_values():
    return form.form_values(inputs_to_dict(default_inputs()))


def cli_design(tmp_path, capsys, text=None):
    args = ["design", "--json"]
    if text is not None:
        path = tmp_path / "car.toml"
        path.write_text(text)
        args.insert(1, str(path))
    code, out, err = run(args, capsys)
    assert code == 0, err
    return json.loads(out)["ratio_design"]


def table_numbers(project):
    rows = model.ratio_rows(project)
    return [(float(r["gearbox"]), float(r["overall"])) for r in rows]


def cli_numbers(design):
    return [(round(g, 3), round(o, 3)) for g, o in
            zip(design["gearbox_ratios"], design["overall_ratios"], strict=True)]


# -- form ------------------------------------------------------------------------------
def test_every_form_field_is_a_key_of_the_file_schema():
    from drivetrain.schemas import vehicle as schema

    tables = {"vehicle": schema.VehicleSchema, "engine": schema.EngineSchema,
              "motor": schema.MotorSchema, "road": schema.RoadSchema,
              "design": schema.DesignSchema}
    for table, fields in form.FIELDS.items():
        known = set(tables[table].model_fields)
        assert {f.key for f in fields} == known, table


def test_default_form_gives_the_default_inputs(default_values):
    values, kind = default_values
    assert kind == "engine"
    inputs = inputs_from_dict(form.file_dict(values, kind), "form")
    assert inputs_to_dict(inputs) == inputs_to_dict(default_inputs())


def test_hidden_parameters_are_left_out(default_values):
    values, kind = default_values
    tables = form.file_dict({**values, "design.progression_factor": 0.85}, kind)
    assert "progression_factor" not in tables["design"]  # spacing is geometric
    tables = form.file_dict({**values, "design.spacing": "progressive",
                             "design.progression_factor": 0.85}, kind)
    assert tables["design"]["progression_factor"] == 0.85


@pytest.mark.parametrize(("name", "value", "rule"), [
    ("engine.torque_polynomial_rpm", "1, x", "must be numbers separated by commas"),
    ("engine.torque_polynomial_rpm", ",".join(["1"] * 201), "at most 200 numbers"),
    ("vehicle.name", "x" * 2001, "at most 2000 characters"),
    ("design.number_of_gears", 5.5, "must be an integer"),
    ("vehicle.drive", "4wd", "must be one of fwd, rwd, awd"),
    ("vehicle.mass_kg", "heavy", "must be a number"),
])
def test_bad_form_values_give_one_line_naming_the_key(default_values, name, value, rule):
    values, kind = default_values
    with pytest.raises(InputFileError) as exc:
        form.file_dict({**values, name: value}, kind)
    msg = str(exc.value)
    assert "\n" not in msg and msg.startswith(f"form: {name} = ") and rule in msg
    assert form.error_field(msg) == name


def test_an_unknown_field_is_refused(default_values):
    values, kind = default_values
    with pytest.raises(InputFileError, match="not a field of the form"):
        form.file_dict({**values, "vehicle.colour": "red"}, kind)


# -- model: the same numbers as drivetrain design --------------------------------------
def test_default_car_matches_drivetrain_design_json(default_values, tmp_path, capsys):
    values, kind = default_values
    ev = model.evaluate(values, kind)
    assert table_numbers(ev.project) == cli_numbers(cli_design(tmp_path, capsys))


def test_six_gears_match_the_cli_and_change_the_table(default_values, tmp_path, capsys):
    values, kind = default_values
    five = model.evaluate(values, kind)
    six = model.evaluate({**values, "design.number_of_gears": 6}, kind)
    assert len(model.ratio_rows(six.project)) == 6
    assert table_numbers(six.project) != table_numbers(five.project)
    cli = cli_design(tmp_path, capsys, model.toml_text(six))
    assert table_numbers(six.project) == cli_numbers(cli)
    t5 = model.measure_rows(five.project)[0]["current"]
    t6 = model.measure_rows(six.project)[0]["current"]
    assert t5 != t6


def test_invalid_mass_gives_the_file_readers_message(default_values):
    values, kind = default_values
    tables = form.file_dict({**values, "vehicle.mass_kg": -5}, kind)
    with pytest.raises(InputFileError) as file_error:
        load_design_text(json_to_toml(tables), "car.toml")
    with pytest.raises(InputFileError) as page_error:
        model.evaluate({**values, "vehicle.mass_kg": -5}, kind)
    assert str(page_error.value).removeprefix("form: ") == \
        str(file_error.value).removeprefix("car.toml: ")
    assert form.error_field(str(page_error.value)) == "vehicle.mass_kg"


def json_to_toml(tables):
    import tomli_w

    return tomli_w.dumps(tables)


def test_toml_download_round_trips(default_values):
    values, kind = default_values
    ev = model.evaluate({**values, "design.number_of_gears": 6,
                         "design.spacing": "progressive",
                         "design.progression_factor": 0.95}, kind)
    again = load_design_text(model.toml_text(ev), "download.toml")
    assert inputs_to_dict(again) == inputs_to_dict(ev.inputs)


def test_ratio_overrides_replace_the_designed_ratio(default_values):
    values, kind = default_values
    base = model.evaluate(values, kind)
    ev = model.evaluate(values, kind, [None, 2.8])
    designed = base.project.ratio_design
    r = ev.project.ratio_design
    assert r.gearbox_ratios[1] == pytest.approx(2.8)
    assert r.gearbox_ratios[0] == pytest.approx(designed.gearbox_ratios[0])
    assert r.final_drive_ratio == pytest.approx(designed.final_drive_ratio)
    assert r.speed_at_max_engine_speed[1] != pytest.approx(
        designed.speed_at_max_engine_speed[1])
    # the download keeps them as the [gearbox] table
    again = load_design_text(model.toml_text(ev), "download.toml")
    assert again.gearbox.gear_ratios[1] == pytest.approx(2.8)


@pytest.mark.parametrize(("overrides", "rule"), [
    ([None, 5.0], "gearbox.gear_ratios[1] = 5.0 must be below gearbox.gear_ratios[0] = "),
    ([None, 100.0], "gearbox.gear_ratios[1] = 100.0: must be in [0.1, 25]"),
    ([None, "x"], "gearbox.gear_ratios[1] = 'x': must be a number"),
])
def test_bad_ratio_overrides_are_input_errors(default_values, overrides, rule):
    values, kind = default_values
    with pytest.raises(InputFileError) as exc:
        model.evaluate(values, kind, overrides)
    assert str(exc.value).startswith(f"form: {rule}")


def test_measures_and_difference_with_a_pinned_design(default_values):
    values, kind = default_values
    five = model.evaluate(values, kind).project
    six = model.evaluate({**values, "design.number_of_gears": 6}, kind).project
    rows = model.measure_rows(six, five)
    first = rows[0]
    assert first["quantity"] == "0–100 km/h"
    expected = round(six.performance.results.time_0_100, 2) - round(
        five.performance.results.time_0_100, 2)
    assert float(first["difference"]) == pytest.approx(expected, abs=1e-9)
    assert [r["quantity"] for r in rows][:3] == ["0–100 km/h", "80–120 km/h", "0–400 m"]


@pytest.mark.parametrize("overrides", [[], [None, 2.8]])
def test_the_pages_quick_evaluation_is_the_full_projects(default_values, overrides):
    import numpy as np

    values, kind = default_values
    values = {**values, "vehicle.mass_kg": 1234.5}  # not cached by another test
    quick = model.evaluate(values, kind, overrides, full=False)
    full = model.evaluate(values, kind, overrides, full=True)
    assert quick is not full and quick.project.tooth_numbers is None
    assert full.project.tooth_numbers is not None and full.project.cycle is not None
    assert model.measure_rows(quick.project) == model.measure_rows(full.project)
    assert model.ratio_rows(quick.project) == model.ratio_rows(full.project)
    a, b = quick.project.performance.results, full.project.performance.results
    for name in ("time", "speed", "tractive_force", "gear"):
        np.testing.assert_array_equal(getattr(a, name), getattr(b, name))
    assert quick.inputs == full.inputs and quick.warnings == full.warnings
    # once the full project is cached it serves the page too
    again = {**values, "vehicle.mass_kg": 1234.25}
    full = model.evaluate(again, kind, overrides, full=True)
    assert model.evaluate(again, kind, overrides, full=False) is full


def test_report_download_is_the_design_report(default_values):
    values, kind = default_values
    html = model.report_html(model.evaluate(values, kind))
    assert html.startswith("<!DOCTYPE html>") and "Gear-ratio design" in html


# -- the page's function and the server ------------------------------------------------
needs_dash = pytest.mark.skipif(importlib.util.find_spec("dash") is None,
                                reason="the serve extra (Dash) is not installed")


@needs_dash
def test_update_keeps_the_message_and_gives_no_result_on_bad_input(default_values):
    from drivetrain.serve.app import update

    values, kind = default_values
    good = update(values, kind, [])
    assert good["error"] is None and len(good["ratio_rows"]) == 5
    assert good["state"] == {"values": values, "source_kind": kind, "overrides": []}
    bad = update({**values, "vehicle.mass_kg": 10}, kind, [])
    assert bad["field"] == "vehicle.mass_kg" and "must be in [50, 100000] kg" in \
        bad["error"]
    assert "ratio_rows" not in bad and "state" not in bad


@needs_dash
def test_later_sections_are_the_reports_own(default_values):
    from drivetrain.report.gears import tooth_section
    from drivetrain.serve.app import section, update

    values, kind = default_values
    state = update(values, kind, [])["state"]
    project = model.evaluate(values, kind, []).project
    assert section("tooth", state) == "".join(tooth_section(project.tooth_numbers).blocks)
    assert "<table>" in section("tooth", state) and "<table>" in section("clutch", state)
    with pytest.raises(KeyError, match="known: tooth, clutch"):
        model.later_section(project, "cycle fuel")


@needs_dash
def test_figures_label_their_axes_with_units(default_values):
    from drivetrain.serve import figures
    from drivetrain.serve.app import figure, update

    values, kind = default_values
    state = update(values, kind, [])["state"]
    for name in figures.FIGURES:
        fig = figure(name, state, state)
        for axis in ("xaxis", "yaxis"):
            title = fig["layout"][axis]["title"]["text"]
            assert title.endswith("]") and "[" in title, title
        assert "pinned design" in [t.get("name") for t in fig["data"]], name


def test_curves_are_thinned_for_the_page_keeping_ends_and_breaks(default_values):
    import numpy as np

    from drivetrain.serve import figures

    values, kind = default_values
    project = model.evaluate(values, kind, []).project
    perf = project.performance.results
    assert perf.speed.size > figures.MAX_POINTS  # else nothing to thin
    for name, make in figures.FIGURES.items():
        for trace in make(project, project)["data"]:
            assert len(trace["x"]) == len(trace["y"]) <= figures.MAX_POINTS, name
    v, f = figures._path(perf)
    tv, tf = figures.thin(v, f)
    assert tv.size <= figures.MAX_POINTS
    drive = np.isfinite(v)
    pieces = np.flatnonzero(np.diff(drive.astype(int)) == 1).size + drive[0]
    assert np.count_nonzero(np.isnan(tv)) == pieces - 1  # one break per shift
    ends = np.flatnonzero(drive & ~np.roll(drive, -1) | drive & ~np.roll(drive, 1))
    assert set(v[ends]) <= set(tv[np.isfinite(tv)])  # every piece keeps its ends
    # the kept points lie on the line: a subset of its points, in order
    where = [int(np.flatnonzero((v == a) & (f == b))[0])
             for a, b in zip(tv, tf, strict=True) if np.isfinite(a)]
    assert np.all(np.diff(where) > 0)


def test_figures_are_drawn_for_a_cheap_redraw(default_values):
    """No plotly legend (the page draws figures.legend as HTML), one trace per
    line style, and set axis ranges that hold every point drawn."""
    import numpy as np

    from drivetrain.serve import figures

    values, kind = default_values
    project = model.evaluate(values, kind, []).project
    pinned = model.evaluate({**values, "design.number_of_gears": 6}, kind, []).project
    r = project.ratio_design
    set_here = {("speed", "x"), ("power", "y"), ("accel", "x"), ("accel", "y")}
    for name, make in figures.FIGURES.items():
        fig = make(project, pinned)
        assert fig["layout"]["showlegend"] is False, name
        names = [t["name"] for t in fig["data"]]
        assert names.count("pinned design") == 1, name
        entries = figures.legend(fig)
        assert [e["name"] for e in entries] == [
            t["name"] for t in fig["data"] if t.get("showlegend", True)]
        for axis in ("x", "y"):
            lo, hi = fig["layout"][axis + "axis"]["range"]
            drawn = np.array([v for t in fig["data"] for v in t[axis] if v is not None])
            assert lo == 0 and drawn.min() >= 0, (name, axis)
            if (name, axis) in set_here:  # the others: as the report draws them
                assert drawn.max() <= hi * (1 + 1e-3), (name, axis)  # display rounding
    traction = figures.traction_figure(project, pinned)
    road, = [t for t in traction["data"] if t["name"] == "road load at grade"]
    assert road["y"].count(None) == len(r.road_slopes) - 1  # one line per grade
    ends = [y for y, nxt in zip(road["y"], [*road["y"][1:], None], strict=True)
            if y is not None and nxt is None]
    assert ends == pytest.approx([float(f[-1]) / 1e3 for f in r.road_load], rel=1e-3)
    pin, = [t for t in traction["data"] if t["name"] == "pinned design"]
    assert pin["y"].count(None) == 6 - 1  # the pinned design's six gears
    labels = [e["name"] for e in figures.legend(figures.speed_figure(project))]
    assert labels[:2] == [f"gear {i + 1} (n = {n:.2f})"
                          for i, n in enumerate(r.overall_ratios[:2])]


@needs_dash
def test_a_legend_is_sent_only_where_it_changed(default_values):
    from dash import no_update

    from drivetrain.serve import figures
    from drivetrain.serve.app import _figure_update

    values, kind = default_values
    light = model.evaluate({**values, "vehicle.mass_kg": 1100}, kind, []).project
    heavy = model.evaluate({**values, "vehicle.mass_kg": 1300}, kind, []).project
    six = model.evaluate({**values, "design.number_of_gears": 6}, kind, []).project
    shown = figures.fingerprint(figures.traction_figure(light))
    # the first draw: the whole legend, one entry per named trace
    _, legend, _ = _figure_update(figures.traction_figure(light), None)
    assert len(legend) == len(figures.legend(figures.traction_figure(light)))
    # another mass: the same entries, only the top speed's name is patched
    _, legend, now = _figure_update(figures.traction_figure(heavy), shown)
    ops = legend.to_plotly_json()["operations"]
    assert heavy.ratio_design.top_speed != light.ratio_design.top_speed
    assert [op["params"]["value"] for op in ops] == [
        f"top speed {heavy.ratio_design.top_speed * 3.6:.1f} km/h"]
    # the same figure again: nothing; a sixth gear: the whole legend
    assert _figure_update(figures.traction_figure(heavy), now)[1] is no_update
    _, legend, _ = _figure_update(figures.traction_figure(six), now)
    assert isinstance(legend, list) and "gear 6" in str(legend)


def _apply(fig, ops):
    import copy

    out = copy.deepcopy(fig)
    for path, value in ops:
        target = out
        for key in path[:-1]:
            target = target[key]
        target[path[-1]] = copy.deepcopy(value)
    return out


@pytest.mark.parametrize("change", [{"vehicle.mass_kg": 1300},
                                    {"design.number_of_gears": 6},
                                    {"road.adhesion_coefficient": 0.7}])
def test_figure_changes_turn_the_shown_figure_into_the_new_one(default_values, change):
    import json

    from drivetrain.serve import figures

    values, kind = default_values
    before = model.evaluate(values, kind, []).project
    after = model.evaluate({**values, **change}, kind, []).project
    for name, make in figures.FIGURES.items():
        old, new = make(before), make(after)
        ops, shown = figures.changes(new, figures.fingerprint(old))
        assert shown == figures.fingerprint(new)
        assert _apply(old, ops) == new, name
        assert len(json.dumps(ops)) <= len(json.dumps(new))
        assert figures.changes(new, shown)[0] == []  # shown already: nothing to send
        assert figures.changes(new, None)[0] is None  # nothing shown: all of it


def test_an_unchanged_curve_is_not_sent_again(default_values):
    from drivetrain.serve import figures

    values, kind = default_values
    base = model.evaluate(values, kind, []).project
    pinned = model.evaluate({**values, "vehicle.mass_kg": 1300}, kind, []).project
    old, new = figures.traction_figure(base), figures.traction_figure(base, pinned)
    ops, _ = figures.changes(new, figures.fingerprint(old))
    assert ops[0][0] == ("data",)  # more traces: the list is sent whole
    # the same pinned design, a new current one: the pinned curves stay put
    old = new
    new = figures.traction_figure(model.evaluate({**values, "vehicle.mass_kg": 1250},
                                                 kind, []).project, pinned)
    ops, _ = figures.changes(new, figures.fingerprint(old))
    sent = {path[1] for path, _ in ops if path[0] == "data"}
    pinned_traces = {i for i, t in enumerate(new["data"])
                     if t.get("legendgroup") == "pinned"}
    assert pinned_traces and not sent & pinned_traces
    assert _apply(old, ops) == new


@pytest.fixture
def client():
    from drivetrain.serve.app import create_app

    return create_app().server.test_client()


@needs_dash
def test_page_and_layout_are_served(client):
    assert client.get("/").status_code == 200
    layout = client.get("/_dash-layout")
    assert layout.status_code == 200 and b"vehicle.mass_kg" in layout.data


@needs_dash
def test_oversized_request_is_refused(client):
    from drivetrain.serve.app import MAX_REQUEST_BYTES

    r = client.post("/_dash-update-component", data=b"x" * (MAX_REQUEST_BYTES + 1),
                    content_type="application/json")
    assert r.status_code == 413 and b"above the limit" in r.data


@needs_dash
@pytest.mark.parametrize("body", [b"{not json", b"[1, 2]", b'{"output": 3}',
                                  b'{"output": "x", "inputs": [{"id": 1}]}'])
def test_malformed_callback_requests_are_refused(client, body):
    r = client.post("/_dash-update-component", data=body,
                    content_type="application/json")
    assert r.status_code == 400 and r.data.startswith(b"malformed request")


@needs_dash
def test_server_binds_loopback_on_a_free_port_and_stops():
    import urllib.request

    from drivetrain.serve.app import ServerThread, create_app

    with ServerThread(create_app(), quiet=True) as srv:
        assert srv.host == "127.0.0.1" and srv.port > 0
        with urllib.request.urlopen(srv.url, timeout=10) as page:
            assert page.status == 200
    assert not srv.thread.is_alive()


def test_cli_without_the_extra_says_what_to_install(monkeypatch, capsys):
    import sys

    monkeypatch.setitem(sys.modules, "dash", None)  # import dash -> ImportError
    code, _, err = run(["serve"], capsys)
    assert code == 2
    assert err.strip() == ("error: drivetrain serve needs the optional extra 'serve': "
                           "pip install 'drivetrain[serve]'")


def test_cli_bad_file_exits_2(tmp_path, capsys):
    bad = tmp_path / "car.toml"
    bad.write_text("[vehicle]\nmass_kg = -1\n")
    code, _, err = run(["serve", str(bad), "--port", "0"], capsys)
    assert code == 2 and err.count("\n") == 1 and "car.toml" in err


def test_import_drivetrain_does_not_import_dash():
    import subprocess
    import sys

    code = ("import sys, drivetrain, drivetrain.cli, drivetrain.serve;"
            "print([m for m in ('dash', 'flask', 'plotly') if m in sys.modules])")
    out = subprocess.run([sys.executable, "-c", code], capture_output=True, text=True)
    assert out.returncode == 0, out.stderr
    assert out.stdout.strip() == "[]"



@needs_dash
def test_cli_serves_the_page_on_loopback_and_stops(tmp_path):
    import os
    import re
    import subprocess
    import sys
    import urllib.request

    car = tmp_path / "car.toml"
    from drivetrain.io.vehicle import dumps_toml

    car.write_text(dumps_toml(default_inputs()))
    proc = subprocess.Popen(
        [sys.executable, "-m", "drivetrain", "serve", str(car), "--port", "0"],
        stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
        env={**os.environ, "PYTHONUNBUFFERED": "1"})
    try:
        line = proc.stdout.readline()
        m = re.match(r"drivetrain serve: (http://127\.0\.0\.1:(\d+)/) ", line)
        assert m, line + proc.stderr.read() if proc.poll() is not None else line
        with urllib.request.urlopen(m.group(1) + "_dash-layout", timeout=30) as r:
            assert r.status == 200 and b"inputs: " in (body := r.read())
            assert b"car.toml" in body and b"vehicle.mass_kg" in body
    finally:
        proc.terminate()
        proc.wait(timeout=30)
