"""Report sections of ``drivetrain validate``: scores, worst cars, assumptions, plots.

Formatting only: every number comes from the
:class:`~drivetrain.workflows.validation.ValidationResult`.
"""

from __future__ import annotations

from drivetrain.report.html import Section, fmt


def _pct(x):
    return "—" if x is None else f"{x:+.1f}" if x < 0 else f"{x:.1f}"


def score_rows(result):
    """One row per split: cars, model MAPE and bias, power law MAPE, top speed."""
    agg = result.aggregate
    out = []
    groups = [("all", "all", agg["all"])]
    for split in ("transmission", "kind", "drive", "fuel"):
        groups += [(split, name, block) for name, block in agg[split].items()]
    for split, name, b in groups:
        t, p, v = b["time_0_100"], b["power_law"], b["top_speed"]
        out.append((split, name, b["cars"], fmt(t["mape_pct"], 3),
                    fmt(t["bias_pct"], 3), fmt(p["mape_pct"], 3),
                    f"{v['n']}", fmt(v["mape_pct"], 3), fmt(v["bias_pct"], 3)))
    return out


SCORE_COLUMNS = ["split", "group", "cars", "0–100 MAPE %", "0–100 bias %",
                 "power law MAPE %", "top speed n", "top speed MAPE %",
                 "top speed bias %"]


def car_rows(result):
    """One row per car for the per-car table."""
    return [(r["id"], r["name"], r["published_0_100_s"],
             fmt(r["predicted_0_100_s"], 3), _pct(r["error_0_100_pct"]),
             fmt(r["error_bar_0_100_s"], 2), fmt(r["power_law_0_100_s"], 3),
             fmt(r["published_top_speed_kph"], 4),
             fmt(r["predicted_top_speed_kph"], 4)
             + (" (unmarked limit, by rule)" if r.get("top_speed_unmarked_limit")
                else " (limit)" if r["top_speed_limited"] else ""),
             "stand-in" if r["stand_in"] else "")
            for r in result.rows]


def target_rows(result):
    """One row per target of issue 16: split, group, quantity, target, value, met."""
    return [(t["split"], t["group"], t["quantity"], t["target"], fmt(t["value"], 3),
             "—" if t["met"] is None else "yes" if t["met"] else "no")
            for t in result.targets]


TARGET_COLUMNS = ["split", "group", "quantity", "target", "reached", "met"]


CAR_COLUMNS = ["id", "car", "0–100 published s", "predicted s", "error %",
               "± s", "power law s", "top published km/h", "predicted km/h", "flag"]


def validation_sections(result) -> list[Section]:
    """The report sections of a validation."""
    from drivetrain.plotting.validation import (
        plot_error_histogram,
        plot_predicted_vs_published,
    )

    pl = result.power_law
    s1 = Section("Scores")
    s1.text(f"Table: {result.source}. {len(result.rows)} cars, "
            f"{len(result.skipped)} rows skipped.")
    s1.table(SCORE_COLUMNS, score_rows(result),
             caption="Mean absolute percentage error (MAPE) and bias of the "
                     "model and of the power law")
    s1.text(f"Power law fitted to these rows: t = {pl['a']:.3f}·(m/P)^{pl['b']:.3f} "
            "(m test mass in kg, P peak power in kW).")
    for f in result.cross_validation["folds"]:
        top = f.get("model_top_speed_mape_pct")
        s1.text(f"Two-fold check, {f['test_rows']} held-out rows: model MAPE "
                f"{fmt(f['model_mape_pct'], 3)} %, power law fitted on the other "
                f"half {fmt(f['power_law_mape_pct'], 3)} %"
                + ("" if top is None else
                   f"; model top-speed MAPE {fmt(top, 3)} %") + ".")
    for note in result.notes:
        s1.text(note)
    met = sum(bool(t["met"]) for t in result.targets)
    s1.table(TARGET_COLUMNS, target_rows(result),
             caption=f"Validation targets (issue 16): {met} of {len(result.targets)} met")
    if result.chosen_on_table:
        s1.text("Chosen on the table (picked by trying them on these rows, so "
                "the scores are not out of sample for them): "
                + "; ".join(result.chosen_on_table) + ".")
    s1.figure(plot_predicted_vs_published(result, "0_100"),
              "0–100 km/h: predicted against published (error bar: Cd ±10 %, "
              "curve shape, shift time)")
    s1.figure(plot_predicted_vs_published(result, "top_speed"),
              "Top speed: predicted against published")
    s1.figure(plot_error_histogram(result), "0–100 km/h errors")
    s2 = Section("Worst ten (0–100 km/h)")
    s2.table(["id", "car", "error %", "likely reason"],
             [(w["id"], w["car"], _pct(w["error_0_100_pct"]), w["likely_reason"])
              for w in result.worst])
    s3 = Section("Assumptions")
    s3.blocks.append("<ul>" + "".join(
        f"<li>{_esc(a)}</li>" for a in result.assumptions) + "".join(
        f"<li>{_esc(c)} — <em>chosen on the table</em></li>"
        for c in result.chosen_on_table) + "</ul>")
    s4 = Section("Every car")
    s4.table(CAR_COLUMNS, car_rows(result))
    out = [s1, s2, s3, s4]
    if result.skipped:
        s5 = Section("Skipped rows")
        s5.blocks.append("<ul>" + "".join(f"<li>{_esc(m)}</li>"
                                          for m in result.skipped) + "</ul>")
        out.append(s5)
    return out


def _esc(text):
    import html

    return html.escape(str(text))
