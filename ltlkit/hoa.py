"""Read and write automata in the Hanoi Omega-Automata format (HOA v1).

Supported: explicit edge or state labels, aliases, Büchi and generalized
Büchi acceptance on states or transitions (``Inf(0)&...&Inf(k-1)``, or
``t``), several automata in one stream separated by ``--END--`` as Spot's
``ltl2tgba -F`` writes them.  Anything else (implicit labels, ``Fin``,
Rabin/parity conditions, alternation) raises :class:`HOAError` with its line.

Printers come in pairs: :func:`dumps` returns a string and :func:`dump`
writes to a stream; :func:`loads` and :func:`load` read.

Examples
--------
>>> from ltlkit import translate, hoa
>>> aut = translate("a U b")
>>> text = hoa.dumps(aut)
>>> print(text.splitlines()[0])
HOA: v1
>>> back = hoa.loads(text)
>>> (back.num_states, back.num_edges) == (aut.num_states, aut.num_edges)
True
"""

from __future__ import annotations

from pathlib import Path
from typing import IO, Iterable

from lark import Lark, Token, Tree
from lark.exceptions import UnexpectedCharacters, UnexpectedInput, UnexpectedToken

from .automaton import Automaton
from .errors import HOAError
from .label import Label

__all__ = ["dumps", "dump", "loads", "loads_all", "load", "load_all", "read"]

_parser: Lark | None = None


def _get_parser() -> Lark:
    global _parser
    if _parser is None:
        grammar = Path(__file__).with_name("hoa.lark").read_text(encoding="utf-8")
        _parser = Lark(grammar, start="automata", parser="lalr", lexer="contextual")
    return _parser


def _quote(s: str) -> str:
    return '"' + s.replace("\\", "\\\\").replace('"', '\\"') + '"'


def dumps(aut: Automaton) -> str:
    """The HOA text of ``aut``.

    Parameters
    ----------
    aut : Automaton

    Returns
    -------
    str

    Examples
    --------
    >>> from ltlkit import translate
    >>> dumps(translate("G a")).splitlines()[:2]
    ['HOA: v1', 'name: "Ga"']
    """
    k = aut.num_sets
    lines = ["HOA: v1"]
    if aut.name is not None:
        lines.append(f"name: {_quote(aut.name)}")
    lines.append(f"States: {aut.num_states}")
    lines.append(f"Start: {aut.initial}")
    lines.append(" ".join([f"AP: {len(aut.aps)}"] + [_quote(a) for a in aut.aps]))
    if k == 0:
        lines += ["acc-name: all", "Acceptance: 0 t"]
    elif k == 1:
        lines += ["acc-name: Buchi", "Acceptance: 1 Inf(0)"]
    else:
        lines += [f"acc-name: generalized-Buchi {k}",
                  f"Acceptance: {k} " + "&".join(f"Inf({i})" for i in range(k))]
    props = ["trans-labels", "explicit-labels", "state-acc" if aut.state_based else "trans-acc"]
    if aut.is_deterministic():
        props.append("deterministic")
    lines.append("properties: " + " ".join(props))
    lines.append("--BODY--")

    def sig(marks) -> str:
        return " {" + " ".join(map(str, sorted(marks))) + "}" if marks else ""

    for s in range(aut.num_states):
        head = f"State: {s}"
        if aut.state_based:
            head += sig(aut.state_marks(s))
        lines.append(head)
        for e in aut.out(s):
            lines.append(f"[{e.label.to_hoa()}] {e.dst}" + ("" if aut.state_based else sig(e.marks)))
    lines.append("--END--")
    return "\n".join(lines) + "\n"


def dump(aut: Automaton, stream: IO[str]) -> None:
    """Write the HOA text of ``aut`` to ``stream``.

    Parameters
    ----------
    aut : Automaton
    stream : text stream

    Returns
    -------
    None

    Examples
    --------
    >>> import io
    >>> from ltlkit import translate
    >>> buf = io.StringIO(); dump(translate("F a"), buf); buf.getvalue().rstrip().endswith("--END--")
    True
    """
    stream.write(dumps(aut))


def loads(text: str) -> Automaton:
    """Read exactly one automaton from HOA text.

    Parameters
    ----------
    text : str

    Returns
    -------
    Automaton

    Raises
    ------
    HOAError
        If the text is malformed, holds no or several automata, or uses an
        unsupported feature.

    Examples
    --------
    >>> from ltlkit import translate
    >>> loads(dumps(translate("G F a"))).num_states
    2
    """
    auts = loads_all(text)
    if len(auts) != 1:
        raise HOAError(f"expected one automaton, found {len(auts)}", 1)
    return auts[0]


def load(stream: IO[str]) -> Automaton:
    """Read exactly one automaton from a stream of HOA text.

    Parameters
    ----------
    stream : text stream

    Returns
    -------
    Automaton

    Examples
    --------
    >>> import io
    >>> from ltlkit import translate
    >>> load(io.StringIO(dumps(translate("F a")))).num_states
    2
    """
    return loads(stream.read())


def load_all(stream: IO[str]) -> list[Automaton]:
    """Read every automaton of a stream of HOA text.

    Parameters
    ----------
    stream : text stream

    Returns
    -------
    list of Automaton

    Examples
    --------
    >>> import io
    >>> from ltlkit import translate
    >>> len(load_all(io.StringIO(dumps(translate("a")) + dumps(translate("b")))))
    2
    """
    return loads_all(stream.read())


def loads_all(text: str) -> list[Automaton]:
    """Read every automaton of a HOA text (separated by ``--END--``).

    Parameters
    ----------
    text : str

    Returns
    -------
    list of Automaton

    Raises
    ------
    HOAError
        With the line of the problem.

    Examples
    --------
    >>> from ltlkit import translate
    >>> [a.name for a in loads_all(dumps(translate("a")) + dumps(translate("G b")))]
    ['a', 'Gb']
    """
    if not text.strip():
        raise HOAError("empty input: no automaton", 1)
    try:
        tree = _get_parser().parse(text)
    except UnexpectedCharacters as e:
        raise HOAError(f"unexpected character {text[e.pos_in_stream]!r} at column {e.column}", e.line) from None
    except UnexpectedToken as e:
        if e.token.type == "$END":
            raise HOAError("unexpected end of input (missing --END--?)", len(text.rstrip().splitlines())) from None
        raise HOAError(f"unexpected {str(e.token)!r} at column {e.token.column}", e.token.line) from None
    except UnexpectedInput as e:  # pragma: no cover
        raise HOAError(str(e).splitlines()[0], getattr(e, "line", 1)) from None
    return [_automaton(t) for t in tree.children]


def _line(node) -> int:
    if isinstance(node, Token):
        return node.line
    for c in node.children:
        line = _line(c)
        if line:
            return line
    return 0


def _acceptance(node, line: int) -> list[int]:
    """The set indices of a conjunction of Inf(i); the empty list for ``t``."""
    if isinstance(node, Tree) and node.data == "a_bool":
        if str(node.children[0]) == "t":
            return []
        raise HOAError("acceptance 'f' (empty language) is not supported", line)
    if isinstance(node, Tree) and node.data == "a_and":
        return _acceptance(node.children[0], line) + _acceptance(node.children[2], line)
    if isinstance(node, Tree) and node.data == "a_set":
        name, *rest = node.children
        if str(name) != "Inf":
            raise HOAError(f"{name} acceptance is not supported; only Büchi and generalized Büchi (Inf) are",
                           line)
        if any(isinstance(t, Token) and t.type == "NOT" for t in rest):
            raise HOAError("negated acceptance sets Inf(!i) are not supported", line)
        return [int(next(t for t in rest if isinstance(t, Token) and t.type == "INT"))]
    if isinstance(node, Tree) and node.data == "a_or":
        raise HOAError("disjunctive acceptance (Rabin, parity, ...) is not supported", line)
    if isinstance(node, Tree) and node.data == "aatom":  # parenthesised
        return _acceptance(node.children[1], line)
    raise HOAError("unsupported acceptance condition", line)  # pragma: no cover


def _label(node, num_aps: int, aliases: dict[str, Label]) -> Label:
    if isinstance(node, Tree):
        d, c = node.data, node.children
        if d == "l_or":
            return _label(c[0], num_aps, aliases) | _label(c[2], num_aps, aliases)
        if d == "l_and":
            return _label(c[0], num_aps, aliases) & _label(c[2], num_aps, aliases)
        if d == "l_not":
            return ~_label(c[1], num_aps, aliases)
        if d == "l_bool":
            return Label.true() if str(c[0]) == "t" else Label.false()
        if d == "l_var":
            i = int(c[0])
            if i >= num_aps:
                raise HOAError(f"label uses proposition {i} but only {num_aps} are declared", c[0].line)
            return Label.literal(i)
        if d == "l_alias":
            name = str(c[0])
            if name not in aliases:
                raise HOAError(f"undefined alias {name}", c[0].line)
            return aliases[name]
        if d in ("lneg", "label"):
            inner = [x for x in c if not isinstance(x, Token)]
            return _label(inner[0], num_aps, aliases)
    raise HOAError("malformed label", _line(node))  # pragma: no cover


def _automaton(tree: Tree) -> Automaton:
    header, _body_kw, body, end = tree.children
    if str(end) == "--ABORT--":
        raise HOAError("the automaton was aborted (--ABORT--)", end.line)
    version = header.children[1]
    if str(version) not in ("v1", "v1.1"):
        raise HOAError(f"unsupported HOA version {version}", version.line)
    num_states = None
    starts: list[int] = []
    aps: list[str] | None = None
    sets: list[int] | None = None
    declared_sets = 0
    aliases: dict[str, Label] = {}
    name = None
    for item in header.children[2:]:
        line = _line(item)
        if item.data == "acceptance":
            declared_sets = int(item.children[1])
            sets = _acceptance(item.children[2], line)
            if any(i >= declared_sets for i in sets) or len(set(sets)) != len(sets):
                raise HOAError("acceptance sets must be distinct and below the declared count", line)
            continue
        if item.data == "alias":
            aliases[str(item.children[1])] = _label(item.children[2], len(aps or ()), aliases)
            continue
        key, values = str(item.children[0])[:-1], item.children[1:]
        if key == "States":
            if len(values) != 1 or values[0].type != "INT":
                raise HOAError("States: takes one number", line)
            num_states = int(values[0])
        elif key == "Start":
            if any(v.type == "AND" for v in values):
                raise HOAError("universal initial states (alternating automata) are not supported", line)
            if len(values) != 1 or values[0].type != "INT":
                raise HOAError("Start: takes one state number", line)
            starts.append(int(values[0]))
        elif key == "AP":
            if not values or values[0].type != "INT" or any(v.type != "STRING" for v in values[1:]):
                raise HOAError("AP: takes a count and that many quoted names", line)
            names = [_unquote(str(v)) for v in values[1:]]
            if len(names) != int(values[0]):
                raise HOAError(f"AP: declares {values[0]} propositions but names {len(names)}", line)
            if len(set(names)) != len(names):
                raise HOAError("AP: names a proposition twice", line)
            aps = names
        elif key == "name":
            name = _unquote(str(values[0])) if values and values[0].type == "STRING" else None
        elif key[0].isupper() and key not in ("acc-name", "tool", "properties"):
            raise HOAError(f"unsupported header {key}:", line)
        # other lower-case headers (acc-name, tool, properties, ...) are optional by the spec
    if aps is None:
        aps = []
    if sets is None:
        raise HOAError("missing Acceptance: header", _line(header))
    if not starts:
        raise HOAError("automata without an initial state are not supported", _line(header))
    remap = {s: i for i, s in enumerate(sets)}
    edges: list[tuple] = []
    edge_marks_used = False
    defined: set[int] = set()
    max_state = max(starts)
    for st in body.children:
        kids = st.children[1:]
        state_label = None
        if kids and isinstance(kids[0], Tree) and kids[0].data == "label":
            state_label = _label(kids[0], len(aps), aliases)
            kids = kids[1:]
        idx_tok = kids[0]
        s = int(idx_tok)
        if s in defined:
            raise HOAError(f"state {s} is defined twice", idx_tok.line)
        defined.add(s)
        max_state = max(max_state, s)
        state_marks: frozenset = frozenset()
        for k in kids[1:]:
            if isinstance(k, Tree) and k.data == "accsig":
                state_marks = frozenset(remap[int(t)] for t in k.children if int(t) in remap)
                _check_sets(k, declared_sets)
        for k in kids[1:]:
            if not (isinstance(k, Tree) and k.data == "edge"):
                continue
            parts = k.children
            lab = None
            if parts and isinstance(parts[0], Tree) and parts[0].data == "label":
                lab = _label(parts[0], len(aps), aliases)
                parts = parts[1:]
            if lab is None:
                if state_label is None:
                    raise HOAError("implicit labels are not supported; use explicit [labels]", _line(k))
                lab = state_label
            elif state_label is not None:
                raise HOAError("a state label and an edge label on the same edge", _line(k))
            targets = [p for p in parts if isinstance(p, Token) and p.type == "INT"]
            if len(targets) != 1:
                raise HOAError("universal branching (alternating automata) is not supported", _line(k))
            marks = state_marks
            for p in parts:
                if isinstance(p, Tree) and p.data == "accsig":
                    _check_sets(p, declared_sets)
                    marks = marks | frozenset(remap[int(t)] for t in p.children if int(t) in remap)
                    edge_marks_used = True
            dst = int(targets[0])
            max_state = max(max_state, dst)
            edges.append((s, dst, lab, marks))
    if num_states is None:
        num_states = max_state + 1
    elif max_state >= num_states:
        raise HOAError(f"state {max_state} is out of range: States: is {num_states}", _line(body) or 1)
    initial = starts[0]
    if len(starts) > 1:  # a fresh initial state that can start like any of them
        initial = num_states
        num_states += 1
        edges += [(initial, d, lab, () if not edge_marks_used else m)
                  for s, d, lab, m in list(edges) if s in starts]
    try:
        return Automaton(aps=aps, num_states=num_states, initial=initial, edges=edges,
                         num_sets=len(sets), state_based=not edge_marks_used, name=name)
    except ValueError as e:
        raise HOAError(str(e), _line(body) or 1) from None


def _check_sets(sig: Tree, declared: int) -> None:
    for t in sig.children:
        if int(t) >= declared:
            raise HOAError(f"acceptance set {t} is not declared (Acceptance: has {declared})", t.line)


def _unquote(s: str) -> str:
    body, out, i = s[1:-1], [], 0
    while i < len(body):
        if body[i] == "\\" and i + 1 < len(body):
            i += 1
        out.append(body[i])
        i += 1
    return "".join(out)


def read(path: str | Path) -> list[Automaton]:
    """Read every automaton of a HOA file.

    Parameters
    ----------
    path : str or Path

    Returns
    -------
    list of Automaton

    Examples
    --------
    >>> import tempfile, pathlib
    >>> from ltlkit import translate
    >>> p = pathlib.Path(tempfile.mkdtemp()) / "a.hoa"; _ = p.write_text(dumps(translate("F a")))
    >>> [a.num_states for a in read(p)]
    [2]
    """
    return loads_all(Path(path).read_text(encoding="utf-8"))


