"""Assembly of self-contained reports: HTML with embedded PNG figures, Markdown and CSV tables.

Nothing here knows about runs or formulas: a report is a list of :class:`Section` objects, each a
sequence of blocks (paragraphs, tables, figures, lists). :func:`render_html` writes one HTML page
with its CSS inline and every figure as a base64 PNG (no network, no external files);
:func:`render_markdown` writes the same sections as Markdown (figures become a note that they are
in the HTML report). Figures are :class:`matplotlib.figure.Figure` objects drawn with the Agg
canvas, never through ``pyplot``, so no global backend or figure state is touched.
"""

from __future__ import annotations

import base64
import csv
import html
import io
import math
import os
from collections.abc import Iterable, Iterator, Mapping, Sequence
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

from matplotlib.backends.backend_agg import FigureCanvasAgg
from matplotlib.figure import Figure

#: Resolution of the embedded PNG figures (dots per inch).
FIGURE_DPI = 110

_CSS = """
body { font-family: system-ui, -apple-system, "Segoe UI", Helvetica, Arial, sans-serif;
       margin: 1.5em auto; max-width: 72em; padding: 0 1em; color: #1b1b1b; line-height: 1.4; }
h1 { font-size: 1.6em; border-bottom: 2px solid #345; padding-bottom: .2em; }
h2 { font-size: 1.25em; margin-top: 1.6em; border-bottom: 1px solid #bbb; }
table { border-collapse: collapse; margin: .6em 0 1em 0; font-size: .88em; }
th, td { border: 1px solid #c8c8c8; padding: .25em .55em; text-align: left; vertical-align: top; }
th { background: #eef1f5; }
tr.outside td { background: #fff3e0; }
tr.na td { color: #777; background: #f6f6f6; }
td.num { text-align: right; font-variant-numeric: tabular-nums; white-space: nowrap; }
figure { margin: .8em 0 1.2em 0; }
figure img { max-width: 100%; border: 1px solid #ddd; }
figcaption { font-size: .85em; color: #444; margin-top: .3em; }
p.note { font-size: .9em; color: #444; }
.warn { color: #a03000; font-weight: 600; }
nav ul { columns: 2; font-size: .9em; }
"""


@dataclass(frozen=True)
class Table:
    """A table: column headers and rows of cell values (formatted by :func:`fmt`).

    ``row_classes`` optionally gives a CSS class per row (``"outside"``, ``"na"``) for the HTML.
    """

    headers: Sequence[str]
    rows: Sequence[Sequence[Any]]
    row_classes: Sequence[str] | None = None
    caption: str = ""


@dataclass(frozen=True)
class FigureBlock:
    """A figure to embed, with its alternative text and caption."""

    figure: Figure
    alt: str
    caption: str = ""


@dataclass(frozen=True)
class Paragraph:
    """A paragraph of plain text (escaped in HTML); ``kind`` ``"note"`` or ``"warn"`` styles it."""

    text: str
    kind: str = ""


@dataclass(frozen=True)
class BulletList:
    """A list of plain-text items."""

    items: Sequence[str]


Block = Table | FigureBlock | Paragraph | BulletList


@dataclass
class Section:
    """One titled section of a report; ``id`` is the HTML anchor (``id="..."``)."""

    id: str
    title: str
    blocks: list[Block] = field(default_factory=list)

    def add(self, *blocks: Block) -> Section:
        """Append blocks; returns the section for chaining."""
        self.blocks.extend(blocks)
        return self


# --------------------------------------------------------------------------------------------
# formatting
# --------------------------------------------------------------------------------------------


def fmt(value: Any, digits: int = 4) -> str:
    """A cell value as text: floats to ``digits`` significant figures, NaN/None as an en dash."""
    if value is None:
        return "–"
    if isinstance(value, bool):
        return "yes" if value else "no"
    if isinstance(value, float):
        if math.isnan(value):
            return "–"
        if math.isinf(value):
            return "∞" if value > 0 else "−∞"
        if value == 0.0:
            return "0"
        return f"{value:.{digits}g}"
    if isinstance(value, (list, tuple)):
        return "; ".join(fmt(v, digits) for v in value)
    return str(value)


def _is_number(value: Any) -> bool:
    return isinstance(value, (int, float)) and not isinstance(value, bool)


# --------------------------------------------------------------------------------------------
# figures
# --------------------------------------------------------------------------------------------


def new_figure(width: float = 7.5, height: float = 4.0) -> Figure:
    """A figure (inches) attached to an Agg canvas, independent of ``pyplot``."""
    fig = Figure(figsize=(width, height), layout="constrained")
    FigureCanvasAgg(fig)
    return fig


def figure_png(fig: Figure, dpi: int = FIGURE_DPI) -> bytes:
    """The figure rendered as PNG bytes by the Agg backend."""
    if not isinstance(fig.canvas, FigureCanvasAgg):
        FigureCanvasAgg(fig)
    buf = io.BytesIO()
    fig.savefig(buf, format="png", dpi=dpi)
    return buf.getvalue()


def figure_data_uri(fig: Figure, dpi: int = FIGURE_DPI) -> str:
    """``data:image/png;base64,...`` of the figure, for an ``<img src>``."""
    return "data:image/png;base64," + base64.b64encode(figure_png(fig, dpi)).decode("ascii")


# --------------------------------------------------------------------------------------------
# HTML
# --------------------------------------------------------------------------------------------


def _table_html(t: Table) -> str:
    out = ["<table>"]
    if t.caption:
        out.append(f"<caption>{html.escape(t.caption)}</caption>")
    out.append("<thead><tr>" + "".join(f"<th>{html.escape(h)}</th>" for h in t.headers)
               + "</tr></thead><tbody>")
    classes = list(t.row_classes) if t.row_classes is not None else [""] * len(t.rows)
    for row, cls in zip(t.rows, classes, strict=True):
        attr = f' class="{html.escape(cls)}"' if cls else ""
        cells = []
        for v in row:
            num = ' class="num"' if _is_number(v) else ""
            cells.append(f"<td{num}>{html.escape(fmt(v))}</td>")
        out.append(f"<tr{attr}>" + "".join(cells) + "</tr>")
    out.append("</tbody></table>")
    return "\n".join(out)


def _block_html(b: Block) -> str:
    if isinstance(b, Table):
        return _table_html(b)
    if isinstance(b, FigureBlock):
        cap = f"<figcaption>{html.escape(b.caption)}</figcaption>" if b.caption else ""
        return (f'<figure><img alt="{html.escape(b.alt)}" src="{figure_data_uri(b.figure)}">'
                f"{cap}</figure>")
    if isinstance(b, Paragraph):
        cls = f' class="{html.escape(b.kind)}"' if b.kind else ""
        return f"<p{cls}>{html.escape(b.text)}</p>"
    if isinstance(b, BulletList):
        if not b.items:
            return "<p>(none)</p>"
        return "<ul>" + "".join(f"<li>{html.escape(i)}</li>" for i in b.items) + "</ul>"
    raise TypeError(f"not a report block: {type(b).__name__}")


def render_html(title: str, sections: Sequence[Section], *, subtitle: str = "") -> str:
    """The whole report as one self-contained HTML page (inline CSS, base64 PNG figures)."""
    parts = [
        "<!DOCTYPE html>",
        '<html lang="en"><head><meta charset="utf-8">',
        f"<title>{html.escape(title)}</title>",
        f"<style>{_CSS}</style></head><body>",
        f"<h1>{html.escape(title)}</h1>",
    ]
    if subtitle:
        parts.append(f'<p class="note">{html.escape(subtitle)}</p>')
    parts.append("<nav><ul>" + "".join(
        f'<li><a href="#{html.escape(s.id)}">{html.escape(s.title)}</a></li>' for s in sections)
        + "</ul></nav>")
    for s in sections:
        parts.append(f'<section id="{html.escape(s.id)}"><h2>{html.escape(s.title)}</h2>')
        parts.extend(_block_html(b) for b in s.blocks)
        parts.append("</section>")
    parts.append("</body></html>")
    return "\n".join(parts)


# --------------------------------------------------------------------------------------------
# Markdown and CSV
# --------------------------------------------------------------------------------------------


def _md_cell(v: Any) -> str:
    return fmt(v).replace("|", "\\|").replace("\n", " ")


def markdown_table(headers: Sequence[str], rows: Iterable[Sequence[Any]]) -> str:
    """A GitHub-flavoured Markdown table."""
    lines = ["| " + " | ".join(_md_cell(h) for h in headers) + " |",
             "|" + "|".join("---" for _ in headers) + "|"]
    lines.extend("| " + " | ".join(_md_cell(v) for v in row) + " |" for row in rows)
    return "\n".join(lines)


def render_markdown(title: str, sections: Sequence[Section], *, subtitle: str = "") -> str:
    """The report's text and tables as Markdown; figures are listed by caption only."""
    out = [f"# {title}", ""]
    if subtitle:
        out += [subtitle, ""]
    for s in sections:
        out += [f"## {s.title}", ""]
        for b in s.blocks:
            if isinstance(b, Table):
                if b.caption:
                    out += [f"*{b.caption}*", ""]
                out += [markdown_table(b.headers, b.rows), ""]
            elif isinstance(b, FigureBlock):
                out += [f"*Figure (in the HTML report): {b.caption or b.alt}*", ""]
            elif isinstance(b, Paragraph):
                out += [("**" + b.text + "**") if b.kind == "warn" else b.text, ""]
            elif isinstance(b, BulletList):
                out += ([f"- {i}" for i in b.items] or ["(none)"]) + [""]
    return "\n".join(out).rstrip() + "\n"


def write_csv(path: str | os.PathLike[str], rows: Sequence[Mapping[str, Any]],
              columns: Sequence[str]) -> Path:
    """Writes dictionaries as CSV (full float precision; None and NaN as empty cells)."""

    def cell(v: Any) -> Any:
        if v is None or (isinstance(v, float) and math.isnan(v)):
            return ""
        if isinstance(v, float):
            return repr(v)
        if isinstance(v, (list, tuple)):
            return " | ".join(str(x) for x in v)
        return v

    p = Path(path)
    with p.open("w", newline="", encoding="utf-8") as f:
        w = csv.writer(f)
        w.writerow(columns)
        for r in rows:
            w.writerow([cell(r.get(c)) for c in columns])
    return p


@dataclass(frozen=True)
class ReportFiles:
    """The files a report wrote."""

    html: Path
    markdown: Path
    csv: Path

    def __iter__(self) -> Iterator[Path]:
        return iter((self.html, self.markdown, self.csv))


def write_report_files(
    out_dir: str | os.PathLike[str],
    stem: str,
    title: str,
    sections: Sequence[Section],
    csv_rows: Sequence[Mapping[str, Any]],
    csv_columns: Sequence[str],
    *,
    subtitle: str = "",
) -> ReportFiles:
    """Writes ``<stem>.html``, ``<stem>.md`` and ``<stem>.csv`` into ``out_dir`` (created)."""
    d = Path(out_dir)
    d.mkdir(parents=True, exist_ok=True)
    h = d / f"{stem}.html"
    m = d / f"{stem}.md"
    h.write_text(render_html(title, sections, subtitle=subtitle), encoding="utf-8")
    m.write_text(render_markdown(title, sections, subtitle=subtitle), encoding="utf-8")
    c = write_csv(d / f"{stem}.csv", csv_rows, csv_columns)
    return ReportFiles(html=h, markdown=m, csv=c)
