"""Reading pybullet's contact points as Kautham's verdicts: the margins a contact subtracts, stale
manifold points, and when a contact decides a pair without the exact copies (see pybullet_world.py)."""

from __future__ import annotations

import math
from dataclasses import dataclass

MARGIN = 0.001      # Bullet's margin around convex pieces (pybullet cannot change it on multibody links)
BREAKING = 1e-5     # contactBreakingThreshold: contacts reported, and AABB padding, beyond the margins
TRUST = 1e-4        # a new point this far past the contact limit on an obstacle pair decides alone
STATIC_GROUP, STATIC_MASK = 2, -1 ^ 2   # Bullet's filter of static bodies (StaticFilter)


def sort_points(points, margin: dict, touch: float, concave: set, seen: dict | None,
                record: dict, trust: float = TRUST) -> tuple[dict, tuple | None]:
    """Read one detection pass: (pairs to re-test by a fresh query -> their worst excess, a pair
    decided colliding without one, or None); records each obstacle pair's points in `record`.

    Bullet's persistent manifolds keep a point from an earlier pass while its bodies move along its
    normal (a point is dropped only after BREAKING of sliding or of separation), so a deep point can
    be stale: a finger that went through a glass wall still reports the wall, deeper and deeper.
    Between two passes a stale point's position on a static obstacle stays bit for bit the same (the
    manifold recomputes it from the obstacle's unchanged frame), while the narrow phase's new points
    land elsewhere.  So a point deeper than TRUST on an obstacle pair decides alone when that position
    was not reported by the previous pass (`seen`, None when unknown); every other pair past the
    limit, and every obstacle pair (its triangles share one 4-point manifold, which can lose the
    deepest point), gets a fresh query.  Pairs of two moving bodies always get one.
    """
    pairs: dict[tuple, float] = {}
    deep = None
    for cp in points:
        a, b = cp[1], cp[2]
        ma, mb = margin[a], margin[b]
        if ma.__class__ is tuple:
            ma = ma[cp[3] + 1]
        if mb.__class__ is tuple:
            mb = mb[cp[4] + 1]
        limit = touch - ma - mb
        excess = cp[8] - limit
        ca = a in concave
        if ca or b in concave:
            key = (a, b, cp[3], cp[4], limit)
            where = cp[5] if ca else cp[6]
            got = record.get(key)
            if got is None:
                record[key] = got = set()
            got.add(where)
            if (deep is None and excess < -trust and seen is not None
                    and where not in seen.get(key, ())):
                deep = key
        elif excess < 0.0:
            key = (a, b, cp[3], cp[4], limit)
        else:
            continue
        if excess < pairs.get(key, math.inf):
            pairs[key] = excess
    return pairs, deep


def per_link(values: list[float]) -> float | tuple:
    """One number when every link has the same, else a tuple indexed by pybullet link index + 1."""
    return values[0] if len(set(values)) == 1 else tuple(values)


def margin_of(margin: float | tuple, link: int) -> float:
    """The margin a body's link subtracts: one number for the body, or one per pybullet link index + 1."""
    return margin[link + 1] if margin.__class__ is tuple else margin


@dataclass
class Certainty:
    """When a fresh query's contact decides a pair without the exact copies (see `certain`); it
    reads a world's per-body records (the same dicts, kept up to date by the world)."""

    dev: dict            # robot body -> how much its pieces were simplified (per link)
    solid: set           # bodies of closed convex obstacle parts
    wmin: dict           # robot / held body -> thinnest piece (per link)
    margin: dict         # body -> the margin its links subtract

    def band(self, a: int, b: int, la: int, lb: int) -> float:
        """How much closer than a pair's simplified pieces its exact hulls can be (0 for exact pieces)."""
        dev = self.dev
        return margin_of(dev.get(a, 0.0), la) + margin_of(dev.get(b, 0.0), lb)

    def certain(self, d: float, limit: float, a: int, b: int, la: int, lb: int) -> bool:
        """Does a pair a fresh query puts at d <= limit touch for sure?  Not when it is within the band
        of simplified pieces, nor when a piece may lie wholly inside a closed convex obstacle part (it
        then touches no triangle): a piece inside a convex part is at least its own thinnest width deep,
        so a shallower contact crosses the part's surface.  Otherwise the exact copies decide."""
        if d > limit - self.band(a, b, la, lb):
            return False
        solid = self.solid
        if b in solid:
            other, link, part = a, la, b
        elif a in solid:
            other, link, part = b, lb, a
        else:
            return True
        depth = -d - MARGIN - self.margin[part]          # of the piece's core (Bullet's margins taken off)
        return depth < 0.9 * margin_of(self.wmin.get(other, 0.0), link)


__all__ = ["BREAKING", "MARGIN", "STATIC_GROUP", "STATIC_MASK", "TRUST", "Certainty", "margin_of", "per_link",
           "sort_points"]
