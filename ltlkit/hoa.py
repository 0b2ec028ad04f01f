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
from typing import IO

from lark import Lark, Token, Tree
from lark.exceptions import UnexpectedCharacters, UnexpectedInput, UnexpectedToken

from .automaton import Automaton
from .errors import HOAError, HOALimitError, ArgumentTypeError
from .label import Label
from .limits import MAX_HOA_APS, MAX_HOA_EDGES, MAX_HOA_STATES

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
    HOALimitError
        A :class:`HOAError` too: more states, edges or propositions than
        :mod:`ltlkit.limits` allows (checked before they are allocated).

    Examples
    --------
    >>> from ltlkit import translate
    >>> loads(dumps(translate("G F a"))).num_states
    2
    """
    trees = _parse(text).children
    if len(trees) != 1:  # the grammar reads at least one
        raise HOAError(f"expected one automaton, found {len(trees)}; the second begins here", _line(trees[1]))
    return _automaton(trees[0])


def _read_stream(stream: IO[str]) -> str:
    try:
        return stream.read()
    except UnicodeDecodeError as e:
        raise HOAError(f"{getattr(stream, 'name', 'the stream')}: not UTF-8 text ({e.reason}); "
                       "HOA files are UTF-8") from None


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
    return loads(_read_stream(stream))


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
    return loads_all(_read_stream(stream))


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
    return [_automaton(t) for t in _parse(text).children]


def _parse(text: str) -> Tree:
    """The parse tree of a HOA text: its children are the automata, one at least."""
    if not isinstance(text, str):
        raise ArgumentTypeError(f"HOA text must be a str, not {type(text).__name__}"
                                + ("; decode it first (data.decode('utf-8'))" if isinstance(text, bytes) else ""))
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
    return tree


def _line(node) -> int:
    """The line of the first token under ``node`` (0 if there is none)."""
    stack = [node]
    while stack:
        n = stack.pop()
        if isinstance(n, Token):
            if n.line:
                return n.line
        else:
            stack.extend(reversed(n.children))
    return 0


def _number(tok, line: int | None = None) -> int:
    """An INT token's value; more than nine digits is refused before ``int()`` sees it."""
    if len(tok) > 9:
        raise HOAError(f"number {str(tok)[:12]}... ({len(tok)} digits) is too large", line or tok.line)
    return int(tok)


def _shown(tok) -> str:
    """A number token as a message shows it: in full up to 24 digits, else its first 12 and its length."""
    return str(tok) if len(tok) <= 24 else f"{str(tok)[:12]}... ({len(tok)} digits)"


def _state_number(tok, what: str = "state") -> int:
    if len(tok) > 9 or int(tok) >= MAX_HOA_STATES:
        raise HOALimitError(f"{what} {_shown(tok)} is beyond the limit of {MAX_HOA_STATES} states "
                            "(ltlkit.limits.MAX_HOA_STATES)", tok.line,
                            limit="MAX_HOA_STATES", maximum=MAX_HOA_STATES)
    return int(tok)


def _acceptance(node, line: int) -> list[int]:
    """The set indices of a conjunction of Inf(i); the empty list for ``t``."""
    sets: list[int] = []
    stack = [node]
    while stack:  # left to right, without recursion
        node = stack.pop()
        if isinstance(node, Tree) and node.data == "a_bool":
            if str(node.children[0]) != "t":
                raise HOAError("acceptance 'f' (empty language) is not supported", line)
        elif isinstance(node, Tree) and node.data == "a_and":
            stack += [node.children[2], node.children[0]]
        elif isinstance(node, Tree) and node.data == "a_set":
            name, *rest = node.children
            if str(name) != "Inf":
                raise HOAError(f"{name} acceptance is not supported; only Büchi and generalized Büchi (Inf) are",
                               line)
            if any(isinstance(t, Token) and t.type == "NOT" for t in rest):
                raise HOAError("negated acceptance sets Inf(!i) are not supported", line)
            sets.append(_number(next(t for t in rest if isinstance(t, Token) and t.type == "INT"), line))
        elif isinstance(node, Tree) and node.data == "a_or":
            raise HOAError("disjunctive acceptance (Rabin, parity, ...) is not supported", line)
        else:  # aatom, parenthesised (LPAR acond RPAR): hoa.lark's acond has no other node
            stack.append(node.children[1])
    return sets


_LABEL_OPERATORS = frozenset({"l_or", "l_and", "l_not", "lneg", "label"})


def _label(node, num_aps: int, aliases: dict[str, Label]) -> Label:
    """The label of a label expression, evaluated bottom-up with explicit stacks."""
    values: list[Label] = []
    stack = [(node, False)]
    while stack:
        n, expanded = stack.pop()
        if not isinstance(n, Tree):  # pragma: no cover
            raise HOAError("malformed label", _line(node))
        d, c = n.data, n.children
        if d == "l_bool":
            values.append(Label.true() if str(c[0]) == "t" else Label.false())
        elif d == "l_var":
            if len(c[0]) > 9 or int(c[0]) >= num_aps:
                raise HOAError(f"label uses proposition {str(c[0])[:12]} but only {num_aps} are declared",
                               c[0].line)
            values.append(Label.literal(int(c[0])))
        elif d == "l_alias":
            name = str(c[0])
            if name not in aliases:
                raise HOAError(f"undefined alias {name}", c[0].line)
            values.append(aliases[name])
        elif d in _LABEL_OPERATORS:
            kids = [x for x in c if isinstance(x, Tree)]
            if not expanded:
                stack.append((n, True))
                stack.extend((k, False) for k in reversed(kids))
                continue
            args = values[len(values) - len(kids):]
            del values[len(values) - len(kids):]
            if d == "l_or":
                values.append(args[0] | args[1])
            elif d == "l_and":
                values.append(args[0] & args[1])
            elif d == "l_not":
                values.append(~args[0])
            else:  # parentheses, brackets
                values.append(args[0])
        else:  # pragma: no cover
            raise HOAError("malformed label", _line(n))
    return values[0]


def _automaton(tree: Tree) -> Automaton:
    header, _body_kw, body, end = tree.children
    if str(end) == "--ABORT--":
        raise HOAError("the automaton was aborted (--ABORT--)", end.line)
    version = header.children[1]
    if str(version) not in ("v1", "v1.1"):
        raise HOAError(f"unsupported HOA version {version}", version.line)
    num_states = None
    starts: list[int] = []
    start_lines: list[int] = []
    aps: list[str] | None = None
    sets: list[int] | None = None
    declared_sets: int  # set with sets by Acceptance:; without one the header is refused before the body
    aliases: dict[str, Label] = {}
    name = None
    for item in header.children[2:]:
        line = _line(item)
        if item.data == "acceptance":
            declared_sets = _number(item.children[1])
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
            if len(values[0]) > 9 or int(values[0]) > MAX_HOA_STATES:
                raise HOALimitError(f"States: {_shown(values[0])} is more than the limit of {MAX_HOA_STATES} "
                                    "states (ltlkit.limits.MAX_HOA_STATES)", line,
                                    limit="MAX_HOA_STATES", maximum=MAX_HOA_STATES)
            num_states = int(values[0])
        elif key == "Start":
            if any(v.type == "AND" for v in values):
                raise HOAError("universal initial states (alternating automata) are not supported", line)
            if len(values) != 1 or values[0].type != "INT":
                raise HOAError("Start: takes one state number", line)
            starts.append(_state_number(values[0], "initial state"))
            start_lines.append(line)
        elif key == "AP":
            if not values or values[0].type != "INT" or any(v.type != "STRING" for v in values[1:]):
                raise HOAError("AP: takes a count and that many quoted names", line)
            if len(values[0]) > 9 or int(values[0]) > MAX_HOA_APS or len(values) - 1 > MAX_HOA_APS:
                raise HOALimitError(f"AP: declares more than the limit of {MAX_HOA_APS} propositions "
                                    "(ltlkit.limits.MAX_HOA_APS)", line, limit="MAX_HOA_APS", maximum=MAX_HOA_APS)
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
    # the largest state number met and its line, for the range error
    max_state, max_line = max(zip(starts, start_lines), key=lambda x: x[0])
    for st in body.children:
        kids = st.children[1:]
        state_label = None
        if isinstance(kids[0], Tree):  # state: "State:" label? INT ...: only a label is a tree before the INT
            state_label = _label(kids[0], len(aps), aliases)
            kids = kids[1:]
        idx_tok = kids[0]
        s = _state_number(idx_tok)
        if s in defined:
            raise HOAError(f"state {s} is defined twice", idx_tok.line)
        defined.add(s)
        if s > max_state:
            max_state, max_line = s, idx_tok.line
        state_marks: frozenset = frozenset()
        for k in kids[1:]:
            if isinstance(k, Tree) and k.data == "accsig":
                _check_sets(k, declared_sets)
                state_marks = frozenset(remap[int(t)] for t in k.children if int(t) in remap)
        for k in kids[1:]:
            if not (isinstance(k, Tree) and k.data == "edge"):
                continue
            parts = k.children
            lab = None
            if isinstance(parts[0], Tree):  # edge: label? INT ...: only a label is a tree before the INT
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
            (target,) = targets
            marks = state_marks
            for p in parts:
                if isinstance(p, Tree) and p.data == "accsig":
                    _check_sets(p, declared_sets)
                    marks = marks | frozenset(remap[int(t)] for t in p.children if int(t) in remap)
                    edge_marks_used = True
            dst = _state_number(target, "edge target")
            if dst > max_state:
                max_state, max_line = dst, target.line
            if len(edges) >= MAX_HOA_EDGES:
                raise HOALimitError(f"more than the limit of {MAX_HOA_EDGES} edges "
                                    "(ltlkit.limits.MAX_HOA_EDGES)", target.line,
                                    limit="MAX_HOA_EDGES", maximum=MAX_HOA_EDGES)
            edges.append((s, dst, lab, marks))
    if num_states is None:
        num_states = max_state + 1
    elif max_state >= num_states:
        raise HOAError(f"state {max_state} is out of range: States: is {num_states}", max_line)
    initial = starts[0]
    if len(starts) > 1:  # a fresh initial state that can start like any of them
        initial = num_states
        num_states += 1
        edges += [(initial, d, lab, () if not edge_marks_used else m)
                  for s, d, lab, m in list(edges) if s in starts]
    try:
        return Automaton(aps=aps, num_states=num_states, initial=initial, edges=edges,
                         num_sets=len(sets), state_based=not edge_marks_used, name=name)
    except ValueError as e:  # pragma: no cover  (a safety net: everything Automaton checks is checked above)
        raise HOAError(str(e), _line(body) or 1) from None


def _check_sets(sig: Tree, declared: int) -> None:
    for t in sig.children:
        if _number(t) >= declared:
            raise HOAError(f"acceptance set {t} is not declared (Acceptance: has {declared})", t.line)


def _unquote(s: str) -> str:
    """The text of a STRING token: hoa.lark's STRING is a run of characters other than a quote or a
    backslash and of escapes (a backslash and the character it escapes), so a backslash is never last."""
    body, out, i = s[1:-1], [], 0
    while i < len(body):
        if body[i] == "\\":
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

    Raises
    ------
    HOAError
        Also for a file that is missing, unreadable, binary, not UTF-8 or over
        :data:`ltlkit.limits.MAX_FILE_BYTES`; the message names the file.

    Examples
    --------
    >>> import tempfile, pathlib
    >>> from ltlkit import translate
    >>> p = pathlib.Path(tempfile.mkdtemp()) / "a.hoa"; _ = p.write_text(dumps(translate("F a")))
    >>> [a.num_states for a in read(p)]
    [2]
    """
    from .textfile import read_text

    return loads_all(read_text(path, what="HOA file", error=HOAError))


