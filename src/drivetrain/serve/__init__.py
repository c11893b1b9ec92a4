"""``drivetrain serve``: the interactive design page (optional extra ``drivetrain[serve]``).

A local web application built on Dash (Flask + plotly figures, callbacks in
pure Python, no hand-written JavaScript). The page edits a vehicle design
file as a form grouped like the TOML file, validates it through the file
reader's own schema (:mod:`drivetrain.schemas.vehicle`), runs the same
workflow as ``drivetrain design``
(:class:`~drivetrain.workflows.project.DesignProject`) and only formats its
results.

Modules
-------
form
    The form's fields (file keys, labels, units) and form values → the file's
    dict; the field an error message names. No Dash import.
model
    Form values → validated inputs → the design project (cached), the tables
    of the page, the TOML and HTML downloads. No Dash import.
figures
    plotly figures of a project result (speed, traction, power diagrams),
    with a pinned design overlaid; curves thinned for display and the parts
    of a figure that changed (sent to the page as a ``dash.Patch``).
app
    The Dash layout, its callbacks and the request guards of the server.

Nothing here is imported by ``import drivetrain``; Dash is imported only by
:mod:`drivetrain.serve.app`.
"""

from __future__ import annotations
