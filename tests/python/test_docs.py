"""docs/python.md cannot go stale: every ```python block followed directly by a plain ``` block
is run (in a fresh interpreter, in a scratch directory) and must print exactly that block."""

import os
import re
import subprocess
import sys

import pytest

from conftest import EXTRA_PATHS
from pitch._build_info import SOURCE_DIR

DOC = os.path.join(SOURCE_DIR, "docs", "python.md")
PAIR = re.compile(r"```python\n((?:(?!```).)*)```\n\n```\n((?:(?!```).)*)```", re.S)


def snippets():
    with open(DOC, encoding="utf-8") as f:
        text = f.read()
    return [(text[:m.start()].count("\n") + 1, m.group(1), m.group(2)) for m in PAIR.finditer(text)]


def test_the_doc_has_snippets_with_outputs():
    assert len(snippets()) >= 5


@pytest.mark.parametrize("line,code,expected", snippets(), ids=lambda v: str(v)[:12])
def test_snippet_prints_what_the_doc_shows(line, code, expected, tmp_path):
    env = dict(os.environ)
    env["PYTHONPATH"] = os.pathsep.join([p for p in [env.get("PYTHONPATH")] if p] + EXTRA_PATHS)
    out = subprocess.run([sys.executable, "-c", code], cwd=tmp_path, env=env, capture_output=True,
                         text=True, timeout=600)
    assert out.returncode == 0, f"docs/python.md:{line}: {out.stderr}"
    assert out.stdout == expected, f"docs/python.md:{line}: the snippet printed\n{out.stdout}"
