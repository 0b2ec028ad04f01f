"""A plain-text printer for automata (``ltlkit translate --format text``), in a pair like HOA and DOT.

Examples
--------
>>> from ltlkit import translate
>>> from ltlkit.text import dumps
>>> print(dumps(translate("F a")), end="")  # doctest: +NORMALIZE_WHITESPACE
Fa: 2 states, 3 edges, Büchi, state-based
  propositions: a
  state 0 (initial)
    --[!a]--> 0
    --[a]--> 1
  state 1 (accepting)
    --[1]--> 1
"""

from __future__ import annotations

from typing import IO

from .automaton import Automaton

__all__ = ["dumps", "dump"]


def dumps(aut: Automaton) -> str:
    """The automaton as readable text: a summary line, the propositions, then each state's edges.

    Parameters
    ----------
    aut : Automaton

    Returns
    -------
    str
        Lines ending in a newline.

    Examples
    --------
    >>> from ltlkit import translate
    >>> dumps(translate("G a")).splitlines()[0]
    'Ga: 1 states, 1 edges, Büchi, state-based'
    """
    acc = {0: "all runs accepting", 1: "Büchi"}.get(aut.num_sets, f"generalized Büchi ({aut.num_sets} sets)")
    where = "state-based" if aut.state_based else "transition-based"
    lines = [f"{aut.name}: {aut.num_states} states, {aut.num_edges} edges, {acc}, {where}",
             f"  propositions: {' '.join(aut.aps) or '(none)'}"]
    for s in range(aut.num_states):
        tags = []
        if s == aut.initial:
            tags.append("initial")
        if aut.state_based and aut.state_marks(s):
            tags.append("accepting")
        lines.append(f"  state {s}" + (f" ({', '.join(tags)})" if tags else ""))
        for e in aut.out(s):
            marks = "" if aut.state_based or not e.marks else "  {" + ",".join(map(str, sorted(e.marks))) + "}"
            lines.append(f"    --[{e.label.to_text(aut.aps)}]--> {e.dst}{marks}")
    return "\n".join(lines) + "\n"


def dump(aut: Automaton, stream: IO[str]) -> None:
    """Write :func:`dumps` of the automaton to a text stream.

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
    >>> buf = io.StringIO(); dump(translate("a"), buf); buf.getvalue().startswith("a: ")
    True
    """
    stream.write(dumps(aut))
