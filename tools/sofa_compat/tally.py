"""Counts over the scene results: the figures and rankings of the report.

Every list is sorted (by count, then by name), so that the same results give
the same text. A scene blocked by several things counts once for each.
"""

from collections import defaultdict
from dataclasses import dataclass

from . import families
from . import messages as m


@dataclass(frozen=True)
class Ranked:
    name: str
    scenes: int  # scenes it blocks
    only: int  # scenes it alone blocks
    family: str  # the family's key, or ""


def summary(results):
    """[(label, count)]: the headline figures."""
    return [
        ("scenes", len(results)),
        ("load (flexgraph check passes)", sum(r.loads for r in results)),
        ("run 20 steps", sum(r.runs for r in results)),
        ("blocked at check", sum(r.stage == "check" for r in results)),
        ("load but fail at run", sum(r.stage == "run" for r in results)),
        ("crash (signal)", _count_category(results, m.CRASH)),
        ("hang (timeout)", _count_category(results, m.HANG)),
        ("memory blow-up", _count_category(results, m.MEMORY)),
    ]


def _count_category(results, category):
    return sum(any(b.category == category for b in r.blockers) for r in results)


def categories(results):
    """[(category, scenes in it, scenes in it alone)] in display order, empty ones left out."""
    rows = []
    for category in m.CATEGORIES:
        having = [r for r in results if any(b.category == category for b in r.blockers)]
        alone = [r for r in having if all(b.category == category for b in r.blockers)]
        if having:
            rows.append((category, len(having), len(alone)))
    return rows


def ranking(results, category):
    """The details of one category (tags, Tag.attribute, files...), ranked by the scenes they block."""
    scenes = defaultdict(int)
    only = defaultdict(int)
    for r in results:
        details = {b.detail for b in r.blockers if b.category == category}
        for d in details:
            scenes[d] += 1
        if len(details) == 1 and all(b.category == category for b in r.blockers):
            only[next(iter(details))] += 1
    rows = []
    for name, count in scenes.items():
        family = families.family_of(name) if category == m.UNKNOWN_COMPONENT else None
        rows.append(Ranked(name, count, only[name], family.key if family else ""))
    return sorted(rows, key=lambda row: (-row.scenes, -row.only, row.name))


def blocked_only_by(results, allowed):
    """The scenes whose every blocker is an unknown component of the families `allowed`,
    with those components."""
    found = []
    for r in results:
        if not r.blockers:
            continue
        tags = sorted(b.detail for b in r.blockers if b.category == m.UNKNOWN_COMPONENT)
        if len(tags) != len(r.blockers):
            continue
        owners = [families.family_of(t) for t in tags]
        if all(f in allowed for f in owners):
            found.append((r.scene, tags))
    return sorted(found)


def blocked_by_family(results, family):
    """[(scene, tags)]: the scenes that miss at least one component of `family`, with those."""
    found = []
    for r in results:
        tags = sorted(b.detail for b in r.blockers if b.category == m.UNKNOWN_COMPONENT and family.contains(b.detail))
        if tags:
            found.append((r.scene, tags))
    return sorted(found)


def next_issue_groups(results):
    """[(title, [(scene, tags)])]: the scenes blocked only by issue 15's
    components, only by issue 16's, and only by both together."""
    groups = []
    for family in families.NEXT_ISSUES:
        groups.append((f"Blocked only by {family.title}", blocked_only_by(results, (family,))))
    singles = {scene for _, rows in groups for scene, _ in rows}
    both = [row for row in blocked_only_by(results, families.NEXT_ISSUES) if row[0] not in singles]
    titles = " and ".join(f"issue {f.key}" for f in families.NEXT_ISSUES)
    groups.append((f"Blocked only by {titles} together", both))
    return groups


def failures(results, category):
    """[(scene, detail, first error)] of the scenes with a blocker of `category`."""
    rows = []
    for r in results:
        for b in r.blockers:
            if b.category == category:
                rows.append((r.scene, b.detail, r.first_error))
    return sorted(rows)
