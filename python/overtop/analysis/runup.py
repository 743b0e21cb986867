"""Run-up under several criteria for the front: how R depends on what counts as water.

The engine measures run-up at every series sample with one default criterion and four
variants (``runup``, ``runup_strict``, ``runup_highest_particle``, ``runup_film_tip``,
``runup_linked``;
docs/case_reference.md, ``measure.runup``). A thin swash tongue in SPH is a few particles thick
or a single layer, so R depends on where the front is taken to end. This module evaluates a
family of criteria on a run's snapshots so that a user can see that dependence. The engine's
criteria are reproduced exactly, and some not built into the engine are added.

Geometry (all lengths in m): the slope line runs from A = ``slope_start`` to B = ``slope_end``
(``measure.runup.slope``). For a fluid particle, s is the distance along the line from A and n
the distance normal to it (positive on the water's side). Particles "over the slope" have s
between the still-water shoreline s0 and L + 2 dp (L = |B - A|) and -dp <= n <= 4 dp. As in the
engine, spray higher above the slope is ignored. A criterion gives a front position s_f. R is
the elevation of the slope line at s_f above the still-water level (the wetted line, not the
particle's own height): ``R = A_y + min(s_f, L) sin(beta) - swl``.

Criteria (the names are the keys of the result):

``rank_k``
    the k-th furthest particle over the slope. ``rank_1`` is the engine's
    ``runup_highest_particle``; k > 1 discards the k - 1 particles furthest ahead.
``neighbours_n``
    the furthest particle with at least n other fluid particles closer than 2 dp: a body of
    water rather than a droplet (n = 3 is the engine's ``runup``, n = 6 ``runup_strict``).
``depth_f``
    the end of a film at least f dp deep. Bins of width ``bin_width`` along s start at the
    shoreline. A bin's depth is its particles times dp^2 (their area) over its width. The front
    is the far end (furthest particle) of the last bin deeper than f dp, reached from the
    shoreline with at most one shallower bin bridged at a time. With ``bin_width = dp`` and f = 1
    this is the engine's ``runup_film_tip``.
``linked_l``
    the furthest particle joined to the water at the shoreline by a chain of particles over the
    slope, each closer than l dp to the next; the seeds are the particles within l dp of the
    shoreline. With l the kernel's support (``kernel_support`` / ``dp``; ``DEFAULT_SUPPORT_DP``,
    3.39, at the engine's defaults) this is the engine's ``runup_linked``: the water the model holds
    together, however thinly it is spread along the bed, without the particles further than the
    support from all of it (spray, which feels none of it).

Every criterion is evaluated on each snapshot, and its largest value over the run is the run's
R. Snapshots are usually far apart (``run.output_interval``), so for this analysis run with
a short output interval, e.g. 0.025 s. A front that decelerates smoothly under gravity is then
caught within g sin^2(beta) dt^2 / 8, about 1e-5 m on a 1:10 beach. A criterion that flickers
can still be missed: a clump at the tip that meets the neighbour count for a few steps. On the
Baldock et al. (2012) row d = 0.21 m, H = 0.098 m at 14 mm, ``neighbours_3`` over the
snapshots reads R/d 1.085, and the engine's ``runup`` series, sampled at every
``run.series_interval``, reads 1.239 (docs/validation.md §4.8).
"""

from __future__ import annotations

import math
import tomllib
from collections.abc import Sequence
from dataclasses import dataclass

import numpy as np
from numpy.typing import ArrayLike, NDArray

from overtop.results import FLUID, Run

FloatArray = NDArray[np.float64]

#: The engine's defaults (measure.runup): radius of the neighbour count, in dp; the default
#: criterion's count; the height above the slope beyond which particles are spray, in dp.
NEIGHBOUR_RADIUS_DP = 2.0
DEFAULT_NEIGHBOURS = 3
SPRAY_HEIGHT_DP = 4.0
#: The kernel support at the engine's defaults, in dp: Wendland C2 reaches 2 h, h = 1.2 sqrt(2) dp.
DEFAULT_SUPPORT_DP = 2.0 * 1.2 * math.sqrt(2.0)


@dataclass(frozen=True)
class Slope:
    """A plane slope and the still water: the line from ``start`` to ``end`` (m), ``swl`` (m)."""

    start: tuple[float, float]
    end: tuple[float, float]
    swl: float

    def __post_init__(self) -> None:
        if not self.length > 0.0:
            raise ValueError(f"slope: start and end must differ, got {self.start} and {self.end}")
        if not self.end[1] > self.start[1]:
            raise ValueError(f"slope: the line must rise from start to end, got {self.start} to "
                             f"{self.end}")

    @property
    def length(self) -> float:
        """L = |end - start| (m), rounded as the engine's measure rounds it."""
        dx, dy = self.end[0] - self.start[0], self.end[1] - self.start[1]
        return math.sqrt(dx * dx + dy * dy)

    @property
    def sin_beta(self) -> float:
        return (self.end[1] - self.start[1]) / self.length

    @property
    def shoreline(self) -> float:
        """s0: where the slope line meets the still water, clamped to [0, L] (m)."""
        return min(max((self.swl - self.start[1]) / self.sin_beta, 0.0), self.length)

    def coordinates(self, x: ArrayLike, y: ArrayLike) -> tuple[FloatArray, FloatArray]:
        """(s, n): distance along the line from start and normal to it, water side positive (m)."""
        L = self.length
        tx, ty = (self.end[0] - self.start[0]) / L, (self.end[1] - self.start[1]) / L
        dx = np.asarray(x, dtype=np.float64) - self.start[0]
        dy = np.asarray(y, dtype=np.float64) - self.start[1]
        return dx * tx + dy * ty, dy * tx - dx * ty

    def elevation(self, s: float) -> float:
        """Height of the slope line above still water at s (m), s capped at L."""
        return self.start[1] + min(s, self.length) * self.sin_beta - self.swl


def _neighbour_counts(x: FloatArray, y: FloatArray, pick: NDArray[np.intp], radius: float,
                      chunk: int = 256) -> NDArray[np.int64]:
    """For each index in ``pick``, the other points closer than ``radius`` (m), in chunks."""
    counts = np.empty(len(pick), dtype=np.int64)
    r2 = radius * radius
    for a in range(0, len(pick), chunk):
        p = pick[a:a + chunk]
        px, py = x[p][:, None], y[p][:, None]
        near = (np.abs(x[None, :] - px) < radius) & (np.abs(y[None, :] - py) < radius)
        d2 = np.where(near, (x[None, :] - px) ** 2 + (y[None, :] - py) ** 2, np.inf)
        counts[a:a + chunk] = np.count_nonzero(d2 < r2, axis=1) - 1  # less the point itself
    return counts


def _film_front(s: FloatArray, s0: float, s_end: float, width: float, needed: float) -> float:
    """Far end of the last bin (from s0, width m) holding >= needed particles, bridging single
    shallower bins; NaN if the first wet bin is never reached."""
    nbins = int(math.floor(s_end / width)) + 1
    b = (s / width).astype(np.int64)
    count = np.bincount(b, minlength=nbins)[:nbins]
    far = np.full(nbins, -np.inf)
    np.maximum.at(far, b, s)
    last, gap = -1, 0
    for k in range(int(s0 / width), nbins):
        if count[k] >= needed:
            last, gap = k, 0
        else:
            gap += 1
            if gap > 1:
                break
    return float(far[last]) if last >= 0 else math.nan


def _linked_front(s: FloatArray, x: FloatArray, y: FloatArray, s0: float, link: float) -> float:
    """Furthest s (m) of the points joined to the shoreline s0 by links shorter than ``link``
    (m), seeded by the points within ``link`` of it; NaN where there are none. Breadth first,
    each point's partners among the points within ``link`` of it in s (the set joined is the
    engine's, which visits them in another order)."""
    order = np.argsort(s, kind="stable")
    ss, xs, ys = s[order], x[order], y[order]
    joined = ss < s0 + link
    frontier = np.flatnonzero(joined)
    if frontier.size == 0:
        return math.nan
    lo = np.searchsorted(ss, ss - link, side="right")
    hi = np.searchsorted(ss, ss + link, side="left")
    link2 = link * link
    while frontier.size:
        new: list[NDArray[np.intp]] = []
        for k in frontier:
            cand = np.arange(lo[k], hi[k])
            cand = cand[~joined[cand]]
            near = cand[(xs[cand] - xs[k]) ** 2 + (ys[cand] - ys[k]) ** 2 < link2]
            joined[near] = True
            new.append(near)
        frontier = np.concatenate(new) if new else np.empty(0, dtype=np.intp)
    return float(ss[joined].max())


def runup_criteria(
    x: ArrayLike, y: ArrayLike, slope: Slope, dp: float, *,
    ranks: Sequence[int] = (1, 3, 5, 10),
    neighbours: Sequence[int] = (1, DEFAULT_NEIGHBOURS, 2 * DEFAULT_NEIGHBOURS),
    depths: Sequence[float] = (0.5, 1.0),
    bin_width: float | None = None,
    links: Sequence[float] = (2.0, DEFAULT_SUPPORT_DP),
) -> dict[str, float]:
    """Run-up (m above still water) of one state of the fluid under each criterion.

    ``x``, ``y``: the fluid particles' positions (m); ``dp``: the particle spacing (m);
    ``bin_width``: the depth criteria's bin width along the slope (m, default 2 dp); ``links``:
    the linked criteria's link lengths (dp). A criterion that no particle meets gives 0, as the
    engine's measure does before the water climbs.
    """
    if not dp > 0.0:
        raise ValueError(f"dp: must be > 0 m, got {dp!r}")
    width = 2.0 * dp if bin_width is None else bin_width
    if not width > 0.0:
        raise ValueError(f"bin_width: must be > 0 m, got {bin_width!r}")
    for k in ranks:
        if k < 1:
            raise ValueError(f"ranks: each must be >= 1, got {k!r}")
    for c in neighbours:
        if c < 1:
            raise ValueError(f"neighbours: each must be >= 1, got {c!r}")
    for f in depths:
        if not f > 0.0:
            raise ValueError(f"depths: each must be > 0 (in dp), got {f!r}")
    for li in links:
        if not li > 0.0:
            raise ValueError(f"links: each must be > 0 (in dp), got {li!r}")
    xf = np.asarray(x, dtype=np.float64)
    yf = np.asarray(y, dtype=np.float64)
    s, n = slope.coordinates(xf, yf)
    s0, s_end = slope.shoreline, slope.length + 2.0 * dp
    over = np.flatnonzero((s >= s0) & (s <= s_end) & (n >= -dp) & (n <= SPRAY_HEIGHT_DP * dp))
    order = over[np.argsort(-s[over], kind="stable")]  # furthest first
    out: dict[str, float] = {}

    def at(s_f: float) -> float:
        return slope.elevation(s_f) if math.isfinite(s_f) else 0.0

    for k in ranks:
        out[f"rank_{k}"] = at(s[order[k - 1]]) if len(order) >= k else 0.0
    # neighbour counts of the furthest particles first, in growing blocks, until each count
    # has been met
    wanted = sorted(set(neighbours))
    found: dict[int, float] = {}
    done = 0
    block = 64
    while done < len(order) and len(found) < len(wanted):
        pick = order[done:done + block]
        counts = _neighbour_counts(xf, yf, pick, NEIGHBOUR_RADIUS_DP * dp)
        for c in wanted:
            if c not in found:
                hit = np.flatnonzero(counts >= c)
                if len(hit):
                    found[c] = s[pick[hit[0]]]
        done += len(pick)
        block *= 2
    for c in neighbours:
        out[f"neighbours_{c}"] = at(found.get(c, math.nan))
    for f in depths:
        # a bin of width w holding m particles is m dp^2 / w deep: f dp needs m >= f w / dp
        needed = math.ceil(f * width / dp - 1e-9)
        out[f"depth_{f:g}"] = at(_film_front(s[over], s0, s_end, width, needed))
    for li in links:
        out[f"linked_{li:g}"] = at(_linked_front(s[over], xf[over], yf[over], s0, li * dp))
    return out


def slope_of(run: Run) -> Slope:
    """The run's ``measure.runup.slope`` and still-water level (from the case it ran)."""
    case = tomllib.loads(run.case_text)
    try:
        (a, b) = case["measure"]["runup"]["slope"]
    except (KeyError, TypeError, ValueError) as e:
        raise ValueError(f"{run.path}: the case has no measure.runup.slope") from e
    return Slope(start=(float(a[0]), float(a[1])), end=(float(b[0]), float(b[1])),
                 swl=float(run.attrs["still_water_level"]))


def runup_sensitivity(
    run: Run, *,
    ranks: Sequence[int] = (1, 3, 5, 10),
    neighbours: Sequence[int] = (1, DEFAULT_NEIGHBOURS, 2 * DEFAULT_NEIGHBOURS),
    depths: Sequence[float] = (0.5, 1.0),
    bin_width: float | None = None,
    links: Sequence[float] | None = None,
) -> dict[str, float]:
    """Largest run-up over the run's snapshots under each criterion (m above still water).

    The criteria are those of :func:`runup_criteria`, with the same arguments, on the run's
    slope (:func:`slope_of`) and spacing; ``links`` defaults to 2 dp and the run's kernel
    support (the engine's ``runup_linked``). The result also holds ``snapshots``, the number of
    snapshots evaluated, and ``runup_series``, the largest of the engine's own ``runup`` series
    (sampled more often, so it may exceed ``neighbours_3``).
    """
    slope = slope_of(run)
    dp = float(run.attrs["dp"])
    if links is None:
        links = (2.0, float(run.attrs["kernel_support"]) / dp)
    best: dict[str, float] = {}
    for i in range(run.n_snapshots):
        snap = run.snapshot(i)
        fluid = snap.type == FLUID
        r = runup_criteria(snap.x[fluid], snap.y[fluid], slope, dp, ranks=ranks,
                           neighbours=neighbours, depths=depths, bin_width=bin_width,
                           links=links)
        for k, v in r.items():
            best[k] = max(best.get(k, 0.0), v)
    best["snapshots"] = float(run.n_snapshots)
    best["runup_series"] = run.runup_max
    return best
