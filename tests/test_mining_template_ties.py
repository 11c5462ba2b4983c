"""Template instances of one hand run that the rule cannot tell apart are reported, not hidden.

A hand run can match several (precondition, effect) pairs. One is kept by a stated rule
(``TEMPLATE_RULE``); those it ranks as high as the kept one but for the names are ties, and the
report lists them with the rule.
"""

from __future__ import annotations

import json
from pathlib import Path

from gstl.cli import main
from gstl.frames import read_frame_table
from gstl.mining.generalise import TEMPLATE_RULE, Settings, mine, read_fps
from gstl.mining.report import header
from gstl.ontology import read_ontology

SHIPPED = Path(__file__).resolve().parent / "data" / "realistic"


def mined(take: str):
    table = read_frame_table(SHIPPED / f"{take}.csv")
    return mine([table], read_ontology(SHIPPED / "ontology.txt"), names=[take],
                settings=Settings())


def test_a_tie_is_reported_with_the_rule_and_the_names_decide_last():
    """take_4: the left hand's run on the plate matches a move and its exact reverse, and the
    rule ranks them alike up to the names."""
    result = mined("take_4")
    occurrences = [o for d in result.demos for o in (*d.occurrences, *d.put_back) if o.tied]
    assert occurrences
    for o in occurrences:
        kept = (o.pre, o.effect)
        assert kept not in o.tied
        assert all(kept < t for t in o.tied)  # the rule's last step: the names
    lines = [line for line in header(result).splitlines() if line.startswith("tie: ")]
    assert len(lines) == len(occurrences)
    assert all(TEMPLATE_RULE in line for line in lines)


def test_ties_are_in_the_json_report_and_absent_where_none(capsys):
    assert main(["-q", "mine", str(SHIPPED / "take_4.csv"), "--json",
                 "--ontology", str(SHIPPED / "ontology.txt")]) == 0
    report = json.loads(capsys.readouterr().out)
    actions = [a for d in report["demos"] for a in d["actions"]]
    tied = [a for a in actions if "tied" in a]
    assert tied and all(a["rule"] == TEMPLATE_RULE for a in tied)
    for a in tied:
        assert [a["key"][1], a["key"][2]] not in a["tied"]
    untied = [a for a in actions if "tied" not in a]
    assert all("rule" not in a for a in untied)


def test_the_bundled_demonstrations_have_no_tie():
    """The six rendered table-setting demonstrations (the paper's a1-a4): every hand run has
    one instance the rule ranks first."""
    folder = Path(__file__).resolve().parents[1] / "data" / "table_setting"
    truth = [folder / f"demo{k}_truth.csv" for k in range(1, 7)]
    result = mine([read_frame_table(p) for p in truth],
                  read_ontology(folder.parent / "ontology.txt"),
                  fps=[read_fps(p) for p in truth], settings=Settings())
    assert set(result.legend.values()) == {"a1", "a2", "a3", "a4"}
    assert all(d.occurrences for d in result.demos)
    assert not any(o.tied for d in result.demos for o in d.occurrences)
