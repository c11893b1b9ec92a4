"""File schemas: the unit-suffixed keys of the input files → SI components.

One parser per file kind, shared by the file readers of :mod:`drivetrain.io`
(a user's files) and by :mod:`drivetrain.library` (the shipped reference data):

* :mod:`drivetrain.schemas.vehicle` — design files (``[vehicle]``, ``[engine]`` or
  ``[motor]``, ``[road]``, ``[design]``, ``[gearbox]``);
* :mod:`drivetrain.schemas.clutch` — clutch files and their ``[plate]`` and
  ``[spring]`` tables;
* :mod:`drivetrain.schemas.train` — planetary-train files (``[train]``).

The package sits directly above :mod:`drivetrain.components` (it builds them)
and below :mod:`drivetrain.library`, the workflows and :mod:`drivetrain.io`;
it knows dicts, not files or paths, and it builds no workflow.
"""
