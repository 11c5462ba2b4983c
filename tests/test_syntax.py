"""The GSTL text syntax: the paper's formulas of Sections 5–7, errors, round trips, renderings."""

from __future__ import annotations

import re
from fractions import Fraction

import pytest
from hypothesis import HealthCheck, given, settings

import gstl
from gstl.errors import GstlError
from gstl.logic.ast import (
    FORALL,
    Always,
    And,
    Atom,
    Bound,
    Child,
    E,
    Empty,
    Eventually,
    Formula,
    Interval,
    Neighbor,
    Neighbourhood,
    NodeSet,
    Not,
    Or,
    Parent,
    Until,
    UntilLink,
    child2,
    instantiate,
    interval,
    is_spatial,
    near,
    parameters,
)
from gstl.logic.syntax import bound_text, parse, to_latex, to_text, to_unicode
from gstl.space.allen import Allen
from tests.helpers.strategies import bounds, formulas, spatial_terms

A = Allen
ANY = Neighbourhood(name="any")


def hand_on(obj: Formula | str) -> Formula:
    o = Atom(obj) if isinstance(obj, str) else obj
    return child2(And(Atom("hand"), Neighbor(E, ANY, o)))


def substitute(f: Formula, terms: dict[str, Formula]) -> Formula:
    """Replace atoms named like terms (s1, a1p …) by the terms themselves."""
    if isinstance(f, Atom):
        return terms.get(f.name, f)
    if isinstance(f, Not):
        return Not(substitute(f.arg, terms))
    if isinstance(f, And | Or):
        return type(f)(substitute(f.left, terms), substitute(f.right, terms))
    if isinstance(f, Always | Eventually):
        return type(f)(f.interval, substitute(f.arg, terms))
    if isinstance(f, Until):
        return Until(tuple(substitute(op, terms) for op in f.operands), f.links)
    return f


# --------------------------------------------------------------------------- Section 5: mining

TEMPLATES = {
    "C_E^2 (nu1 & N_E^<*,*,*> nu2)": child2(And(Atom("nu1"), Neighbor(E, ANY, Atom("nu2")))),
    "C_E^2 P_E nu": child2(Parent(E, Atom("nu"))),
    "C_E^2 (nu1 & N_E^<*,*,*> P_E nu2)":
        child2(And(Atom("nu1"), Neighbor(E, ANY, Parent(E, Atom("nu2"))))),
    "C_E^2 (P_E nu1 & N_E^<*,*,*> P_E nu2)":
        child2(And(Parent(E, Atom("nu1")), Neighbor(E, ANY, Parent(E, Atom("nu2"))))),
}

BBBI = Neighbourhood(axes=(frozenset({A.BEFORE}), frozenset({A.BEFORE}), frozenset({A.AFTER})))

R_TERMS = {
    "r1": ("C_E^2 (cup & N_E^behind plate)", child2(near("cup", "back", "plate"))),
    "r2": ("C_E^2 (fork & N_E^right plate)", child2(near("fork", "right", "plate"))),
    "r3": ("C_E^2 (hand & N_E^<b,b,bi> cup)",
           child2(And(Atom("hand"), Neighbor(E, BBBI, Atom("cup"))))),
    "r4": ("C_E^2 (P_E tool)", child2(Parent(E, Atom("tool")))),
    "r5": ("C_E^2 (hand & N_E^<b,b,bi> P_E tool)",
           child2(And(Atom("hand"), Neighbor(E, BBBI, Parent(E, Atom("tool")))))),
    "r6": ("C_E^2 (P_E body_part & N_E^<b,b,bi> P_E tool)",
           child2(And(Parent(E, Atom("body_part")), Neighbor(E, BBBI, Parent(E, Atom("tool")))))),
}


@pytest.mark.parametrize("text", list(TEMPLATES))
def test_spatial_term_templates(text: str) -> None:
    f = parse(text)
    assert f == TEMPLATES[text]
    assert is_spatial(f)
    assert to_text(f) == text


@pytest.mark.parametrize("name", list(R_TERMS))
def test_mined_terms_r1_to_r6(name: str) -> None:
    text, expected = R_TERMS[name]
    assert parse(text) == expected
    assert parse(to_text(expected)) == expected


def test_paper_spellings_of_b_inverse_and_unicode() -> None:
    r3 = R_TERMS["r3"][1]
    for text in ["C_E^2 (hand & N_E^<b,b,b^-1> cup)", "C_E^2 (hand & N_E^<b,b,b⁻¹> cup)",
                 "C_∃^2 (hand ∧ N_∃^<b,b,b-1> cup)", "C_E C_E (hand & N_E^<b, b, bi> cup)"]:
        assert parse(text) == r3


def test_always_formulas_and_the_mined_until_a1() -> None:
    phi1 = parse("[]_[0,90] C_E^2 (cup & N_E^behind plate)")
    phi2 = parse("□_[100,190] C_E^2 (fork & N_E^right plate)")
    psi = parse("[]_[45,120] C_E^2 (hand & N_E^<b,b,bi> cup)")
    assert phi1 == Always(interval(0, 90), R_TERMS["r1"][1])
    a1 = parse(f"{phi1} U^o_[45,90] {psi} U^o_[100,120] {phi2}")
    assert a1 == Until((phi1, psi, phi2), (UntilLink(A.OVERLAPS, interval(45, 90)),
                                          UntilLink(A.OVERLAPS, interval(100, 120))))


def test_until_template_a() -> None:
    text = ("([]_[t1,t2] tau1) U^o_[alpha1,beta1] ([]_[alpha,beta] tau2)"
            " U^o_[alpha2,beta2] ([]_[t3,t4] tau3)")
    a = parse(text)
    assert isinstance(a, Until) and len(a.operands) == 3
    assert parameters(a) == {"t1", "t2", "t3", "t4", "alpha", "beta", "alpha1", "beta1",
                             "alpha2", "beta2"}
    tau3 = parse("C_E^2 (nu1 & N_E^<*,*,*> nu3)")
    assert tau3 == child2(And(Atom("nu1"), Neighbor(E, ANY, Atom("nu3"))))
    # Redundant parentheses around the operands are dropped by the printer.
    assert to_text(a) == ("[]_[t1, t2] tau1 U^o_[alpha1, beta1] []_[alpha, beta] tau2"
                          " U^o_[alpha2, beta2] []_[t3, t4] tau3")


# ------------------------------------------------------------------ Section 6: domain theory

S_TERMS = {
    "s1": "C_E^2 (cup & N_E^back plate)",
    "s2": "C_E^2 (fork & N_E^left cup)",
    "s3": "C_E^2 (spoon & N_E^left fork)",
    "s4": "C_E^2 (fork & N_E^left empty)",
    "s1star": "C_E^2 (cup & N_E^top plate)",
    "s2star": "C_E^2 (fork & N_E^left plate)",
    "s3star": "C_E^2 (spoon & N_E^right plate)",
    "a1p": "C_E^2 (hand & N_E^<*,*,*> cup)",
    "a2p": "C_E^2 (hand & N_E^<*,*,*> fork)",
    "a3p": "C_E^2 (hand & N_E^<*,*,*> spoon)",
    "a4p": "C_E^2 (hand & N_E^<*,*,*> plate)",
}
TERMS = {name: parse(text) for name, text in S_TERMS.items()}

ACTIONS = {  # a_k = □ pre ⊔ᵒ □ hand ⊔ᵒ □ effect (knowledge base of Section 6.1)
    "a1": ("s1", "a1p", "s1star"),
    "a2": ("s2", "a2p", "s2star"),
    "a3": ("s3", "a3p", "s3star"),
    "a4": ("s4", "a4p", "s2star"),
}


def action_text(pre: str, hand: str, post: str) -> str:
    return (f"[]_[t1,t2] {pre} U^o_[alpha1,beta1] []_[t3,t4] {hand}"
            f" U^o_[alpha2,beta2] []_[t5,t6] {post}")


@pytest.mark.parametrize("name", list(S_TERMS))
def test_domain_terms(name: str) -> None:
    f = TERMS[name]
    assert is_spatial(f) and to_text(f) == S_TERMS[name]
    if name.startswith("a"):
        obj = {"1": "cup", "2": "fork", "3": "spoon", "4": "plate"}[name[1]]
        assert f == hand_on(obj)


def test_s_terms_structure() -> None:
    assert TERMS["s1"] == child2(near("cup", "back", "plate"))
    assert TERMS["s4"] == child2(And(Atom("fork"), Neighbor(E, Neighbourhood(name="left"),
                                                             Empty())))
    assert TERMS["s1star"] == child2(near("cup", "top", "plate"))
    assert parse("C_E^2 (cup & N_E^on plate)") == TERMS["s1star"]
    assert parse("C_E^2 (cup & N_E^above plate)") == TERMS["s1star"]


@pytest.mark.parametrize("name", list(ACTIONS))
def test_actions_a1_to_a4(name: str) -> None:
    pre, hand, post = ACTIONS[name]
    short = parse(action_text(pre, hand, post))
    full = parse(action_text(S_TERMS[pre], S_TERMS[hand], S_TERMS[post]))
    assert full == substitute(short, TERMS)
    assert isinstance(full, Until) and len(full.operands) == 3
    assert [link.relation for link in full.links] == [A.OVERLAPS, A.OVERLAPS]
    assert full.operands[1] == Always(interval("t3", "t4"), TERMS[hand])
    assert parameters(full) == {"t1", "t2", "t3", "t4", "t5", "t6", "alpha1", "beta1",
                                "alpha2", "beta2"}


def test_domain_theory_example() -> None:
    f = parse("[]_[t1,t2] C_E (tool & C_E (cup | plate | fork | spoon))")
    inner = Or(Or(Or(Atom("cup"), Atom("plate")), Atom("fork")), Atom("spoon"))
    assert f == Always(interval("t1", "t2"), Child(E, And(Atom("tool"), Child(E, inner))))
    phi1 = "[]_[t1,t2] C_E^2 (hand & N_E^<*,*,*> cup)"
    phi2 = "[]_[t1,t2] C_E^2 (cup & N_E^<d,d,m> table)"
    chain = parse(f"{phi2} U^o_[alpha1,beta1] {phi1} U^o_[alpha2,beta2] {phi2}")
    assert isinstance(chain, Until)
    assert chain.operands[0] == chain.operands[2] == parse(phi2)
    ddm = chain.operands[0].arg.arg.arg.right.direction
    assert ddm.axes == (frozenset({A.DURING}), frozenset({A.DURING}), frozenset({A.MEETS}))


def test_every_formula_of_the_table_setting_domain_file(table_setting) -> None:
    text = (table_setting / "domain.lp").read_text()
    strings = re.findall(r'(?:gstl|formula)\(\s*(\w+)\s*,\s*"([^"]*)"\s*\)', text)
    assert len(strings) >= 15
    for name, formula in strings:
        f = parse(formula, source="domain.lp")
        assert parse(to_text(f)) == f, name
        if name.startswith("a") and name[1:].isdigit():
            pre, hand, post = ACTIONS[name]
            assert f == substitute(parse(action_text(pre, hand, post)), TERMS)


# --------------------------------------------------------------------------- Section 7: evaluation

VIDEO1 = [
    ("[]_[1,117] s1 U^o_[75,117] []_[75,183] a1p U^o_[126,183] []_[126,669] s1star"),
    ("[]_[118,339] s4 U^o_[274,339] []_[274,386] a4p U^o_[340,386] []_[340,669] s2star"),
    ("[]_[1,494] s3 U^o_[458,494] []_[458,584] a3p U^o_[535,584] []_[535,669] s3star"),
]


@pytest.mark.parametrize("text", VIDEO1)
def test_mined_video1_untils(text: str) -> None:
    f = parse(text)
    assert isinstance(f, Until) and parameters(f) == frozenset()
    first, hand, last = f.operands
    assert isinstance(hand, Always) and hand.arg.name.endswith("p")
    assert first.interval.hi == f.links[0].interval.hi  # the overlap ends with the precondition
    full = substitute(f, TERMS)
    assert parse(to_text(full)) == full


def test_video1_always_formulas() -> None:
    texts = ["[]_[1,117] s1", "[]_[1,75] s2", "[]_[1,494] s3", "[]_[118,339] s4",
             "[]_[75,183] a1p", "[]_[126,669] s1star", "[]_[274,386] a4p",
             "[]_[340,669] s2star", "[]_[458,584] a3p", "[]_[535,669] s3star"]
    for text in texts:
        f = parse(text)
        assert isinstance(f, Always) and f.interval.is_numeric


PARAMETRIC_ACTION = (
    "[]_[t_i0, t_i0 + c_i + 5] s_i"
    " U^o_[t_i0 + c_i, t_i0 + c_i + 5] []_[t_i0 + c_i, t_i0 + d_i + 5] a_ip"
    " U^o_[t_i0 + d_i, t_i0 + d_i + 5] []_[t_i0 + d_i, t_i0 + d_i + 5 + epsilon] s_istar"
)


def test_parametric_verifier_formula() -> None:
    f = parse(PARAMETRIC_ACTION)
    assert isinstance(f, Until)
    assert parameters(f) == {"t_i0", "c_i", "d_i", "epsilon"}
    hi = f.operands[0].interval.hi
    assert hi == Bound.make(5, {"t_i0": 1, "c_i": 1})
    assert bound_text(hi) == "c_i + t_i0 + 5"
    assert str(f.operands[2].interval.hi) == "d_i + epsilon + t_i0 + 5"
    # The paper's solved a3, a2, a1 (eq. "smt result"): t_i0 = 1, 13, 25; c_i = 1; d_i = 7; ε = 1.
    solved = {
        1: "[]_[1,7] s_i U^o_[2,7] []_[2,13] a_ip U^o_[8,13] []_[8,14] s_istar",
        13: "[]_[13,19] s_i U^o_[14,19] []_[14,25] a_ip U^o_[20,25] []_[20,26] s_istar",
        25: "[]_[25,31] s_i U^o_[26,31] []_[26,37] a_ip U^o_[32,37] []_[32,38] s_istar",
    }
    for t0, text in solved.items():
        g = instantiate(f, {"t_i0": t0, "c_i": 1, "d_i": 7, "epsilon": 1})
        assert parameters(g) == frozenset()
        assert g == parse(text)
    partial = instantiate(f, {"t_i0": 10})
    assert parameters(partial) == {"c_i", "d_i", "epsilon"}
    assert str(partial.operands[0].interval) == "[10, c_i + 15]"


def test_plate_action_with_ten_seconds() -> None:
    a4 = parse("[]_[t_40, t_40 + c_4 + 10] s4 U^o_[t_40 + c_4, t_40 + c_4 + 10]"
               " ([]_[t_40 + c_4, t_40 + d_4 + 10] a4p)"
               " U^o_[t_40 + d_4, t_40 + d_4 + 10] []_[t_40 + d_4, t_40 + d_4 + 10 + epsilon]"
               " s2star")
    assert parameters(a4) == {"t_40", "c_4", "d_4", "epsilon"}


def test_schedule_and_task() -> None:
    phi = parse("a3p U^b_[e1,e2] a2p U^b_[e3,e4] a1p")
    assert phi == Until((Atom("a3p"), Atom("a2p"), Atom("a1p")),
                        (UntilLink(A.BEFORE, interval("e1", "e2")),
                         UntilLink(A.BEFORE, interval("e3", "e4"))))
    solved = instantiate(phi, {"e1": 13, "e2": 14, "e3": 25, "e4": 26})
    assert solved == parse("a3p U^b_[13,14] a2p U^b_[25,26] a1p")
    assert to_text(solved) == "a3p U^b_[13, 14] a2p U^b_[25, 26] a1p"
    psi = parse("<>_[0,40] (s1star & s2star & s3star)")
    assert psi == Eventually(interval(0, 40), And(And(Atom("s1star"), Atom("s2star")),
                                                  Atom("s3star")))
    assert parse("◇_[0,40] (s1star ∧ s2star ∧ s3star)") == psi
    assert parameters(psi) == frozenset()
    full = substitute(psi, TERMS)
    assert parse(to_text(full)) == full


def test_verifier_rewrites_of_section_6() -> None:
    # ◇ = ¬□¬ and the overlap-until rewrite of the verifier algorithm.
    assert parse("!([]_[alpha,beta] !phi)") == Not(Always(interval("alpha", "beta"),
                                                          Not(Atom("phi"))))
    f = parse("[]_[alpha,beta] (phi1 & phi2) & []_[alpha - 1, alpha - 1] !phi2"
              " & []_[beta - 1, beta - 1] !phi1")
    assert isinstance(f, And) and isinstance(f.left, And)
    assert f.left.right.interval == Interval(Bound.make(-1, {"alpha": 1}),
                                             Bound.make(-1, {"alpha": 1}))
    assert str(f.right.interval) == "[beta - 1, beta - 1]"
    # The CNF expansion of s3 with explicit node sets.
    g = parse("C_{a_j} C_{a_i} spoon | C_{a_j} C_{a_i} N_{a_k}^left fork")
    assert g.left == Child(NodeSet({"a_j"}), Child(NodeSet({"a_i"}), Atom("spoon")))


# --------------------------------------------------------------------------- syntax details


def test_precedence_and_associativity() -> None:
    a, b, c = Atom("a"), Atom("b"), Atom("c")
    assert parse("a & b & c") == And(And(a, b), c)
    assert to_text(And(And(a, b), c)) == "a & b & c"
    assert to_text(And(a, And(b, c))) == "a & (b & c)"
    assert parse("a | b & c") == Or(a, And(b, c))
    assert parse("!a & b") == And(Not(a), b)
    assert parse("not a") == parse("~a") == parse("¬a") == Not(a)
    assert parse("a & b U^o c") == And(a, Until((b, c), (UntilLink(A.OVERLAPS),)))
    assert parse("(a & b) U^m c").operands[0] == And(a, b)
    nested = parse("(a U^o b) U^o c")
    assert nested.operands[0] == Until((a, b), (UntilLink(A.OVERLAPS),))
    assert to_text(nested) == "(a U^o b) U^o c"
    assert to_text(Until((a, Or(b, c)), (UntilLink(A.MEETS),))) == "a U^m (b | c)"
    assert parse("[]_[0,1] a & b") == And(Always(interval(0, 1), a), b)
    assert parse("P_E C_A N_E^left a") == Parent(E, Child(FORALL, Neighbor(
        E, Neighbourhood(name="left"), a)))


def test_scopes_powers_and_comments() -> None:
    assert parse("C_E^3 x") == Child(E, Child(E, Child(E, Atom("x"))))
    assert to_text(parse("C_E^2 C_E x")) == "C_E^3 x"
    assert to_text(parse("C_E C_A C_A x")) == "C_E C_A^2 x"
    assert parse("P_∀ x") == Parent(FORALL, Atom("x"))
    assert parse("P_{plate_2, cup_1} x") == Parent(NodeSet({"cup_1", "plate_2"}), Atom("x"))
    assert to_text(parse("P_{plate_2,cup_1} x")) == "P_{cup_1, plate_2} x"
    text = """# the cup is on the plate
    C_E^2 (cup      # a comment
           & N_E^top plate)"""
    assert parse(text) == TERMS["s1star"]


def test_neighbourhood_triples_print_canonically() -> None:
    f = parse("N_E^<{e,s,d},≡,*> x")
    assert to_text(f) == "N_E^<{s,d,e},e,*> x"
    assert parse("N_E^<*,*,*> x").direction == ANY
    assert parse("N_E^any x").direction == ANY


def test_bounds() -> None:
    f = parse("[]_[t_i0 + c_i + 5, 2*c - 1] x")
    assert f.interval.lo == Bound.make(5, {"t_i0": 1, "c_i": 1})
    assert f.interval.hi == Bound.make(-1, {"c": 2})
    assert str(f.interval) == "[c_i + t_i0 + 5, 2*c - 1]"
    g = parse("[]_[-3, 2.5] x")
    assert g.interval == Interval(Bound(-3), Bound(Fraction(5, 2)))
    assert to_text(g) == "[]_[-3, 2.5] x"
    assert bound_text(Bound.make(Fraction(1, 3), {"a": -1, "b": Fraction(1, 2)})) \
        == "-a + 0.5*b + 1/3"
    assert parse("[]_[c*2 - (a - b), 7] x").interval.lo == Bound.make(0, {"a": -1, "b": 1,
                                                                          "c": 2})
    assert parse("[]_[t - t, 0] x").interval.lo == Bound(0)


def test_str_and_package_entry_point() -> None:
    f = gstl.parse("C_E^2 (cup & N_E^back plate)")
    assert str(f) == "C_E^2 (cup & N_E^back plate)"
    assert str(Bound.make(5, {"t_i0": 1, "c_i": 1})) == "c_i + t_i0 + 5"


def test_quoted_names_round_trip() -> None:
    f = And(Atom("Cup 1"), Atom("empty"))
    assert to_text(f) == '"Cup 1" & "empty"'
    assert to_text(Atom("tasse à café")) == r'"tasse \u00e0 caf\u00e9"'
    assert parse(to_text(Atom("tasse à café"))) == Atom("tasse à café")
    assert parse(to_text(f)) == f
    g = Parent(NodeSet({"Plate 2", "cup_1"}), Atom("x"))
    assert parse(to_text(g)) == g


# --------------------------------------------------------------------------- bad input


def error(text: str, source: str | None = None) -> GstlError:
    with pytest.raises(GstlError) as info:
        parse(text, source=source)
    return info.value


def test_unknown_direction() -> None:
    err = error("C_E^2 (cup & N_E^lft plate)", source="terms.txt")
    assert (err.file, err.line, err.column) == ("terms.txt", 1, 18)
    assert "unknown direction 'lft'" in err.message
    assert "left, right, front, back, below, top" in err.message
    assert str(err).startswith("terms.txt, line 1, column 18: ")


def test_unbalanced_parentheses() -> None:
    err = error("C_E^2 (cup & N_E^back plate")
    assert (err.line, err.column) == (1, 28)
    assert "end of input" in err.message and "')'" in err.message and "'&'" in err.message
    err = error("cup & plate)")
    assert err.column == 12 and "unexpected ')'" in err.message
    assert "end of input" in err.message
    err = error("((cup)")
    assert "expected" in err.message and "')'" in err.message


def test_reversed_interval() -> None:
    err = error("cup U^o q &\n  []_[5,2] cup")
    assert (err.line, err.column) == (2, 6)
    assert "reversed interval [5,2]" in err.message


def test_unknown_allen_relation() -> None:
    err = error("a U^x_[1,2] b")
    assert (err.line, err.column) == (1, 5)
    assert "unknown Allen relation 'x'" in err.message and "b, m, o" in err.message
    err = error("N_E^<b,q,b> x")
    assert err.column == 8 and "unknown Allen relation 'q'" in err.message


def test_trailing_garbage() -> None:
    err = error("C_E^2 (cup & N_E^back plate) plate")
    assert (err.line, err.column) == (1, 30)
    assert "unexpected 'plate'" in err.message and "end of input" in err.message
    err = error("cup $")
    assert err.column == 5 and "unexpected character '$'" in err.message


@pytest.mark.parametrize("text, words", [
    ("", "a formula"),
    ("N_E^", "a direction"),
    ("[]_[1,", "a bound"),
    ("a U^o_[1,2", "']'"),
    ("C_E^0 x", "at least 1"),
    ("C_E^1000 x", "at most 100"),
    ("Cup & plate", "names start with a lower-case letter (expected 'cup', or quoted \"Cup\")"),
    ("a & Tool", "unexpected 'Tool': names start with a lower-case letter"),
    ("N_E^Left x", "unexpected 'Left'; expected a direction (left, right"),
    ("a U^O b", "unexpected 'O'; expected an Allen relation"),
    ("P_{} x", "a node id"),
    ("N_E^<b,b> x", "','"),
    ("[]_[1/0,2] x", "division by zero"),
])
def test_other_errors_say_what_was_expected(text: str, words: str) -> None:
    err = error(text)
    assert words in err.message
    assert err.line is not None and err.column is not None
    assert "\n" not in str(err)


def test_not_text_and_too_deep() -> None:
    with pytest.raises(GstlError):
        parse(None)  # type: ignore[arg-type]
    with pytest.raises(GstlError, match="nested too deeply"):
        parse("(" * 5000 + "a" + ")" * 5000)


# --------------------------------------------------------------------------- round trips

ROUND_TRIP = settings(max_examples=300, deadline=None,
                      suppress_health_check=[HealthCheck.too_slow])


@ROUND_TRIP
@given(formulas(max_leaves=10, weird_names=True))
def test_round_trip_formulas(f: Formula) -> None:
    text = to_text(f)
    assert text.isascii()
    g = parse(text)
    assert g == f
    assert to_text(g) == text  # canonical
    assert parse(str(f)) == f


@ROUND_TRIP
@given(spatial_terms(max_leaves=12))
def test_round_trip_spatial_terms(f: Formula) -> None:
    assert is_spatial(f)
    assert parse(to_text(f)) == f
    to_unicode(f)
    to_latex(f)


@ROUND_TRIP
@given(bounds())
def test_round_trip_bounds(b: Bound) -> None:
    f = Always(Interval(b, b), Atom("x"))
    assert parse(to_text(f)).interval.lo == b


@settings(max_examples=100, deadline=None)
@given(formulas(max_leaves=6, parametric=False, max_time=20))
def test_numeric_strategy_has_no_parameters(f: Formula) -> None:
    assert parameters(f) == frozenset()
    text = to_text(f)
    assert to_text(parse(text)) == text
    # Re-parsing after extra whitespace, newlines and comments gives the same formula.
    spaced = text.replace(" ", "  \n ").replace("(", "( # c\n")
    assert parse(spaced) == f


# --------------------------------------------------------------------------- renderings


def test_unicode_rendering() -> None:
    assert to_unicode(R_TERMS["r3"][1]) == "C²_∃ (hand ∧ N_∃^⟨b,b,b⁻¹⟩ cup)"
    assert to_unicode(TERMS["s1"]) == "C²_∃ (cup ∧ N_∃^{back} plate)"
    assert to_unicode(TERMS["a1p"]) == "C²_∃ (hand ∧ N_∃^⟨*,*,*⟩ cup)"
    a1 = parse(action_text("s1", "a1p", "s1star"))
    assert to_unicode(a1) == ("□_[t₁,t₂] s1 ⊔ᵒ_[α₁,β₁] □_[t₃,t₄] a1p ⊔ᵒ_[α₂,β₂] □_[t₅,t₆]"
                              " s1star")
    assert to_unicode(parse("<>_[0,40] !(a | b)")) == "◇_[0,40] ¬(a ∨ b)"
    assert to_unicode(parse("P_A x U^e y U^bi_[epsilon, 2*c] z")) == \
        "P_∀ x ⊔^≡ y ⊔ᵇ⁻¹_[ε,2·c] z"


def test_latex_rendering() -> None:
    assert to_latex(parse("[]_[1,117] s")) == r"\Box_{[1,117]} \mathit{s}"
    assert to_latex(TERMS["a1p"]) == (
        r"\mathbf{C}^2_{\exists} \left(\mathit{hand} \land "
        r"\mathbf{N}_{\exists}^{\langle *,*,*\rangle} \mathit{cup}\right)")
    assert r"\sqcup^{o}_{[\alpha_1,\beta_1]}" in to_latex(parse(action_text("s1", "a1p", "s2")))
    assert to_latex(parse("<>_[t_i0, c_i + 5] body_part")) == \
        r"\Diamond_{[t_{i0},c_i + 5]} \mathit{body\_part}"
    assert to_latex(parse("N_A^left !x")) == r"\mathbf{N}_{\forall}^{\mathit{left}} \neg \mathit{x}"
