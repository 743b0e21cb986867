"""Running a case from Python: the same engine and the same validation as ``overtop-run``."""

from __future__ import annotations

import os
import sys
import time
import tomllib
from collections.abc import Callable, Mapping
from pathlib import Path
from typing import Any

from . import _core
from .results import Run

CaseLike = str | os.PathLike[str] | Mapping[str, Any]
ProgressFn = Callable[[dict[str, float]], None]


def _case_source(case: CaseLike) -> str | dict[str, Any]:
    """TOML text or a dict for the engine. A str is a path if it names a file, else TOML text."""
    if isinstance(case, Mapping):
        return dict(case)
    if isinstance(case, os.PathLike) or (
        isinstance(case, str) and "\n" not in case and "=" not in case
    ):
        path = Path(case)
        if not path.is_file():
            raise _core.CaseError(f"<file>: cannot open '{path}'")
        return path.read_text(encoding="utf-8")
    if isinstance(case, str):
        return case
    raise TypeError(f"case: expected a path, TOML text or a dict, got {type(case).__name__}")


def load_case(path: str | os.PathLike[str]) -> dict[str, Any]:
    """Reads a case file into a dict (to modify and pass to :func:`simulate`); validates it."""
    with open(path, "rb") as f:
        data = tomllib.load(f)
    _core.validate_case_dict(data)
    return data


def validate(case: CaseLike) -> str:
    """Validates a case (path, TOML text or dict); returns its name or raises CaseError."""
    src = _case_source(case)
    return _core.validate_case_dict(src) if isinstance(src, dict) else _core.validate_case(src)


def describe(case: CaseLike) -> dict[str, Any]:
    """Builds the scene without running it: particle count, resolved h, c0, B, mass, physics."""
    return dict(_core.describe(_case_source(case)))


def parameters() -> list[dict[str, str]]:
    """The engine's parameter registry (key, type, unit, default, allowed, description)."""
    return list(_core.parameters())


def _print_progress(p: Mapping[str, float]) -> None:
    sys.stderr.write(
        f"\r  t = {p['time']:8.4f} / {p['end_time']:.4f} s  {p['steps_per_second']:7.1f} steps/s"
        f"  ETA {p['eta_seconds']:6.0f} s "
    )
    sys.stderr.flush()


def simulate(
    case: CaseLike,
    *,
    output: str | os.PathLike[str] | None = None,
    overwrite: bool = False,
    threads: int | None = None,
    end_time: float | None = None,
    progress: ProgressFn | bool | None = None,
) -> Run:
    """Runs a case and returns its results.

    Parameters
    ----------
    case
        Path of a TOML case file, TOML text, or a dict with the same structure.
    output
        The HDF5 file to write (default ``runs/<case name>.h5`` under the working directory).
    overwrite
        Replace an existing output file (otherwise OutputError).
    threads
        OpenMP threads (default: the case's ``run.threads``, else all cores).
    end_time
        Override ``run.end_time`` (s).
    progress
        A callable receiving ``{time, end_time, step, steps_per_second, eta_seconds, n_fluid}``
        about once a second, or True to print progress on stderr. The GIL is released while
        the engine steps; Ctrl-C stops the run cleanly (the file is kept, ``complete`` False)
        and raises KeyboardInterrupt.

    Raises
    ------
    CaseError
        The case is invalid (message ``key.path: reason``).
    SimulationError
        The run became unstable (attributes cause, time, step, ids, positions); the output
        file holds a diagnostic snapshot.
    OutputError
        The output file cannot be written.
    """
    if threads is not None and (not isinstance(threads, int) or threads < 1):
        raise ValueError(f"threads: must be an integer >= 1, got {threads!r}")
    if end_time is not None and not end_time > 0:
        raise ValueError(f"end_time: must be > 0 s, got {end_time!r}")
    src = _case_source(case)
    name = _core.validate_case_dict(src) if isinstance(src, dict) else _core.validate_case(src)
    out = Path(output) if output is not None else Path("runs") / f"{name}.h5"
    if not out.parent.exists() and output is None:
        out.parent.mkdir(parents=True, exist_ok=True)
    callback = _print_progress if progress is True else (progress or None)
    t0 = time.perf_counter()
    result = _core.run(
        src,
        output=str(out),
        overwrite=overwrite,
        threads=threads or 0,
        end_time=end_time or 0.0,
        progress=callback,
    )
    if progress is True:
        sys.stderr.write(f"\n  {result['status']} in {time.perf_counter() - t0:.1f} s\n")
    return Run(result["output"] or out)
