"""plotly figures of the design page, from a :class:`DesignProjectResult`.

The same diagrams as :mod:`drivetrain.plotting.ratios` draws for the report
(Figs 4.6, 4.12, 4.13, 4.17), drawn with plotly for the browser: each
function takes the project's result (and optionally a pinned one, drawn grey
and dashed), converts to display units (km/h, rpm, kN, kW) at the last moment
and returns the figure as a dict. Nothing here computes physics.

For the browser, each curve is thinned to at most :data:`MAX_POINTS` points
(what the eye resolves on a half-page plot; :data:`CURVE_POINTS` for a smooth
curve) and :func:`changes` says which
parts of a figure differ from the one the page shows (by
:func:`fingerprint`), so that the page is sent only those parts (a
``dash.Patch``) and plotly redraws only figures that changed.

plotly's redraw costs grow with every trace and every legend entry (each
entry's text is measured on each redraw), so the figures are drawn for a
cheap redraw: lines of one style (the road loads at all grades, the pinned
design's gears) are one trace broken by gaps, the axis ranges are set (no
autorange pass) and plotly draws no legend; :func:`legend` lists the entries
for the page to show as HTML beside the figure.
"""

from __future__ import annotations

import hashlib
import json

import numpy as np

from drivetrain.units import KPH, RPM

#: Colours of the gears (plotly's qualitative palette).
COLOURS = ("#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd", "#8c564b",
           "#e377c2", "#7f7f7f", "#bcbd22", "#17becf")
PINNED = "#888888"
FONT = dict(family="DejaVu Sans, Arial, sans-serif", size=12)
#: Most points of one curve sent to the page (a plot is about 560 px wide).
MAX_POINTS = 200
#: Points of one smooth curve (a gear's full-load curve, the road load): a
#: polynomial in speed, at most half a plot wide; the full-throttle path, with
#: its kinks at the shifts, keeps MAX_POINTS.
CURVE_POINTS = 60


def _colour(i: int) -> str:
    return COLOURS[i % len(COLOURS)]


def _layout(title: str, xlabel: str, ylabel: str, **axes) -> dict:
    return dict(
        title=dict(text=title, x=0.02, xanchor="left", font=dict(size=14)),
        font=FONT, template="plotly_white", height=360,
        margin=dict(l=64, r=16, t=40, b=48),
        # ticklabeloverflow 'allow': the margins hold the labels, and plotly's
        # default check ('hide past div') measures every label on every redraw
        xaxis=dict(title=dict(text=xlabel, standoff=6), rangemode="tozero", zeroline=False,
                   ticklabeloverflow="allow", **axes.get("x", {})),
        yaxis=dict(title=dict(text=ylabel), rangemode="tozero", zeroline=False,
                   ticklabeloverflow="allow", **axes.get("y", {})),
        # no plotly legend (its entries are measured on every redraw): the page
        # shows legend(figure) as HTML below the axes
        showlegend=False,
        uirevision="keep",
    )


def _display(a, digits: int = 4) -> list:
    """Values in display units rounded to `digits` significant figures of the
    largest (a quarter of the JSON the page sends; NaN breaks a line)."""
    a = np.asarray(a, float)
    finite = np.abs(a[np.isfinite(a)])
    top = float(finite.max()) if finite.size else 0.0
    decimals = max(0, digits - 1 - int(np.floor(np.log10(top)))) if top > 0 else 0
    return [None if not np.isfinite(v) else v for v in np.round(a, decimals).tolist()]


def thin(x, y, n: int = MAX_POINTS):
    """At most `n` points of the polyline (`x`, `y`), for display only.

    Runs of non-finite points (where a line is broken) shrink to one NaN; each
    unbroken piece keeps its first and last point and a share of the `n`
    points in proportion to its length, evenly spaced by index.

    Parameters
    ----------
    x, y : array_like
        Points of the line, the same length; NaN in either breaks it. [-]
    n : int, default MAX_POINTS
        Most points returned, breaks included. [-]

    Returns
    -------
    x, y : ndarray
        The thinned line. [-]

    Examples
    --------
    >>> x = np.arange(10.0)
    >>> y = np.where((x > 3) & (x < 6), np.nan, x)
    >>> [float(v) for v in thin(x, y, 6)[1]]
    [0.0, 3.0, nan, 6.0, 9.0]
    """
    x, y = np.asarray(x, float), np.asarray(y, float)
    if x.size <= n:
        return x, y
    ok = np.isfinite(x) & np.isfinite(y)
    edges = np.flatnonzero(np.diff(np.concatenate(([0], ok.view(np.int8), [0]))))
    pieces = list(zip(edges[::2], edges[1::2], strict=True))  # [start, stop) of runs
    budget = max(n - (len(pieces) - 1), 2 * len(pieces))
    total = sum(b - a for a, b in pieces)
    keep = []
    for k, (a, b) in enumerate(pieces):
        if k:
            keep.append(-1)  # a break
        m = min(b - a, max(2, round(budget * (b - a) / total)))
        keep.extend(np.unique(np.round(np.linspace(a, b - 1, m)).astype(int)).tolist())
    idx = np.array(keep)
    nan = idx < 0
    xs, ys = x[np.where(nan, 0, idx)], y[np.where(nan, 0, idx)]
    xs[nan] = ys[nan] = np.nan
    return xs, ys


def _line(x, y, name, colour, dash="solid", width=1.6, group=None, n=MAX_POINTS,
          **kw) -> dict:
    x, y = thin(x, y, n)
    return dict(type="scatter", mode="lines", x=_display(x), y=_display(y), name=name,
                line=dict(color=colour, dash=dash, width=width),
                legendgroup=group or name, **kw)


def _lines(pieces, name, colour, dash="solid", width=1.6, group=None, **kw) -> dict:
    """One trace of several lines of one style, each (x, y) piece broken from
    the next by a gap, thinned together (:func:`thin`)."""
    gap = np.array([np.nan])
    x = np.concatenate([c for px, _ in pieces for c in (gap, np.asarray(px, float))][1:])
    y = np.concatenate([c for _, py in pieces for c in (gap, np.asarray(py, float))][1:])
    return _line(x, y, name, colour, dash, width, group, **kw)


def _set_ranges(figure: dict, pad: float = 1.05) -> dict:
    """Give each axis without a range ``[0, pad × largest value drawn]``, so
    plotly skips its autorange pass on a redraw (the axes start at zero)."""
    for axis, key in (("xaxis", "x"), ("yaxis", "y")):
        ax = figure["layout"][axis]
        if "range" in ax:
            continue
        top = max((v for t in figure["data"] for v in t[key] if v is not None),
                  default=1.0)
        ax["range"] = [0, (pad if axis == "yaxis" else 1.0) * top]
    return figure


def legend(figure: dict) -> list[dict]:
    """The legend entries of `figure`, for the page to draw in HTML.

    Returns
    -------
    list of dict
        Per trace shown in a legend (``showlegend`` not False), in order:
        ``name``, ``colour``, ``dash`` (plotly's line dash or None for markers
        only), ``width`` [px] and ``symbol`` (the marker symbol or None).
    """
    out = []
    for t in figure["data"]:
        if t.get("showlegend", True) is False:
            continue
        mode = t.get("mode", "lines")
        line, marker = t.get("line") or {}, t.get("marker") or {}
        symbol = marker.get("symbol", "circle") if "markers" in mode else None
        if isinstance(symbol, list | tuple):
            symbol = symbol[-1]
        out.append(dict(name=t.get("name", ""),
                        colour=line.get("color") or marker.get("color") or "#444",
                        dash=line.get("dash", "solid") if "lines" in mode else None,
                        width=line.get("width", 2), symbol=symbol))
    return out


def _speed_traces(r, pinned: bool) -> list[dict]:
    w_max = r.inputs["engine"]["max_speed"] / RPM
    v_end = np.asarray(r.speed_at_max_engine_speed) / KPH
    if pinned:  # one grey trace for all the pinned gears
        out = [_lines([([0.0, v], [0.0, w_max]) for v in v_end], "pinned design",
                      PINNED, "dash", group="pinned")]
    else:
        out = [_line([0.0, v], [0.0, w_max],
                     f"gear {i + 1} (n = {r.overall_ratios[i]:.2f})", _colour(i))
               for i, v in enumerate(v_end)]
    xs, ys = [], []
    for i in range(len(v_end) - 1):
        xs += [v_end[i], v_end[i], None]
        ys += [w_max, r.shift_landing_engine_speed[i] / RPM, None]
    if xs:
        out.append(dict(type="scatter", mode="lines+markers", x=_display(xs),
                        y=_display(ys),
                        name="pinned upshifts" if pinned else "upshift at ω_max",
                        line=dict(color=PINNED if pinned else "black", dash="dot",
                                  width=1),
                        marker=dict(size=5, symbol="circle"),
                        legendgroup="pinned" if pinned else "shift",
                        showlegend=not pinned))
    return out


def speed_figure(project, pinned=None) -> dict:
    """Engine–vehicle speed diagram with the upshift points (Figs 4.13, 4.15).

    Each gear is ω = n v / r_w up to the engine's maximum speed; the dotted
    saw-tooth shows upshifts at maximum engine speed at constant road speed.
    """
    r = project.ratio_design
    traces = []
    if pinned is not None:
        traces += _speed_traces(pinned.ratio_design, True)
    traces += _speed_traces(r, False)
    w_max = r.inputs["engine"]["max_speed"] / RPM
    spacing = r.inputs["design"]["spacing"]
    spacing = f"{spacing} spacing" if isinstance(spacing, str) else str(spacing)
    layout = _layout(f"Speed diagram, {spacing}",
                     "Vehicle speed [km/h]", "Engine speed [rpm]",
                     y={"range": [0, 1.12 * w_max]})
    layout["shapes"] = [dict(type="line", xref="paper", x0=0, x1=1, y0=w_max, y1=w_max,
                             line=dict(color="#999", dash="dash", width=1))]
    return _set_ranges(dict(data=traces, layout=layout))


def _path(perf):
    """(speed [km/h], force [kN]) of the full-throttle run while the wheels drive
    (NaN during shifts)."""
    drive = perf.gear >= 0
    v = np.where(drive, perf.speed / KPH, np.nan)
    f = np.where(drive, perf.tractive_force / 1e3, np.nan)
    return v, f


def traction_figure(project, pinned=None) -> dict:
    """Tractive force per gear, road loads at several grades and the full-throttle path.

    The road load is drawn at the design grades (0, 5, 10, 20, 30 %); the red
    star is the top speed in the top gear; the thick grey line is the force the
    full-throttle run used along its speed (clutch launch, then gear by gear,
    adhesion-capped, sec. 4.3.4).
    """
    r = project.ratio_design
    traces = []
    if pinned is not None:
        traces.append(_lines([(c.vehicle_speed / KPH, c.tractive_force / 1e3)
                              for c in pinned.ratio_design.curves],
                             "pinned design", PINNED, "dash", group="pinned"))
        if pinned.performance is not None:
            v, f = _path(pinned.performance.results)
            traces.append(_line(v, f, "pinned full-throttle path", PINNED, "dot", 2.5,
                                group="pinned"))
    for i, c in enumerate(r.curves):
        traces.append(_line(c.vehicle_speed / KPH, c.tractive_force / 1e3,
                            f"gear {c.gear}", _colour(i), n=CURVE_POINTS))
    traces.append(_lines([(r.road_speed / KPH, load / 1e3) for load in r.road_load],
                         "road load at grade", "#666", "dash", 1.0, group="road"))
    annotations = []
    for j, th in enumerate(r.road_slopes):
        annotations.append(dict(
            x=float(r.road_speed[-1] / KPH), y=float(r.road_load[j][-1] / 1e3),
            text=f"{100 * np.tan(th):.0f} %", showarrow=False, xanchor="right",
            yanchor="bottom", font=dict(size=10, color="#444")))
    if project.performance is not None:
        v, f = _path(project.performance.results)
        traces.append(_line(v, f, "full-throttle path", "rgba(0,0,0,0.45)", "solid", 3.5))
    f_top = float(np.interp(r.top_speed, r.road_speed, r.road_load[0]))
    traces.append(dict(type="scatter", mode="markers", x=[r.top_speed / KPH],
                       y=[f_top / 1e3], name=f"top speed {r.top_speed / KPH:.1f} km/h",
                       marker=dict(symbol="star", size=14, color="red")))
    ymax = 1.1 * max(float(c.tractive_force.max()) for c in r.curves) / 1e3
    layout = _layout("Traction diagram (dashed: road load at grade)",
                     "Vehicle speed [km/h]", "Tractive force [kN]",
                     x={"range": [0, float(r.road_speed[-1] / KPH)]},
                     y={"range": [0, ymax]})
    layout["annotations"] = annotations
    return dict(data=traces, layout=layout)


def power_figure(project, pinned=None) -> dict:
    """Full-load wheel power per gear, road-load power and the reserves (Fig. 4.12).

    The reserve power of the two highest gears is marked at the reserve speed
    of the design (:attr:`RatioDesignResult.reserve_speed`).
    """
    r = project.ratio_design
    traces = []
    if pinned is not None:
        traces.append(_lines([(c.vehicle_speed / KPH, c.wheel_power / 1e3)
                              for c in pinned.ratio_design.curves],
                             "pinned design", PINNED, "dash", group="pinned"))
    for i, c in enumerate(r.curves):
        traces.append(_line(c.vehicle_speed / KPH, c.wheel_power / 1e3,
                            f"gear {c.gear}", _colour(i), n=CURVE_POINTS))
    p_road = r.road_load[0] * r.road_speed  # the road-load power as the report draws it
    traces.append(_line(r.road_speed / KPH, p_road / 1e3, "road load, level", "black",
                        "dash", 1.2, n=CURVE_POINTS))
    vr = r.reserve_speed / KPH
    p_r = float(np.interp(r.reserve_speed, r.road_speed, p_road)) / 1e3
    n = len(r.curves)
    for i in (-1, -2):
        if n + i < 0 or r.reserve_power[i] <= 0:
            continue
        top = p_r + r.reserve_power[i] / 1e3
        traces.append(dict(
            type="scatter", mode="lines+markers", x=[vr, vr], y=[p_r, top],
            name=f"reserve gear {n + i + 1}: {r.reserve_power[i] / 1e3:.1f} kW",
            line=dict(color=_colour(n + i), width=2),
            marker=dict(symbol=["line-ew", "triangle-up"], size=9,
                        color=_colour(n + i))))
    layout = _layout(f"Power and reserve power (at {vr:.0f} km/h)",
                     "Vehicle speed [km/h]", "Power at the wheels [kW]",
                     x={"range": [0, float(r.road_speed[-1] / KPH)]})
    return _set_ranges(dict(data=traces, layout=layout))


def acceleration_figure(project, pinned=None) -> dict:
    """Speed against time of the full-throttle standing start (sec. 4.3.4)."""
    traces = []
    for proj, name, colour, dash in ((pinned, "pinned design", PINNED, "dash"),
                                     (project, "speed", _colour(0), "solid")):
        if proj is None or proj.performance is None:
            continue
        p = proj.performance.results
        traces.append(_line(p.time, p.speed / KPH, name, colour, dash, 2.0))
        if p.time_0_100 is not None:
            traces.append(dict(
                type="scatter", mode="markers", x=[p.time_0_100],
                y=[p.target_speed / KPH], marker=dict(size=8, color=colour),
                name=f"{p.target_speed / KPH:.0f} km/h in {p.time_0_100:.2f} s"))
    layout = _layout("Full-throttle standing start", "Time [s]", "Speed [km/h]")
    return _set_ranges(dict(data=traces, layout=layout))


#: The page's figures by name (the ``graph-<name>`` element of the page).
FIGURES = {"speed": speed_figure, "traction": traction_figure, "power": power_figure,
           "accel": acceleration_figure}


def _digest(obj) -> str:
    text = json.dumps(obj, sort_keys=True, separators=(",", ":"), default=str)
    return hashlib.blake2b(text.encode(), digest_size=8).hexdigest()


def fingerprint(figure: dict) -> dict:
    """Digests of a figure's parts: per trace its style and its x and y data,
    each layout key and its :func:`legend` (a few hundred bytes the page keeps
    beside the figure)."""
    return {
        "traces": [[_digest({k: v for k, v in t.items() if k not in ("x", "y")}),
                    _digest(t.get("x")), _digest(t.get("y"))] for t in figure["data"]],
        "layout": {k: _digest(v) for k, v in figure["layout"].items()},
        # per entry: its style, its name (names change alone, e.g. the top speed)
        "legend": [[_digest({k: v for k, v in it.items() if k != "name"}), it["name"]]
                   for it in legend(figure)],
    }


def changes(figure: dict, shown: dict | None):
    """What to send so that the page's figure (fingerprint `shown`) becomes `figure`.

    Parameters
    ----------
    figure : dict
        The new figure (``data``, ``layout``).
    shown : dict or None
        :func:`fingerprint` of the figure on the page; None: nothing shown yet.

    Returns
    -------
    ops : list of (tuple, object) or None
        ``(path, value)`` assignments (``("data", 3, "y")``, ``("layout",
        "title")``, ``("data",)``, …) that turn the shown figure into
        `figure`; an empty list if nothing changed; None if the whole figure
        must be sent.
    new : dict
        The fingerprint of `figure`.

    Examples
    --------
    >>> old = {"data": [{"x": [0, 1], "y": [0, 1]}], "layout": {"title": "a"}}
    >>> new = {"data": [{"x": [0, 1], "y": [0, 2]}], "layout": {"title": "a"}}
    >>> changes(new, fingerprint(old))[0]
    [(('data', 0, 'y'), [0, 2])]
    >>> changes(old, fingerprint(old))[0], changes(old, None)[0]
    ([], None)
    """
    new = fingerprint(figure)
    if not shown:
        return None, new
    ops = []
    if len(shown["traces"]) != len(new["traces"]):
        ops.append((("data",), figure["data"]))
    else:
        for i, (trace, was, now) in enumerate(zip(figure["data"], shown["traces"],
                                                  new["traces"], strict=True)):
            if was[0] != now[0]:
                ops.append((("data", i), trace))
                continue
            ops += [(("data", i, axis), trace[axis]) for axis, a, b in
                    (("x", was[1], now[1]), ("y", was[2], now[2])) if a != b]
    if set(shown["layout"]) != set(new["layout"]):
        ops.append((("layout",), figure["layout"]))
    else:
        ops += [(("layout", k), figure["layout"][k]) for k, h in new["layout"].items()
                if shown["layout"][k] != h]
    return ops, new
