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
from .errors import ArgumentTypeError, FormulaLimitError, ParseError
from .limits import MAX_BOUND, MAX_FORMULA_CHARS, MAX_FORMULA_DEPTH, MAX_FORMULA_SIZE

__all__ = ["parse", "MAX_BOUND"]

_parser: Lark | None = None


class _Positioned(Exception):
    def __init__(self, message, token, limit: tuple[str, int] | None = None):
        self.message, self.token, self.limit = message, token, limit


def _bound(tok) -> int:
    if len(tok) > 9 or int(tok) > MAX_BOUND:  # no int() of a thousand digits
        shown = str(tok) if len(tok) <= 12 else f"{str(tok)[:6]}... ({len(tok)} digits)"
        raise _Positioned(f"bound {shown} exceeds the maximum of {MAX_BOUND} (ltlkit.limits.MAX_BOUND)", tok,
                          ("MAX_BOUND", MAX_BOUND))
    return int(tok)


def _within_limits(depth: int, size: int, tok) -> None:
    if depth > MAX_FORMULA_DEPTH:
        raise _Positioned(f"the formula is nested deeper than the limit of {MAX_FORMULA_DEPTH} "
                          "(ltlkit.limits.MAX_FORMULA_DEPTH)", tok, ("MAX_FORMULA_DEPTH", MAX_FORMULA_DEPTH))
    if size > MAX_FORMULA_SIZE:
        raise _Positioned(f"the formula is larger than the limit of {MAX_FORMULA_SIZE} operators and atoms "
                          "(ltlkit.limits.MAX_FORMULA_SIZE)", tok, ("MAX_FORMULA_SIZE", MAX_FORMULA_SIZE))


def _checked(f: fm.Formula, tok) -> fm.Formula:
    _within_limits(f.depth, f.size, tok)
    return f


def _nested(step, join, lo: int, hi: int | None, f: fm.Formula, tok) -> fm.Formula:
    # Spot's nested_unop_range: F[n..m] f = X^n (f | X(f | ... X f)).
    if hi is None:
        _within_limits(f.depth + lo + 1, f.size + lo + 1, tok)
        inner = fm.F(f) if join is fm.Or else fm.G(f)
    else:
        if hi < lo:
            lo, hi = hi, lo
        # the expansion's depth and size, checked before it is built
        _within_limits(f.depth + lo + 2 * (hi - lo), (hi - lo + 1) * f.size + 2 * (hi - lo) + lo, tok)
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

    # Every operator checks the limits of ltlkit.limits on what it built (depth
    # and size are O(1) attributes), so the error points at the operator.
    def implies(self, a, op, b):
        return _checked(fm.Implies(a, b), op)

    def equiv(self, a, op, b):
        return _checked(fm.Equiv(a, b), op)

    def or_(self, *items):  # operand, OR, operand, OR, ...
        return _checked(fm.Or(*items[::2]), items[1])

    def xor(self, *items):  # left-associative: ((a xor b) xor c) ...
        f = items[0]
        for i in range(2, len(items), 2):
            f = _checked(fm.Xor(f, items[i]), items[i - 1])
        return f

    def and_(self, *items):
        return _checked(fm.And(*items[::2]), items[1])

    def until(self, a, op, b):
        return _checked(fm.U(a, b), op)

    def release(self, a, op, b):
        return _checked(fm.R(a, b), op)

    def weak_until(self, a, op, b):
        return _checked(fm.W(a, b), op)

    def strong_release(self, a, op, b):
        return _checked(fm.M(a, b), op)

    def not_(self, op, f):
        return _checked(fm.Not(f), op)

    def eventually(self, op, f):
        return _checked(fm.F(f), op)

    def always(self, op, f):
        return _checked(fm.G(f), op)

    def next(self, op, f):
        return _checked(fm.X(f), op)

    def strong_next(self, op, f):
        return _checked(fm.StrongX(f), op)

    def strong_next_bracket(self, op, _close, f):
        return _checked(fm.StrongX(f), op)

    def next_n(self, op, num, strong, f):
        n = _bound(num)
        return _nested(fm.StrongX if strong else fm.X, fm.Or, n, n, f, op)

    def eventually_range(self, op, rng, f):
        lo, hi, strong = self._range(op, rng)
        return _nested(fm.StrongX if strong else fm.X, fm.Or, lo, hi, f, op)

    def always_range(self, op, rng, f):
        lo, hi, strong = self._range(op, rng)
        return _nested(fm.StrongX if strong else fm.X, fm.And, lo, hi, f, op)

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


_parsed: dict[str, fm.Formula] = {}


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
    FormulaLimitError
        A :class:`ParseError` too: the text, depth or size of the formula is
        over a limit of :mod:`ltlkit.limits` (checked before the formula is
        built, or as soon as the operator that exceeds it is read).
    ArgumentTypeError
        ``text`` is not a string (``None``, ``bytes``, a number, ...).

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
        if isinstance(text, (bytes, bytearray)):
            raise ArgumentTypeError(f"parse() takes a formula as str, not {type(text).__name__}; decode it first "
                                 "(text.decode('utf-8'))")
        raise ArgumentTypeError(f"parse() takes a formula as str (or a Formula), not {type(text).__name__}")
    if len(text) > MAX_FORMULA_CHARS:
        raise FormulaLimitError(f"the formula has {len(text)} characters, more than the limit of "
                                f"{MAX_FORMULA_CHARS} (ltlkit.limits.MAX_FORMULA_CHARS)", text, 1, 1,
                                limit="MAX_FORMULA_CHARS", maximum=MAX_FORMULA_CHARS)
    hit = _parsed.get(text)
    if hit is not None:
        return hit
    if not text.strip() or not _strip_comments(text).strip():
        raise ParseError("empty formula", text, *_end_position(text.rstrip()) if text.strip() else (1, 1))
    try:
        f = _get_parser().parse(text)
        if len(_parsed) > 10_000:
            _parsed.clear()
        _parsed[text] = f  # formulas are immutable values: parse each text once
        return f
    except _Positioned as e:
        if e.limit is not None:
            raise FormulaLimitError(e.message, text, e.token.line, e.token.column,
                                    limit=e.limit[0], maximum=e.limit[1]) from None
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
    return re.sub(r"/\*.*?\*/", " ", text, flags=re.S)
