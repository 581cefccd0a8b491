"""docs/your_env.md runs as written: its Python blocks in order, each printing what the text block after it shows."""

import contextlib
import io
import re
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]


def blocks(text: str) -> list[tuple[str, str | None]]:
    """(python code, the ```text block right after it or None) for every python block."""
    found = list(re.finditer(r"```(\w+)\n(.*?)```", text, flags=re.S))
    pairs = []
    for i, block in enumerate(found):
        if block.group(1) == "python":
            after = found[i + 1] if i + 1 < len(found) else None
            shown = after.group(2) if after is not None and after.group(1) == "text" else None
            pairs.append((block.group(2), shown))
    return pairs


def test_the_worked_example_runs_and_prints_what_the_page_shows(monkeypatch):
    monkeypatch.chdir(ROOT)
    page = (ROOT / "docs" / "your_env.md").read_text()
    pddl = re.search(r"```pddl\n(.*?)```", page, flags=re.S).group(1)
    assert pddl.strip() in (ROOT / "docs" / "your_env" / "push.pddl").read_text()  # the page shows the file
    namespace: dict = {}
    pairs = blocks(page)
    assert len(pairs) >= 4
    for code, shown in pairs:
        out = io.StringIO()
        with contextlib.redirect_stdout(out):
            exec(compile(code, "docs/your_env.md", "exec"), namespace)
        if shown is not None:
            assert out.getvalue() == shown
