"""Specification mining (Section 5): frame tables → Always formulas → action primitives →
a parametric domain theory. Entry points:

- :func:`mine` — the whole pipeline over several demonstrations (a :class:`MiningResult`);
- :func:`spatial_terms` — the per-frame template terms as Boolean signals;
- :func:`until_formulas` — Algorithm 1's Until step on a list of Always formulas;
- :func:`replay` — run a demonstration's observed actions on the mined theory;
- :func:`inconsistent_pairs` — Definition 4 with pySMT.
"""

from gstl.mining.always import always_runs, denoise
from gstl.mining.consistency import inconsistent_pairs, satisfiable
from gstl.mining.generalise import MiningResult, Settings, mine, replay
from gstl.mining.terms import spatial_terms, term_name
from gstl.mining.until import primitives, until_formulas

__all__ = ["always_runs", "denoise", "inconsistent_pairs", "satisfiable", "MiningResult",
           "Settings", "mine", "replay", "spatial_terms", "term_name", "primitives",
           "until_formulas"]
