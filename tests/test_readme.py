"""The README's Python examples run, so they never rot."""

from __future__ import annotations

import os
import re


def test_readme_python_examples_run(root, capsys):
    text = (root / "README.md").read_text()
    blocks = re.findall(r"```python\n(.*?)```", text, flags=re.S)
    assert blocks
    cwd = os.getcwd()
    os.chdir(root)
    try:
        for block in blocks:
            exec(compile(block, "README.md", "exec"), {})
    finally:
        os.chdir(cwd)
    out = capsys.readouterr().out
    # any of the four valid orders (the solver's first); all finish by 38 s
    assert re.search(r"feasible \['a[1-4]', 'a[1-4]', 'a[1-4]'\] 38", out)


def test_readme_names_the_two_commands(root):
    """The quick start is the core install and the demo; CI runs the README's test command."""
    text = (root / "README.md").read_text()
    assert "pip install . && gstl demo" in text
    ci = (root / ".ci" / "run").read_text().splitlines()
    test_command = re.search(r"^pip install '\.\[test\]' && python -m pytest .*$", text,
                             flags=re.M).group(0)
    for part in test_command.split(" && "):
        assert part in ci, part
