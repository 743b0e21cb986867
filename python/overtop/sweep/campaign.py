"""Campaign files: a base case plus parameter rows and grids, expanded into named cases.

The format is documented in docs/campaigns.md. In short::

    [campaign]
    name = "baldock_runup"        # letters, digits, _ . -
    base = "base.toml"            # the base case, relative to this file (or an inline [base] table)
    threads_per_case = 1
    [table]                       # rows from a CSV file (optional)
    csv = "rows.csv"
    columns = { "fluid.region.0.level" = "d_m", "wave.height" = "H_m" }
    [[case]]                      # more rows, written out (optional)
    "wave.height" = 0.1
    [grid]                        # every row is combined with every grid point (optional)
    "resolution.dp" = [0.01, 0.005]
    [derived]                     # values computed from the others (optional)
    "wave.crest_x" = "-6 * {fluid.region.0.level}"
    [naming]
    pattern = "d{fluid.region.0.level}_H{wave.height}_dp{resolution.dp}"

A key path addresses a value of the case: dots separate table keys, an integer selects an element
of an array (``fluid.region.0.level`` is ``level`` in the first ``[[fluid.region]]``,
``wall.0.points.2.1`` the y of the third point of the first wall). Paths under ``var.`` are
campaign variables, not written into the case. The base stays an ordinary case file; nothing in it
is a template.

Instead of a base case, a campaign can build every case from a scene template
(``campaign.scene = "solitary_beach"``, :func:`overtop.scenes.solitary_beach`): ``[scene]`` holds
the template's arguments for every case, and paths under ``scene.`` set them per row
(``scene.depth``, ``scene.freeboard``); the other paths then change the case the template built.
Such a campaign runs the same scene and physics as ``overtop validation`` does.
"""

from __future__ import annotations

import copy
import csv
import functools
import hashlib
import itertools
import json
import math
import re
import string
import tomllib
from collections.abc import Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from overtop.sweep.expressions import Expression, ExpressionSyntaxError, ExpressionValueError

#: Characters allowed in a case name (the engine's rule for ``case.name``).
NAME_CHARACTERS = re.compile(r"[A-Za-z0-9_.\-]+")
DEFAULT_PATTERN = "{campaign}_{index:03d}"
#: Key paths under this prefix are campaign variables: in the table, in derived expressions and in
#: names, but not in the case (``var.Z`` = a crest freeboard the geometry is derived from).
VARIABLE_PREFIX = "var."

#: Key paths under this prefix are the arguments of the campaign's scene template.
SCENE_PREFIX = "scene."

_KNOWN = {
    "": {"campaign", "base", "scene", "table", "case", "grid", "derived", "naming"},
    "campaign": {"name", "base", "scene", "threads_per_case", "directory", "description"},
    "table": {"csv", "columns", "name"},
    "naming": {"pattern"},
}


class CampaignError(ValueError):
    """An invalid campaign file; the message starts with the key path, then the reason."""


# --------------------------------------------------------------------------------------------
# key paths
# --------------------------------------------------------------------------------------------


def split_path(path: str) -> list[str | int]:
    """``"fluid.region.0.level"`` -> ``["fluid", "region", 0, "level"]``."""
    if not isinstance(path, str) or not path or any(not part for part in path.split(".")):
        raise KeyError(f"{path!r} is not a key path (keys separated by dots)")
    return [int(part) if part.isdigit() else part for part in path.split(".")]


def get_path(data: Any, path: str) -> Any:
    """The value at ``path`` in nested dicts and lists; KeyError if there is none."""
    parts = split_path(path)
    node = data
    for depth, part in enumerate(parts):
        here = ".".join(str(p) for p in parts[:depth]) or "the case"
        if isinstance(part, int):
            if not isinstance(node, list) or part >= len(node):
                raise KeyError(f"{path}: {here} has no element {part}")
            node = node[part]
        else:
            if not isinstance(node, dict) or part not in node:
                raise KeyError(f"{path}: {here} has no key {part!r}")
            node = node[part]
    return node


def set_path(data: dict[str, Any], path: str, value: Any) -> None:
    """Sets the value at ``path``, creating missing tables (not missing array elements).

    An int is stored as a float where the value it replaces is a float, so that a CSV cell "1" or
    a grid value 1 does not change a float parameter's type.
    """
    parts = split_path(path)
    node: Any = data
    for depth, (part, child) in enumerate(itertools.pairwise([*parts, None])):
        here = ".".join(str(p) for p in parts[:depth]) or "the case"
        last = child is None
        if isinstance(part, int):
            if not isinstance(node, list) or part >= len(node):
                raise KeyError(f"{path}: {here} has no element {part}")
        elif not isinstance(node, dict):
            raise KeyError(f"{path}: {here} is not a table")
        if last:
            old = node[part] if isinstance(part, int) or part in node else None
            if isinstance(old, float) and isinstance(value, int) and not isinstance(value, bool):
                value = float(value)
            node[part] = value
            return
        if isinstance(part, str) and part not in node:
            node[part] = [] if isinstance(child, int) else {}
        node = node[part]


def flatten(table: Mapping[str, Any], prefix: str = "") -> dict[str, Any]:
    """Nested tables -> ``{"a.b.c": value}``; lists and scalars are leaves."""
    out: dict[str, Any] = {}
    for key, value in table.items():
        path = f"{prefix}{key}"
        if isinstance(value, Mapping):
            out.update(flatten(value, f"{path}."))
        else:
            out[path] = value
    return out


# --------------------------------------------------------------------------------------------
# cases and campaigns
# --------------------------------------------------------------------------------------------


@dataclass(frozen=True)
class CaseSpec:
    """One case of a campaign.

    ``inputs`` are the values the campaign set (rows, grid, derived), by key path, in column
    order; ``case`` is the complete case dict given to the runner (``case.name`` = ``name``);
    ``error`` is set when the case could not be built (a derived value that cannot be computed):
    such a case is recorded as failed without running.
    """

    index: int
    name: str
    inputs: dict[str, Any] = field(compare=False)
    case: dict[str, Any] = field(repr=False, compare=False)
    error: str | None = None

    def hash(self, code_version: str) -> str:
        """Identity of the case's result: SHA-256 of the resolved case and the code version."""
        return case_hash(self.case, code_version)


def case_hash(case: Mapping[str, Any], code_version: str) -> str:
    """First 16 hex digits of SHA-256 over canonical JSON of the case and the code version."""
    text = json.dumps(
        {"case": case, "code_version": code_version},
        sort_keys=True,
        separators=(",", ":"),
        default=str,
    )
    return hashlib.sha256(text.encode()).hexdigest()[:16]


@dataclass(frozen=True)
class Campaign:
    """A campaign expanded into cases. Build it with :func:`load_campaign` or
    :meth:`Campaign.from_dict`."""

    name: str
    cases: tuple[CaseSpec, ...] = field(repr=False)
    input_columns: tuple[str, ...]
    threads_per_case: int = 1
    directory: Path | None = None
    description: str = ""
    base: dict[str, Any] = field(default_factory=dict, repr=False, compare=False)
    source: Path | None = None

    def __len__(self) -> int:
        return len(self.cases)

    @classmethod
    def from_dict(cls, data: Mapping[str, Any], base_dir: Path | str = ".") -> Campaign:
        """Expands a parsed campaign file; relative paths are relative to ``base_dir``."""
        return _expand(data, Path(base_dir), source=None)


def load_campaign(path: Path | str) -> Campaign:
    """Reads and expands a campaign TOML file."""
    path = Path(path)
    try:
        data = tomllib.loads(path.read_text(encoding="utf-8"))
    except OSError as exc:
        raise CampaignError(f"<file>: cannot read {path}: {exc.strerror}") from None
    except tomllib.TOMLDecodeError as exc:
        raise CampaignError(f"<toml>: {path}: {exc}") from None
    return _expand(data, path.resolve().parent, source=path.resolve())


def _check_keys(table: Any, where: str) -> None:
    if not isinstance(table, Mapping):
        raise CampaignError(f"{where or '<root>'}: must be a table")
    unknown = sorted(set(table) - _KNOWN[where])
    if unknown:
        prefix = f"{where}." if where else ""
        raise CampaignError(
            f"{prefix}{unknown[0]}: unknown key (allowed: {', '.join(sorted(_KNOWN[where]))})"
        )


def _parse_scalar(text: str) -> Any:
    """A CSV cell: int, float, true/false, or the string itself."""
    for kind in (int, float):
        try:
            return kind(text)
        except ValueError:
            pass
    return {"true": True, "false": False}.get(text.strip().lower(), text)


@dataclass(frozen=True)
class _Scene:
    """A campaign's scene template: its name, the function, the arguments it takes (all but
    ``name``, which the campaign's naming sets) and those given for every case."""

    name: str
    template: Any
    allowed: tuple[str, ...]
    args: dict[str, Any]

    def check(self, key: str, where: str) -> None:
        if key not in self.allowed:
            raise CampaignError(f"{where}.{key}: not an argument of the {self.name} template "
                                f"(allowed: {', '.join(self.allowed)})")


def _scene_template(data: Mapping[str, Any]) -> _Scene | None:
    """The campaign's scene template and its arguments for every case, if it has one."""
    meta = data["campaign"]
    if "scene" not in meta:
        if "scene" in data:
            raise CampaignError("scene: the template's arguments need campaign.scene (the "
                                "template's name)")
        return None
    if "base" in meta or "base" in data:
        raise CampaignError("campaign.scene: give either a base case (campaign.base or [base]) "
                            "or a scene template, not both")
    from overtop import scenes

    name = meta["scene"]
    if name not in SCENES:
        raise CampaignError(f"campaign.scene: unknown template {name!r} (known: "
                            f"{', '.join(SCENES)})")
    import inspect

    template = getattr(scenes, name)
    args = data.get("scene", {})
    if not isinstance(args, Mapping):
        raise CampaignError("scene: must be a table of the template's arguments")
    allowed = tuple(p for p in inspect.signature(template).parameters if p != "name")
    scene = _Scene(name, template, allowed, dict(args))
    for key in args:
        scene.check(key, "scene")
    return scene


#: Scene templates a campaign can build its cases from: functions of overtop.scenes.
SCENES = ("solitary_beach",)



def _load_base(data: Mapping[str, Any], base_dir: Path) -> dict[str, Any]:
    meta = data["campaign"]
    if ("base" in meta) == ("base" in data):
        raise CampaignError(
            "campaign.base: give the base case either as a file (campaign.base) or inline ([base])"
        )
    if "base" in data:
        if not isinstance(data["base"], Mapping):
            raise CampaignError("base: must be a table (the base case)")
        return copy.deepcopy(dict(data["base"]))
    if not isinstance(meta["base"], str):
        raise CampaignError(f"campaign.base: must be a file name, got {meta['base']!r}")
    path = base_dir / meta["base"]
    try:
        return tomllib.loads(path.read_text(encoding="utf-8"))
    except OSError as exc:
        raise CampaignError(f"campaign.base: cannot read {path}: {exc.strerror}") from None
    except tomllib.TOMLDecodeError as exc:
        raise CampaignError(f"campaign.base: {path}: {exc}") from None


def _table_rows(spec: Mapping[str, Any], base_dir: Path) -> list[tuple[str | None, dict]]:
    _check_keys(spec, "table")
    if "csv" not in spec:
        raise CampaignError("table.csv: required (the CSV file with one row per case)")
    path = base_dir / spec["csv"]
    try:
        lines = path.read_text(encoding="utf-8").splitlines()
    except OSError as exc:
        raise CampaignError(f"table.csv: cannot read {path}: {exc.strerror}") from None
    reader = csv.DictReader(line for line in lines if line.strip() and not line.startswith("#"))
    header = reader.fieldnames or []
    columns = flatten(spec.get("columns", {name: name for name in header}))
    name_column = spec.get("name")
    for key, column in [*columns.items(), ("name", name_column)]:
        if column is not None and column not in header:
            raise CampaignError(
                f"table.columns.{key}: no column {column!r} in {path.name} "
                f"(columns: {', '.join(header)})"
            )
    rows: list[tuple[str | None, dict]] = []
    for number, record in enumerate(reader, start=1):
        values = {}
        for key, column in columns.items():
            cell = (record.get(column) or "").strip()
            if not cell:
                raise CampaignError(f"table.csv: {path.name} row {number}: {column!r} is empty")
            values[key] = _parse_scalar(cell)
        rows.append((record[name_column].strip() if name_column else None, values))
    if not rows:
        raise CampaignError(f"table.csv: {path.name} has no data rows")
    return rows


def _explicit_rows(entries: Any) -> list[tuple[str | None, dict]]:
    if not isinstance(entries, list) or not all(isinstance(e, Mapping) for e in entries):
        raise CampaignError("case: must be an array of tables ([[case]])")
    rows = []
    for i, entry in enumerate(entries):
        values = flatten({k: v for k, v in entry.items() if k != "name"})
        name = entry.get("name")
        if name is not None and not isinstance(name, str):
            raise CampaignError(f"case[{i}].name: must be a string, got {name!r}")
        rows.append((name, values))
    return rows


def _grid(spec: Any) -> dict[str, list[Any]]:
    if not isinstance(spec, Mapping):
        raise CampaignError("grid: must be a table of key path = [values]")
    grid = flatten(spec)
    for key, values in grid.items():
        if not isinstance(values, list) or not values:
            raise CampaignError(f"grid.{key}: must be a non-empty array of values")
    return grid


def _pattern_fields(pattern: str) -> list[tuple[str, str, str, str | None]]:
    try:
        parts = list(string.Formatter().parse(pattern))
    except ValueError as exc:
        raise CampaignError(f"naming.pattern: {exc}") from None
    return [(lit, fld, spec or "", conv) for lit, fld, spec, conv in parts]


def _format_name(
    fields: Sequence[tuple[str, str, str, str | None]],
    values: Mapping[str, Any],
    scope: Mapping[str, Any],
) -> str:
    out = []
    for literal, field_name, spec, conversion in fields:
        out.append(literal)
        if field_name is None:
            continue
        value = values[field_name] if field_name in values else _lookup(scope, field_name)
        if conversion:
            value = string.Formatter().convert_field(value, conversion)
        out.append(format(value, spec))
    return re.sub(r"[^A-Za-z0-9_.\-]+", "_", "".join(out)).strip("_") or "case"


def _expand(data: Mapping[str, Any], base_dir: Path, source: Path | None) -> Campaign:
    _check_keys(data, "")
    if "campaign" not in data:
        raise CampaignError("campaign: required ([campaign] with name and base)")
    meta = data["campaign"]
    _check_keys(meta, "campaign")
    name = meta.get("name")
    if not isinstance(name, str) or not NAME_CHARACTERS.fullmatch(name):
        raise CampaignError(f"campaign.name: required, letters, digits, _ . - only; got {name!r}")
    threads = meta.get("threads_per_case", 1)
    if isinstance(threads, bool) or not isinstance(threads, int) or threads < 1:
        raise CampaignError(f"campaign.threads_per_case: must be an integer >= 1, got {threads!r}")
    scene = _scene_template(data)
    base = {} if scene else _load_base(data, base_dir)

    rows = []
    if "table" in data:
        rows += _table_rows(data["table"], base_dir)
    if "case" in data:
        rows += _explicit_rows(data["case"])
    rows = rows or [(None, {})]
    grid = _grid(data.get("grid", {}))
    derived_spec = data.get("derived", {})
    if not isinstance(derived_spec, Mapping):
        raise CampaignError('derived: must be a table of key path = "expression"')
    derived: dict[str, Expression] = {}
    for key, text in flatten(derived_spec).items():
        try:
            derived[key] = Expression(text)
        except ExpressionSyntaxError as exc:
            raise CampaignError(f"derived.{key}: {exc}") from None
    naming = data.get("naming", {})
    _check_keys(naming, "naming")
    pattern = naming.get("pattern", DEFAULT_PATTERN)
    if not isinstance(pattern, str):
        raise CampaignError(f"naming.pattern: must be a string, got {pattern!r}")
    fields = _pattern_fields(pattern)

    columns: list[str] = []
    for key in itertools.chain(
        (k for _, row in rows for k in row), grid, derived
    ):  # first appearance order, no repeats
        if key not in columns:
            columns.append(key)
    overlap = sorted({k for _, row in rows for k in row} & (set(grid) | set(derived)))
    overlap += sorted(set(grid) & set(derived))
    if overlap:
        raise CampaignError(f"grid.{overlap[0]}: set by more than one of rows, grid and derived")
    if "case.name" in columns:
        raise CampaignError("case.name: set by the campaign's naming.pattern, not by a parameter")

    cases: list[CaseSpec] = []
    points = list(itertools.product(*grid.values())) if grid else [()]
    for (row_index, (row_name, row)), point in itertools.product(enumerate(rows), points):
        index = len(cases)
        scope: dict[str, Any] = {"case": copy.deepcopy(base), "var": {}}
        if scene:
            # the case is built from the template when it is first needed: after the rows' and
            # grid's scene values, before the first value of the case itself
            scope.update(case=None, scene=copy.deepcopy(scene.args), template=scene,
                         pending=[])
        inputs: dict[str, Any] = {}
        error = None
        for key, value in itertools.chain(row.items(), zip(grid, point, strict=True)):
            where = "grid" if key in grid else "case"
            if scene and not key.startswith((VARIABLE_PREFIX, SCENE_PREFIX)):
                scope["pending"].append((key, value, where))  # a value of the built case
            else:
                _set(scope, key, value, where)
            inputs[key] = value
        for key, expression in derived.items():
            if scene and scope["case"] is None and any(
                    not path.startswith((VARIABLE_PREFIX, SCENE_PREFIX))
                    for path in (key, *expression.references)):
                error = error or _build_scene(scope)  # this value needs the built case
            if scene and scope["case"] == {}:  # the scene could not be built: no case values
                inputs[key] = math.nan
                continue
            try:
                value = expression.evaluate(functools.partial(_get, scope, where=f"derived.{key}"))
            except ExpressionValueError as exc:
                error = f"derived.{key}: {exc}"
                value = math.nan
            _set(scope, key, value, "derived")
            inputs[key] = value
        if scene and scope["case"] is None:
            error = error or _build_scene(scope)
        case = scope["case"]
        special = {"index": index, "campaign": name, "row": row_name or row_index}
        try:
            case_name = _format_name(fields, special, scope)
        except KeyError as exc:
            raise CampaignError(f"naming.pattern: {exc.args[0]}") from None
        except (ValueError, TypeError) as exc:
            raise CampaignError(f"naming.pattern: {pattern!r}: {exc}") from None
        set_path(case, "case.name", case_name)
        cases.append(CaseSpec(index, case_name, inputs, case, error))

    seen: dict[str, int] = {}
    for spec in cases:
        if spec.name in seen:
            raise CampaignError(
                f"naming.pattern: cases {seen[spec.name]} and {spec.index} are both named "
                f"{spec.name!r}; put the varied keys into the pattern"
            )
        seen[spec.name] = spec.index

    directory = meta.get("directory")
    return Campaign(
        name=name,
        cases=tuple(cases),
        input_columns=tuple(columns),
        threads_per_case=threads,
        directory=None if directory is None else (base_dir / directory),
        description=str(meta.get("description", "")),
        base=base,
        source=source,
    )


def _build_scene(scope: dict[str, Any]) -> str | None:
    """Builds the case from the scene template; the template's reason if it refuses the
    arguments (the case is then recorded as failed, with no case values)."""
    try:
        _built(scope)
    except CampaignError:  # a value of the campaign file, not the template, is wrong
        raise
    except ValueError as exc:
        scope["case"] = {}
        return f"scene: {exc}"
    return None


def _built(scope: dict[str, Any]) -> dict[str, Any]:
    """The case being built; with a scene template, built from the scene's arguments the first
    time it is needed, with the rows' and grid's values of the case applied to it then."""
    if scope["case"] is None:
        scope["case"] = scope["template"].template(**scope["scene"])
        for key, value, where in scope.pop("pending"):
            _set(scope, key, value, where)
    return scope["case"]


def _lookup(scope: dict[str, Any], key: str) -> Any:
    """A value of the case being built, of a campaign variable (``var.<name>``) or of a scene
    template's argument (``scene.<name>``)."""
    if key.startswith(VARIABLE_PREFIX):
        return get_path(scope["var"], key[len(VARIABLE_PREFIX) :])
    if key.startswith(SCENE_PREFIX) and "scene" in scope:
        return get_path(scope["scene"], key[len(SCENE_PREFIX) :])
    if scope["case"] is None:  # a scene's case, not built yet
        return get_path(_built(scope), key)
    return get_path(scope["case"], key)


def _set(scope: dict[str, Any], key: str, value: Any, where: str) -> None:
    try:
        if key.startswith(VARIABLE_PREFIX):
            set_path(scope["var"], key[len(VARIABLE_PREFIX) :], value)
        elif key.startswith(SCENE_PREFIX) and "scene" in scope:
            arg = key[len(SCENE_PREFIX) :]
            scope["template"].check(arg, f"{where}.scene")
            if scope["case"] is not None:
                raise CampaignError(f"{where}.{key}: set after the case was built from the "
                                    "scene; derive the scene's values before the case's")
            scope["scene"][arg] = value
        else:
            set_path(_built(scope) if "scene" in scope else scope["case"], key, value)
    except KeyError as exc:
        raise CampaignError(f"{where}.{key}: {exc.args[0]}") from None


def _get(scope: Mapping[str, Any], key: str, *, where: str) -> Any:
    try:
        return _lookup(scope, key)
    except KeyError as exc:
        raise CampaignError(f"{where}: {exc.args[0]}") from None
