"""Parse LTL formulas written in Spot's infix syntax.

The grammar is ``ltl.lark`` beside this module.  It reads every LTL operator
of Spot 2.13 with Spot's precedence and associativity, its aliases
(``[]``, ``<>``, ``&&``, ``/\\``, ``V``, ``-->``, Unicode symbols ...), glued
operators (``GFp0``), double-quoted atomic propositions, Wring's ``a=0``,
``/* comments */``, ``X[!]`` and the bounded operators ``X[n]``,
``F[n..m]`` and ``G[n..m]``, which are expanded into nested ``X`` as Spot
does.  PSL/SERE operators (``{...}``, ``[]->``) and past operators are not
part of LTL and are rejected.

One difference remains: after a constant, Spot's lexer expects an operand
again, so ``1 Ua`` is an error for Spot (``Ua`` is read as a proposition)
while ltlkit reads ``1 U a``.

Spot's ``spot.formula()`` falls back to LBT's prefix syntax when the infix
parse fails (so ``spot.formula("FG")`` is the proposition ``"FG"``); ltlkit
reads infix syntax only and reports the error instead.

Examples
--------
>>> from ltlkit import parse
>>> str(parse("GFp0 -> (p1 U p2 U p3)"))
'GFp0 -> (p1 U (p2 U p3))'
>>> str(parse("F[1..3] a"))
'X(a | X(a | Xa))'
>>> parse("a U")
Traceback (most recent call last):
...
ltlkit.errors.ParseError: line 1, column 4: unexpected end of formula; expected an operand
  a U
     ^
"""

from __future__ import annotations

from pathlib import Path

from lark import Lark, Transformer, v_args
from lark.exceptions import UnexpectedCharacters, UnexpectedInput, UnexpectedToken

from . import formula as fm
from .errors import ArgumentTypeError, ParseError

__all__ = ["parse", "MAX_BOUND"]

#: Largest bound accepted in ``X[n]``, ``F[n..m]`` and ``G[n..m]``.  Bounds
#: expand into nested ``X``, so a larger bound means a formula that large.
MAX_BOUND = 500

_parser: Lark | None = None


class _Positioned(Exception):
    def __init__(self, message, token):
        self.message, self.token = message, token


def _bound(tok) -> int:
    n = int(tok)
    if n > MAX_BOUND:
        raise _Positioned(f"bound {n} exceeds the maximum of {MAX_BOUND}", tok)
    return n


def _nested(step, join, lo: int, hi: int | None, f: fm.Formula) -> fm.Formula:
    # Spot's nested_unop_range: F[n..m] f = X^n (f | X(f | ... X f)).
    if hi is None:
        inner = fm.F(f) if join is fm.Or else fm.G(f)
    else:
        if hi < lo:
            lo, hi = hi, lo
        inner = f
        for _ in range(hi - lo):
            inner = join(f, step(inner))
    for _ in range(lo):
        inner = step(inner)
    return inner


def _unquote(tok) -> str:
    body = str(tok)[1:-1]
    out, i = [], 0
    while i < len(body):
        if body[i] == "\\" and i + 1 < len(body):
            i += 1
        out.append(body[i])
        i += 1
    if not out:
        raise _Positioned("empty atomic proposition name", tok)
    return "".join(out)


@v_args(inline=True)
class _Build(Transformer):
    def start(self, f):
        return f

    def implies(self, a, _op, b):
        return fm.Implies(a, b)

    def equiv(self, a, _op, b):
        return fm.Equiv(a, b)

    def or_(self, a, _op, b):
        return fm.Or(a, b)

    def xor(self, a, _op, b):
        return fm.Xor(a, b)

    def and_(self, a, _op, b):
        return fm.And(a, b)

    def until(self, a, _op, b):
        return fm.U(a, b)

    def release(self, a, _op, b):
        return fm.R(a, b)

    def weak_until(self, a, _op, b):
        return fm.W(a, b)

    def strong_release(self, a, _op, b):
        return fm.M(a, b)

    def not_(self, _op, f):
        return fm.Not(f)

    def eventually(self, _op, f):
        return fm.F(f)

    def always(self, _op, f):
        return fm.G(f)

    def next(self, _op, f):
        return fm.X(f)

    def strong_next(self, _op, f):
        return fm.StrongX(f)

    def strong_next_bracket(self, _op, _close, f):
        return fm.StrongX(f)

    def next_n(self, _op, num, strong, f):
        n = _bound(num)
        return _nested(fm.StrongX if strong else fm.X, fm.Or, n, n, f)

    def eventually_range(self, op, rng, f):
        lo, hi, strong = self._range(op, rng)
        return _nested(fm.StrongX if strong else fm.X, fm.Or, lo, hi, f)

    def always_range(self, op, rng, f):
        lo, hi, strong = self._range(op, rng)
        return _nested(fm.StrongX if strong else fm.X, fm.And, lo, hi, f)

    @staticmethod
    def _range(op, rng):
        if rng[0] == "single":
            raise _Positioned(f"{str(op)[0]}[n..m] expects two bounds", op)
        return rng[1:]

    def range_closed(self, lo, _sep, hi, strong):
        return ("closed", _bound(lo), _bound(hi), strong)

    def range_open(self, lo, _sep, *rest):
        return ("open", _bound(lo), None, rest[-1])

    def range_single(self, num, strong):
        return ("single", _bound(num), None, strong)

    def close(self, tok):
        return tok.type == "SQSTRONG"

    def ap(self, tok, *_post):
        return fm.Ap(str(tok))

    def ap_neg(self, tok, _post):
        return fm.Not(fm.Ap(str(tok)))

    def quoted(self, tok, *_post):
        return fm.Ap(_unquote(tok))

    def quoted_neg(self, tok, _post):
        return fm.Not(fm.Ap(_unquote(tok)))

    def true(self, _tok):
        return fm.TRUE

    def false(self, _tok):
        return fm.FALSE

    def atom(self, _l, f, _r):
        return f


def _get_parser() -> Lark:
    global _parser
    if _parser is None:
        grammar = (Path(__file__).with_name("ltl.lark")).read_text(encoding="utf-8")
        _parser = Lark(grammar, parser="lalr", lexer="contextual", transformer=_Build())
    return _parser


_NAMES = {
    "AP": "atomic proposition", "QUOTED": "atomic proposition", "TRUE": "constant true",
    "FALSE": "constant false", "LPAR": "'('", "RPAR": "')'", "$END": "end of formula",
    "NUM": "number", "SQCLOSE": "']'", "SQSTRONG": "'!]'", "SEP": "range separator",
}


def _describe_expected(expected: set[str]) -> str:
    if {"AP", "LPAR", "NOT"} & expected:
        return "an operand"
    if "NUM" in expected:
        return "a number"
    if "SEP" in expected or "SQCLOSE" in expected:
        return "'..' or ']'"
    if "RPAR" in expected:
        return "an operator or ')'"
    return "an operator or the end of the formula"


def _end_position(text: str) -> tuple[int, int]:
    lines = text.split("\n")
    return len(lines), len(lines[-1]) + 1


def parse(text: str) -> fm.Formula:
    """Parse an LTL formula in Spot's syntax.

    Parameters
    ----------
    text : str
        The formula.

    Returns
    -------
    Formula
        The hash-consed formula.

    Raises
    ------
    ParseError
        With the line, column and a caret snippet of the first problem.

    Examples
    --------
    >>> str(parse("[] (request -> <> grant)"))
    'G(request -> Fgrant)'
    >>> parse("GF a") is parse("G(F(a))")
    True
    """
    if isinstance(text, fm.Formula):
        return text
    if not isinstance(text, str):
        raise ArgumentTypeError(f"parse() takes a string, not {type(text).__name__}")
    if not text.strip() or not _strip_comments(text).strip():
        raise ParseError("empty formula", text, *_end_position(text.rstrip()) if text.strip() else (1, 1))
    try:
        return _get_parser().parse(text)
    except _Positioned as e:
        raise ParseError(e.message, text, e.token.line, e.token.column) from None
    except UnexpectedCharacters as e:
        ch = text[e.pos_in_stream] if e.pos_in_stream < len(text) else ""
        if ch == "{":
            msg = "SERE braces {...} are PSL, not LTL, and are not supported"
        elif ch == '"':
            msg = "unclosed string in a quoted atomic proposition"
        elif ch == "/" and text.startswith("/*", e.pos_in_stream):
            msg = "unclosed comment"
        else:
            msg = f"unexpected character {ch!r}"
        raise ParseError(msg, text, e.line, e.column) from None
    except UnexpectedToken as e:
        tok = e.token
        if tok.type == "$END":
            line, col = _end_position(text.rstrip())
            what = "end of formula"
        else:
            line, col = tok.line, tok.column
            kind = _NAMES.get(tok.type)
            what = f"{kind} {str(tok)!r}" if kind in ("atomic proposition", "number") else (kind or repr(str(tok)))
        raise ParseError(f"unexpected {what}; expected {_describe_expected(set(e.expected))}",
                         text, line, col) from None
    except UnexpectedInput as e:  # pragma: no cover - other lark errors
        raise ParseError(str(e).splitlines()[0], text, getattr(e, "line", 1), getattr(e, "column", 1)) from None


def _strip_comments(text: str) -> str:
    import re
    return re.sub(r"/\*(.|\n)*?\*/", " ", text)
