"""The docs hold together: the README stays short, and every relative link in the markdown resolves."""

import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[1]
MARKDOWN = [ROOT / "README.md", *sorted((ROOT / "docs").rglob("*.md")), *sorted((ROOT / "weights").rglob("*.md"))]
README_LINES, README_WIDTH = 150, 110  # issue 38: a README a newcomer reads in five minutes

# [text](target) or ![alt](target), with one level of brackets inside the text (a linked image, `[x]`)
LINK = re.compile(r"!?\[(?:[^\[\]]|\[[^\]]*\])*\]\(([^)\s]+)(?:\s+\"[^\"]*\")?\)")
FENCE = re.compile(r"^(```|~~~).*?^\1", re.S | re.M)
CODE_SPAN = re.compile(r"`[^`\n]*`")


def _prose(text: str) -> str:
    """The text without fenced code blocks and inline code, where brackets are not links."""
    return CODE_SPAN.sub("", FENCE.sub("", text))


def _anchors(path: Path) -> set[str]:
    """GitHub's heading anchors of a markdown file: lower case, punctuation dropped, spaces to hyphens, repeats
    numbered."""
    seen: dict[str, int] = {}
    out = set()
    for line in FENCE.sub("", path.read_text()).splitlines():
        m = re.match(r"#{1,6} +(.*?) *#* *$", line)
        if not m:
            continue
        slug = re.sub(r"[^\w\- ]", "", m.group(1).lower()).replace(" ", "-")
        n = seen.get(slug, 0)
        seen[slug] = n + 1
        out.add(slug if n == 0 else f"{slug}-{n}")
    return out


def _broken(path: Path) -> list[str]:
    """The relative links of one markdown file whose file (or, in a markdown file, heading) does not exist."""
    bad = []
    for target in LINK.findall(_prose(path.read_text())):
        if re.match(r"[a-z][a-z0-9+.-]*:", target):  # https:, mailto:
            continue
        file, _, anchor = target.partition("#")
        dest = (path.parent / file).resolve() if file else path
        if not dest.exists():
            bad.append(f"{target} (no such file)")
        elif anchor and dest.suffix == ".md" and anchor not in _anchors(dest):
            bad.append(f"{target} (no such heading)")
    return bad


def test_readme_is_short():
    lines = (ROOT / "README.md").read_text().splitlines()
    wide = [f"line {i}: {len(line)} characters" for i, line in enumerate(lines, 1) if len(line) > README_WIDTH]
    assert len(lines) <= README_LINES, f"README.md has {len(lines)} lines, more than {README_LINES}"
    assert not wide, f"README.md lines wider than {README_WIDTH}: {wide}"


@pytest.mark.parametrize("path", MARKDOWN, ids=lambda p: str(p.relative_to(ROOT)))
def test_relative_links_resolve(path):
    assert not _broken(path), f"{path.relative_to(ROOT)}: broken links {_broken(path)}"


def test_link_checker_sees_a_broken_link(tmp_path):
    page = tmp_path / "page.md"
    page.write_text("# A title\n\n[ok](#a-title) [gone](missing.md) [no heading](page.md#nowhere)\n"
                    "`[code](not-a-link.md)`\n```\n[fenced](not-a-link-either.md)\n```\n![img](page.md)\n")
    assert _broken(page) == ["missing.md (no such file)", "page.md#nowhere (no such heading)"]


def test_readme_keeps_the_two_commands():
    """CI (.ci/run) runs `make test`; the README's two commands are the ones the Makefile has."""
    readme = (ROOT / "README.md").read_text()
    makefile = (ROOT / "Makefile").read_text()
    for target in ("demo", "test"):
        assert f"make {target}" in readme
        assert re.search(rf"^{target}: \$\(STAMP\)", makefile, re.M), f"make {target} must set up .venv first"
    assert "make test" in (ROOT / ".ci" / "run").read_text()
