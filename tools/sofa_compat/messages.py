"""What blocks a scene, read from flexgraph's error messages.

flexgraph prints one line per problem (framework/core/Error.cpp,
Diagnostic::format):

    FILE:LINE: error: /root/node/component: MESSAGE

and, for an error outside any scene element, "flexgraph: error: MESSAGE".
Errors found while initialising a component start MESSAGE with its tag
("MeshGmshLoader: ..."). The wordings matched here are the loader's and the
framework's (framework/io/SceneLoader.cpp, framework/io/InputFile.cpp,
framework/plugin/PluginLoader.cpp); a message none of them matches is
"other", shown as written.
"""

import functools
import os
import re
from dataclasses import dataclass

# Display order of the categories.
UNKNOWN_COMPONENT = "unknown component"
UNKNOWN_ATTRIBUTE = "unknown attribute"
FILE = "missing or unreadable file"
TEMPLATE = "bad template"
PLUGIN = "missing plugin"
BAD_VALUE = "bad value"
MEMORY = "memory blow-up"
CRASH = "crash (signal)"
HANG = "hang (timeout)"
OTHER = "other"
CATEGORIES = (UNKNOWN_COMPONENT, UNKNOWN_ATTRIBUTE, FILE, TEMPLATE, PLUGIN, BAD_VALUE, MEMORY, CRASH, HANG, OTHER)


@dataclass(frozen=True, order=True)
class Blocker:
    """One reason a scene does not load or run: a category and what in it
    (a tag, Tag.attribute, a file, a message)."""

    category: str
    detail: str

    def __str__(self):
        return f"{self.category}: {self.detail}"


@dataclass(frozen=True)
class ErrorLine:
    where: str  # "FILE:LINE", or "" when flexgraph named no place
    path: str  # the component path, or ""
    message: str


_ERROR = re.compile(r"^(?:(?P<where>.*?): )?error: (?P<rest>.*)$")
_PATH = re.compile(r"^(?P<path>/[^:]*): (?P<message>.*)$")

_UNKNOWN_COMPONENT = re.compile(r"unknown component <(?P<tag>[^>]+)>")
_UNKNOWN_ATTRIBUTE = re.compile(r"unknown attribute '(?P<attribute>[^']*)' of <(?P<tag>[^>]+)>")
_TEMPLATE = re.compile(r"template '(?P<template>[^']*)' is not available for <(?P<tag>[^>]+)>")
# A tag naming a file of SOFA's examples/Objects/ that the data search path does not find.
_MACRO = re.compile(r"unknown component <(?P<tag>[^>]+)>: one of SOFA's XML macros \((?P<file>[^ ]+\.xml)")
_PLUGIN = re.compile(r"plugin '(?P<plugin>[^']*)' not found")
_BAD_VALUE = re.compile(r"bad value for '(?P<field>[^']*)'")
_MEMORY = re.compile(r"out of memory|std::bad_alloc")
# The scene loader: "cannot open scene file 'F': no such file", "cannot read 'F'".
_SCENE_FILE = re.compile(r"cannot (?:open scene file|read) '(?P<file>[^']*)'(?:: (?P<why>.*))?")
# The data search path (framework/core/DataSearchPath.h): "cannot find 'NAME': no such file in ...".
_NOT_ON_PATH = re.compile(r"cannot find '(?P<file>[^']*)': (?P<why>no such file) in")
# requireRegularFile and the mesh readers: "F: cannot open the mesh file (no such file)".
_INPUT_FILE = re.compile(r"(?P<file>[^\s:][^:]*): cannot open the [\w ]+?(?: \((?P<why>[^)]*)\))?$")
# A reader's located error: "F:LINE: what" or "F: what", F an existing file.
_READER_ERROR = re.compile(r"^(?:[A-Za-z0-9_]+: )?(?P<file>[^\s:][^:]*):(?:\d+:)? (?P<why>.*)$")
_TAG_PREFIX = re.compile(r"^[A-Z][A-Za-z0-9_]*: ")


def error_lines(output):
    """The error lines of flexgraph's output (notices, warnings and the
    continuation lines of a message are left out)."""
    found = []
    for line in output.splitlines():
        m = _ERROR.match(line)
        if not m:
            continue
        where = m.group("where") or ""
        if where == "flexgraph":
            where = ""
        rest = m.group("rest")
        p = _PATH.match(rest)
        if p:
            found.append(ErrorLine(where, p.group("path"), p.group("message")))
        else:
            found.append(ErrorLine(where, "", rest))
    return found


def classify(error, base_folder, shorten):
    """The Blocker of one error line. `base_folder` resolves relative file
    names in messages; `shorten` turns absolute paths into the report's
    relative ones."""
    text = error.message
    if m := _MACRO.search(text):
        return Blocker(FILE, f"{m.group('file')} (SOFA's XML macro <{m.group('tag')}/>: not found)")
    if m := _UNKNOWN_COMPONENT.search(text):
        return Blocker(UNKNOWN_COMPONENT, m.group("tag"))
    if m := _UNKNOWN_ATTRIBUTE.search(text):
        return Blocker(UNKNOWN_ATTRIBUTE, f"{m.group('tag')}.{m.group('attribute')}")
    if m := _TEMPLATE.search(text):
        return Blocker(TEMPLATE, f"{m.group('tag')} template {m.group('template') or '(empty)'}")
    if m := _PLUGIN.search(text):
        return Blocker(PLUGIN, m.group("plugin"))
    if _MEMORY.search(text):
        return Blocker(MEMORY, shorten(_without_tag(text)))
    if m := _BAD_VALUE.search(text):
        return Blocker(BAD_VALUE, f"{_tag_of(text) or tag_at(error.where) or '?'}.{m.group('field')}")
    if blocker := _file_problem(text, base_folder, shorten):
        return blocker
    return Blocker(OTHER, shorten(text))


def _file_problem(text, base_folder, shorten):
    if m := _NOT_ON_PATH.search(text):
        return Blocker(FILE, f"{shorten(m.group('file'))} (not on the data search path)")
    m = _SCENE_FILE.search(text) or _INPUT_FILE.search(_without_tag(text))
    if m:
        why = m.group("why") or "cannot read"
        return Blocker(FILE, f"{shorten(m.group('file'))} ({why})")
    m = _READER_ERROR.match(text)
    if m and os.path.isfile(os.path.join(base_folder, m.group("file"))):
        return Blocker(FILE, f"{shorten(m.group('file'))} (unreadable: {_abbreviated(m.group('why'))})")
    return None


def _without_tag(text):
    return _TAG_PREFIX.sub("", text, count=1)


def _tag_of(text):
    m = _TAG_PREFIX.match(text)
    return m.group(0)[:-2] if m else ""


_OPENING_TAG = re.compile(r"<\s*(?P<tag>[A-Za-z_][\w.-]*)(?P<attributes>[^>]*)")
_TYPE_ATTRIBUTE = re.compile(r"\btype\s*=\s*[\"'](?P<type>[^\"']*)")


@functools.lru_cache(maxsize=256)
def _lines_of(file):
    try:
        with open(file, encoding="utf-8", errors="replace") as f:
            return f.read().splitlines()
    except OSError:
        return []


def tag_at(where):
    """The tag of the element written at "FILE:LINE" (tinyxml2 gives the line
    an element opens on), SOFA's <Object type=...> read as its type; "" when
    the line holds none."""
    file, _, line = where.rpartition(":")
    if not line.isdigit() or int(line) < 1:
        return ""
    lines = _lines_of(file)
    if int(line) > len(lines):
        return ""
    m = _OPENING_TAG.search(lines[int(line) - 1])
    if not m:
        return ""
    if m.group("tag") == "Object" and (t := _TYPE_ATTRIBUTE.search(m.group("attributes"))):
        return t.group("type")
    return m.group("tag")


def _abbreviated(text, limit=80):
    return text if len(text) <= limit else text[: limit - 3] + "..."
