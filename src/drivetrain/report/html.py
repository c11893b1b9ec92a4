"""A small, self-contained HTML report: sections of text, tables and figures.

Figures are embedded as base64 PNG, so the report is one file. Section builders
live in ``drivetrain.report.<topic>`` and return :class:`Section` objects;
:func:`render` joins them with the Jinja2 template.
"""

from __future__ import annotations

import base64
import html
import io
import math
import warnings
from dataclasses import dataclass, field

from jinja2 import Environment, PackageLoader, select_autoescape


def fmt(x, digits: int = 4) -> str:
    """Format a report cell: floats to `digits` significant figures, '—' for None/NaN."""
    if x is None or (isinstance(x, float) and not math.isfinite(x)):
        return "—"
    if isinstance(x, float):
        return f"{x:.{digits}g}"
    return str(x)


def _as_written(x) -> str:
    """An input value as in its file: ``true``, ``3981.5``, ``0.0007922``, text."""
    if isinstance(x, bool):
        return "true" if x else "false"
    if isinstance(x, float):
        return fmt(x, 10)
    if isinstance(x, dict):
        return ", ".join(f"{k} = {_as_written(v)}" for k, v in x.items())
    return str(x)


@dataclass
class Section:
    """One section of the report: a title and a list of HTML blocks."""

    title: str
    blocks: list[str] = field(default_factory=list)

    def text(self, paragraph: str) -> Section:
        """Append a paragraph of plain text (escaped)."""
        self.blocks.append(f"<p>{html.escape(paragraph)}</p>")
        return self

    def table(self, columns, rows, caption: str | None = None) -> Section:
        """Append a table; cells are converted with str() and escaped."""
        head = "".join(f"<th>{html.escape(str(c))}</th>" for c in columns)
        body = "".join(
            "<tr>" + "".join(f"<td>{html.escape(str(c))}</td>" for c in row) + "</tr>"
            for row in rows
        )
        cap = f"<caption>{html.escape(caption)}</caption>" if caption else ""
        self.blocks.append(
            f"<table>{cap}<thead><tr>{head}</tr></thead><tbody>{body}</tbody></table>"
        )
        return self

    def inputs(self, file_dict: dict) -> Section:
        """Append one key/value table per table of an input file (keys carry units).

        Values are shown as the file gives them (up to 10 significant figures,
        ``true``/``false`` as in TOML), not rounded like computed results.
        """
        for table, values in file_dict.items():
            rows = [
                (k, ", ".join(_as_written(x) for x in v) if isinstance(v, list)
                 else _as_written(v))
                for k, v in values.items()
            ]
            self.table(["key", "value"], rows, caption=f"[{table}]")
        return self

    def figure(self, fig, caption: str = "") -> Section:
        """Append a matplotlib figure as an embedded SVG (and close it if pyplot owns it).

        Vector graphics: sharp at any zoom in a report, about a third faster
        to render than a 100 dpi PNG and less than half its size."""
        buf = io.BytesIO()
        with warnings.catch_warnings():
            # a name from an input file in a title may hold characters the font
            # lacks (drawn as boxes; the report's text shows them): no warning
            warnings.filterwarnings("ignore", r"Glyph \d+ .* missing from font",
                                    UserWarning)
            fig.savefig(buf, format="svg", metadata={"Date": None})
        if getattr(fig, "number", None) is not None:  # created through pyplot
            import matplotlib.pyplot as plt

            plt.close(fig)
        data = base64.b64encode(buf.getvalue()).decode("ascii")
        self.blocks.append(
            f'<figure><img alt="{html.escape(caption)}" '
            f'src="data:image/svg+xml;base64,{data}"/>'
            f"<figcaption>{html.escape(caption)}</figcaption></figure>"
        )
        return self


_ENV = Environment(
    loader=PackageLoader("drivetrain.report", "templates"),
    autoescape=select_autoescape(["html"]),
)


def render(title: str, sections: list[Section], subtitle: str = "") -> str:
    """Render the whole report as one HTML string."""
    template = _ENV.get_template("report.html")
    return template.render(title=title, subtitle=subtitle, sections=sections)
