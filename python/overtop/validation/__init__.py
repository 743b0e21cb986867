"""Validation campaigns against laboratory data shipped with the package (overtop/data)."""

from .baldock2012 import (
    Row,
    build_cases,
    load_rows,
    run_validation,
    summarise,
    write_outputs,
)

__all__ = ["Row", "build_cases", "load_rows", "run_validation", "summarise", "write_outputs"]
