"""Benchmark: the fact reader on a large fact file (run by hand, not by pytest).

``python tests/benchmarks/bench_fact_reader.py --actions 3000`` writes a domain of N actions
(6 facts each) and N terms with GSTL texts, and times ``gstl.theory.load`` on it against the
baseline measured in the same run: clingo alone adding and grounding the same text (what the
reader did before it read files as data: no AST whitelist, no literal checks, no GSTL parse).
Prints seconds and the ratio reader/baseline.
"""

from __future__ import annotations

import argparse
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[2]
sys.path.insert(0, str(ROOT))

import clingo  # noqa: E402

from gstl.theory import load  # noqa: E402


def facts(actions: int) -> str:
    lines = [f'term(t{i}). gstl(t{i}, "C_E^2 (cup & N_E^top plate)").' for i in range(actions)]
    lines += [f"action(a{i}). agent(a{i}, hand). pre(a{i}, t{i}). add(a{i}, t{(i + 1) % actions})."
              f" del(a{i}, t{i}). duration(a{i}, 3, 4)." for i in range(actions)]
    return "\n".join(lines) + "\n"


def baseline(text: str) -> float:
    start = time.perf_counter()
    ctl = clingo.Control(["--warn=none"])
    ctl.add("base", [], text)
    ctl.ground([("base", [])])
    _atoms = [sa.symbol for sa in ctl.symbolic_atoms if sa.is_fact]
    return time.perf_counter() - start


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--actions", type=int, default=3000)
    args = parser.parse_args()
    text = facts(args.actions)
    with tempfile.TemporaryDirectory() as folder:
        path = Path(folder) / "domain.lp"
        path.write_text(text)
        base = baseline(text)
        start = time.perf_counter()
        theory, _problem = load(path, need_goal=False)
        reader = time.perf_counter() - start
    assert len(theory.actions) == args.actions
    print(f"{args.actions} actions, {7 * args.actions} facts")
    print(f"clingo alone (baseline)  {base:7.2f} s")
    print(f"gstl.theory.load         {reader:7.2f} s   ratio {reader / base:5.1f}")


if __name__ == "__main__":
    main()
