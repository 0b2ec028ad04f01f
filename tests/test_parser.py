import pytest
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

from ltlkit import ParseError, parse
from ltlkit.strategies import formulas

# (text, line, column) of the first problem; every one is also an error for Spot's infix parser.
MALFORMED = [
    ("", 1, 1), ("   ", 1, 1), ("a U", 1, 4), ("U a", 1, 1), ("a &", 1, 4), ("& a", 1, 1),
    ("(a", 1, 3), ("a)", 1, 2), ("((a | b)", 1, 9), ("a b", 1, 3), ("a U U b", 1, 5),
    ("!", 1, 2), ("G", 1, 2), ("X[", 1, 3), ("X[2", 1, 4), ("X[2]", 1, 5), ("F[1..", 1, 6),
    ("F[1..2", 1, 7), ("F[1..2]", 1, 8), ("F[..3] a", 1, 3), ("F[2] a", 1, 1),
    ("a -> -> b", 1, 6), ("a <->", 1, 6), ("a xor", 1, 6), ("xor a", 1, 1), ("a = 0", 1, 3),
    ("a=2", 1, 2), ("a - b", 1, 3), ("a[*]", 1, 2), ('"unclosed', 1, 1), ("/* comment", 1, 1),
    ("a @ b", 1, 3), ("1 2", 1, 3), ("()", 1, 3), ("a U (b", 1, 7), ("G[3..x] a", 1, 6),
    ("X[999999] a", 1, 3), ("a & (b | )", 1, 10), ("F", 1, 2), ("a\n& \n| b", 3, 1),
    ("a | b\n  c", 2, 3), ("a ||| b", 1, 5), ("a !& b", 1, 3), ("#a", 1, 1), ("a; b", 1, 2),
    ("$", 1, 1), ("a U b )", 1, 7), ("FG", 1, 3), ("GU", 1, 2),
]


@pytest.mark.parametrize("text, line, column", MALFORMED)
def test_malformed_formulas_report_their_position(text, line, column):
    with pytest.raises(ParseError) as info:
        parse(text)
    e = info.value
    assert (e.line, e.column) == (line, column), e.one_line()
    assert e.message and "^" in e.snippet()
    assert str(e).startswith(f"line {line}, column {column}: ")


def test_psl_is_rejected_with_a_clear_message():
    with pytest.raises(ParseError, match="PSL"):
        parse("{a;b}[]-> c")


@pytest.mark.parametrize("text, expected", [
    ("GFp0", "GFp0"), ("Foo", "Foo"), ("GF0", 'G"F0"'), ("aUb", "aUb"), ("a Ub", "a U b"),
    ("a U b U c", "a U (b U c)"), ("a -> b -> c", "a -> (b -> c)"), ("a & b | c", "c | (a & b)"),
    ("a xor b & c", "a xor (b & c)"), ("a | b xor c", "a | (b xor c)"), ("X[!]a", "X[!]a"),
    ("F[1..3]a", "X(a | X(a | Xa))"), ("F[1:3]a", "X(a | X(a | Xa))"), ("G[2..4]a", "XX(a & X(a & Xa))"),
    ("X[3]a", "XXXa"), ("F[2..]a", "XXFa"), ("F[1..$]a", "XFa"), ("G[0..2]a", "a & X(a & Xa)"),
    ("F[3..1]a", "X(a | X(a | Xa))"), ("X[2!]a", "X[!]X[!]a"), ("X[]a", "XGa"),
    ("a=0 & b=1", "!a & b"), ("TRUE | False", "1"), ('"Foo"', '"Foo"'), ("Ga U b", "Ga U b"),
    ("a M b W c", "a M (b W c)"), ("a R b V c", "a R (b R c)"), ("a * b + c", "c | (a & b)"),
    ("a /\\ b \\/ c", "c | (a & b)"), ("a => b <=> c", "a -> (b <-> c)"), ("a --> b", "a -> b"),
    ("~a", "!a"), ("[]<>a", "GFa"), ("()a", "Xa"), ("a && b || c", "c | (a & b)"),
    ("□◇a ∧ ¬b", "!b & GFa"), ("X0 | F1", '"F1" | "X0"'), ("FX1", 'F"X1"'), ("/* c */ a", "a"),
    ("trueish", "trueish"), ("a.b_c", "a.b_c"), ("X_a", "X_a"),
])
def test_spot_syntax(text, expected):
    assert str(parse(text)) == expected


@given(formulas(max_leaves=12, strong_next=True))
def test_printer_round_trips(f):
    assert parse(str(f)) is f


@settings(max_examples=300)
@given(st.text(alphabet="aUbFGX!&|()[]0123.:<->~ \"xor", max_size=16))
def test_parser_never_fails_with_anything_but_parse_error(text):
    try:
        parse(text)
    except ParseError:
        pass


def test_grammar_fuzzing_with_from_lark():
    # Strings drawn from the grammar itself: they parse, or fail with ParseError
    # (glued tokens can lex differently), never with another exception.
    from pathlib import Path

    from hypothesis import given as given_
    from hypothesis.extra.lark import from_lark
    from lark import Lark

    import ltlkit

    grammar = Lark((Path(ltlkit.__file__).parent / "ltl.lark").read_text(), parser="lalr",
                   lexer="contextual", start="start")

    @settings(max_examples=40, suppress_health_check=list(HealthCheck))
    @given_(from_lark(grammar, explicit={"AP": st.sampled_from(["a", "p0", "b.c"]),
                                        "QUOTED": st.just('"q r"'), "NUM": st.sampled_from(["0", "2"]),
                                        "COMMENT": st.just("/**/")}))
    def run(text):
        try:
            parse(text)
        except ParseError:
            pass

    run()
