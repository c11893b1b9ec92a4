"""Seeded mutations of the example files, with what each mutation must give.

Each :class:`Case` is one command run on one mutated copy of one example
file. A mutation is labelled ``invalid`` when the file it makes breaks a
documented rule (wrong type, NaN/inf, unknown key or enum value, a value
outside the per-key range of ``drivetrain/schemas/_limits.py``, conflicting keys,
bytes that are not UTF-8, …): the run must then exit 2. Every other mutation
is ``any``: exit 0 with plausible output, or exit 2 with a one-line error.

Case ``i`` of seed ``s`` depends on ``(s, i)`` only, so the CI sample (the
first few hundred) is a prefix of the full campaign.
"""

from __future__ import annotations

import copy
import importlib.util
import math
import random
import sys
from dataclasses import dataclass, field
from pathlib import Path

import tomli_w

ROOT = Path(__file__).resolve().parents[2]
EXAMPLES = ROOT / "examples"


def _load_limits():
    """The per-key limit table, loaded from this worktree's source by path.

    Loading by path lets a campaign label cases with the same table when it
    runs against an older checkout of the package that has no table yet.
    """
    path = ROOT / "src" / "drivetrain" / "schemas" / "_limits.py"
    spec = importlib.util.spec_from_file_location("_fuzz_limits", path)
    mod = importlib.util.module_from_spec(spec)
    sys.modules.setdefault("_fuzz_limits", mod)
    spec.loader.exec_module(mod)
    return mod.LIMITS


LIMITS = _load_limits()

#: kind → (example glob, command templates); ``{f}`` is the file, ``{o}`` a report.
KINDS = {
    "vehicle": ("vehicle_*.toml", [
        ["design", "{f}", "-o", "{o}"],
        ["design", "{f}", "--json", "--no-report"],
        ["design", "{f}", "--no-report"],
        ["simulate", "accel", "{f}"],
        ["simulate", "accel", "{f}", "--json"],
        ["simulate", "accel", "{f}", "--transmission", "automatic", "--json"],
        ["simulate", "accel", "{f}", "--transmission", "cvt", "--json"],
    ]),
    "box": ("box_*.toml", [["gears", "{f}"], ["gears", "{f}", "--json"]]),
    "train": ("train_*.toml", [
        ["planetary", "{f}"], ["planetary", "{f}", "--json"],
        ["planetary", "{f}", "--all-pairs"],
    ]),
    "clutch": ("clutch_*.toml", [
        ["clutch", "{f}", "-o", "{o}"], ["clutch", "{f}", "--json"], ["clutch", "{f}"],
    ]),
    "schedule": ("schedule_*.toml", [
        ["schedule", "{f}"], ["schedule", "{f}", "--json"],
        ["schedule", "{f}", "-o", "{o}"],
    ]),
    "converter": ("converter_*.toml", [
        ["converter", "{f}", "-o", "{o}"], ["converter", "{f}", "--json"],
        ["converter", "{f}"],
    ]),
    "cvt": ("cvt_*.toml", [
        ["cvt", "{f}", "-o", "{o}"], ["cvt", "{f}", "--json"], ["cvt", "{f}"],
        ["simulate", "accel", "--transmission", "cvt", "--cvt", "{f}", "--json"],
    ]),
    "launch": ("launch_*.toml", [
        ["simulate", "launch", "{f}", "-o", "{o}"],
        ["simulate", "launch", "{f}", "--json", "--no-history"],
        ["simulate", "launch", "{f}"],
    ]),
    # CSV kinds (make_csv_case): a user cycle and a fuel map
    "cycle": ("cycle_*.csv", [
        ["cycle", "--cycle", "{f}"], ["cycle", "--cycle", "{f}", "--json"],
        ["cycle", "--cycle", "{f}", "--shift", "optimal", "--json"],
    ]),
    "fuel_map": ("fuel_map_*.csv", [
        ["cycle", "--fuel-map", "{f}", "--json"], ["cycle", "--fuel-map", "{f}"],
    ]),
    "synchronizer": ("synchronizer_*.toml", [
        ["synchronizer", "{f}", "-o", "{o}"], ["synchronizer", "{f}", "--json"],
        ["synchronizer", "{f}"],
    ]),
    "shift": ("shift_*.toml", [
        ["simulate", "shift", "{f}", "-o", "{o}"],
        ["simulate", "shift", "{f}", "--json", "--no-history"],
        ["simulate", "shift", "{f}"],
    ]),
}

#: kinds whose examples are CSV files, mutated row by row
CSV_KINDS = {"cycle", "fuel_map"}

#: Commands that build an HTML report (slow): only every few cases use them.
REPORT_FLAG = "-o"

#: String keys that are free text (any value is valid).
FREE_TEXT = {"name", "description", "gear"}
#: String keys naming planetary members: a new name makes a new member.
MEMBER_DEFS = {"sun", "ring", "carrier"}
#: Lists that must not be empty.
NON_EMPTY = {
    "gear_ratios", "modules_mm", "torque_polynomial_rpm", "torque_table_speed_rpm",
    "torque_table_Nm", "relative_low_speeds", "sets", "engaged", "members",
    "efficiencies", "gear_inertias_kg_m2",
    "speed_ratio", "torque_ratio", "capacity_factor_rad_s_per_sqrtNm",
    "pump_torque_at_reference_speed_Nm",
}
#: Keys whose values are names of other things in the file (a typo is an error).
REFERENCES = {"members", "engaged", "input_member", "output_member", "fixed", "shafts"}

#: kind → (table, key, value) additions that conflict with, or are ignored by,
#: what the example files already say.
CONFLICTS = {
    "vehicle": [
        ("vehicle", "drag_coefficient", 0.3),
        ("vehicle", "frontal_area_m2", 2.2),
        ("vehicle", "aerodynamic_coefficient_kg_per_m", 0.4),
        ("vehicle", "cg_height_m", 0.5),
        ("vehicle", "cg_height_ratio", 0.25),
        ("road", "grade_percent", 5.0),
        ("road", "slope_deg", 2.0),
        ("design", "target_top_speed_kph", 150.0),
        ("engine", "torque_polynomial_rpm", [-4.45e-6, 0.0317, 55.24]),
        ("engine", "torque_table_Nm", [100.0, 120.0]),
        ("motor", "max_torque_Nm", 200.0),
    ],
    "launch": [
        ("clutch", "pedal_travel_m", 0.13),
        ("clutch", "release_time_s", 1.0),
        ("launch", "engine_torque_Nm", 60.0),
        ("vehicle", "cg_height_m", 0.5),
    ],
    "clutch": [
        ("spring", "set_load_kgf", 400.0),
        ("spring", "force_factor", 1.2),
    ],
    "box": [("box", "max_centre_distance_mm", 10.0)],
    "converter": [("converter", "pump_torque_at_reference_speed_Nm", [100.0, 50.0])],
    "train": [],
    "schedule": [],
    "synchronizer": [],
    "shift": [],
}

ODD_NAMES = [
    "[/x]", "[bold red]x[/]", "x" * 3000, "ü∂ 日本 ☃", "tab\there", "line\nbreak", "",
    "[link=file:///etc]y[/link]", "\\[escaped]", "<script>alert(1)</script>",
]
ODD_FILENAMES = ["my car [x].toml", "ü ☃.toml", "[red]car.toml", "a b.toml", "x.TOML"]


@dataclass
class Case:
    """One fuzz case: a mutated file and the command that reads it."""

    index: int
    seed: int
    kind: str
    example: str
    argv: list[str]
    filename: str
    content: bytes
    mutations: list[str] = field(default_factory=list)
    expect: str = "any"  # 'invalid' or 'any'
    keys: list[str] = field(default_factory=list)  # keys an error should name

    @property
    def id(self) -> str:
        """A short test id: ``s0-i17-vehicle-design``."""
        cmd = "-".join(a for a in self.argv[:2] if not a.startswith(("{", "-")))
        return f"s{self.seed}-i{self.index}-{self.kind}-{cmd}"

    def describe(self) -> str:
        """One line: example, command and mutations."""
        return (f"{self.id}: {self.example} | {' '.join(self.argv)} | "
                f"{'; '.join(self.mutations)} | expect {self.expect}")


def example_files() -> dict[str, list[Path]]:
    """kind → its example files (the vehicle kind adds the built-in default)."""
    out = {k: sorted(EXAMPLES.glob(g)) for k, (g, _) in KINDS.items()}
    out["vehicle"].append(ROOT / "src" / "drivetrain" / "library" / "vehicles"
                          / "example_4_3_1.toml")
    return out


# -- walking a parsed file ------------------------------------------------------------
def _leaves(data, path=()):
    """Every (path, value) below `data`: table keys, list elements and lists."""
    if isinstance(data, dict):
        for k, v in data.items():
            yield from _leaves(v, (*path, k))
        return
    if isinstance(data, list):
        if path:
            yield path, data
        for i, v in enumerate(data):
            yield from _leaves(v, (*path, i))
        return
    yield path, data


def _tables(data, path=()):
    """Every (path, table) of `data` (the top level included)."""
    if isinstance(data, dict):
        yield path, data
        for k, v in data.items():
            yield from _tables(v, (*path, k))
    elif isinstance(data, list):
        for i, v in enumerate(data):
            yield from _tables(v, (*path, i))


def _get(data, path):
    for p in path:
        data = data[p]
    return data


def _set(data, path, value):
    _get(data, path[:-1])[path[-1]] = value


def limit_key(path) -> str:
    """The :data:`LIMITS` key of a leaf path: names only, no list indices."""
    names = [p for p in path if isinstance(p, str)]
    return ".".join(names)


def _leaf_name(path) -> str:
    names = [p for p in path if isinstance(p, str)]
    return names[-1] if names else ""


def _is_num(x) -> bool:
    return isinstance(x, (int, float)) and not isinstance(x, bool)


def _range_label(path, value) -> str:
    """'invalid' if `value` breaks the documented range of its key, else 'any'."""
    if isinstance(value, float) and not math.isfinite(value):
        return "invalid"
    lim = LIMITS.get(limit_key(path))
    if lim is None or not _is_num(value):
        return "any"
    return "any" if lim.contains(float(value)) else "invalid"


def _in_range_value(rng, path, value):
    """A random value inside the documented range of the key (log-uniform-ish)."""
    lim = LIMITS.get(limit_key(path))
    if lim is None or not (math.isfinite(lim.low) and math.isfinite(lim.high)):
        return value * rng.choice([0.5, 0.9, 1.1, 2.0])
    lo, hi = lim.low, lim.high
    if rng.random() < 0.3:  # the ends themselves, or just inside
        x = rng.choice([lo, hi])
        if (x == lo and lim.low_open) or (x == hi and lim.high_open):
            x = lo + (hi - lo) * 1e-6 if x == lo else hi - (hi - lo) * 1e-6
    elif lo > 0:
        x = math.exp(rng.uniform(math.log(lo), math.log(hi)))
    else:
        x = rng.uniform(lo, hi)
    if isinstance(value, int):
        x = round(x)
        if not lim.contains(x):
            x = math.ceil(lo) if lim.contains(math.ceil(lo)) else int(hi)
    return x


# -- mutation operators ---------------------------------------------------------------
# Each takes (rng, data, kind) and returns (description, expectation, keys) or
# None when it does not apply; it edits `data` in place.
def _op_number(rng, data, kind):
    leaves = [(p, v) for p, v in _leaves(data) if _is_num(v)]
    if not leaves:
        return None
    path, v = rng.choice(leaves)
    choice = rng.random()
    if choice < 0.35:
        new = _in_range_value(rng, path, v)
    elif choice < 0.45:
        new = rng.choice([math.nan, math.inf, -math.inf])
    elif choice < 0.6:
        new = -v if v else -1
    elif choice < 0.7:
        new = 0 if isinstance(v, int) else 0.0
    elif choice < 0.85:
        new = v * rng.choice([10, 100, 1e3, 1e6, 0.1, 1e-3, 1e-6])
        if isinstance(v, int):
            new = int(new) if abs(new) < 1e15 else float(new)
    else:
        new = rng.choice([1e308, -1e308, 1e-300, 1e6, 1e5, -1.0, 1e100, 5, 55, 1000,
                          100_000, 30, 2**63 - 1])
        if isinstance(v, float):
            new = float(new)
    _set(data, path, new)
    label = _range_label(path, new)
    if isinstance(v, int) and isinstance(new, float) and path and \
            limit_key(path).split(".")[-1] in INT_KEYS:
        label = "invalid"
    return f"{_fmt_path(path)} = {new!r} (was {v!r})", label, [_leaf_name(path)], path


#: Integer keys (a float there is a type error).
INT_KEYS = {"number_of_gears", "friction_faces", "points", "min_teeth", "max_teeth",
            "max_candidates", "sun_teeth", "ring_teeth", "planet_teeth"}


def _op_type(rng, data, kind):
    leaves = [(p, v) for p, v in _leaves(data) if not isinstance(v, (dict, list))]
    if not leaves:
        return None
    path, v = rng.choice(leaves)
    if isinstance(v, str):
        new = rng.choice([1, 2.5, True, [1, 2], {"a": 1}])
    elif isinstance(v, bool):
        new = rng.choice([1, "true", "yes"])
    elif isinstance(v, int) and _leaf_name(path) in INT_KEYS:
        new = rng.choice(["abc", "5", True, float(v) + 0.5, [v], {"v": v}])
    elif isinstance(v, int):  # an int written for a float key: floats are fine
        new = rng.choice(["abc", "5", True, [v], {"v": v}])
    else:
        new = rng.choice(["abc", "1.5", True, [v, v], {"v": v}])
    _set(data, path, new)
    return (f"{_fmt_path(path)} = {new!r} (type, was {v!r})", "invalid",
            [_leaf_name(path)], path)


def _op_string(rng, data, kind):
    leaves = [(p, v) for p, v in _leaves(data) if isinstance(v, str)]
    if not leaves:
        return None
    path, v = rng.choice(leaves)
    name = _leaf_name(path)
    if name in FREE_TEXT:
        new = rng.choice(ODD_NAMES)
        label = "any"
    elif name in MEMBER_DEFS:
        new = rng.choice(["Zq", v + "x", "[/x]", v])
        label = "any"
    elif name in REFERENCES:
        new = rng.choice(["Zq", v + "x", v.upper() + "_", ""])
        label = "invalid" if new != v else "any"
    else:  # an enumerated choice
        new = rng.choice(["bogus", v.upper(), v + " ", "", v[:-1]])
        label = "invalid" if new != v else "any"
    _set(data, path, new)
    return f"{_fmt_path(path)} = {new[:40]!r} (was {v[:40]!r})", label, [name], path


def _op_list(rng, data, kind):
    leaves = [(p, v) for p, v in _leaves(data) if isinstance(v, list) and p]
    if not leaves:
        return None
    path, v = rng.choice(leaves)
    name = _leaf_name(path)
    choice = rng.random()
    label = "any"
    if choice < 0.3:
        new = []
        if name in NON_EMPTY:
            label = "invalid"
        desc = "emptied"
    elif choice < 0.5 and v:
        new = copy.deepcopy(v)
        del new[rng.randrange(len(new))]
        desc = "one element dropped"
        if not new and name in NON_EMPTY:
            label = "invalid"
    elif choice < 0.7 and v:
        new = copy.deepcopy(v)
        i = rng.randrange(len(new))
        new.insert(i, copy.deepcopy(new[i]))
        desc = "one element duplicated"
        if isinstance(new[0], dict) or name in ("members", "engaged"):
            label = "invalid"  # duplicate sets/elements/gears, or a member twice
    elif choice < 0.8 and v:
        new = list(reversed(v))
        desc = "reversed"
    elif choice < 0.9 and v and not isinstance(v[0], (dict, list)):
        new = (v * (10_000 // max(len(v), 1) + 1))[:10_000]
        desc = "repeated to 10000 elements"
    else:
        new = [*copy.deepcopy(v), copy.deepcopy(v[-1]) if v else 1.0]
        desc = "last element appended again"
        if v and isinstance(v[0], dict):
            label = "invalid"
    _set(data, path, new)
    return f"{_fmt_path(path)}: {desc}", label, [name], path


def _op_delete(rng, data, kind):
    leaves = [(p, v) for p, v in _leaves(data) if p and not isinstance(p[-1], int)]
    tables = [(p, t) for p, t in _tables(data) if p and not isinstance(p[-1], int)]
    if rng.random() < 0.8 and leaves:
        path, _ = rng.choice(leaves)
        del _get(data, path[:-1])[path[-1]]
        return f"{_fmt_path(path)} deleted", "any", [_leaf_name(path)], path
    if tables:
        path, _ = rng.choice(tables)
        del _get(data, path[:-1])[path[-1]]
        return f"table {_fmt_path(path)} deleted", "any", [_leaf_name(path)], path
    return None


def _op_unknown_key(rng, data, kind):
    tables = [(p, t) for p, t in _tables(data)]
    path, table = rng.choice(tables)
    keys = [k for k, v in table.items() if not isinstance(v, (dict, list))]
    if keys and rng.random() < 0.6:
        k = rng.choice(keys)
        typo = rng.choice([k + "s", k.replace("_", "", 1), k.upper(), k[:-1],
                           _swap_unit(k)])
        if typo == k or typo in table:
            typo = k + "_x"
        table[typo] = table.pop(k)
        return (f"{_fmt_path((*path, k))} renamed {typo!r}", "invalid", [typo],
                (*path, typo))
    if not path:
        table["extra_table"] = {"x": 1}
        return ("unknown table [extra_table]", "invalid", ["extra_table"],
                ("extra_table",))
    table["colour"] = "red"
    return f"{_fmt_path(path)}.colour added", "invalid", ["colour"], (*path, "colour")


def _swap_unit(key):
    for a, b in (("_kg", "_g"), ("_mm", "_m"), ("_m", "_mm"), ("_deg", "_rad"),
                 ("_rpm", "_rad_per_s"), ("_kph", "_mps"), ("_s", "_ms"),
                 ("_Nm", "_kNm"), ("_kPa", "_Pa"), ("_percent", "_fraction")):
        if key.endswith(a):
            return key[: -len(a)] + b
    return key + "_si"


def _op_conflict(rng, data, kind):
    # a table an earlier mutation replaced by a scalar takes no key
    options = [c for c in CONFLICTS.get(kind, []) if isinstance(data.get(c[0]), dict)]
    # only a real conflict: the table exists and the key is not already there
    options = [c for c in options if c[1] not in data[c[0]]
               and _conflicts(data, kind, c)]
    if not options:
        return None
    table, key, value = rng.choice(options)
    data[table][key] = copy.deepcopy(value)
    return (f"{table}.{key} = {value!r} added (conflict)", "invalid", [key],
            (table, key))


def _conflicts(data, kind, c):
    """Whether adding `c` makes a conflicting or ignored key in `data`."""
    table, key, _ = c
    t = data[table]
    if kind == "vehicle" and table == "vehicle":
        if key in ("drag_coefficient", "frontal_area_m2"):
            return "aerodynamic_coefficient_kg_per_m" in t
        if key == "aerodynamic_coefficient_kg_per_m":
            return "drag_coefficient" in t or "frontal_area_m2" in t
        if key == "cg_height_m":
            return "cg_height_ratio" in t
        if key == "cg_height_ratio":
            return "cg_height_m" in t
    if table == "road":
        return ("slope_deg" if key == "grade_percent" else "grade_percent") in t
    if table == "design" and key == "target_top_speed_kph":
        return t.get("top_gear", "max_speed") != "target_speed"
    if table == "engine" and key == "torque_polynomial_rpm":
        return "torque_table_Nm" in t
    if table == "engine" and key == "torque_table_Nm":
        return "torque_polynomial_rpm" in t
    if table == "motor":
        return "engine" in data
    if kind == "launch":
        if table == "clutch" and key == "pedal_travel_m":
            return t.get("release", "uniform") == "uniform"
        if table == "clutch" and key == "release_time_s":
            return t.get("release") == "pedal"
        if table == "launch" and key == "engine_torque_Nm":
            return "engine" in data
        if table == "vehicle" and key == "cg_height_m":
            return "cg_height_ratio" in t
    if kind == "clutch" and table == "spring":
        other = "force_factor" if key == "set_load_kgf" else "set_load_kgf"
        return other in t
    if kind == "box" and key == "max_centre_distance_mm":
        return t.get("min_centre_distance_mm", 0) > 10.0
    return False


# -- cross-key rules ----------------------------------------------------------------
# Rules no single key's range states: ``_op_rule`` breaks one on purpose and
# ``_rule_broken`` re-checks it once all mutations are in (a later edit may undo it).
def _sync_numbers(data):
    """(μ, R_m, α, cones, μc, R_c) of a synchronizer file, or None if not numeric."""
    t = data.get("synchronizer")
    if not isinstance(t, dict):
        return None
    defaults = {"friction_coefficient": 0.1, "mean_cone_radius_mm": 32.0,
                "cone_angle_deg": 6.5, "cones": 1, "chamfer_friction_coefficient": 0.1,
                "chamfer_radius_mm": 36.0}
    vals = [t.get(k, d) for k, d in defaults.items()]
    if not all(_is_num(v) and math.isfinite(v) for v in vals):
        return None
    return vals


def _sync_margin(data, beta_deg):
    """Blocking margin T_c/T_i of the file's synchronizer at chamfer angle β.

    T_c = n μ F R_m / sin α and T_i = F R_c (1 - μc tan β)/(μc + tan β), as
    drivetrain.synchronizer.blocking_margin; None where it is undefined.
    """
    vals = _sync_numbers(data)
    if vals is None:
        return None
    mu, r_m, alpha, cones, mu_c, r_c = vals
    if not (0 < alpha < 90 and 0 < beta_deg < 90 and r_c > 0 and mu > 0):
        return None
    tb = math.tan(math.radians(beta_deg))
    if mu_c * tb >= 1.0:
        return math.inf
    t_c = cones * mu * r_m / math.sin(math.radians(alpha))
    return t_c * (mu_c + tb) / (r_c * (1.0 - mu_c * tb))


def _amt_rule(rng, amt):
    """Break a rule of an AMT shift file: a negative actuator delay, a rate <= 0, or
    neutral + free travel that leaves no dog-teeth travel."""
    choice = rng.choice(["delay", "rate", "travel"])
    if choice == "travel":
        nt = amt.get("neutral_travel", 0.4)
        if not _is_num(nt) or not 0 < nt < 1:
            return None
        new = round(1.0 - nt + rng.choice([0.0, 0.05, 0.3]), 6)
        if not 0 < new < 1 or nt + new < 1:
            return None
        amt["free_travel"] = new
        return (f"amt.free_travel = {new!r} (neutral + free travel >= 1) (rule)", "invalid",
                ["free_travel"], ("amt", "free_travel"))
    act = rng.choice(["clutch", "select", "engage"])
    table = amt.setdefault(act, {})
    if not isinstance(table, dict):
        return None
    if choice == "delay":
        key, new, why = "dead_time_s", -rng.choice([0.001, 0.01, 1.0]), "negative delay"
    else:
        key, new, why = "rate_limit_per_s", rng.choice([0.0, -1.0, -8.0]), "rate <= 0"
    table[key] = new
    return (f"amt.{act}.{key} = {new!r} ({why})", "invalid", [key], ("amt", act, key))


def _shift_rule(rng, data):
    """Break a cross-key rule of a shift file: a negative phase, a negative clamp
    force, a pre-selected gear on the active shaft; of an AMT file, see _amt_rule."""
    tr, clamp = data.get("transmission"), data.get("clamp")
    if isinstance(tr, dict) and tr.get("kind") == "amt" and isinstance(data.get("amt"),
                                                                       dict):
        return _amt_rule(rng, data["amt"])
    if not isinstance(tr, dict) or not isinstance(clamp, dict):
        return None
    frm, to = tr.get("from_gear", 1), tr.get("to_gear", 2)
    if not (isinstance(frm, int) and isinstance(to, int)) or isinstance(frm, bool):
        return None
    choice = rng.choice(["phase", "force", "shaft"])
    if choice == "shaft" and tr.get("kind", "dct") == "dct":
        new = frm + 2 if frm + 2 <= 5 else frm - 2
        tr["to_gear"] = new
        return (f"transmission.to_gear = {new!r} (on the active shaft) (rule)", "invalid",
                ["to_gear"], ("transmission", "to_gear"))
    if choice == "phase" and to > frm:
        start, ramp = clamp.get("start_s", 0.1), clamp.get("ramp_s", 0.15)
        if not (_is_num(start) and _is_num(ramp)):
            return None
        new = min(start + ramp + rng.choice([0.01, 0.1, 1.0]), 10.0)
        if not new > start + ramp:
            return None
        clamp["overlap_s"] = new
        return (f"clamp.overlap_s = {new!r} (> start_s + ramp_s: negative phase) (rule)",
                "invalid", ["overlap_s"], ("clamp", "overlap_s"))
    key = rng.choice(["off_hold_N", "on_hold_N"])
    new = -rng.choice([1.0, 100.0, 3000.0])
    clamp[key] = new
    return (f"clamp.{key} = {new!r} (clamp force below zero)", "invalid", [key],
            ("clamp", key))


def _shift_rule_broken(data, desc) -> bool:
    tr, clamp = data.get("transmission"), data.get("clamp")
    if desc.startswith("amt.free_travel"):
        amt = data.get("amt")
        if not (isinstance(tr, dict) and tr.get("kind") == "amt" and isinstance(amt, dict)):
            return False
        nt, ft = amt.get("neutral_travel", 0.4), amt.get("free_travel", 0.2)
        return _is_num(nt) and _is_num(ft) and nt + ft >= 1
    if not isinstance(tr, dict) or not isinstance(clamp, dict):
        return False
    if "active shaft" in desc:
        a, b = tr.get("from_gear", 1), tr.get("to_gear", 2)
        return (tr.get("kind", "dct") == "dct" and isinstance(a, int) and isinstance(b, int)
                and a != b and a % 2 == b % 2)
    start, ramp, ov = (clamp.get("start_s", 0.1), clamp.get("ramp_s", 0.15),
                       clamp.get("overlap_s"))
    return (all(_is_num(v) for v in (start, ramp, ov)) and ov > start + ramp
            and tr.get("to_gear", 2) > tr.get("from_gear", 1))


def _op_rule(rng, data, kind):
    """Break a cross-key rule of the synchronizer (cone angle, blocking chamfer)
    or of a shift file."""
    if kind == "shift":
        return _shift_rule(rng, data)
    if kind != "synchronizer" or not isinstance(data.get("synchronizer"), dict):
        return None
    t = data["synchronizer"]
    vals = _sync_numbers(data)
    choice = rng.choice(["cone", "never", "self"])
    if choice == "cone" or vals is None:
        new = rng.choice([0.0, 90.0, 95.0, -6.5, 180.0, 360.0])
        t["cone_angle_deg"] = new
        return (f"synchronizer.cone_angle_deg = {new!r} (outside (0, 90) °)", "invalid",
                ["cone_angle_deg"], ("synchronizer", "cone_angle_deg"))
    mu_c = vals[4]
    if choice == "self" and mu_c > 0:
        lock = math.degrees(math.atan(1.0 / mu_c))
        new = rng.uniform(lock, 90.0)
        new = min(max(new, lock + 1e-6), 90.0 - 1e-6)
        if not lock < new < 90:
            return None
        t["chamfer_angle_deg"] = new
        return (f"synchronizer.chamfer_angle_deg = {new!r} (self-locking: μc tan β ≥ 1)"
                " (rule)", "invalid", ["chamfer_angle_deg"],
                ("synchronizer", "chamfer_angle_deg"))
    # never blocks: the margin grows with β, so a small enough β indexes too early
    for new in (30.0, 20.0, 10.0, 5.0, 2.0, 1.0, 0.5):
        margin = _sync_margin(data, new)
        if margin is not None and margin < 0.95:
            t["chamfer_angle_deg"] = new
            return (f"synchronizer.chamfer_angle_deg = {new!r} (never blocks: margin "
                    f"{margin:.2f} ≤ 1) (rule)", "invalid", ["chamfer_angle_deg"],
                    ("synchronizer", "chamfer_angle_deg"))
    return None


def _rule_broken(data, kind, desc) -> bool:
    """Whether the rule that `desc` broke is still broken in the final `data`."""
    if kind == "shift":
        return _shift_rule_broken(data, desc)
    t = data.get("synchronizer")
    beta = t.get("chamfer_angle_deg", 60.0) if isinstance(t, dict) else None
    if not _is_num(beta):
        return False
    margin = _sync_margin(data, beta)
    if margin is None:
        return False
    return margin == math.inf if "self-locking" in desc else margin <= 1.0


def _fmt_path(path) -> str:
    out = ""
    for p in path:
        out += f"[{p}]" if isinstance(p, int) else (f".{p}" if out else p)
    return out or "<root>"


DICT_OPS = [
    (_op_number, 34), (_op_type, 8), (_op_string, 10), (_op_list, 10),
    (_op_delete, 10), (_op_unknown_key, 8), (_op_conflict, 6), (_op_rule, 4),
]


# -- raw (byte-level) operators ----------------------------------------------------------
def _raw_truncate(rng, content):
    cut = rng.randrange(0, max(len(content), 1))
    return content[:cut], f"truncated at byte {cut}", "any"


def _raw_bad_utf8(rng, content):
    pos = rng.randrange(0, max(len(content), 1))
    junk = rng.choice([b"\xff", b"\xc3\x28", b"\x80\x81", b"\xe2\x82", b"\xfe\xfe"])
    return content[:pos] + junk + content[pos:], f"{junk!r} at byte {pos}", "invalid"


def _raw_binary(rng, content):
    n = rng.randrange(1, 4000)
    blob = bytes(rng.randrange(256) for _ in range(n))
    if b"\xff" not in blob:
        blob += b"\xff"
    return blob, f"{n} random bytes", "invalid"


def _raw_empty(rng, content):
    return b"", "empty file", "invalid"


def _raw_nul(rng, content):
    pos = rng.randrange(0, max(len(content), 1))
    return content[:pos] + b"\x00" + content[pos:], f"NUL at byte {pos}", "invalid"


def _raw_dup_table(rng, content):
    text = content.decode("utf-8")
    heads = [ln for ln in text.splitlines() if ln.startswith("[") and
             not ln.startswith("[[")]
    if not heads:
        return None
    h = rng.choice(heads)
    return (text + f"\n{h}\nx = 1\n").encode(), f"table {h} repeated", "invalid"


def _raw_crlf_bom(rng, content):
    if rng.random() < 0.5:
        return content.replace(b"\n", b"\r\n"), "CRLF line ends", "any"
    return b"\xef\xbb\xbf" + content, "UTF-8 byte-order mark", "any"


RAW_OPS = [(_raw_truncate, 4), (_raw_bad_utf8, 5), (_raw_binary, 2), (_raw_empty, 1),
           (_raw_nul, 2), (_raw_dup_table, 3), (_raw_crlf_bom, 2)]


def _weighted(rng, ops):
    total = sum(w for _, w in ops)
    x = rng.uniform(0, total)
    for op, w in ops:
        x -= w
        if x <= 0:
            return op
    return ops[-1][0]


def make_case(seed: int, index: int, report_every: int = 4) -> Case:
    """Case `index` of campaign `seed` (deterministic)."""
    rng = random.Random(f"drivetrain-fuzz-{seed}-{index}")
    files = example_files()
    kind = rng.choice(sorted(files))
    path = rng.choice(files[kind])
    commands = KINDS[kind][1]
    if kind in CSV_KINDS:
        return make_csv_case(rng, seed, index, kind, path, commands)
    with_report = [c for c in commands if REPORT_FLAG in c]
    without = [c for c in commands if REPORT_FLAG not in c]
    if with_report and rng.randrange(report_every) == 0:
        argv = list(rng.choice(with_report))
    else:
        argv = list(rng.choice(without))
    original = path.read_bytes()
    import tomllib

    data = tomllib.loads(original.decode("utf-8"))
    pristine = copy.deepcopy(data)
    mutations, labels, keys, paths = [], [], [], []
    n_ops = rng.choice([1, 1, 1, 1, 2, 2, 3])
    for _ in range(n_ops):
        for _attempt in range(10):
            op = _weighted(rng, DICT_OPS)
            got = op(rng, data, kind)
            if got is not None:
                desc, label, k, op_path = got
                # a later edit at or above an earlier one may undo it, and a
                # deletion in a table may remove what an added key conflicted with
                for j, earlier in enumerate(paths):
                    if tuple(earlier[: len(op_path)]) == tuple(op_path) or (
                        desc.endswith("deleted") and "(conflict)" in mutations[j]
                        and tuple(earlier[:1]) == tuple(op_path[:1])
                    ):
                        labels[j] = "any"
                mutations.append(desc)
                labels.append(label)
                keys += k
                paths.append(op_path)
                break
    for j, p in enumerate(paths):  # edits that end where they started change nothing
        try:
            if _get(data, p) == _get(pristine, p):
                labels[j] = "any"
        except (KeyError, IndexError, TypeError):
            pass
    for j, desc in enumerate(mutations):  # a cross-key rule a later edit may undo
        if desc.endswith("(rule)") and not _rule_broken(data, kind, desc):
            labels[j] = "any"
    content = _dumps(data)
    if rng.random() < 0.12:
        got = None
        for _attempt in range(5):
            got = _weighted(rng, RAW_OPS)(rng, content)
            if got is not None:
                break
        if got is not None:
            content, desc, label = got
            mutations.append(desc)
            if label == "invalid":
                labels.append("invalid")
            elif desc.startswith("truncated"):
                labels = ["any"]  # the cut may remove the invalid part
    filename = path.name
    if rng.random() < 0.06:
        filename = rng.choice(ODD_FILENAMES)
        mutations.append(f"file named {filename!r}")
    elif rng.random() < 0.02:
        filename = path.stem + ".json"
        mutations.append("TOML text in a .json file")
        labels.append("invalid")
    expect = "invalid" if "invalid" in labels else "any"
    return Case(index=index, seed=seed, kind=kind, example=path.name, argv=argv,
                filename=filename, content=content, mutations=mutations,
                expect=expect, keys=[k for k in keys if k])


def _dumps(data) -> bytes:
    """TOML bytes of `data` (NaN and inf written as TOML's nan/inf)."""
    return tomli_w.dumps(data).encode("utf-8")


def generate(n: int, seed: int = 0, start: int = 0, report_every: int = 4) -> list[Case]:
    """Cases ``start`` … ``start + n - 1`` of campaign `seed`."""
    return [make_case(seed, i, report_every) for i in range(start, start + n)]


def _csv_cell(rng, rows, protect_header=True):
    """(row index, column index) of a random data cell."""
    r = rng.randrange(1, len(rows)) if protect_header else rng.randrange(len(rows))
    return r, rng.randrange(len(rows[r]))


def make_csv_case(rng, seed, index, kind, path, commands) -> Case:
    """A mutated copy of a CSV example (cycle or fuel map) and its command.

    ``invalid``: a negative speed, a non-increasing time, a non-number, a
    removed grid point (hole), a negative BSFC, a bad header, an empty file,
    bytes that are not UTF-8; ``any``: changed values that keep the rules
    (the run may still find seconds it cannot follow and report them).
    """
    argv = list(rng.choice(commands))
    text = path.read_text("utf-8")
    head = [ln for ln in text.splitlines() if ln.startswith("#")]
    rows = [ln.split(",") for ln in text.splitlines() if ln and not ln.startswith("#")]
    cols = rows[0]
    ops = ["number", "text", "delete_row", "header", "scale", "swap", "blank_lines"]
    if kind == "cycle":
        ops.append("limit")
    op = rng.choice(ops)
    expect, keys = "any", []
    if op == "number":
        r, c = _csv_cell(rng, rows)
        col = cols[c]
        value = rng.choice(["-1", "-0.5", "nan", "inf", "1e400", "0", "1e6"])
        rows[r][c] = value
        if value in ("nan", "inf", "1e400") or (value.startswith("-") and (
                col.startswith(("speed_", "bsfc", "torque")) or col == "time_s")):
            expect = "invalid"
        if col == "time_s" and r > 1 and value in ("-1", "-0.5", "0"):
            expect = "invalid"
        if kind == "fuel_map" and value in ("0", "1e6"):
            expect = "invalid"  # outside (100 %-efficiency value, 10,000] g/kWh
        if kind == "cycle" and col.startswith(("grade", "speed_")) and value == "1e6":
            expect = "invalid"          # |grade| > 1, speed > 400 km/h
        if kind == "fuel_map" and col != "bsfc_g_per_kWh":
            expect = "any"  # a moved grid point may still form a grid or a hole
            if value in ("nan", "inf", "1e400") or value.startswith("-") or value == "0":
                expect = "invalid"
        desc = f"row {r + 1} {col} = {value}"
    elif op == "limit":
        # a sample beyond the admissible speed (400 km/h) or a jump of the
        # speed beyond the admissible acceleration (10 m/s²) from the row before
        c = next(i for i, name in enumerate(cols) if name.startswith("speed_"))
        per_kph = {"speed_kph": 1.0, "speed_m_per_s": 1 / 3.6, "speed_mph": 1 / 1.609344}
        k = per_kph.get(cols[c], 1.0)
        r = rng.randrange(2, len(rows))
        if rng.random() < 0.5:
            value, keys = f"{900 * k:g}", ["cycle.speed_kph"]
        else:
            value = f"{float(rows[r - 1][c]) + 60 * k:g}"
            keys = ["cycle.acceleration_m_per_s2"]
        rows[r][c] = value
        expect = "invalid"
        desc = f"row {r + 1} {cols[c]} = {value}"
    elif op == "text":
        r, c = _csv_cell(rng, rows)
        value = rng.choice(["abc", "", "1,5", "12 km/h", "0x10"])
        rows[r][c] = value
        expect = "invalid" if value != "1,5" else "any"
        desc = f"row {r + 1} {cols[c]} = {value!r}"
    elif op == "delete_row":
        r = rng.randrange(1, len(rows))
        del rows[r]
        # a missing grid point is a hole; a missing sample is fine
        expect = "invalid" if kind == "fuel_map" else "any"
        desc = f"row {r + 1} deleted"
    elif op == "header":
        c = rng.randrange(len(cols))
        rows[0] = list(cols)
        rows[0][c] = rng.choice(["speed", "t", "", cols[c].upper(), "bsfc"])
        expect = "invalid"
        desc = f"header column {cols[c]} -> {rows[0][c]!r}"
    elif op == "scale":
        c = rng.randrange(len(cols))
        k = rng.choice([0.5, 2.0, 3.0, 10.0])
        for row in rows[1:]:
            try:
                row[c] = f"{float(row[c]) * k:g}"
            except ValueError:
                pass
        expect = "any"  # a steep grade or a fast trace may be infeasible, reported
        desc = f"{cols[c]} x {k}"
    elif op == "swap":
        r = rng.randrange(2, len(rows))
        rows[r - 1], rows[r] = rows[r], rows[r - 1]
        expect = "invalid" if kind == "cycle" else "any"
        desc = f"rows {r} and {r + 1} swapped"
    else:
        desc = "blank lines inserted"
    body = "\n".join(head + [",".join(x) for x in rows]) + "\n"
    if op == "blank_lines":
        body = body.replace("\n", "\n\n", 3)
    content = body.encode("utf-8")
    mutations = [desc]
    if rng.random() < 0.12:
        got = _weighted(rng, [(_raw_truncate, 3), (_raw_bad_utf8, 4), (_raw_empty, 1),
                              (_raw_nul, 2), (_raw_crlf_bom, 2)])(rng, content)
        if got is not None:
            content, d, label = got
            mutations.append(d)
            if label == "invalid":
                expect = "invalid"
            elif d.startswith("truncated"):
                expect = "any"
    return Case(index=index, seed=seed, kind=kind, example=path.name, argv=argv,
                filename=path.name, content=content, mutations=mutations,
                expect=expect, keys=keys)
