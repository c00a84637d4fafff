"""The scenes of a folder, without the files that are only parts of scenes.

A SOFA folder holds scenes (.scn, .xml) and XML fragments that scenes pull
in: files named by an `<include href=...>` (examples/Component/LinearSolver/
FEMBAR-common.xml), and SOFA's XML macros, the files of an `Objects/` folder
that a scene names as a tag (`<TorusRigid/>` for examples/Objects/
TorusRigid.xml). A fragment is not a scene of its own; it is measured through
the scenes that use it. Any other .scn or .xml file is a scene.
"""

import os
import re

SCENE_ENDINGS = (".scn", ".xml")

_INCLUDE = re.compile(r"<include\b[^>]*?\bhref\s*=\s*[\"'](?P<href>[^\"']+)[\"']")
_TAG = re.compile(r"<(?P<tag>[A-Za-z_][\w.-]*)")


def scene_files(root):
    """The .scn and .xml files under `root`, relative to it, sorted."""
    found = []
    for folder, subfolders, files in os.walk(root):
        subfolders.sort()
        for name in files:
            if name.endswith(SCENE_ENDINGS):
                found.append(os.path.relpath(os.path.join(folder, name), root))
    return sorted(found)


def search_folders(root):
    """Where SOFA looks for a relative file after the scene's own folder: the
    measured folder and its ancestors, each with its share/ and examples/."""
    folders = []
    current = os.path.abspath(root)
    while True:
        folders += [current, os.path.join(current, "share"), os.path.join(current, "examples")]
        parent = os.path.dirname(current)
        if parent == current:
            return folders
        current = parent


def _read(path):
    with open(path, encoding="utf-8", errors="replace") as f:
        return f.read()


def _included_file(root, includer, href):
    """The file (relative to root) an <include href> of `includer` names, or None."""
    candidates = [os.path.join(root, os.path.dirname(includer), href)]
    candidates += [os.path.join(folder, href) for folder in search_folders(root)]
    for candidate in candidates:
        if os.path.isfile(candidate):
            path = os.path.relpath(os.path.realpath(candidate), os.path.realpath(root))
            return None if path.startswith("..") else path
    return None


def fragments(root, files):
    """{fragment: why it is one} among `files` (relative to root)."""
    includers = {}
    tag_users = {}
    for file in files:
        text = _read(os.path.join(root, file))
        for m in _INCLUDE.finditer(text):
            target = _included_file(root, file, m.group("href"))
            if target is not None and target != file:
                includers.setdefault(target, set()).add(file)
        for tag in {m.group("tag") for m in _TAG.finditer(text)}:
            tag_users.setdefault(tag, set()).add(file)
    found = {}
    for file in files:
        if file in includers:
            users = sorted(includers[file])
            found[file] = _used_by("included by", users)
            continue
        folder, name = os.path.split(file)
        stem = os.path.splitext(name)[0]
        users = sorted(tag_users.get(stem, set()) - {file})
        if os.path.basename(folder) == "Objects" and file.endswith(".xml") and users:
            found[file] = _used_by(f"SOFA's XML macro <{stem}/>, used by", users)
    return found


def _used_by(what, users):
    more = f" and {len(users) - 1} more" if len(users) > 1 else ""
    return f"{what} {users[0]}{more}"
