"""The Dash application of ``drivetrain serve``: layout, callbacks, request guards.

Why Dash: a well-kept framework for data applications (Plotly) whose pages
are built and updated from pure Python callbacks, with plotly figures; it
runs on Flask, so the request guards (body size, malformed callback
requests) are ordinary Flask hooks, and it serves its JavaScript from the
installed package (no network). Panel would do as well; Dash's stateless
callbacks suit a page that is a pure function of its form.

The page is a function of the form: every callback validates the form with
the file reader's schema and runs the design project through
:func:`drivetrain.serve.model.evaluate`; the figures and tables only format
the result. When the form is invalid the field is marked with the reader's
one-line message and the last good result stays on the page.

A change of the form is answered in two steps, so that the tables are
painted within about 100 ms (``benchmarks/bench_serve.py``): the first
request returns only the status, the two tables and small stores (the good
state, the error to mark, the ratio boxes); fired by those stores, the next
requests return the ratio boxes and the figures, each figure in its own
output as a ``dash.Patch`` of the traces and layout keys that changed
(:func:`figures.changes`; an unchanged figure is neither sent nor redrawn)
with its HTML legend beside it (:func:`figures.legend`: plotly draws none,
as it measures every entry on every redraw; only names that changed are
sent). Requesting the figures beside the tables rather than after them
(one round trip less) was measured and dropped: their redraw then lands
before the tables' paint and delays it. The later
section of an open tab follows in a third request (a closed tab is neither
computed nor sent: the tables and figures need only the ratio design and the
full-throttle run, ``model.evaluate(..., full=False)``). Marking an invalid
field and hiding the rows a rule ignores are callbacks of their own that run
only when the error or those rules change.
"""

from __future__ import annotations

import json
import threading
import time

from drivetrain.exceptions import DrivetrainError
from drivetrain.serve import figures, model
from drivetrain.serve.form import BY_NAME, FIELDS, MAX_GEARS, error_field, visible

#: Largest request body the server reads. [bytes]
MAX_REQUEST_BYTES = 256 * 1024
#: Most fields a callback request may carry (the form has fewer).
MAX_CALLBACK_INPUTS = 400
#: The later-sections tab that shows none of them (the page opens with it).
CLOSED = "closed"
_NO_MARKS = {"field": None, "error": None}
CLOSED_TEXT = ("Pick a tab to show that section of the design report for the current "
               "design; a section is formatted and sent only while its tab is open.")

CSS = """
body { font-family: 'DejaVu Sans', Arial, sans-serif; margin: 0; color: #222;
       background: #f6f7f9; font-size: 13px; }
header { background: #243447; color: #fff; padding: 8px 16px; display: flex;
         align-items: baseline; gap: 16px; }
header h1 { font-size: 18px; margin: 0; font-weight: 600; }
header span { font-size: 12px; opacity: 0.85; }
.page { display: flex; gap: 12px; padding: 10px; align-items: flex-start; }
.form { width: 366px; flex: none; background: #fff; border: 1px solid #dde;
        border-radius: 4px; padding: 6px 10px; max-height: calc(100vh - 70px);
        overflow-y: auto; box-sizing: border-box; scrollbar-gutter: stable; }
.main { flex: 1; min-width: 0; }
fieldset { border: 1px solid #dde; border-radius: 4px; margin: 6px 0; padding: 4px 8px; }
legend { font-weight: 600; font-size: 13px; padding: 0 4px; }
.frow { display: grid; grid-template-columns: 130px 1fr 44px; gap: 4px;
        align-items: center; margin: 3px 0; }
.frow label { font-size: 12px; overflow: hidden; text-overflow: ellipsis;
              white-space: nowrap; }
.frow input, .frow select { width: 100%; box-sizing: border-box; font-size: 12px;
                            padding: 2px 4px; border: 1px solid #bbb; border-radius: 3px; }
.frow .unit { font-size: 11px; color: #555; }
.frow .err { grid-column: 1 / 4; color: #b00020; font-size: 11px; }
.frow .err:empty { display: none; }
.frow.invalid input, .frow.invalid .dash-dropdown { border: 2px solid #b00020 !important;
                                                    background: #fff0f0; }
.frow.invalid label { color: #b00020; font-weight: 600; }
.ratios { display: grid; grid-template-columns: repeat(5, 1fr); gap: 4px; }
.ratios input { width: 100%; box-sizing: border-box; font-size: 12px; padding: 2px; }
.ratios label { font-size: 11px; color: #555; display: block; }
.buttons { display: flex; flex-wrap: wrap; gap: 6px; margin: 6px 0 10px; }
button { font-size: 12px; padding: 4px 10px; border: 1px solid #243447;
         background: #fff; border-radius: 3px; cursor: pointer; }
button:hover { background: #e8eef5; }
#status { padding: 6px 10px; border-radius: 4px; margin-bottom: 8px;
          background: #e8f5e9; border: 1px solid #b7dfb9; }
#status.error { background: #fdecea; border-color: #f5c2c0; color: #8a1c14;
                font-weight: 600; }
.tables { display: flex; gap: 12px; flex-wrap: wrap; }
.card { background: #fff; border: 1px solid #dde; border-radius: 4px; padding: 6px 10px;
        margin-bottom: 10px; }
.card h2 { font-size: 14px; margin: 2px 0 6px; }
table.res { border-collapse: collapse; font-size: 12px; }
table.res th, table.res td { border-bottom: 1px solid #e3e3e3; padding: 3px 8px;
                             text-align: right; white-space: nowrap; }
table.res th { background: #f0f2f5; font-weight: 600; }
table.res td:first-child, table.res th:first-child { text-align: left; }
.summary { font-size: 12px; color: #333; margin: 4px 0 0; }
.warn { color: #8a5a00; font-size: 12px; }
.graphs { display: grid; grid-template-columns: 1fr 1fr; gap: 10px; }
.later table { border-collapse: collapse; font-size: 12px; margin: 6px 0; }
.later th, .later td { border-bottom: 1px solid #e3e3e3; padding: 3px 8px; text-align: right; }
.later th { background: #f0f2f5; }
.later caption { text-align: left; font-weight: 600; padding: 4px 0; }
.later p { font-size: 12px; max-width: 1000px; }
.graphs > div { background: #fff; border: 1px solid #dde; border-radius: 4px;
                min-width: 0; }
.legend { display: flex; flex-wrap: wrap; gap: 2px 14px; padding: 0 12px 8px 64px;
          font-size: 11px; color: #333; min-height: 30px; align-content: flex-start; }
.legend .item { display: inline-flex; align-items: center; gap: 5px; white-space: nowrap; }
.legend .line { display: inline-block; width: 24px; height: 0; }
.legend .mark { font-size: 12px; line-height: 1; margin-left: -16px; margin-right: 4px; }
.legend .mark:first-child { margin-left: 0; }
"""


def _html_page(title: str) -> str:
    return f"""<!DOCTYPE html>
<html lang="en"><head>{{%metas%}}<title>{title}</title>{{%favicon%}}{{%css%}}
<style>{CSS}</style></head>
<body>{{%app_entry%}}<footer>{{%config%}}{{%scripts%}}{{%renderer%}}</footer></body></html>"""


# -- the page's functions ---------------------------------------------------------------
def update(values: dict, source_kind: str, overrides, pinned=None) -> dict:
    """The tables and messages the page shows for one state of the form (no Dash types).

    The figures (:func:`figure`) and the later sections (:func:`section`) are
    fetched by their own requests once this state is on the page.

    Parameters
    ----------
    values : dict
        Form values by ``table.key``.
    source_kind : {'engine', 'motor'}
        Torque-source table.
    overrides : list of float or None
        Gearbox ratio per gear typed on the page. [-]
    pinned : dict, optional
        A pinned state ``{'values', 'source_kind', 'overrides'}`` to compare with.

    Returns
    -------
    dict
        ``error`` (the one-line message or None) and ``field`` (the key it
        names); without an error also ``ratio_rows``, ``measure_rows``,
        ``summary``, ``warnings``, ``placeholders`` (designed gearbox ratio per
        gear), ``state`` (the good state, for the figures, pinning and
        downloads) and ``ms`` (time taken).
    """
    t0 = time.perf_counter()
    state = {"values": values, "source_kind": source_kind,
             "overrides": list(overrides or [])}
    try:
        ev = model.evaluate(values, source_kind, state["overrides"], full=False)
        pin = _pinned_project(pinned)
    except DrivetrainError as exc:
        msg = str(exc).replace("\n", " ")
        return {"error": msg, "field": error_field(msg)}
    p = ev.project
    out = {
        "error": None, "field": None,
        "ratio_rows": model.ratio_rows(p),
        "measure_rows": model.measure_rows(p, pin),
        "summary": model.summary_line(p),
        "warnings": list(ev.warnings),
        "placeholders": [f"{x:.3f}" for x in p.ratio_design.gearbox_ratios],
        # the overrides as the page holds them, so that every request of this
        # state finds the same evaluation in the cache
        "state": state,
    }
    out["ms"] = 1e3 * (time.perf_counter() - t0)
    return out


def _pinned_project(pinned):
    if not pinned:
        return None
    return model.evaluate(pinned["values"], pinned["source_kind"],
                          pinned.get("overrides") or (), full=False).project


def figure(name: str, state: dict, pinned=None) -> dict:
    """The plotly figure `name` (:data:`figures.FIGURES`) of a good `state`.

    `state` and `pinned` are the ``state`` dicts :func:`update` returned; the
    evaluation comes from the cache that :func:`update` filled.
    """
    ev = model.evaluate(state["values"], state["source_kind"], state["overrides"],
                        full=False)
    return figures.FIGURES[name](ev.project, _pinned_project(pinned))


def section(key: str, state: dict) -> str:
    """HTML of the report's later section `key` (:data:`model.SECTIONS`) of `state`.

    The whole design project runs for it (the tables need only its ratio
    design and full-throttle run), so a closed tab costs nothing.
    """
    ev = model.evaluate(state["values"], state["source_kind"], state["overrides"])
    body = model.later_section(ev.project, key)
    return "Not computed for this design." if body is None else body


# -- layout ------------------------------------------------------------------------------
def _field_row(field, value):
    from dash import dcc, html

    fid = {"type": "field", "name": field.name}
    if field.kind == "choice":
        control = dcc.Dropdown(id=fid, options=list(field.choices), value=value,
                               clearable=False, searchable=False)
    elif field.kind in ("text", "list"):
        control = dcc.Input(id=fid, type="text", value=value, debounce=True,
                            maxLength=2000)
    else:
        control = dcc.Input(id=fid, type="number", value=value, debounce=True,
                            step="any" if field.kind == "number" else 1)
    hint = " ".join(x for x in (field.help, field.limit_text) if x)
    return html.Div(
        [html.Label(field.label, title=f"{field.name}: {hint}" if hint else field.name),
         control, html.Span(field.unit, className="unit"),
         html.Div("", id={"type": "ferr", "name": field.name}, className="err")],
        id={"type": "frow", "name": field.name}, className="frow")


def layout(values: dict, source_kind: str, source: str):
    """The page's components, filled with the form `values` of the vehicle file."""
    from dash import dcc, html

    groups = []
    for table, fields in FIELDS.items():
        rows = [_field_row(f, values.get(f.name)) for f in fields]
        if table == "engine":
            groups.append(html.Fieldset([
                html.Legend("torque source"),
                dcc.RadioItems(id="source-kind", options=["engine", "motor"],
                               value=source_kind, inline=True)]))
        groups.append(html.Fieldset([html.Legend(f"[{table}]"), *rows],
                                    id=f"group-{table}"))
    ratio_inputs = [
        html.Div([html.Label(f"gear {i + 1}"),
                  dcc.Input(id={"type": "ratio", "index": i}, type="number",
                            debounce=True, step="any")],
                 id={"type": "ratio-box", "index": i})
        for i in range(MAX_GEARS)]
    groups.append(html.Fieldset([
        html.Legend("gearbox ratios (override the design)"),
        html.Div(ratio_inputs, className="ratios"),
        html.Div("Blank: designed ratio (shown grey). The final drive stays the "
                 "design's; set ratios go to the [gearbox] table of the download.",
                 className="unit")]))
    graphs = [[dcc.Graph(id=f"graph-{name}", config={"displayModeBar": False}),
               html.Div(id=f"legend-{name}", className="legend")]
              for name in figures.FIGURES]
    tabs = [dcc.Tab(label="closed", value=CLOSED)] + [
        dcc.Tab(label=title, value=key) for key, title in model.SECTIONS.items()]
    main = html.Div([
        html.Div("loading…", id="status"),
        html.Div([
            html.Button("Pin this design", id="pin"),
            html.Button("Unpin", id="unpin"),
            html.Button("Clear ratio overrides", id="clear-ratios"),
            html.Button("Download TOML", id="get-toml"),
            html.Button("Download HTML report", id="get-report"),
        ], className="buttons"),
        html.Div([
            html.Div([html.H2("Gear ratios"), html.Div(id="ratio-table"),
                      html.P(id="summary", className="summary")], className="card"),
            html.Div([html.H2("Performance"), html.Div(id="measure-table"),
                      html.Div(id="pin-note", className="summary")], className="card"),
        ], className="tables"),
        html.Div(id="warnings", className="warn"),
        html.Div([html.Div(g) for g in graphs], className="graphs"),
        html.Div([html.H2("Later sections of the report"),
                  dcc.Tabs(tabs, id="later-tabs", value=CLOSED),
                  html.Div(CLOSED_TEXT, id="later")], className="card later"),
    ], className="main")
    return html.Div([
        html.Header([html.H1("drivetrain — interactive design"),
                     html.Span(f"inputs: {source}"),
                     html.Span("Mashadi & Crolla, Vehicle Powertrain Systems, ch. 4")]),
        html.Div([html.Div(groups, className="form"), main], className="page"),
        dcc.Store(id="good"), dcc.Store(id="pinned"),
        # the error the form shows (field, message), the field marked, the
        # ratio boxes (count, placeholders)
        dcc.Store(id="marks"), dcc.Store(id="marked"), dcc.Store(id="hints"),
        # the good state once the figures have it, while a later tab is open
        dcc.Store(id="later-state"),
        # the fingerprint of each figure on the page (figures.fingerprint)
        *[dcc.Store(id=f"shown-{name}") for name in figures.FIGURES],
        dcc.Download(id="download"),
    ])


def _table(columns, rows, table_id):
    from dash import html

    return html.Table(
        [html.Thead(html.Tr([html.Th(c) for c in columns])),
         html.Tbody([html.Tr([html.Td(r.get(c, "")) for c in columns]) for r in rows])],
        className="res", id=table_id)


# -- the application ---------------------------------------------------------------------
def create_app(inputs=None, source: str = "built-in default vehicle (Example 4.3.1/4.3.3)"):
    """The Dash application for `inputs` (a DesignInputs; default: the built-in car).

    Returns the :class:`dash.Dash` object; its Flask server is ``app.server``.
    """
    import dash
    from dash import ALL, Input, Output, State, ctx, dcc, no_update

    from drivetrain.io.vehicle import default_inputs, inputs_to_dict
    from drivetrain.serve.form import form_values

    inputs = default_inputs() if inputs is None else inputs
    values, kind = form_values(inputs_to_dict(inputs))
    app = dash.Dash(__name__, title="drivetrain serve", update_title=None,
                    serve_locally=True, compress=False)
    app.index_string = _html_page("drivetrain serve")
    app.layout = layout(values, kind, source)
    names = [f.name for fs in FIELDS.values() for f in fs]
    _guard(app.server)

    # 1. the tables and the status: few outputs, so the browser applies and
    #    paints them at once; everything else follows from the stores it sets
    @app.callback(
        Output("status", "children"), Output("status", "className"),
        Output("ratio-table", "children"), Output("measure-table", "children"),
        Output("summary", "children"), Output("warnings", "children"),
        Output("good", "data"), Output("pin-note", "children"),
        Output("marks", "data"), Output("hints", "data"),
        Input({"type": "field", "name": ALL}, "value"),
        Input("source-kind", "value"),
        Input({"type": "ratio", "index": ALL}, "value"),
        Input("pinned", "data"),
        State("marks", "data"), State("hints", "data"),
    )
    def _update(field_values, source_kind, ratio_values, pinned, marks, hints):
        ids = [i["id"]["name"] for i in ctx.inputs_list[0]]
        vals = dict(zip(ids, field_values, strict=True))
        out = update(vals, source_kind, ratio_values, pinned)
        new_marks = {"field": out["field"], "error": out["error"]}
        new_marks = no_update if new_marks == (marks or _NO_MARKS) else new_marks
        if out["error"] is not None:
            n_gears = vals.get("design.number_of_gears")
            n_gears = n_gears if isinstance(n_gears, int) else 0
            n_shown = n_gears if 2 <= n_gears <= MAX_GEARS else MAX_GEARS
            new_hints = {**(hints or {}), "boxes": n_shown}
            return (f"error: {out['error']} (the last good result is shown)", "error",
                    *[no_update] * 6, new_marks,
                    no_update if new_hints == hints else new_hints)
        n = len(out["placeholders"])
        new_hints = {"boxes": n, "holders": out["placeholders"] + [""] * (MAX_GEARS - n)}
        ratio = _table(model.RATIO_COLUMNS, out["ratio_rows"], "ratios")
        cols = ["quantity", "unit", "current"] + (["pinned", "difference"] if pinned
                                                  else [])
        meas = _table(cols, out["measure_rows"], "measures")
        note = ("difference = current − pinned; the pinned design is drawn grey and "
                "dashed" if pinned else "Pin a design to compare it with the next.")
        return (f"up to date: computed in {out['ms']:.0f} ms", "ok", ratio, meas,
                out["summary"], "; ".join(f"warning: {w}" for w in out["warnings"]),
                out["state"], note, new_marks,
                no_update if new_hints == hints else new_hints)

    # 2. the invalid field marked and explained; only rows whose mark changes
    @app.callback(
        Output({"type": "frow", "name": ALL}, "className"),
        Output({"type": "ferr", "name": ALL}, "children"), Output("marked", "data"),
        Input("marks", "data"), State("marked", "data"))
    def _mark(marks, marked):
        ids = [o["id"]["name"] for o in ctx.outputs_list[0]]
        bad, msg = (marks or _NO_MARKS)["field"], (marks or _NO_MARKS)["error"]
        touch = {bad, marked} if ctx.triggered_id else set(ids)
        return ([("frow invalid" if n == bad else "frow") if n in touch else no_update
                 for n in ids],
                [(msg if n == bad else "") if n in touch else no_update for n in ids],
                bad)

    # 3. the rows a rule hides, when the spacing, the top-gear rule or the source change
    @app.callback(
        Output({"type": "frow", "name": ALL}, "style"),
        Output("group-engine", "style"), Output("group-motor", "style"),
        Input({"type": "field", "name": "design.spacing"}, "value"),
        Input({"type": "field", "name": "design.top_gear"}, "value"),
        Input("source-kind", "value"))
    def _visible(spacing, top, source_kind):
        ids = [o["id"]["name"] for o in ctx.outputs_list[0]]
        return ([None if visible(BY_NAME[n], spacing, top, source_kind)
                 else {"display": "none"} for n in ids],
                *[None if source_kind == t else {"display": "none"}
                  for t in ("engine", "motor")])

    # 4. what follows the tables once they are on the page, each in its own
    #    request (sent together): the figures, only the parts that changed (a
    #    Patch; an unchanged figure is neither sent nor redrawn), and the ratio
    #    boxes. The renderer drops the answer of a request that a newer one of
    #    the same callback supersedes, so the `shown-*` fingerprints always
    #    describe the figures on the page.
    names_ = list(figures.FIGURES)

    @app.callback(
        *[Output(f"graph-{n}", "figure") for n in names_],
        *[Output(f"legend-{n}", "children") for n in names_],
        *[Output(f"shown-{n}", "data") for n in names_],
        Output("later-state", "data"),
        Input("good", "data"), State("pinned", "data"), State("later-tabs", "value"),
        *[State(f"shown-{n}", "data") for n in names_])
    def _views(good, pinned, tab, *shown):
        k = len(names_)
        out = [no_update] * (3 * k)
        if not good:
            return (*out, no_update)
        for i, name in enumerate(names_):
            try:
                out[i], out[k + i], out[2 * k + i] = _figure_update(
                    figure(name, good, pinned), shown[i])
            except DrivetrainError:  # busy: keep the figure shown
                pass
        # the open later section follows the design after the figures; a
        # closed tab is neither computed nor sent
        return (*out, good if tab in model.SECTIONS else no_update)

    @app.callback(
        Output({"type": "ratio-box", "index": ALL}, "style"),
        Output({"type": "ratio", "index": ALL}, "placeholder"),
        Input("hints", "data"))
    def _boxes(hints):
        if not hints:
            return [no_update] * MAX_GEARS, [no_update] * MAX_GEARS
        boxes = [None if i < hints["boxes"] else {"display": "none"}
                 for i in range(MAX_GEARS)]
        return boxes, hints.get("holders") or [no_update] * MAX_GEARS

    # 5. the later section of the open tab
    @app.callback(Output("later", "children"), Input("later-tabs", "value"),
                  Input("later-state", "data"), State("good", "data"))
    def _later(tab, _state, good):
        if tab not in model.SECTIONS:
            return CLOSED_TEXT
        if not good:
            return no_update
        try:
            return dcc.Markdown(section(tab, good), dangerously_allow_html=True)
        except DrivetrainError:
            return no_update

    @app.callback(Output("pinned", "data"), Input("pin", "n_clicks"),
                  Input("unpin", "n_clicks"), State("good", "data"),
                  prevent_initial_call=True)
    def _pin(_pin, _unpin, good):
        return good if ctx.triggered_id == "pin" and good else None

    @app.callback(Output({"type": "ratio", "index": ALL}, "value"),
                  Input("clear-ratios", "n_clicks"), prevent_initial_call=True)
    def _clear(_n):
        return [None] * MAX_GEARS

    @app.callback(Output("download", "data"), Input("get-toml", "n_clicks"),
                  Input("get-report", "n_clicks"), State("good", "data"),
                  prevent_initial_call=True)
    def _download(_toml, _report, good):
        if not good:
            return no_update
        toml = ctx.triggered_id == "get-toml"  # the inputs only: no later sections
        ev = model.evaluate(good["values"], good["source_kind"], good["overrides"],
                            full=not toml)
        if toml:
            return dcc.send_string(model.toml_text(ev), "vehicle.toml")
        return dcc.send_string(model.report_html(ev), "drivetrain-report.html")

    app._drivetrain_fields = names  # for tests: the form's field names in order
    return app


def _figure_update(fig: dict, shown):
    """(figure, legend, fingerprint) to send for the page's figure `shown` to
    become `fig`: the whole figure, a ``dash.Patch`` of the parts that changed,
    or no_update; its HTML legend (:func:`figures.legend`) or no_update if the
    legend on the page is the same."""
    from dash import Patch, no_update

    ops, now = figures.changes(fig, shown)
    legend = _legend_update(figures.legend(fig), now["legend"],
                            (shown or {}).get("legend"))
    if ops is None:
        return fig, legend, now
    if not ops:
        return no_update, legend, (no_update if legend is no_update else now)
    patch = Patch()
    for path, value in ops:
        target = patch
        for key in path[:-1]:
            target = target[key]
        target[path[-1]] = value
    return patch, legend, now


#: Text marks of plotly's marker symbols in the HTML legend.
_SYMBOLS = {"star": "\u2605", "triangle-up": "\u25b2", "circle": "\u25cf"}
_BORDER = {"dash": "dashed", "dot": "dotted", "dashdot": "dashed"}


def _legend_update(items, now, shown):
    """The HTML legend to send: all of it, a ``dash.Patch`` of the names that
    changed (the same entries in the same styles) or no_update."""
    from dash import Patch, no_update

    if now == shown:
        return no_update
    if not shown or [s for s, _ in shown] != [s for s, _ in now]:
        return _legend(items)
    patch = Patch()
    for i, ((_, name), (_, was)) in enumerate(zip(now, shown, strict=True)):
        if name != was:
            # the name is the entry's last child, after its samples
            patch[i]["props"]["children"][_n_samples(items[i])] = name
    return patch


def _n_samples(item) -> int:
    return (item["dash"] is not None) + (item["symbol"] is not None)


def _legend(items):
    """HTML legend entries: a line (and marker) sample in the trace's style, its name."""
    from dash import html

    out = []
    for it in items:
        sample = []
        if it["dash"] is not None:
            width = max(1, round(float(it["width"])))
            sample.append(html.Span(className="line", style={
                "borderTop": f"{width}px {_BORDER.get(it['dash'], 'solid')} "
                             f"{it['colour']}"}))
        if it["symbol"] is not None:
            sample.append(html.Span(_SYMBOLS.get(it["symbol"], "\u25cf"),
                                    className="mark", style={"color": it["colour"]}))
        out.append(html.Span([*sample, it["name"]], className="item"))
    return out


# -- request guards ----------------------------------------------------------------------
def _guard(server) -> None:
    """Reject oversized bodies (413) and malformed callback requests (400), as text."""
    from flask import request
    from werkzeug.exceptions import HTTPException

    server.config["MAX_CONTENT_LENGTH"] = MAX_REQUEST_BYTES

    def plain(text, status):
        return text + "\n", status, {"Content-Type": "text/plain; charset=utf-8"}

    @server.before_request
    def _check():
        size = request.content_length
        if size is not None and size > MAX_REQUEST_BYTES:
            return plain(f"request body of {size} bytes is above the limit of "
                         f"{MAX_REQUEST_BYTES} bytes", 413)
        if request.method == "POST" and request.path.endswith("/_dash-update-component"):
            try:
                body = json.loads(request.get_data(cache=True) or b"")
            except (ValueError, UnicodeDecodeError):
                return plain("malformed request: the body is not JSON", 400)
            if not (isinstance(body, dict) and isinstance(body.get("output"), str)
                    and isinstance(body.get("inputs"), list)):
                return plain("malformed request: not a callback of this page", 400)
            if len(body["inputs"]) + len(body.get("state") or []) > MAX_CALLBACK_INPUTS:
                return plain("malformed request: too many inputs", 400)
        return None

    @server.errorhandler(Exception)
    def _error(exc):
        if isinstance(exc, HTTPException):
            return plain(f"{exc.code} {exc.name}: {exc.description}", exc.code)
        if request.path.endswith("/_dash-update-component"):
            # a callback payload of the wrong shape (a field missing, a wrong type)
            server.logger.warning("refused callback request: %r", exc, exc_info=exc)
            return plain(f"malformed request: {type(exc).__name__}", 400)
        raise exc


class ServerThread:
    """The page's WSGI server in a background thread (tests, ``drivetrain serve``).

    Parameters
    ----------
    app : dash.Dash
        The application.
    host : str, default '127.0.0.1'
        Address to bind (loopback by default).
    port : int, default 0
        Port; 0 picks a free one (see :attr:`port`).
    quiet : bool, default False
        Do not log each request.
    """

    def __init__(self, app, host: str = "127.0.0.1", port: int = 0, quiet=False):
        from werkzeug.serving import WSGIRequestHandler, make_server

        class Handler(WSGIRequestHandler):
            def log_request(self, *args, **kwargs):
                if not quiet:
                    super().log_request(*args, **kwargs)

        self.server = make_server(host, port, app.server, threaded=True,
                                  request_handler=Handler)
        self.host, self.port = host, self.server.server_port
        self.thread = threading.Thread(target=self.server.serve_forever,
                                       name="drivetrain-serve", daemon=True)

    @property
    def url(self) -> str:
        """The page's address."""
        host = f"[{self.host}]" if ":" in self.host else self.host
        return f"http://{host}:{self.port}/"

    def start(self) -> ServerThread:
        """Serve in the background; returns self."""
        self.thread.start()
        return self

    def stop(self) -> None:
        """Stop serving and close the socket."""
        self.server.shutdown()
        self.server.server_close()
        self.thread.join(timeout=10)

    def __enter__(self):
        return self.start()

    def __exit__(self, *exc):
        self.stop()
