"""Fuzzing the case parser: every document is either a valid case or an overtop.CaseError.

Three sources of documents, each fed to ``overtop.validate`` (TOML text, and the dict door where
the document is a dict), and the cheap valid ones also to ``overtop.describe`` (which builds the
scene):

- TOML-ish text put together by hypothesis from the case schema's words, TOML punctuation,
  numbers of every kind (nan, inf, 1e308, 0x7f, dates) and unicode;
- structured mutations of every shipped case under cases/: values replaced by other types,
  NaN/inf/huge/negative numbers, unicode strings, deep nesting; keys deleted, added, renamed;
- line-level mutations of the shipped case texts: lines deleted, duplicated (duplicate tables
  and keys), swapped, truncated, spliced with fragments.

Anything else — another exception, a crash of the process, or a document that takes more than a
second — fails. The default suite runs a short pass (about 10 s); the long pass is
``OVERTOP_FUZZ_EXAMPLES=5000 python -m pytest tests/test_fuzz_case.py -m slow -s`` (a few
minutes; it prints the number of documents tried). docs/robustness.md records the last long run.
"""

from __future__ import annotations

import copy
import json
import math
import os
import subprocess
import sys
import tomllib
import warnings
from collections import Counter
from collections.abc import Iterator
from pathlib import Path
from typing import Any

import overtop
import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

# Hypothesis writes its report of a failing example with libcst, whose import warns (through
# mypy_extensions, attributed to libcst: pyproject's filter misses it) and, under
# filterwarnings = error, turned every fuzz failure into a pytest INTERNALERROR that hid the
# example. Importing it here, warnings ignored, keeps the report.
with warnings.catch_warnings():
    warnings.simplefilter("ignore", DeprecationWarning)
    try:
        import hypothesis.extra._patching  # noqa: F401
    except ImportError:  # libcst not installed: hypothesis skips the patch
        pass

CASES = Path(__file__).resolve().parent.parent / "cases"
SHIPPED_TEXT = {
    p.relative_to(CASES).as_posix(): p.read_text() for p in sorted(CASES.rglob("*.toml"))
}
SHIPPED = {k: tomllib.loads(v) for k, v in SHIPPED_TEXT.items()}
# the case files proper (campaign files are not cases: they are refused, which is fine too)
SHIPPED_CASES = {k: v for k, v in SHIPPED.items() if "campaign" not in v}

LONG = int(os.environ.get("OVERTOP_FUZZ_EXAMPLES", "5000"))
TALLY: Counter[str] = Counter()

# ---- the oracle -----------------------------------------------------------------------------


def _cheap_to_build(doc: Any) -> bool:
    """A valid case small enough to build in a few milliseconds."""
    try:
        dx = doc["domain"]["x"][1] - doc["domain"]["x"][0]
        dy = doc["domain"]["y"][1] - doc["domain"]["y"][0]
        dp = doc["resolution"]["dp"]
        walls = sum(len(w["points"]) for w in doc["wall"])
        return dx * dy / dp**2 < 3e4 and walls < 50
    except (KeyError, TypeError, IndexError, ZeroDivisionError):
        return False


def check(doc: str | dict[str, Any], *, build: bool = False) -> None:
    """validate (and describe) either succeed or raise CaseError: anything else propagates."""
    kind = "text" if isinstance(doc, str) else "dict"
    try:
        overtop.validate(doc)
    except overtop.CaseError as e:
        assert str(e), "a CaseError without a message"
        assert ": " in str(e), f"no 'key: reason' in {e}"
        TALLY[f"{kind}: CaseError"] += 1
        return
    TALLY[f"{kind}: valid"] += 1
    if build:
        try:
            parsed = tomllib.loads(doc) if isinstance(doc, str) else doc
        except tomllib.TOMLDecodeError:  # toml++ and tomllib differ at the edges of the spec
            return
        if _cheap_to_build(parsed):
            try:
                overtop.describe(doc)
                TALLY["describe: built"] += 1
            except overtop.CaseError:
                TALLY["describe: CaseError"] += 1


# ---- TOML text from a document ----------------------------------------------------------------


def _key(k: str) -> str:
    return json.dumps(k, ensure_ascii=False)


def _value(v: Any) -> str:
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, int):
        return str(v)
    if isinstance(v, float):
        if math.isnan(v):
            return "nan"
        return ("inf" if v > 0 else "-inf") if math.isinf(v) else repr(v)
    if isinstance(v, str):
        return json.dumps(v, ensure_ascii=False)
    if isinstance(v, dict):
        return "{ " + ", ".join(f"{_key(k)} = {_value(x)}" for k, x in v.items()) + " }"
    return "[" + ", ".join(_value(x) for x in v) + "]"


def toml_text(doc: dict[str, Any]) -> str:
    return "".join(f"{_key(k)} = {_value(v)}\n" for k, v in doc.items())


# ---- strategies: values, structured mutations -------------------------------------------------

NASTY_FLOATS = [
    math.nan,
    math.inf,
    -math.inf,
    1e308,
    -1e308,
    5e-324,
    -0.0,
    0.0,
    -1.0,
    1e-300,
    1e30,
    2.0**53,
    -(2.0**63),
]
NASTY_INTS = [0, -1, 1, 2**31, -(2**31) - 1, 2**63 - 1, -(2**63), 10**18]
NASTY_STRINGS = [
    "",
    " ",
    "nan",
    "1e30",
    "../../etc/passwd",
    "/dev/null",
    "$(rm -rf /)",
    "a\x00b",
    "é",
    "水",
    "🌊",
    "\u202e",
    "\ufeff",
    "x" * 10_000,
    "wendland-c2 ",
    "DBC",
]

leaf = st.one_of(
    st.sampled_from(NASTY_FLOATS),
    st.sampled_from(NASTY_INTS),
    st.sampled_from(NASTY_STRINGS),
    st.floats(allow_nan=True, allow_infinity=True),
    st.integers(min_value=-(2**63), max_value=2**63 - 1),
    st.text(max_size=8),
    st.booleans(),
)


def _nested(inner: st.SearchStrategy[Any]) -> st.SearchStrategy[Any]:
    return st.one_of(
        inner,
        st.lists(inner, max_size=4),
        st.dictionaries(st.text(max_size=6), inner, max_size=3),
    )


# two levels of lists and tables (not st.recursive: its check of the extend function reads the
# source, and warns, an error here, when the file changes under a running suite)
values = _nested(_nested(leaf))


def _paths(doc: Any, prefix: tuple[Any, ...] = ()) -> Iterator[tuple[Any, ...]]:
    yield prefix
    if isinstance(doc, dict):
        for k, v in doc.items():
            yield from _paths(v, (*prefix, k))
    elif isinstance(doc, list):
        for i, v in enumerate(doc):
            yield from _paths(v, (*prefix, i))


def _get(doc: Any, path: tuple[Any, ...]) -> Any:
    for k in path:
        doc = doc[k]
    return doc


@st.composite
def mutated_cases(draw: st.DrawFn) -> dict[str, Any]:
    doc = copy.deepcopy(SHIPPED_CASES[draw(st.sampled_from(sorted(SHIPPED_CASES)))])
    for _ in range(draw(st.integers(1, 4))):
        paths = list(_paths(doc))[1:]
        if not paths:
            break
        path = draw(st.sampled_from(paths))
        parent, last = _get(doc, path[:-1]), path[-1]
        op = draw(st.sampled_from(["replace", "replace", "delete", "add", "nest", "scale"]))
        if op == "replace":
            parent[last] = draw(values)
        elif op == "delete":
            del parent[last]
        elif op == "add" and isinstance(parent, dict):
            parent[draw(st.sampled_from(["x", "dp", "level", "extra", "points", "é"]))] = draw(
                values
            )
        elif op == "nest":
            parent[last] = [parent[last]] if draw(st.booleans()) else {"value": parent[last]}
        elif op == "scale" and isinstance(parent[last], int | float):
            factor = draw(st.sampled_from([-1.0, 0.0, 1e-12, 1e-3, 0.5, 2.0, 1e3, 1e12]))
            parent[last] = parent[last] * factor
    return doc


# ---- strategies: text ---------------------------------------------------------------------------

WORDS = [
    "case",
    "name",
    "fluid",
    "region",
    "level",
    "x",
    "y",
    "polygon",
    "density",
    "gravity",
    "viscosity",
    "resolution",
    "dp",
    "domain",
    "wall",
    "points",
    "layers",
    "motion",
    "wave",
    "type",
    "height",
    "crest_x",
    "method",
    "measure",
    "gauges",
    "runup",
    "slope",
    "overtopping",
    "numerics",
    "kernel",
    "coefsound",
    "cfl",
    "dt_fixed",
    "run",
    "end_time",
    "output_interval",
    "threads",
    "solitary",
    "piston",
    "scheme",
    "alpha",
]
PUNCT = [
    "[",
    "]",
    "[[",
    "]]",
    " = ",
    "=",
    ",",
    "{",
    "}",
    ".",
    '"',
    "'",
    '"""',
    "'''",
    "\n",
    "\n",
    "\n",
    "# ",
    " ",
    "\t",
    "\\",
    "\\u0000",
    "\\U0010FFFF",
    "\r\n",
]
NUMBERS = [
    "0",
    "-1",
    "1.5",
    "1e308",
    "1e309",
    "-1e-400",
    "nan",
    "+inf",
    "-inf",
    "0x7f",
    "0o17",
    "0b101",
    "1_000",
    "9223372036854775808",
    "-9223372036854775809",
    "1979-05-27",
    "07:32:00",
    "1979-05-27T07:32:00Z",
    "true",
    "false",
    "00",
    "1.",
    ".5",
    "1e",
]


def _fragment() -> st.SearchStrategy[str]:
    return st.one_of(
        st.sampled_from(WORDS),
        st.sampled_from(PUNCT),
        st.sampled_from(NUMBERS),
        st.text(max_size=3),
    )


toml_ish = st.lists(_fragment(), max_size=60).map("".join)


@st.composite
def line_mutations(draw: st.DrawFn) -> str:
    lines = SHIPPED_TEXT[draw(st.sampled_from(sorted(SHIPPED_TEXT)))].splitlines(keepends=True)
    for _ in range(draw(st.integers(1, 5))):
        if not lines:
            break
        i = draw(st.integers(0, len(lines) - 1))
        op = draw(st.sampled_from(["delete", "duplicate", "swap", "splice", "truncate", "table"]))
        if op == "delete":
            del lines[i]
        elif op == "duplicate":
            lines.insert(i, lines[i])
        elif op == "swap":
            j = draw(st.integers(0, len(lines) - 1))
            lines[i], lines[j] = lines[j], lines[i]
        elif op == "splice":
            at = draw(st.integers(0, len(lines[i])))
            lines[i] = lines[i][:at] + draw(toml_ish) + lines[i][at:]
        elif op == "truncate":
            lines = lines[: i + 1]
            lines[-1] = lines[-1][: draw(st.integers(0, len(lines[-1])))]
        else:  # a table header again, or a new one
            lines.insert(
                i,
                draw(
                    st.sampled_from(
                        [
                            "[run]\n",
                            "[[wall]]\n",
                            "[fluid]\n",
                            "[[fluid.region]]\n",
                            "[wave]\n",
                            "[a.b.c]\n",
                        ]
                    )
                ),
            )
    return "".join(lines)


# ---- the tests ----------------------------------------------------------------------------------

FAST = settings(
    max_examples=100,
    deadline=1000,
    database=None,
    derandomize=True,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large],
)
SLOW = settings(  # failures are kept in .hypothesis/ and tried first next time
    max_examples=LONG,
    deadline=1000,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large],
)


def test_every_shipped_case_is_valid() -> None:
    for name, doc in SHIPPED_CASES.items():
        assert overtop.validate(SHIPPED_TEXT[name]) == overtop.validate(doc), name


@FAST
@given(toml_ish)
def test_fuzz_toml_text(text: str) -> None:
    check(text)


@FAST
@given(mutated_cases())
def test_fuzz_mutated_cases(doc: dict[str, Any]) -> None:
    check(toml_text(doc), build=True)
    check(doc)


@FAST
@given(line_mutations())
def test_fuzz_line_mutations(text: str) -> None:
    check(text, build=True)


def test_fuzz_known_crashers() -> None:
    """Documents that once crashed or hung the parser (found by this fuzzer and by hand)."""
    deep = 100_000
    for text in [
        "[" + ".".join(["a"] * deep) + "]\n",  # toml++ recursed once per part: stack overflow
        "a." * deep + "b = 1\n",
        'x = "' + '\\"' * 100_000 + "\n",
        "a = " + "[" * deep,
        "a = " + "{b = " * deep,
    ]:
        check(text)
    tank = SHIPPED_CASES["validation/hydrostatic_tank.toml"]
    # a NUL in a key or a value ended the message where Python reads it ("case.")
    nul_key = {**copy.deepcopy(tank), "case": {"\x00": math.nan}}
    nul_name = {**copy.deepcopy(tank), "case": {"name": "a\x00b"}}
    for doc in (nul_key, nul_name):
        for form in (doc, toml_text(doc)):
            with pytest.raises(overtop.CaseError, match=r"\\u0000"):
                overtop.validate(form)
    far = copy.deepcopy(tank)
    far["domain"]["x"] = [1e17, 1e17 + 64.0]  # the lattice loop never advanced: a hang
    check(far)


@pytest.fixture(scope="module")
def tally_report() -> Iterator[None]:
    TALLY.clear()
    yield
    total = sum(v for k, v in TALLY.items() if not k.startswith("describe"))
    sys.stderr.write(
        f"\nfuzz: {total} documents: "
        + ", ".join(f"{k} {v}" for k, v in sorted(TALLY.items()))
        + "\n"
    )


@pytest.mark.slow
@SLOW
@given(toml_ish)
def test_fuzz_long_toml_text(tally_report: None, text: str) -> None:
    check(text)


@pytest.mark.slow
@SLOW
@given(mutated_cases())
def test_fuzz_long_mutated_cases(tally_report: None, doc: dict[str, Any]) -> None:
    check(toml_text(doc), build=True)
    check(doc)


@pytest.mark.slow
@SLOW
@given(line_mutations())
def test_fuzz_long_line_mutations(tally_report: None, text: str) -> None:
    check(text, build=True)


# ---- found by the fuzzer outside the parser (fixed; kept as regression tests) -----------------


def test_dict_door_huge_int_is_a_case_error() -> None:
    doc = copy.deepcopy(SHIPPED_CASES["validation/hydrostatic_tank.toml"])
    doc["run"]["end_time"] = 2**70
    with pytest.raises(overtop.CaseError, match="run.end_time"):
        overtop.validate(doc)


def test_dict_door_deep_nesting_is_a_case_error() -> None:
    code = (
        "import overtop\n"
        "d = 1\n"
        "for _ in range(200_000):\n"
        "    d = {'a': d}\n"
        "try:\n"
        "    overtop.validate({'case': d})\n"
        "except overtop.CaseError:\n"
        "    pass\n"
    )
    p = subprocess.run([sys.executable, "-c", code], capture_output=True, timeout=120, check=False)
    assert p.returncode == 0, f"exit status {p.returncode}"


def test_case_file_with_invalid_utf8_is_a_case_error(tmp_path: Path) -> None:
    bad = tmp_path / "bad.toml"
    bad.write_bytes(b'[case]\nname = "\xff\xfe"\n')
    for door in (overtop.validate, overtop.describe, overtop.simulate):
        with pytest.raises(overtop.CaseError, match="utf-8|UTF-8"):
            door(bad)


def test_dict_door_self_containing_dict_is_a_case_error() -> None:
    d: dict[str, Any] = {}
    d["a"] = d
    with pytest.raises(overtop.CaseError, match="nested more than 64 levels"):
        overtop.validate({"case": d})
