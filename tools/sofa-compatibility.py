#!/usr/bin/python3
"""How many of a folder's SOFA scenes flexgraph loads and runs, and what blocks the others.

    /usr/bin/python3 tools/sofa-compatibility.py FOLDER [--flexgraph PATH] [--markdown FILE] [--json FILE]

Every .scn and .xml scene under FOLDER (recursive; include-only fragments left
out, tools/sofa_compat/scenes.py) gets `flexgraph check --quiet SCENE`, then,
if it loads, `flexgraph run --quiet SCENE --steps 20 --output TMP`, each under
a timeout and an address-space limit. The terminal table counts the scenes
that load, run and are blocked, by category (unknown component, unknown
attribute, missing or unreadable file, template, plugin, bad value, memory,
crash, hang, other), and ranks what blocks them. --markdown writes the whole
report file (docs/sofa-compatibility.md); --json the per-scene results.
"""

import argparse
import concurrent.futures
import datetime
import json
import multiprocessing
import os
import shlex
import subprocess
import sys

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

from sofa_compat import report, runner, scenes  # noqa: E402

REPOSITORY = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
MAX_JOBS = 2  # the machine is shared: at most two scenes at a time
# Below about 384 MiB of address space, OpenBLAS's thread server (linked by
# flexgraph) cannot allocate its buffers and spins, and flexgraph never exits:
# every scene would be reported as a hang.
MIN_MEMORY_GIB = 0.5


def default_flexgraph():
    built = os.path.join(REPOSITORY, "build", "release", "tools", "flexgraph", "flexgraph")
    return built if os.access(built, os.X_OK) else "flexgraph"


def parse_arguments(argv):
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("folder", help="folder of SOFA scenes (searched recursively)")
    p.add_argument("--flexgraph", default=default_flexgraph(), help="the flexgraph program (default: %(default)s)")
    p.add_argument("--steps", type=int, default=20, help="steps of each run (default 20)")
    p.add_argument("--timeout", type=float, default=120.0, help="seconds allowed to each command (default 120)")
    p.add_argument(
        "--memory-limit", type=float, default=4.0, help="address-space limit of each command, GiB (default 4)"
    )
    p.add_argument("--jobs", type=int, default=MAX_JOBS, choices=range(1, MAX_JOBS + 1), help="scenes at a time")
    p.add_argument("--top", type=int, default=25, help="rows of each ranking on the terminal (default 25)")
    p.add_argument("--markdown", metavar="FILE", help="write the whole report as Markdown to FILE")
    p.add_argument("--json", metavar="FILE", help="write the per-scene results as JSON to FILE")
    args = p.parse_args(argv)
    if not os.path.isdir(args.folder):
        p.error(f"{args.folder}: not a folder")
    if args.steps < 1 or args.timeout <= 0 or args.top < 1:
        p.error("--steps, --timeout and --top must be positive")
    if args.memory_limit < MIN_MEMORY_GIB:
        p.error(f"--memory-limit must be at least {MIN_MEMORY_GIB} GiB: with less, OpenBLAS spins at exit")
    return args


def measure(files, settings, jobs):
    """The SceneResults of `files`, in their order. Worker processes (not
    threads) start the commands: preexec_fn is only safe in a single-threaded parent."""
    context = multiprocessing.get_context("spawn")
    with concurrent.futures.ProcessPoolExecutor(max_workers=jobs, mp_context=context) as pool:
        futures = [pool.submit(runner.evaluate, f, settings) for f in files]
        results = []
        for i, future in enumerate(futures):
            results.append(future.result())
            if sys.stderr.isatty():
                print(f"\r{i + 1}/{len(files)} scenes", end="", file=sys.stderr, flush=True)
        if sys.stderr.isatty():
            print(file=sys.stderr)
    return results


def flexgraph_version(program):
    try:
        done = subprocess.run([program, "--version"], capture_output=True, text=True, timeout=30)
        return done.stdout.strip() or done.stderr.strip()
    except (OSError, subprocess.TimeoutExpired) as e:
        sys.exit(f"sofa-compatibility: cannot run {program}: {e}")


def shown_path(word):
    """An absolute path beside or inside the repository, written relative to it
    (../shared/sofa-scenes/examples); anything else as it is."""
    if not os.path.isabs(word):
        return word
    if os.path.commonpath([os.path.abspath(word), os.path.dirname(REPOSITORY)]) == os.path.dirname(REPOSITORY):
        return os.path.relpath(word, REPOSITORY)
    return word


def command_line(argv):
    """The command as run, paths near the repository written relative to it."""
    words = ["/usr/bin/python3", "tools/sofa-compatibility.py"] + [shown_path(w) for w in argv]
    return " ".join(shlex.quote(w) for w in words)


def checkout_commit(program):
    """The commit of the git checkout holding `program`, or "" (the binary may
    have been built from another one)."""
    folder = os.path.dirname(os.path.abspath(program)) if os.sep in program else REPOSITORY
    try:
        done = subprocess.run(["git", "-C", folder, "rev-parse", "--short", "HEAD"], capture_output=True, text=True)
        return done.stdout.strip() if done.returncode == 0 else ""
    except OSError:
        return ""


INTRODUCTION = """\
This file is written by `tools/sofa-compatibility.py`; do not edit it by hand:
run the command below again. It measures flexgraph against SOFA's own example
scenes (`../shared/sofa-scenes/`, SOFA master `2a278d8`, LGPL-2.1; see its README).

For every `.scn` and `.xml` scene of the folder, recursively, the script runs
`flexgraph check --quiet SCENE`, then, if the scene loads, `flexgraph run --quiet
SCENE --steps {steps} --output TMP`. Each command has {timeout:g} s and {memory:g} GiB of
address space (RLIMIT_AS); a scene that exceeds them is reported as a hang or a
memory blow-up, one killed by a signal as a crash. {jobs} scene(s) at a time.

- Fragments are not scenes: a `.xml` file that another file of the folder
  includes (`<include href=...>`, found beside the includer or on SOFA's data
  path), or a file of an `Objects/` folder that a scene names as a tag (SOFA's
  XML macros). They are measured through the scenes that use them.
- Categories come from flexgraph's error lines (`FILE:LINE: error: PATH: MESSAGE`,
  parsed in `tools/sofa_compat/messages.py`). A scene blocked by several
  things counts once for each.
- flexgraph reports every problem of one stage at once, but the stages follow one
  another: reading the scene (unknown components, attributes, templates),
  initialising it (files, links, values), running it. A scene "blocked only by X"
  is blocked by nothing else *yet*: once X exists, its next stage may show more.
"""


def markdown(args, argv, heading, all_sections, results, skipped):
    when = datetime.datetime.now(datetime.timezone.utc).strftime("%Y-%m-%d %H:%M UTC")
    intro = INTRODUCTION.format(steps=args.steps, timeout=args.timeout, memory=args.memory_limit, jobs=args.jobs)
    lines = ["# SOFA compatibility", "", intro]
    lines += ["```", command_line(argv), "```", ""]
    commit = checkout_commit(args.flexgraph)
    built = f" (`{shown_path(args.flexgraph)}`, in a checkout at commit {commit})" if commit else ""
    lines += [f"Measured {when} with {flexgraph_version(args.flexgraph)}{built}. {heading}", ""]
    lines += [report.as_markdown(all_sections)]
    appendix = report.scene_table(results)
    lines += ["## Every scene", "", "<details><summary>{} scenes</summary>".format(len(results)), ""]
    lines += report.markdown_table(appendix.headers, appendix.rows) + ["", "</details>", ""]
    lines += ["## Fragments left out", ""]
    lines += [f"- `{f}`: {why}" for f, why in sorted(skipped.items())] or ["None."]
    return "\n".join(lines) + "\n"


def write_atomically(path, text):
    temporary = path + ".tmp"
    with open(temporary, "w", encoding="utf-8") as f:
        f.write(text)
    os.replace(temporary, path)


def main(argv):
    args = parse_arguments(argv)
    root = os.path.abspath(args.folder)
    files = scenes.scene_files(root)
    skipped = scenes.fragments(root, files)
    files = [f for f in files if f not in skipped]
    flexgraph = args.flexgraph if os.sep not in args.flexgraph else os.path.abspath(args.flexgraph)
    flexgraph_version(flexgraph)  # fails early and clearly if the program cannot run
    memory = int(args.memory_limit * (1 << 30))
    settings = runner.Settings(flexgraph, root, args.steps, args.timeout, memory)
    results = measure(files, settings, args.jobs)
    fragments = f"{len(skipped)} fragment{'' if len(skipped) == 1 else 's'} left out"
    heading = f"{shown_path(args.folder)}: {len(files)} scenes ({fragments})."
    all_sections = report.sections(results)
    print(report.as_text(heading, all_sections, args.top), end="")
    if args.json:
        data = [
            {
                "scene": r.scene,
                "loads": r.loads,
                "runs": r.runs,
                "stage": r.stage,
                "blockers": [{"category": b.category, "detail": b.detail} for b in r.blockers],
                "first_error": r.first_error,
            }
            for r in results
        ]
        text = json.dumps({"scenes": data, "fragments": skipped}, indent=1, sort_keys=True)
        write_atomically(args.json, text + "\n")
    if args.markdown:
        write_atomically(args.markdown, markdown(args, argv, heading, all_sections, results, skipped))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
