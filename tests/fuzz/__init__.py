"""Fuzz suite: seeded mutations of every example file, run through every command.

``generator`` makes the cases, ``runner`` runs one case in a forked child with
bounded memory and time, ``oracle`` classifies the outcome. ``test_fuzz.py``
runs a seeded sample in CI (``--fuzz-all`` for thousands), and
``python -m fuzz`` (from ``tests/``) runs a campaign and prints the classes.
"""
