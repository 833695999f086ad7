"""The docs as contracts (docs/design.md "Docs"): every Python and shell snippet of README.md and
docs/**/*.md runs, and every relative link and quoted repository path points to a file.

A snippet is a fenced block tagged python or py (run with this interpreter, where `import
casadyn` works) or sh, bash or console (run with bash -e -o pipefail; in a console block only
the lines that start with `$ ` are commands). Each runs in a fresh temporary folder holding links
to the repository's models/ and examples/ (and TMPDIR inside it), with the built `casadyn`
(CASADYN_BIN) and this Python (`python`, `dask`, ...) first on PATH. The comment on the line before a fence changes
that:

    <!-- docs-test: skip (KIND: why) -->   not run; KIND is heavy, network, test command or gui
    <!-- docs-test: continues -->          run after the page's previous snippet, in one process

A marker without a known KIND or without a reason fails the test.

Environment (ctest sets it, docs/design.md "Docs"): CASADYN_BIN (default build/casadyn),
CASADYN_ROBOT_DATA (passed on to the snippets).
"""
from __future__ import annotations

import os
import re
import subprocess
import sys
from dataclasses import dataclass, field
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[2]
PAGES = [ROOT / "README.md"] + sorted((ROOT / "docs").rglob("*.md"))
LANGUAGES = {"python": "python", "py": "python", "sh": "shell", "bash": "shell",
             "console": "shell"}
SKIP_KINDS = ("heavy", "network", "test command", "gui")
LINKED = ("models", "examples")  # repository folders the snippets' working folder links to
TIMEOUT = 240  # seconds per snippet

FENCE = re.compile(r"^(\s*)(`{3,}|~{3,})\s*([\w+-]*)")
MARKER = re.compile(r"<!--\s*docs-test:(.*?)-->")
SKIP = re.compile(r"^\s*skip\s*\((?P<kind>[^:()]+):\s*(?P<why>[^()]*\S[^()]*)\)\s*$")


@dataclass
class Snippet:
    page: Path
    line: int  # the fence's line, 1-based
    language: str  # python or shell
    body: list[str]  # the block's lines
    marker: str | None  # the text of a docs-test marker on the line before the fence
    parts: list["Snippet"] = field(default_factory=list)  # continued snippets, this one last

    @property
    def where(self) -> str:
        return f"{self.page.relative_to(ROOT)}:{self.line}"


def fenced_blocks(page: Path):
    """(line of the fence, its info word, its lines, the marker before it) for every block."""
    lines = page.read_text(encoding="utf-8").splitlines()
    i = 0
    while i < len(lines):
        m = FENCE.match(lines[i])
        if not m:
            i += 1
            continue
        indent, fence, info = m.group(1), m.group(2), m.group(3).lower()
        start = i
        body = []
        i += 1
        while i < len(lines) and not lines[i].strip().startswith(fence[0] * len(fence)):
            line = lines[i]
            body.append(line[len(indent):] if line.startswith(indent) else line.lstrip())
            i += 1
        i += 1
        before = start - 1
        while before >= 0 and not lines[before].strip():
            before -= 1
        marker = None
        if before >= 0 and (mm := MARKER.search(lines[before])):
            marker = mm.group(1).strip()
        yield start + 1, info, body, marker


def snippets() -> list[Snippet]:
    """Every runnable snippet, continued ones folded into the snippet they continue."""
    found = []
    for page in PAGES:
        previous = None
        for line, info, body, marker in fenced_blocks(page):
            if info not in LANGUAGES:
                continue
            s = Snippet(page, line, LANGUAGES[info], body, marker)
            if info == "console":
                s.body = [b[2:] for b in body if b.startswith("$ ")]
            if marker == "continues":
                if previous is None or previous.language != s.language or previous.marker \
                        and previous.marker.startswith("skip"):
                    raise AssertionError(f"{s.where}: 'continues' needs a runnable {info} "
                                         "snippet before it on the page")
                s.parts = previous.parts + [s]
                found.remove(previous)
            else:
                s.parts = [s]
            found.append(s)
            previous = s
    return found


def check_marker(s: Snippet) -> str | None:
    """None for a snippet to run, else the skip reason; a malformed marker fails."""
    if s.marker is None or s.marker == "continues":
        return None
    m = SKIP.match(s.marker)
    assert m and m.group("kind").strip() in SKIP_KINDS, (
        f"{s.where}: marker '{s.marker}' is not 'skip (KIND: why)' with KIND one of "
        f"{', '.join(SKIP_KINDS)} (docs/design.md \"Docs\")")
    return f"{m.group('kind').strip()}: {m.group('why').strip()}"


ALL = snippets()


def script_of(s: Snippet) -> tuple[str, list[tuple[int, str]]]:
    """The script and, per script line, the page line it comes from."""
    text, origin = [], []
    for part in s.parts:
        for k, line in enumerate(part.body):
            text.append(line)
            origin.append((part.line + 1 + k, str(part.page.relative_to(ROOT))))
    return "\n".join(text) + "\n", origin


def environment(tmp: Path) -> dict[str, str]:
    """This process's environment with the CLI and this Python first on PATH, and TMPDIR in the
    snippet's folder (the examples cache their generated libraries under it)."""
    env = dict(os.environ)
    cli = Path(os.environ.get("CASADYN_BIN", ROOT / "build/casadyn")).resolve()
    assert cli.is_file(), f"no casadyn at {cli} (set CASADYN_BIN)"
    env["PATH"] = os.pathsep.join([str(cli.parent), str(Path(sys.executable).parent),
                                   env.get("PATH", "")])
    env["MPLBACKEND"] = "Agg"
    (tmp / "tmp").mkdir()
    env["TMPDIR"] = str(tmp / "tmp")
    env.pop("PYTHONPATH", None)
    return env


def failing_line(output: str, script: Path, origin) -> str:
    """The page line of the last script line named in the output, where one is."""
    lines = re.findall(rf'File "{re.escape(str(script))}", line (\d+)', output)
    lines += re.findall(r"docs-test: line (\d+)", output)
    if not lines:
        return ""
    n = int(lines[-1]) - (3 if script.suffix == ".sh" else 1)  # the shell script's 2 header lines
    if 0 <= n < len(origin):
        return f" (failed at {origin[n][1]}:{origin[n][0]})"
    return ""


@pytest.mark.parametrize("snippet", ALL, ids=[s.where for s in ALL])
def test_snippet_runs(snippet: Snippet, tmp_path: Path):
    reason = check_marker(snippet)
    if reason:
        pytest.skip(reason)
    for name in LINKED:
        (tmp_path / name).symlink_to(ROOT / name, target_is_directory=True)
    text, origin = script_of(snippet)
    if snippet.language == "python":
        script = tmp_path / "snippet.py"
        script.write_text(text)
        command = [sys.executable, str(script)]
    else:
        script = tmp_path / "snippet.sh"
        script.write_text("trap 'echo \"docs-test: line $LINENO\" >&2' ERR\nset -e -o pipefail\n"
                          + text)
        command = ["bash", str(script)]
    try:
        r = subprocess.run(command, cwd=tmp_path, env=environment(tmp_path), capture_output=True,
                           text=True, timeout=TIMEOUT)
    except subprocess.TimeoutExpired as e:
        pytest.fail(f"{snippet.where}: over {TIMEOUT} s (mark it 'heavy' or make it smaller)\n"
                    f"{e.stdout or ''}{e.stderr or ''}", pytrace=False)
    output = r.stdout + r.stderr
    where = ", ".join(p.where for p in snippet.parts)
    if r.returncode != 0:
        pytest.fail(f"{where}: exit {r.returncode}{failing_line(output, script, origin)}\n"
                    f"{output[-4000:]}", pytrace=False)


def test_every_marker_is_well_formed():
    """Markers name their kind and reason (also those the run does not reach)."""
    bad = []
    for s in ALL:
        try:
            check_marker(s)
        except AssertionError as e:
            bad.append(str(e))
    assert not bad, "\n".join(bad)


LINK = re.compile(r"\[[^\]]*\]\(([^)\s]+)(?:\s+\"[^\"]*\")?\)")
QUOTED_PATH = re.compile(
    r"`((?:docs|bench|tests|tools|scripts|examples|models|include|src|cli|python|fuzz|cmake|"
    r"third_party)/[A-Za-z0-9_./+-]+)`")


def without_code_blocks(page: Path) -> list[tuple[int, str]]:
    """The page's lines outside fenced blocks, numbered from 1."""
    out, inside = [], None
    for n, line in enumerate(page.read_text(encoding="utf-8").splitlines(), 1):
        m = FENCE.match(line)
        if m and inside is None:
            inside = m.group(2)[0] * len(m.group(2))
            continue
        if inside is not None:
            if line.strip().startswith(inside):
                inside = None
            continue
        out.append((n, line))
    return out


def test_relative_links_point_to_files():
    """Every relative Markdown link resolves from its page; every quoted repository path
    (`docs/...`, `src/...`, ...) resolves from the repository root, unless it is another
    project's ("casadi_kin_dyn's `src/casadi_kin_dyn.cpp`", "in its `include/...`")."""
    broken = []
    for page in PAGES:
        for n, line in without_code_blocks(page):
            for target in LINK.findall(line):
                if re.match(r"^[a-z]+:", target) or target.startswith("#"):
                    continue
                path = target.split("#", 1)[0]
                if not (page.parent / path).exists():
                    broken.append(f"{page.relative_to(ROOT)}:{n}: link {target}")
            for m in QUOTED_PATH.finditer(line):
                quoted, before = m.group(1), line[:m.start()]
                path = quoted.rstrip(".,;:")
                if any(c in path for c in "*<>") or (ROOT / path).exists():
                    continue
                if re.search(r"(?:'s|\bits|\bin)\s+(?:\w+\s+)?$", before):
                    continue  # another project's file: "casadi_kin_dyn's `src/...`"
                broken.append(f"{page.relative_to(ROOT)}:{n}: path `{quoted}` (no such file; "
                              "another project's path reads \"<project>'s `path`\")")
    assert not broken, "\n".join(broken)
