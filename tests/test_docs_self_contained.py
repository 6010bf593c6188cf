"""The repository is self-contained: no tracked file points outside it (to the design notes
or the report's text the project was started from), and every relative link in the README
and the docs leads to a file that exists, with the heading it names."""

from __future__ import annotations

import re
import subprocess
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parent.parent

# Spelled in pieces so that this file does not match itself.
OUTSIDE = [re.compile(p) for p in (r"\bshared" + "/", r"\.\./shared", r"\bseeds" + "/")]


def tracked_text_files() -> list[Path]:
    names = subprocess.run(["git", "ls-files", "-z"], cwd=ROOT, check=True,
                           capture_output=True).stdout.decode().split("\0")
    files = []
    for name in filter(None, names):
        path = ROOT / name
        if not path.is_file():  # deleted in the work tree, not yet committed
            continue
        data = path.read_bytes()
        if b"\0" not in data[:8192]:
            files.append(path)
    return files


def test_no_tracked_file_refers_outside_the_repository():
    offending = []
    for path in tracked_text_files():
        for number, line in enumerate(path.read_text(errors="replace").splitlines(), 1):
            if any(p.search(line) for p in OUTSIDE):
                offending.append(f"{path.relative_to(ROOT)}:{number}: {line.strip()}")
    assert not offending, "\n".join(offending)


def test_the_check_sees_an_outside_reference(tmp_path):
    # The patterns catch the forms the project once used.
    for text in ["see `sha" + "red/design/model.md`", "(../sha" + "red/design/fmi.md)",
                 "../see" + "ds/000.txt"]:
        assert any(p.search(text) for p in OUTSIDE), text
    assert not any(p.search("docs/model.md, the shared parameters") for p in OUTSIDE)


DOCUMENTS = [ROOT / "README.md", *sorted((ROOT / "docs").glob("*.md"))]
LINK = re.compile(r"\[[^\]]*\]\(([^)\s]+)\)")


def anchors(markdown: str) -> set[str]:
    """GitHub's heading anchors: lower case, punctuation dropped, spaces to hyphens."""
    out = set()
    for line in markdown.splitlines():
        heading = re.match(r"#{1,6}\s+(.*)", line)
        if heading:
            text = heading.group(1).strip().lower()
            text = re.sub(r"[^\w\- ]", "", text)
            out.add(text.replace(" ", "-"))
    return out


def relative_links(document: Path) -> list[str]:
    text = re.sub(r"```.*?```", "", document.read_text(), flags=re.S)  # code is not links
    return [t for t in LINK.findall(text) if not re.match(r"[a-z]+:", t)]


@pytest.mark.parametrize("document", DOCUMENTS, ids=lambda p: p.name)
def test_every_relative_link_resolves(document):
    broken = []
    for target in relative_links(document):
        path, _, anchor = target.partition("#")
        file = (document.parent / path).resolve() if path else document
        if not file.exists():
            broken.append(f"{target}: no such file")
        elif not file.is_relative_to(ROOT):
            broken.append(f"{target}: outside the repository")
        elif anchor and file.suffix == ".md" and anchor not in anchors(file.read_text()):
            broken.append(f"{target}: no heading #{anchor}")
    assert not broken, f"{document.name}: " + "; ".join(broken)


def test_the_docs_exist_and_the_readme_links_them():
    readme_links = {link.partition("#")[0] for link in relative_links(ROOT / "README.md")}
    for name in ("model.md", "interface.md", "fmi.md"):
        assert (ROOT / "docs" / name).is_file(), name
        assert f"docs/{name}" in readme_links, name


def test_the_link_check_finds_a_broken_link(tmp_path):
    doc = tmp_path / "x.md"
    doc.write_text("[a](missing.md) [b](x.md#nowhere) [c](https://example.org) "
                   "```\n[d](in-code.md)\n```")
    assert relative_links(doc) == ["missing.md", "x.md#nowhere"]
    assert anchors("## How each host couples: plant & controller\n") == {
        "how-each-host-couples-plant--controller"}
