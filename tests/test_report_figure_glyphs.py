"""A report figure whose title holds characters the font lacks (a name from an
input file: 'ü∂ 日本 ☃') is embedded without a warning on standard error."""

import io
import warnings

import pytest

from drivetrain.report.html import Section

NAME = "ü∂ 日本 ☃"


def _figure():
    from matplotlib.figure import Figure

    fig = Figure()
    ax = fig.subplots()
    ax.plot([0, 1], [0, 1])
    ax.set_title(f"{NAME}: up and down shifts")
    return fig


def test_missing_glyphs_do_not_warn():
    with warnings.catch_warnings(record=True) as plain:
        warnings.simplefilter("always")
        _figure().savefig(io.BytesIO(), format="svg")
    if not any("missing from font" in str(w.message) for w in plain):
        pytest.skip("the font has these glyphs: nothing to silence")
    section = Section("t")
    with warnings.catch_warnings():
        warnings.simplefilter("error")
        section.figure(_figure(), caption=NAME)
    assert section.blocks and "data:image/svg+xml;base64," in section.blocks[-1]
    assert NAME in section.blocks[-1]  # the caption keeps the name


def test_other_figure_warnings_still_show():
    fig = _figure()
    real = fig.savefig

    def savefig(*args, **kwargs):
        warnings.warn("Glyph 26085 (x) missing from font(s) DejaVu Sans.", UserWarning,
                      stacklevel=2)
        warnings.warn("some other trouble while drawing", UserWarning, stacklevel=2)
        return real(*args, **kwargs)

    fig.savefig = savefig
    with warnings.catch_warnings(record=True) as caught:
        warnings.simplefilter("always")
        Section("t").figure(fig)
    shown = [str(w.message) for w in caught]
    assert "some other trouble while drawing" in shown
    assert not any("missing from font" in m for m in shown)
