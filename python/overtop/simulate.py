"""Running a case from Python: the same engine and the same validation as ``overtop-run``."""

from __future__ import annotations

import contextlib
import os
import signal
import sys
import threading
import time
import tomllib
from collections.abc import Callable, Iterator, Mapping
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
        raw = path.read_bytes()
        try:
            return raw.decode("utf-8")
        except UnicodeDecodeError as e:
            # The engine's parser names the place, as overtop-run does for the same file.
            _core.validate_case(raw)
            raise _core.CaseError(f"<toml>: {path}: not UTF-8 text ({e.reason})") from None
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


#: Exit status of a run stopped by SIGTERM (128 + 15, what a shell reports for a process that
#: SIGTERM killed).
SIGTERM_EXIT_STATUS = 128 + signal.SIGTERM


def _raise_system_exit(signum: int, frame: object) -> None:
    raise SystemExit(SIGTERM_EXIT_STATUS)


@contextlib.contextmanager
def _sigterm_stops_cleanly() -> Iterator[None]:
    """While a run goes on, SIGTERM raises SystemExit(143) in the main thread instead of killing
    the process: the engine sees it within about a second (as it sees Ctrl-C), stops, finishes the
    file (``complete = 0``) and the SystemExit goes on. Only where SIGTERM has its default action
    and only in the main thread (Python's signal handlers live there); a handler of the caller's
    own is left alone."""
    install = (
        threading.current_thread() is threading.main_thread()
        and signal.getsignal(signal.SIGTERM) == signal.SIG_DFL
    )
    if install:
        signal.signal(signal.SIGTERM, _raise_system_exit)
    try:
        yield
    finally:
        if install:
            signal.signal(signal.SIGTERM, signal.SIG_DFL)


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
    restart: str | os.PathLike[str] | None = None,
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
        and raises KeyboardInterrupt; SIGTERM does the same and raises SystemExit(143) (in the
        main thread, when SIGTERM has its default action).
    restart
        A previous run of the same case (``RUN.h5``, or the ``RUN.h5.partial`` of a killed
        run): continue from its last snapshot to the end time (give a later ``end_time`` to
        extend a finished run). The new ``output`` (another file) starts with the snapshots
        and series the old one held up to there. Only ``run.end_time`` and ``run.threads``
        may differ from the old run's case (CaseError otherwise).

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
    if restart is not None:
        restart = Path(restart)
        if not restart.is_file():
            raise _core.OutputError(f"restart: no such file: {restart}")
        if out.exists() and out.resolve() == restart.resolve():
            raise _core.OutputError(
                f"restart: the output {out} must be another file than the run restarted from"
            )
    callback = _print_progress if progress is True else (progress or None)
    t0 = time.perf_counter()
    with _sigterm_stops_cleanly():
        result = _core.run(
            src,
            output=str(out),
            overwrite=overwrite,
            threads=threads or 0,
            end_time=end_time or 0.0,
            progress=callback,
            restart=str(restart or ""),
        )
    if progress is True:
        sys.stderr.write(f"\n  {result['status']} in {time.perf_counter() - t0:.1f} s\n")
    return Run(result["output"] or out)
