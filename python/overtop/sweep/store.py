"""The campaign directory: per-case results written atomically, and the table rebuilt from them.

Layout of a campaign directory::

    campaign.json          manifest: campaign name, code version, cases (name, hash, inputs)
    campaign.csv           the campaign table, rebuilt from the records (never appended to)
    campaign.log           the driver's log (appended by every run of the campaign)
    campaign.lock          present while a driver runs the campaign (host and pid)
    cases/<name>/          one folder per case, present only once the case has finished:
        record.json          status ("complete" or "failed"), hash, inputs, summary, error, times
        case.toml            the resolved case, runnable alone
        result.h5 (+ .xmf)   the engine's output (failed cases keep a diagnostic file if any)
        log.txt              the case's log
    cases/.attempt-*/      a case being computed (a killed attempt leaves one; removed later)

A case is computed inside its own ``.attempt-<name>-<id>`` folder, which is renamed to
``cases/<name>`` when the case has finished (rename is atomic on POSIX file systems), so a reader
never sees half a case. A second attempt of a case that is already complete with the same hash
(a worker presumed lost that was only slow) is discarded, so a case is never counted twice.
"""

from __future__ import annotations

import contextlib
import csv
import io
import json
import math
import os
import shutil
import socket
import uuid
from collections.abc import Iterable, Iterator, Mapping
from dataclasses import dataclass
from pathlib import Path
from typing import Any

MANIFEST, TABLE, LOG, CASES = "campaign.json", "campaign.csv", "campaign.log", "cases"
LOCK = "campaign.lock"
RECORD, CASE_FILE, RESULT, CASE_LOG = "record.json", "case.toml", "result.h5", "log.txt"
ATTEMPT_PREFIX, TRASH_PREFIX = ".attempt-", ".trash-"

COMPLETE, FAILED, PENDING, STALE = "complete", "failed", "pending", "stale"

#: Table columns before the inputs, and after the summary values.
LEAD_COLUMNS = ("name", "status")
TAIL_COLUMNS = (
    "wall_time_s",
    "threads",
    "host",
    "worker",
    "started_at",
    "finished_at",
    "hash",
    "error",
)
#: Summary keys shown first (when the runner reports them), in this order.
MEASURE_COLUMNS = (
    "runup_max_m",
    "overtopping_volume_L_per_m",
    "overtopping_discharge_L_per_s_per_m",
    "n_particles",
)


class CampaignBusyError(RuntimeError):
    """Another driver is running the same campaign directory."""


def _alive(pid: int) -> bool:
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    except PermissionError:
        return True
    return True


def atomic_write_text(path: Path, text: str) -> None:
    """Writes ``text`` to ``path`` through a temporary file in the same folder and a rename."""
    tmp = path.with_name(f".{path.name}.{uuid.uuid4().hex[:8]}.tmp")
    with open(tmp, "w", encoding="utf-8", newline="") as f:
        f.write(text)
        f.flush()
        os.fsync(f.fileno())
    os.replace(tmp, path)


def to_json_value(value: Any) -> Any:
    """A JSON-serialisable copy (numpy scalars and arrays become Python numbers and lists)."""
    if isinstance(value, Mapping):
        return {str(k): to_json_value(v) for k, v in value.items()}
    if isinstance(value, (list, tuple)):
        return [to_json_value(v) for v in value]
    if hasattr(value, "tolist"):  # numpy scalar or array
        return to_json_value(value.tolist())
    if value is None or isinstance(value, (bool, int, float, str)):
        return value
    return str(value)


@dataclass(frozen=True)
class CampaignStore:
    """The files of one campaign directory (see the module docstring for the layout)."""

    root: Path

    def __post_init__(self) -> None:
        object.__setattr__(self, "root", Path(self.root).resolve())

    @property
    def cases_dir(self) -> Path:
        return self.root / CASES

    def case_dir(self, name: str) -> Path:
        return self.cases_dir / name

    def create(self) -> None:
        self.cases_dir.mkdir(parents=True, exist_ok=True)

    @contextlib.contextmanager
    def lock(self) -> Iterator[None]:
        """Holds ``campaign.lock`` while a driver runs the campaign.

        One driver per campaign directory: a second one would delete the first one's attempts as
        orphans. A lock left by a process that no longer exists on this host is taken over.
        """
        path = self.root / LOCK
        me = {"host": socket.gethostname(), "pid": os.getpid()}
        for _ in range(3):
            try:
                fd = os.open(path, os.O_CREAT | os.O_EXCL | os.O_WRONLY, 0o644)
            except FileExistsError:
                try:
                    holder = json.loads(path.read_text(encoding="utf-8"))
                except (OSError, ValueError):
                    holder = {}
                pid = holder.get("pid")
                if holder.get("host") == me["host"] and isinstance(pid, int) and not _alive(pid):
                    path.unlink(missing_ok=True)
                    continue
                raise CampaignBusyError(
                    f"{self.root}: the campaign is being run by pid {pid} on "
                    f"{holder.get('host')}; if that run is gone, delete {path}"
                ) from None
            with os.fdopen(fd, "w", encoding="utf-8") as f:
                json.dump(me, f)
            break
        else:
            raise CampaignBusyError(f"{path}: cannot take the campaign lock")
        try:
            yield
        finally:
            path.unlink(missing_ok=True)

    # ---------------------------------------------------------------- records

    def read_record(self, name: str) -> dict[str, Any] | None:
        """The record of a finished case, or None (not finished, or unreadable)."""
        try:
            return json.loads((self.case_dir(name) / RECORD).read_text(encoding="utf-8"))
        except (OSError, ValueError):
            return None

    def is_complete(self, name: str, case_hash: str) -> bool:
        """True if the case finished successfully with this hash and its result is on disk."""
        record = self.read_record(name)
        if record is None or record.get("status") != COMPLETE or record.get("hash") != case_hash:
            return False
        result = record.get("result")
        return result is None or (self.case_dir(name) / result).exists()

    def new_attempt(self, name: str) -> Path:
        """A fresh, empty folder in which to compute one attempt of a case."""
        path = self.cases_dir / f"{ATTEMPT_PREFIX}{name}-{uuid.uuid4().hex[:12]}"
        path.mkdir(parents=True)
        return path

    def publish(self, attempt: Path, record: Mapping[str, Any]) -> bool:
        """Writes the record into the attempt folder and moves the folder to ``cases/<name>``.

        Returns False, and deletes the attempt, if the case is already complete with the same
        hash (a duplicate attempt). A complete case is never replaced by a failed one of the
        same hash; anything else (an older failure, a stale hash) is replaced.
        """
        name = record["name"]
        atomic_write_text(attempt / RECORD, json.dumps(to_json_value(record), indent=1) + "\n")
        final = self.case_dir(name)
        for _ in range(3):
            try:
                os.rename(attempt, final)
                return True
            except OSError:
                if not final.exists():
                    continue
            existing = self.read_record(name)
            if (
                existing is not None
                and existing.get("hash") == record["hash"]
                and existing.get("status") == COMPLETE
            ):
                shutil.rmtree(attempt, ignore_errors=True)
                return False
            trash = self.cases_dir / f"{TRASH_PREFIX}{name}-{uuid.uuid4().hex[:12]}"
            try:
                os.rename(final, trash)
            except FileNotFoundError:
                continue  # someone else moved it away meanwhile: retry
            shutil.rmtree(trash, ignore_errors=True)
        raise OSError(f"{final}: could not publish the attempt {attempt.name}")

    def remove_orphans(self) -> list[Path]:
        """Deletes attempt and trash folders left behind by killed or interrupted attempts."""
        if not self.cases_dir.is_dir():
            return []
        orphans = [
            p
            for p in self.cases_dir.iterdir()
            if p.is_dir() and p.name.startswith((ATTEMPT_PREFIX, TRASH_PREFIX))
        ]
        for path in orphans:
            shutil.rmtree(path, ignore_errors=True)
        return orphans

    # ---------------------------------------------------------------- manifest and table

    def write_manifest(self, manifest: Mapping[str, Any]) -> None:
        atomic_write_text(self.root / MANIFEST, json.dumps(to_json_value(manifest), indent=1))

    def read_manifest(self) -> dict[str, Any]:
        path = self.root / MANIFEST
        try:
            return json.loads(path.read_text(encoding="utf-8"))
        except OSError as exc:
            raise FileNotFoundError(f"{path}: no campaign manifest ({exc.strerror})") from None

    def table_rows(self) -> list[dict[str, Any]]:
        """One row per case of the manifest, in campaign order, from the records on disk.

        status: ``complete`` / ``failed`` (from the record), ``pending`` (no record yet) or
        ``stale`` (a record of a different case or code version: it will be recomputed).
        """
        manifest = self.read_manifest()
        rows = []
        for entry in manifest["cases"]:
            record = self.read_record(entry["name"])
            row: dict[str, Any] = {"name": entry["name"], **entry["inputs"]}
            if record is None:
                row.update(status=PENDING, hash=entry["hash"])
            else:
                summary = {
                    (f"run_{k}" if k in _RESERVED else k): v
                    for k, v in (record.get("summary") or {}).items()
                    if k != "case"  # the engine's copy of the case name
                }
                row.update(summary)
                row.update({k: record.get(k) for k in TAIL_COLUMNS})
                current = record.get("hash") == entry["hash"]
                row["status"] = record.get("status", FAILED) if current else STALE
            rows.append(row)
        return rows

    def write_table(self, rows: Iterable[Mapping[str, Any]] | None = None) -> Path:
        """Rebuilds ``campaign.csv`` (atomically) from the records; returns its path."""
        rows = self.table_rows() if rows is None else list(rows)
        manifest = self.read_manifest()
        inputs = list(manifest.get("input_columns", []))
        seen = set(LEAD_COLUMNS) | set(inputs) | set(TAIL_COLUMNS)
        extra = [k for row in rows for k in row if k not in seen]
        summary = [c for c in MEASURE_COLUMNS if c in extra]
        summary += sorted(set(extra) - set(summary))
        columns = [*LEAD_COLUMNS, *inputs, *summary, *TAIL_COLUMNS]
        buffer = io.StringIO()
        writer = csv.DictWriter(buffer, fieldnames=columns, lineterminator="\n")
        writer.writeheader()
        for row in rows:
            writer.writerow({k: _cell(row.get(k)) for k in columns})
        path = self.root / TABLE
        atomic_write_text(path, buffer.getvalue())
        return path


_RESERVED = set(LEAD_COLUMNS) | set(TAIL_COLUMNS)


def _cell(value: Any) -> str:
    if value is None:
        return ""
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, float):
        return "nan" if math.isnan(value) else repr(value)
    if isinstance(value, (list, dict)):
        return json.dumps(value)
    return str(value)
