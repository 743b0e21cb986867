"""Where a benchmark point was measured: the commit of this checkout and the machine.

Shared by the study scripts under benchmarks/ (speed_accuracy, flume_length); the engine
benchmark (run.py) owns the CPU description.
"""

from __future__ import annotations

import importlib.util
import subprocess
import sys
from pathlib import Path

HERE = Path(__file__).resolve().parent


def commit() -> str:
    """The short hash of this checkout's HEAD ("unknown" outside git)."""
    try:
        return subprocess.run(["git", "-C", str(HERE), "rev-parse", "--short=12", "HEAD"],
                              capture_output=True, text=True, check=True).stdout.strip()
    except (OSError, subprocess.CalledProcessError):
        return "unknown"


def machine() -> str:
    """The CPU model and core count, as benchmarks/run.py records them."""
    spec = importlib.util.spec_from_file_location("engine_bench", HERE / "run.py")
    assert spec is not None and spec.loader is not None
    engine_bench = importlib.util.module_from_spec(spec)
    sys.modules["engine_bench"] = engine_bench  # (its dataclasses look their module up)
    spec.loader.exec_module(engine_bench)
    return str(engine_bench.cpu())


def append(results: Path, text: str) -> None:
    """Prints a study's block and appends it to its results file."""
    print(text)
    with results.open("a") as f:
        f.write(text)
