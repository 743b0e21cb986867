"""Comparison reports: SPH runs against the empirical run-up and overtopping formulas.

One run (:mod:`overtop.report.single`)::

    >>> from overtop.report import compare_run, write_report
    >>> comp = compare_run("runs/case.h5")                      # doctest: +SKIP
    >>> [(c.label, c.predicted, c.measured, c.status) for c in comp.comparisons]  # doctest: +SKIP
    >>> write_report("runs/case.h5")                            # doctest: +SKIP
    ReportFiles(html=.../case_report.html, markdown=.../case_report.md, csv=.../case_report.csv)

Many runs (:mod:`overtop.report.campaign`)::

    >>> from overtop.report import write_campaign_report
    >>> write_campaign_report(sorted(Path("runs").glob("*.h5")), "reports")  # doctest: +SKIP

From the shell: ``overtop report RUN.h5`` or ``overtop report runs/ -o reports``. See
``docs/reports.md``.
"""

from __future__ import annotations

from .campaign import (
    CampaignEntry,
    compare_campaign,
    formula_statistics,
    plot_design_chart,
    plot_overtopping_scatter,
    plot_solitary_runup,
    write_campaign_report,
)
from .html import ReportFiles, Section, render_html, render_markdown
from .single import (
    SIGMA_BANDS,
    Comparison,
    IncidentWaves,
    Measured,
    RunComparison,
    Structure,
    compare_run,
    incident_waves,
    measured,
    run_structure,
    structure_from_case,
    write_report,
)

__all__ = [
    "SIGMA_BANDS",
    "CampaignEntry",
    "Comparison",
    "IncidentWaves",
    "Measured",
    "ReportFiles",
    "RunComparison",
    "Section",
    "Structure",
    "compare_campaign",
    "compare_run",
    "formula_statistics",
    "incident_waves",
    "measured",
    "plot_design_chart",
    "plot_overtopping_scatter",
    "plot_solitary_runup",
    "render_html",
    "render_markdown",
    "run_structure",
    "structure_from_case",
    "write_campaign_report",
    "write_report",
]
