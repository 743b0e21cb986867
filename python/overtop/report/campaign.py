"""Campaign report: many SPH runs against the formulas.

Every run goes through :func:`overtop.report.single.compare_run`; the report then shows

* SPH vs formula on log axes for every formula (q for wave trains, V for solitary waves), the
  1:1 line and a factor 3 either side, formulas outside their validity range as open markers;
* the design chart of the wave-train runs: Owen's Q* = q/(g Hm0 Tm02) against
  R* = Rc/(Tm02 √(g Hm0)) with the Owen (1980) and Besley (1999) curves of each slope, and the
  EurOtop form q/√(g Hm0³) against Rc/Hm0 with the EurOtop (2018) and TAW (2002) mean curves;
* the run-up chart of the solitary runs: R/d against H/d with the Synolakis (1987),
  Li & Raichlen (2001) and Hall & Watts (1953) laws for each slope and the breaking limit;
* per-formula statistics of SPH/formula (geometric mean, scatter of log10) and the validity
  messages, run by run.

Runs that cannot be analysed (no gauges, no case text, ...) are listed with the reason, not
dropped silently.
"""

from __future__ import annotations

import math
import os
import warnings
from collections import defaultdict
from collections.abc import Iterable, Sequence
from dataclasses import dataclass
from pathlib import Path
from typing import Any

import numpy as np
from matplotlib.figure import Figure

from overtop.empirical import (
    BESLEY1999,
    EUROTOP2018_MEAN,
    OWEN1980,
    TAW2002_MEAN,
    G,
    ValidityWarning,
    eurotop2018,
    hall_watts1953_runup,
    li_raichlen2001_runup,
    seed_study_runup_power,
    synolakis1987_breaking_limit,
    synolakis1987_runup,
    taw2002,
)
from overtop.empirical.solitary import STUDY_COT_BETA

from .html import (
    BulletList,
    FigureBlock,
    Paragraph,
    ReportFiles,
    Section,
    Table,
    new_figure,
    write_report_files,
)
from .single import CSV_COLUMNS, Comparison, RunComparison, RunLike, compare_run

#: Factor either side of the 1:1 line drawn in the scatter plots.
SCATTER_FACTOR = 3.0


@dataclass(frozen=True)
class CampaignEntry:
    """One run of a campaign: its comparison, or the reason it could not be analysed."""

    path: Path
    comparison: RunComparison | None
    error: str | None = None


def compare_campaign(
    runs: Iterable[RunLike | RunComparison],
    *,
    gauge: int | None = None,
    window: tuple[float, float] | None = None,
) -> list[CampaignEntry]:
    """:func:`compare_run` for each run (paths, :class:`~overtop.Run` objects or finished
    comparisons); a run that fails is kept with its error message."""
    out: list[CampaignEntry] = []
    for run in runs:
        if isinstance(run, RunComparison):
            out.append(CampaignEntry(run.path, run))
            continue
        path = Path(getattr(run, "path", run))  # type: ignore[arg-type]
        try:
            out.append(CampaignEntry(path, compare_run(run, gauge=gauge, window=window)))
        except (ValueError, KeyError, OSError) as exc:
            out.append(CampaignEntry(path, None, f"{type(exc).__name__}: {exc}"))
    return out


def _ok(entries: Sequence[CampaignEntry]) -> list[RunComparison]:
    return [e.comparison for e in entries if e.comparison is not None]


# --------------------------------------------------------------------------------------------
# figures
# --------------------------------------------------------------------------------------------

_MARKERS = "osD^v<>pPX*h"


def _style(i: int) -> tuple[str, str]:
    return f"C{i % 10}", _MARKERS[(i // 10 + i) % len(_MARKERS)]


def plot_overtopping_scatter(comps: Sequence[RunComparison]) -> Figure:
    """SPH against each formula on log axes: q (wave trains) and V (solitary waves)."""
    quantities = [q for q in ("q", "V")
                  if any(c.quantity == q for rc in comps for c in rc.evaluated)]
    fig = new_figure(9.0, 4.6 * max(len(quantities), 1))
    if not quantities:
        ax = fig.subplots()
        ax.text(0.5, 0.5, "no overtopping formula could be evaluated", ha="center",
                va="center")
        ax.set_axis_off()
        return fig
    axes = fig.subplots(len(quantities), 1, squeeze=False)[:, 0]
    for ax, q in zip(axes, quantities, strict=True):
        points: dict[str, list[tuple[float, float, bool]]] = defaultdict(list)
        dropped = 0
        for rc in comps:
            for c in rc.evaluated:
                if c.quantity != q:
                    continue
                if c.predicted > 0 and c.measured > 0:
                    points[c.label].append((c.predicted, c.measured,
                                            c.status == "outside validity"))
                else:
                    dropped += 1
        allv: list[float] = []
        for i, (label, pts) in enumerate(sorted(points.items())):
            color, marker = _style(i)
            x = np.array([p[0] for p in pts])
            y = np.array([p[1] for p in pts])
            out = np.array([p[2] for p in pts])
            allv += list(x) + list(y)
            if (~out).any():
                ax.plot(x[~out], y[~out], marker, color=color, ls="none", ms=6, label=label)
            if out.any():
                ax.plot(x[out], y[out], marker, mfc="none", mec=color, ls="none", ms=6,
                        label=f"{label} (outside validity)")
        unit = "m³/s per m" if q == "q" else "m³/m"
        name = "mean discharge q" if q == "q" else "overtopped volume V"
        if allv:
            lo, hi = min(allv) / 2.0, max(allv) * 2.0
            xx = np.array([lo, hi])
            ax.plot(xx, xx, "k-", lw=0.8, label="1:1")
            ax.plot(xx, xx * SCATTER_FACTOR, "k:", lw=0.7, label=f"×{SCATTER_FACTOR:g}, "
                    f"÷{SCATTER_FACTOR:g}")
            ax.plot(xx, xx / SCATTER_FACTOR, "k:", lw=0.7)
            ax.set_xscale("log")
            ax.set_yscale("log")
            ax.set_xlim(lo, hi)
            ax.set_ylim(lo, hi)
            ax.legend(fontsize=6, loc="upper left", bbox_to_anchor=(1.02, 1.0))
        else:
            ax.text(0.5, 0.5, "no positive pair to plot", ha="center", va="center",
                    transform=ax.transAxes)
        ax.set_xlabel(f"formula {name} ({unit})")
        ax.set_ylabel(f"SPH {name} ({unit})")
        if dropped:
            ax.set_title(f"{dropped} pair(s) with a zero value not shown", fontsize=8)
        ax.grid(alpha=0.3, which="both")
    return fig


def _owen_groups(rc: RunComparison) -> tuple[float, float] | None:
    w, st = rc.waves, rc.structure
    q, Rc = rc.measured.mean_discharge, st.freeboard
    if Rc is None or not (w.hm0 > 0 and w.tm02 > 0) or not math.isfinite(q):
        return None
    return Rc / (w.tm02 * math.sqrt(G * w.hm0)), q / (G * w.hm0 * w.tm02)


def _eurotop_groups(rc: RunComparison) -> tuple[float, float] | None:
    w, st = rc.waves, rc.structure
    q, Rc = rc.measured.mean_discharge, st.freeboard
    if Rc is None or not w.hm0 > 0 or not math.isfinite(q):
        return None
    return Rc / w.hm0, q / math.sqrt(G * w.hm0**3)


def plot_design_chart(comps: Sequence[RunComparison]) -> Figure:
    """Wave-train runs on the dimensionless overtopping charts, with the formula curves."""
    fig = new_figure(10.0, 4.4)
    ax1, ax2 = fig.subplots(1, 2)
    trains = [rc for rc in comps if not rc.structure.solitary]
    cots = sorted({round(rc.structure.cot_alpha, 3) for rc in trains
                   if rc.structure.cot_alpha is not None and rc.structure.cot_alpha > 0})

    # (a) Owen's groups
    rs = np.linspace(0.0, 0.45, 200)
    for i, cot in enumerate(cots):
        for coef, ls in ((OWEN1980, "-"), (BESLEY1999, "--")):
            if coef.covers(cot):
                A, B = (float(v) for v in coef.at(cot))
                ax1.plot(rs, A * np.exp(-B * rs), ls, color=f"C{i}", lw=0.9,
                         label=f"{coef.name} 1:{cot:g}")
    ax1.axvspan(0.05, 0.30, color="0.93", zorder=0, label="Owen validity 0.05 < R* < 0.30")
    pts = [(g, rc) for rc in trains if (g := _owen_groups(rc)) is not None]
    for (x, y), _ in pts:
        if y > 0:
            ax1.plot([x], [y], "ko", ms=5)
    if pts:
        ax1.plot([], [], "ko", ms=5, label="SPH")
    ax1.set_yscale("log")
    ax1.set_ylim(1e-7, 1e-1)
    ax1.set_xlabel("R* = Rc / (Tm02 √(g Hm0))")
    ax1.set_ylabel("Q* = q / (g Hm0 Tm02)")
    ax1.set_title("Owen (1980) groups", fontsize=9)
    ax1.legend(fontsize=6)
    ax1.grid(alpha=0.3, which="both")

    # (b) EurOtop groups: the maximum (non-breaking) curve and the breaking curve at the
    # campaign's median xi for each slope
    x = np.linspace(1e-3, 3.0, 200)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", ValidityWarning)
        q_max = EUROTOP2018_MEAN.a_n * np.exp(-((EUROTOP2018_MEAN.c_n * x) ** 1.3))
        ax2.plot(x, q_max, "k-", lw=1.0, label="EurOtop 2018 mean, maximum")
        for i, cot in enumerate(cots):
            xis = [float(c.row.result.groups["xi"]) for rc in trains
                   for c in rc.evaluated
                   if rc.structure.cot_alpha is not None
                   and round(rc.structure.cot_alpha, 3) == cot
                   and c.row.coefficients == "EurOtop2018-mean" and c.row.result is not None
                   and "xi" in c.row.result.groups]
            if not xis:
                continue
            xi = float(np.median(xis))
            # Hm0 = 1 m and the Tm-1,0 that gives this xi on this slope
            tm10 = xi * math.sqrt(2.0 * math.pi / G) * cot
            e = eurotop2018(1.0, tm10, x, cot, coefficients=EUROTOP2018_MEAN)
            t = taw2002(1.0, tm10, x, cot, coefficients=TAW2002_MEAN)
            ax2.plot(x, np.asarray(e.value) / math.sqrt(G), "-", color=f"C{i}", lw=0.9,
                     label=f"EurOtop 2018 mean, 1:{cot:g}, ξ = {xi:.3g}")
            ax2.plot(x, np.asarray(t.value) / math.sqrt(G), "--", color=f"C{i}", lw=0.9,
                     label=f"TAW 2002 mean, 1:{cot:g}, ξ = {xi:.3g}")
    pts2 = [g for rc in trains if (g := _eurotop_groups(rc)) is not None and g[1] > 0]
    for gx, gy in pts2:
        ax2.plot([gx], [gy], "ko", ms=5)
    if pts2:
        ax2.plot([], [], "ko", ms=5, label="SPH")
    ax2.set_yscale("log")
    ax2.set_ylim(1e-7, 1.0)
    ax2.set_xlabel("Rc / Hm0")
    ax2.set_ylabel("q / √(g Hm0³)")
    ax2.set_title("EurOtop groups", fontsize=9)
    ax2.legend(fontsize=6)
    ax2.grid(alpha=0.3, which="both")
    if not trains:
        for ax in (ax1, ax2):
            ax.text(0.5, 0.5, "no wave-train runs", ha="center", va="center",
                    transform=ax.transAxes)
    return fig


def plot_solitary_runup(comps: Sequence[RunComparison]) -> Figure:
    """R/d against H/d of the solitary runs, with the run-up laws of each slope."""
    fig = new_figure(8.0, 4.8)
    ax = fig.subplots()
    sol = [rc for rc in comps if rc.structure.solitary and rc.structure.cot_alpha]
    cots = sorted({round(float(rc.structure.cot_alpha), 3) for rc in sol
                   if rc.structure.cot_alpha})
    ratios = [rc.waves.H / rc.structure.depth for rc in sol]
    hi = max(ratios + [0.1]) * 1.3
    h = np.linspace(hi / 400.0, hi, 300)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore", ValidityWarning)
        for i, cot in enumerate(cots):
            color = f"C{i}"
            ax.plot(h, synolakis1987_runup(h, 1.0, cot).value, "-", color=color, lw=1.0,
                    label=f"Synolakis (1987), 1:{cot:g}")
            ax.plot(h, li_raichlen2001_runup(h, 1.0, cot).value, "--", color=color, lw=0.9,
                    label=f"Li & Raichlen (2001), 1:{cot:g}")
            if 1.0 <= cot <= 11.0:
                ax.plot(h, hall_watts1953_runup(h, 1.0, cot).value, ":", color=color, lw=1.0,
                        label=f"Hall & Watts (1953), 1:{cot:g}")
            if abs(cot / STUDY_COT_BETA - 1.0) <= 0.02:
                ax.plot(h, seed_study_runup_power(h, 1.0, cot).value, "-.", color=color,
                        lw=0.9, label="reference study power fit")
            lim = float(synolakis1987_breaking_limit(cot))
            if lim < hi:
                ax.axvline(lim, color=color, lw=0.7, ls=(0, (1, 3)),
                           label=f"breaking limit 1:{cot:g} (H/d = {lim:.3g})")
    full = [(rc.waves.H / rc.structure.depth, rc.measured.runup / rc.structure.depth)
            for rc in sol if not rc.measured.runup_truncated and math.isfinite(rc.measured.runup)]
    cut = [(rc.waves.H / rc.structure.depth, rc.measured.runup / rc.structure.depth)
           for rc in sol if rc.measured.runup_truncated and math.isfinite(rc.measured.runup)]
    if full:
        ax.plot(*zip(*full, strict=True), "ko", ms=5, label="SPH")
    if cut:
        ax.plot(*zip(*cut, strict=True), "k^", mfc="none", ms=6,
                label="SPH, truncated at the crest (lower bound)")
    ax.set_xlim(0.0, hi)
    ax.set_ylim(bottom=0.0)
    ax.set_xlabel("H / d")
    ax.set_ylabel("R / d")
    ax.grid(alpha=0.3)
    if sol:
        ax.legend(fontsize=6, loc="upper left", bbox_to_anchor=(1.02, 1.0))
    else:
        ax.text(0.5, 0.5, "no solitary-wave runs", ha="center", va="center",
                transform=ax.transAxes)
    return fig


# --------------------------------------------------------------------------------------------
# tables
# --------------------------------------------------------------------------------------------


def runs_table(entries: Sequence[CampaignEntry]) -> Table:
    rows, classes = [], []
    for e in entries:
        rc = e.comparison
        if rc is None:
            rows.append((e.path.name, "–", "not analysed", None, None, None, None, None, None,
                         None, None, e.error))
            classes.append("na")
            continue
        st, w, m = rc.structure, rc.waves, rc.measured
        rows.append((rc.case_name, st.wave_type, rc.status,
                     w.H if st.solitary else w.hm0, None if st.solitary else w.tp,
                     None if st.solitary else w.tm_minus1_0, st.freeboard,
                     None if st.cot_alpha is None else st.cot_alpha, m.runup, m.volume,
                     m.mean_discharge, f"{len(rc.outside_validity)} of {len(rc.evaluated)} "
                     f"formulas outside validity"))
        classes.append("" if rc.complete else "outside")
    return Table(("case", "wave", "status", "H or Hm0 (m)", "Tp (s)", "Tm-1,0 (s)", "Rc (m)",
                  "cot α", "SPH R (m)", "SPH V (m3/m)", "SPH q (m3/s/m)", "remarks"),
                 rows, classes)


def formula_statistics(comps: Sequence[RunComparison]) -> list[dict[str, Any]]:
    """Per formula and quantity: runs evaluated, outside validity, and the statistics of
    SPH/formula (geometric mean, std of log10, min, max) over the positive pairs."""
    groups: dict[tuple[str, str], list[Comparison]] = defaultdict(list)
    for rc in comps:
        for c in rc.evaluated:
            groups[(c.label, c.quantity)].append(c)
    out = []
    for (label, q), cs in sorted(groups.items()):
        r = np.array([c.ratio for c in cs if math.isfinite(c.ratio) and c.ratio > 0])
        lg = np.log10(r) if r.size else np.zeros(0)
        out.append({
            "formula": label, "quantity": q, "runs": len(cs),
            "outside_validity": sum(c.status == "outside validity" for c in cs),
            "pairs": int(r.size),
            "geometric_mean_ratio": float(10 ** lg.mean()) if r.size else float("nan"),
            "std_log10_ratio": float(lg.std(ddof=1)) if r.size > 1 else float("nan"),
            "min_ratio": float(r.min()) if r.size else float("nan"),
            "max_ratio": float(r.max()) if r.size else float("nan"),
        })
    return out


def _stats_table(stats: Sequence[dict[str, Any]]) -> Table:
    return Table(("formula [coefficients]", "quantity", "runs", "outside validity",
                  "positive pairs", "SPH/formula, geometric mean", "std log10", "min", "max"),
                 [tuple(s.values()) for s in stats])


def _validity_list(comps: Sequence[RunComparison]) -> list[str]:
    by_formula: dict[str, list[str]] = defaultdict(list)
    for rc in comps:
        for c in rc.outside_validity:
            msgs = "; ".join(c.row.validity)
            by_formula[c.label].append(f"{rc.case_name} ({msgs})")
    return [f"{label}: " + " | ".join(runs) for label, runs in sorted(by_formula.items())]


# --------------------------------------------------------------------------------------------
# report
# --------------------------------------------------------------------------------------------


def campaign_sections(entries: Sequence[CampaignEntry], name: str) -> list[Section]:
    """The sections of a campaign report."""
    comps = _ok(entries)
    failed = [e for e in entries if e.comparison is None]
    n_sol = sum(rc.structure.solitary for rc in comps)
    summary = Section("summary", "Summary").add(
        Paragraph(f"Campaign {name!r}: {len(entries)} run(s), {len(comps)} analysed "
                  f"({n_sol} solitary, {len(comps) - n_sol} wave train), {len(failed)} not "
                  "analysed."),
        BulletList([f"{e.path}: {e.error}" for e in failed]) if failed else Paragraph(
            "Every run was analysed."),
    )
    runs = Section("runs", "Runs").add(runs_table(entries))
    scatter = Section("scatter", "SPH vs formula (overtopping)").add(
        FigureBlock(plot_overtopping_scatter(comps), "SPH vs formula scatter",
                    "SPH against each formula on log axes (q for wave trains, V for solitary "
                    f"waves); the 1:1 line and a factor {SCATTER_FACTOR:g} either side; open "
                    "markers: the formula is outside its validity range for that run."))
    design = Section("design", "Design chart: Q* vs R*").add(
        FigureBlock(plot_design_chart(comps), "design chart",
                    "Wave-train runs in Owen's groups (left, Owen 1980 and Besley 1999 "
                    "curves per slope, validity range shaded) and in EurOtop's groups (right, "
                    "EurOtop 2018 and TAW 2002 mean curves at the median ξ of each slope)."))
    if n_sol == len(comps):
        design.add(Paragraph("No wave-train runs: the chart has no SPH points.", "note"))
    runup = Section("runup", "Run-up: R/d vs H/d").add(
        FigureBlock(plot_solitary_runup(comps), "solitary run-up chart",
                    "Solitary runs: maximum run-up against wave height, both over the depth, "
                    "with the run-up laws of each slope (Synolakis 1987, Li & Raichlen 2001, "
                    "Hall & Watts 1953 on 1:1–1:11) and the Synolakis breaking limit; open "
                    "triangles: the front reached the crest, a lower bound."))
    if n_sol == 0:
        runup.add(Paragraph("No solitary-wave runs: the chart has no SPH points.", "note"))
    stats = formula_statistics(comps)
    stat_sec = Section("statistics", "Statistics per formula").add(
        _stats_table(stats),
        Paragraph("SPH/formula over the runs where both are positive; std log10 is the scatter "
                  "of log10(SPH/formula).", "note"))
    validity = Section("validity", "Formulas outside their validity range").add(
        BulletList(_validity_list(comps)))
    return [summary, runs, scatter, design, runup, stat_sec, validity]


def write_campaign_report(
    runs: Iterable[RunLike | RunComparison],
    out_dir: str | os.PathLike[str] = ".",
    *,
    name: str = "campaign",
    gauge: int | None = None,
    window: tuple[float, float] | None = None,
) -> ReportFiles:
    """Writes ``<name>.html``, ``<name>.md`` and ``<name>.csv`` (every run × formula) for a set
    of runs into ``out_dir``; ``gauge`` and ``window`` apply to every run."""
    entries = compare_campaign(runs, gauge=gauge, window=window)
    if not entries:
        raise ValueError("runs: no run given")
    rows = [row for rc in _ok(entries) for row in rc.rows()]
    return write_report_files(
        out_dir, name, f"overtop campaign report: {name}", campaign_sections(entries, name),
        rows, CSV_COLUMNS,
        subtitle=f"{len(entries)} SPH run(s) compared with the empirical formulas.")
