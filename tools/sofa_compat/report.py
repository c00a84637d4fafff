"""The report: the same sections as a terminal table or as Markdown.

A section is a title, a sentence saying what it counts, and a table. Ranked
sections are cut to the top rows on the terminal; the Markdown file holds
every row.
"""

from dataclasses import dataclass, field

from . import families
from . import messages as m
from . import tally


@dataclass
class Section:
    title: str
    note: str
    headers: list
    rows: list
    ranked: bool = False  # long: cut to --top rows on the terminal
    lines: list = field(default_factory=list)  # free text instead of a table


def _ranking_section(results, category, title, what):
    rows = tally.ranking(results, category)
    table = [[str(i + 1), r.name, str(r.scenes), str(r.only)] for i, r in enumerate(rows)]
    headers = ["rank", what, "scenes", "only this"]
    if category == m.UNKNOWN_COMPONENT:
        headers.append("issue")
        for row, r in zip(table, rows):
            row.append(r.family)
    note = (
        f"{len(rows)} distinct; 'scenes': the scenes it blocks, 'only this': the scenes "
        "nothing else blocks (so far: a scene's later problems show once the earlier ones are gone)."
    )
    return Section(title, note, headers, table, ranked=True)


def _failure_section(results, category, title):
    rows = [[scene, detail, first] for scene, detail, first in tally.failures(results, category)]
    return Section(title, "There must be none." if not rows else "", ["scene", "what", "first error"], rows)


def sections(results):
    """The report's sections, in order."""
    out = [
        Section("Summary", "", ["", "scenes"], [[label, str(n)] for label, n in tally.summary(results)]),
        Section(
            "Blocked scenes by category",
            "A scene blocked by several categories counts in each; 'only this': the scenes blocked by that "
            "category alone.",
            ["category", "scenes", "only this"],
            [[c, str(n), str(alone)] for c, n, alone in tally.categories(results)],
        ),
        _ranking_section(
            results, m.UNKNOWN_COMPONENT, "Missing components, ranked by the scenes they block", "component"
        ),
    ]
    legend = "; ".join(f"{f.key}: {f.title[len('issue ' + f.key + ': '):]}" for f in families.FAMILIES)
    out[-1].note += f" Issue: the issue meant to add it ({legend})."
    for category, title, what in (
        (m.UNKNOWN_ATTRIBUTE, "Unknown attributes", "component.attribute"),
        (m.FILE, "Missing or unreadable files", "file"),
        (m.TEMPLATE, "Templates not available", "component and template"),
        (m.PLUGIN, "Missing plugins", "plugin"),
        (m.BAD_VALUE, "Bad values", "component.attribute"),
        (m.OTHER, "Other errors", "message"),
    ):
        if any(b.category == category for r in results for b in r.blockers):
            out.append(_ranking_section(results, category, title, what))
    for category, title in ((m.CRASH, "Crashes"), (m.HANG, "Hangs"), (m.MEMORY, "Memory blow-ups")):
        out.append(_failure_section(results, category, title))
    current = families.MAPPINGS_AND_LOADERS
    rows = tally.blocked_by_family(results, current)
    note = f"{len(rows)} scenes miss a component of {current.title} (none should, once it is done)."
    table = [[scene, ", ".join(tags)] for scene, tags in rows]
    title = f"Blocked by issue {current.key}'s components"
    out.append(Section(title, note, ["scene", "missing components"], table, ranked=True))
    for title, rows in tally.next_issue_groups(results):
        note = f"{len(rows)} scenes: the next issues' work."
        out.append(Section(title, note, ["scene", "missing components"], [[s, ", ".join(t)] for s, t in rows]))
    return out


def scene_table(results):
    """Every scene with its outcome and blockers (the Markdown file's appendix)."""
    rows = []
    for r in sorted(results, key=lambda r: r.scene):
        outcome = "runs" if r.runs else ("fails at run" if r.loads else "blocked")
        rows.append([r.scene, outcome, "; ".join(str(b) for b in r.blockers)])
    return Section("Every scene", "", ["scene", "outcome", "blocked by"], rows)


def _aligned(headers, rows):
    widths = [max(len(str(x)) for x in column) for column in zip(headers, *rows)]
    numeric = [_numeric(rows, i) for i in range(len(headers))]

    def line(cells):
        parts = [str(c).rjust(w) if n else str(c).ljust(w) for c, w, n in zip(cells, widths, numeric)]
        return "  " + "  ".join(parts).rstrip()

    return [line(headers)] + [line(row) for row in rows]


def as_text(heading, all_sections, top):
    """The terminal report; ranked tables cut to `top` rows."""
    out = [heading, ""]
    for s in all_sections:
        rows = s.rows[:top] if s.ranked else s.rows
        cut = f" (first {top} of {len(s.rows)})" if s.ranked and len(s.rows) > top else ""
        out.append(f"{s.title}{cut}")
        if not s.rows:
            out.append("  none")
        else:
            out += _aligned(s.headers, rows)
        out.append("")
    return "\n".join(out)


def _cell(text):
    return str(text).replace("|", "\\|").replace("<", "&lt;").replace(">", "&gt;")


def _numeric(rows, column):
    return bool(rows) and all(str(row[column]).isdigit() for row in rows)


def markdown_table(headers, rows):
    out = ["| " + " | ".join(_cell(h) for h in headers) + " |"]
    out.append("|" + "|".join("---:" if _numeric(rows, i) else "---" for i in range(len(headers))) + "|")
    out += ["| " + " | ".join(_cell(c) for c in row) + " |" for row in rows]
    return out


def as_markdown(all_sections, level="##"):
    out = []
    for s in all_sections:
        out += [f"{level} {s.title}", ""]
        if s.note:
            out += [s.note, ""]
        out += (markdown_table(s.headers, s.rows) if s.rows else ["None."]) + [""]
    return "\n".join(out)
