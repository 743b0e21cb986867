"""A minimal TOML writer for case dicts: tables, arrays of tables, strings, numbers, arrays.

The standard library reads TOML (``tomllib``) but does not write it; the campaign writes each
resolved case as ``case.toml`` so that it can be rerun alone (``overtop run case.toml``).
``tomllib.loads(dumps(d)) == d`` for every dict of those types.
"""

from __future__ import annotations

import math
import re
from collections.abc import Mapping
from typing import Any

_BARE_KEY = re.compile(r"[A-Za-z0-9_-]+")


_ESCAPES = {
    '"': '\\"',
    "\\": "\\\\",
    "\b": "\\b",
    "\t": "\\t",
    "\n": "\\n",
    "\f": "\\f",
    "\r": "\\r",
}


def _string(text: str) -> str:
    """A TOML basic string: quote, backslash and control characters escaped, the rest literal."""
    out = []
    for char in text:
        if char in _ESCAPES:
            out.append(_ESCAPES[char])
        elif ord(char) < 0x20 or ord(char) == 0x7F:
            out.append(f"\\u{ord(char):04X}")
        else:
            out.append(char)
    return '"' + "".join(out) + '"'


def _key(key: str) -> str:
    return key if _BARE_KEY.fullmatch(key) else _string(key)


def _value(value: Any, where: str) -> str:
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        if math.isnan(value):
            return "nan"
        if math.isinf(value):
            return "inf" if value > 0 else "-inf"
        return repr(value)
    if isinstance(value, str):
        return _string(value)
    if isinstance(value, Mapping):
        inner = ", ".join(f"{_key(k)} = {_value(v, f'{where}.{k}')}" for k, v in value.items())
        return "{ " + inner + " }" if inner else "{}"
    if isinstance(value, (list, tuple)):
        return "[" + ", ".join(_value(v, f"{where}[{i}]") for i, v in enumerate(value)) + "]"
    if hasattr(value, "item"):  # numpy scalar
        return _value(value.item(), where)
    raise TypeError(f"{where}: cannot write {type(value).__name__} {value!r} as TOML")


def _is_table_array(value: Any) -> bool:
    return (
        isinstance(value, (list, tuple))
        and len(value) > 0
        and all(isinstance(v, Mapping) for v in value)
    )


def _table(table: Mapping[str, Any], path: list[str], out: list[str]) -> None:
    scalars = [
        (k, v) for k, v in table.items() if not isinstance(v, Mapping) and not _is_table_array(v)
    ]
    where = ".".join(path) or "<root>"
    for key, value in scalars:
        out.append(f"{_key(key)} = {_value(value, f'{where}.{key}')}")
    for key, value in table.items():
        sub = [*path, _key(key)]
        if isinstance(value, Mapping):
            out.append("")
            out.append(f"[{'.'.join(sub)}]")
            _table(value, sub, out)
        elif _is_table_array(value):
            for element in value:
                out.append("")
                out.append(f"[[{'.'.join(sub)}]]")
                _table(element, sub, out)


def dumps(data: Mapping[str, Any]) -> str:
    """TOML text for a dict of tables, arrays of tables and scalar or array values."""
    out: list[str] = []
    _table(data, [], out)
    return "\n".join(out).lstrip("\n") + "\n"
