"""HOA header checks at their exact boundaries (tests/mutation.py's survivors)."""

import pytest
from hypothesis import given
from hypothesis import strategies as st

from ltlkit import Automaton, Label, hoa, translate
from ltlkit.errors import HOAError, HOALimitError
from ltlkit.limits import MAX_HOA_APS, MAX_HOA_STATES
from ltlkit.strategies import automata


def _with_aps(count: int, names: int) -> str:
    quoted = " ".join(f'"p{i}"' for i in range(names))
    return (f"HOA: v1\nStates: 1\nStart: 0\nAP: {count} {quoted}\nAcceptance: 0 t\n--BODY--\n"
            "State: 0\n[t] 0\n--END--\n")


def test_exactly_the_limit_of_propositions_is_read_and_one_more_is_refused():
    assert len(hoa.loads(_with_aps(MAX_HOA_APS, MAX_HOA_APS)).aps) == MAX_HOA_APS
    with pytest.raises(HOALimitError, match="MAX_HOA_APS"):
        hoa.loads(_with_aps(MAX_HOA_APS + 1, MAX_HOA_APS + 1))


@pytest.mark.parametrize("count", ["t", "abc", "@x", '"a"', "(", ")", "!", "&", "|"])
def test_an_ap_count_that_is_not_a_number_is_an_hoa_error(count):
    text = f'HOA: v1\nStates: 1\nStart: 0\nAP: {count} "a"\nAcceptance: 0 t\n--BODY--\n--END--\n'
    with pytest.raises(HOAError, match="AP: takes a count") as info:
        hoa.loads(text)
    assert info.value.line == 4


@pytest.mark.parametrize("names", ['"a" 3', "b", "t", '"a" @x', '"a" (', '"a" !'])
def test_an_ap_name_that_is_not_quoted_is_an_hoa_error(names):
    """The HOA format's ``AP: INT STRING*``: every name after the count is a quoted string, so ``AP: 2 "a" 3``
    (an unquoted 3, of the right count) is refused with its line.  (Survivor, seed 11: the token types
    compared with ``is "STRING"``, never true for lark's types, which read ``3`` as a proposition named ``""``.)"""
    count = len(names.split())
    text = f'HOA: v1\nStates: 1\nStart: 0\nAP: {count} {names}\nAcceptance: 0 t\n--BODY--\nState: 0\n[t] 0\n--END--\n'
    with pytest.raises(HOAError, match="AP: takes a count and that many quoted names") as info:
        hoa.loads(text)
    assert info.value.line == 4
    assert hoa.loads(text.replace(f"AP: {count} {names}", f"AP: {count} " + " ".join(f'"p{i}"' for i in range(count)))
                     ).aps == tuple(f"p{i}" for i in range(count))


@pytest.mark.parametrize("state, edge", [(" {0}", ""), ("", " {0}")])
def test_a_mark_under_acceptance_0_t_is_not_declared(state, edge):
    """``Acceptance: 0 t`` declares no set, so a mark 0 on a state or an edge is refused with its line (the
    count of declared sets comes from that header; without one the header is refused, tests/test_automata.py)."""
    text = f"HOA: v1\nStates: 1\nStart: 0\nAcceptance: 0 t\n--BODY--\nState: 0{state}\n[t] 0{edge}\n--END--\n"
    with pytest.raises(HOAError, match=r"acceptance set 0 is not declared \(Acceptance: has 0\)") as info:
        hoa.loads(text)
    assert info.value.line == (6 if state else 7)


def test_a_huge_state_number_is_shown_in_full_up_to_24_digits():
    def message(start):
        with pytest.raises(HOALimitError) as info:
            hoa.loads(f"HOA: v1\nStates: 1\nStart: {start}\nAcceptance: 0 t\n--BODY--\n--END--\n")
        return str(info.value)

    assert "9" * 24 + " is beyond" in message("9" * 24)
    assert "9" * 12 + "... (25 digits) is beyond" in message("9" * 25)
    assert f"{MAX_HOA_STATES} is beyond the limit of {MAX_HOA_STATES}" in message(str(MAX_HOA_STATES))
    assert hoa.loads("HOA: v1\nStates: 1\nStart: 0\nAcceptance: 0 t\n--BODY--\nState: 0\n[t] 0\n--END--\n"
                     ).initial == 0


def test_a_huge_states_count_is_shown_as_a_state_number_is():
    def message(count):
        with pytest.raises(HOALimitError) as info:
            hoa.loads(f"HOA: v1\nStates: {count}\nStart: 0\nAcceptance: 0 t\n--BODY--\n--END--\n")
        return str(info.value)

    assert f"States: {'9' * 24} is more than" in message("9" * 24)
    assert f"States: {'9' * 12}... (25 digits) is more than" in message("9" * 25)
    assert "States: 123456789012... (40 digits) is more than" in message("1234567890" * 4)


@given(automata(aps=("a", "b", "c"), max_states=3, max_sets=2, max_edges=6), st.integers(0, 2))
def test_a_round_trip_keeps_every_edge_and_its_letters(aut, initial):
    # any initial state; labels over three propositions have conjunctions, disjunctions and negations
    aut = Automaton(aps=aut.aps, num_states=aut.num_states, initial=initial % aut.num_states, edges=aut.edges,
                    num_sets=aut.num_sets)
    back = hoa.loads(hoa.dumps(aut))
    assert (back.aps, back.num_states, back.initial, back.num_sets) == (aut.aps, aut.num_states, aut.initial,
                                                                         aut.num_sets)
    assert [(e.src, e.dst, e.marks) for e in back.edges] == [(e.src, e.dst, e.marks) for e in aut.edges]
    for e, f in zip(aut.edges, back.edges):
        assert [f.label.evaluate(x) for x in range(8)] == [e.label.evaluate(x) for x in range(8)], (e, f)


def test_a_conjunction_in_a_label_is_read_as_one():
    text = ('HOA: v1\nStates: 1\nStart: 0\nAP: 2 "a" "b"\nAcceptance: 0 t\n--BODY--\nState: 0\n'
            "[0 & !1] 0\n--END--\n")
    (edge,) = hoa.loads(text).edges
    assert [edge.label.evaluate(x) for x in range(4)] == [False, True, False, False]  # a = bit 0, b = bit 1


@pytest.mark.parametrize("acceptance, fragment", [("1 Inf(1)", "below the declared count"),
                                                  ("1 Inf(2)", "below the declared count"),  # seed 20: `is`
                                                  ("2 Inf(0)&Inf(5)", "below the declared count"),
                                                  ("2 Inf(0)&Inf(0)", "distinct"),
                                                  ("2 Inf(1)&Inf(1)", "distinct")])
def test_acceptance_sets_out_of_range_or_repeated_are_refused(acceptance, fragment):
    text = f"HOA: v1\nStates: 1\nStart: 0\nAcceptance: {acceptance}\n--BODY--\nState: 0\n[t] 0\n--END--\n"
    with pytest.raises(HOAError, match=fragment) as info:
        hoa.loads(text)
    assert info.value.line == 4
    assert hoa.loads(text.replace(acceptance, "2 Inf(0)&Inf(1)")).num_sets == 2


def test_long_numbers_in_messages_show_their_first_twelve_digits():
    head = 'HOA: v1\nStates: 1\nStart: 0\nAP: 1 "a"\n'
    with pytest.raises(HOAError, match=r"number 123456789012\.\.\. \(20 digits\) is too large") as info:
        hoa.loads(head + f"Acceptance: {'1234567890' * 2} t\n--BODY--\n--END--\n")
    assert info.value.line == 5
    with pytest.raises(HOAError, match=r"label uses proposition 123456789012 but only 1 are declared") as info:
        hoa.loads(head + f"Acceptance: 0 t\n--BODY--\nState: 0\n[{'1234567890' * 2}] 0\n--END--\n")
    assert info.value.line == 8


@pytest.mark.parametrize("acceptance, sets", [("1 (Inf(0))", 1), ("2 (Inf(0))&(Inf(1))", 2), ("2 (Inf(0)&Inf(1))", 2),
                                              ("0 (t)", 0), ("2 ((Inf(1)))&Inf(0)", 2)])
def test_parenthesised_acceptance_conditions_are_read(acceptance, sets):
    text = (f"HOA: v1\nStates: 1\nStart: 0\nAcceptance: {acceptance}\n--BODY--\nState: 0\n"
            f"[t] 0 {{{' '.join(map(str, range(sets)))}}}\n--END--\n")
    aut = hoa.loads(text)
    assert aut.num_sets == sets and aut.edges[0].marks == frozenset(range(sets))


def test_set_numbers_of_nine_digits_are_read_and_ten_are_refused():
    text = ("HOA: v1\nStates: 1\nStart: 0\nAcceptance: 123456789 Inf(123456788)\n--BODY--\nState: 0\n"
            "[t] 0 {123456788}\n--END--\n")
    aut = hoa.loads(text)  # the one set used is renumbered 0
    assert aut.num_sets == 1 and aut.edges[0].marks == frozenset({0})
    with pytest.raises(HOAError, match=r"number 1234567890\.\.\. \(10 digits\) is too large") as info:
        hoa.loads(text.replace("123456789 ", "1234567890 "))
    assert info.value.line == 4


@pytest.mark.parametrize("states", ["", "2 3", '"2"', "t"])
def test_states_takes_exactly_one_number(states):
    with pytest.raises(HOAError, match="States: takes one number") as info:
        hoa.loads(f"HOA: v1\nStates: {states}\nStart: 0\nAcceptance: 0 t\n--BODY--\n--END--\n")
    assert info.value.line == 2


@pytest.mark.parametrize("acceptance", ["0 f", "0 (f)", "1 Inf(0)&f", "1 f&Inf(0)"])
def test_the_acceptance_f_of_the_empty_language_is_refused(acceptance):
    """Survivor (seed 5): ``!= "t"`` changed to ``is "t"`` (never true: str() of a token is a new string)
    read ``f`` as ``t``, the language of every run."""
    def text(condition):
        return (f"HOA: v1\nStates: 1\nStart: 0\nAcceptance: {condition}\n--BODY--\nState: 0\n"
                f"[t] 0 {{{' '.join(map(str, range(int(condition[0]))))}}}\n--END--\n")

    with pytest.raises(HOAError, match="acceptance 'f'") as info:
        hoa.loads(text(acceptance))
    assert info.value.line == 4
    assert hoa.loads(text(acceptance.replace("f", "t").replace("Int", "Inf"))).num_sets == int(acceptance[0])


def test_exactly_the_limit_of_states_is_read_and_one_more_is_refused(monkeypatch):
    """Survivor (seed 5): ``> MAX_HOA_STATES`` changed to ``>=`` refused ``States:`` at the limit, which is
    allowed (ltlkit.limits: "states of one HOA automaton"); a small limit keeps the test cheap."""
    monkeypatch.setattr(hoa, "MAX_HOA_STATES", 3)
    text = "HOA: v1\nStates: {}\nStart: 0\nAcceptance: 0 t\n--BODY--\nState: 0\n[t] 0\n--END--\n"
    assert hoa.loads(text.format(3)).num_states == 3
    with pytest.raises(HOALimitError, match="States: 4 is more than the limit of 3") as info:
        hoa.loads(text.format(4))
    assert info.value.line == 2 and info.value.maximum == 3
    monkeypatch.undo()
    with pytest.raises(HOALimitError, match=f"States: {MAX_HOA_STATES + 1} is more than"):
        hoa.loads(text.format(MAX_HOA_STATES + 1))


@pytest.mark.parametrize("start", ["", "0 0", '"0"', "t", "@x"])
def test_start_takes_exactly_one_state_number(start):
    """Survivor (seed 6): ``len(values) != 1`` changed to ``> 1`` let an empty ``Start:`` reach
    ``values[0]`` (an IndexError, not an HOAError with the line)."""
    with pytest.raises(HOAError, match="Start: takes one state number") as info:
        hoa.loads(f"HOA: v1\nStates: 1\nStart: {start}\nAcceptance: 0 t\n--BODY--\n--END--\n")
    assert info.value.line == 3


@given(automata(aps=("a", "b"), max_states=4, max_sets=2, max_edges=6), st.integers(0, 3))
def test_without_a_states_header_the_states_are_counted_from_the_body(aut, initial):
    """Survivors (seeds 7, 8): ``max_state + 1`` changed to ``max_state ** 1`` and ``max_state + 0``.
    States: is optional in HOA; without it the states are 0 up to the largest number the text names
    (dumps writes a State: line for each), so the automaton reads back the same, with any initial state."""
    aut = Automaton(aps=aut.aps, num_states=aut.num_states, initial=initial % aut.num_states, edges=aut.edges,
                    num_sets=aut.num_sets)
    text = hoa.dumps(aut)
    assert f"States: {aut.num_states}\n" in text
    back = hoa.loads(text.replace(f"States: {aut.num_states}\n", ""))
    assert (back.num_states, back.initial, back.num_sets) == (aut.num_states, aut.initial, aut.num_sets)
    assert [(e.src, e.dst, e.marks) for e in back.edges] == [(e.src, e.dst, e.marks) for e in aut.edges]


def test_without_a_states_header_an_edge_target_counts_too():
    text = "HOA: v1\nStart: 1\nAcceptance: 0 t\n--BODY--\nState: 0\n[t] 3\n--END--\n"
    aut = hoa.loads(text)
    assert (aut.num_states, aut.initial) == (4, 1)
    assert [(e.src, e.dst) for e in aut.edges] == [(0, 3)]


@pytest.mark.parametrize("num_sets, lines", [
    (0, ["acc-name: all", "Acceptance: 0 t"]),
    (1, ["acc-name: Buchi", "Acceptance: 1 Inf(0)"]),
    (2, ["acc-name: generalized-Buchi 2", "Acceptance: 2 Inf(0)&Inf(1)"]),
    (3, ["acc-name: generalized-Buchi 3", "Acceptance: 3 Inf(0)&Inf(1)&Inf(2)"])])
def test_the_acceptance_is_named_as_the_hoa_format_names_it(num_sets, lines):
    """Survivor (seed 7): ``k == 1`` changed to ``k == 0`` named one Inf set "generalized-Buchi 1".  The HOA
    format's acc-name for ``1 Inf(0)`` is Buchi (its list of names; Spot writes the same)."""
    aut = Automaton(aps=["a"], num_states=1, initial=0, edges=[(0, 0, Label.true(), range(num_sets))],
                    num_sets=num_sets)
    text = hoa.dumps(aut).splitlines()
    i = text.index(lines[1])
    assert text[i - 1:i + 1] == lines
    assert hoa.loads("\n".join(text)).num_sets == num_sets


_GF_A = ('HOA: v1\nStates: 2\nStart: 0\nAP: 1 "a"\nAcceptance: 1 Inf(0)\n--BODY--\n'
         "State: 0{name} {{0}}\n[0] 0\n[!0] 1\nState: 1{name}\n[0] 0\n[!0] 1\n--END--\n")


@pytest.mark.parametrize("name", ["", ' "s"'])
def test_state_based_acceptance_is_read_with_or_without_a_state_name(name):
    """``State: 0 {0}``: the acceptance signature follows the state number, or its name when it has
    one (hoa.lark: ``STATE_KW label? INT STRING? accsig? edge*``).  The automaton is entered at
    state 0 on every ``a`` and is accepting there: its language is GF a, checked against `holds` on
    the lassos over {a} of a prefix and a cycle of at most two letters.  (Survivor, seed 101: the
    signature looked for from ``kids[2:]``, past an unnamed state's signature, which dropped it.)"""
    import itertools

    from ltlkit import Lasso, accepts, holds, parse

    aut = hoa.loads(_GF_A.format(name=name))
    assert aut.state_based and aut.num_sets == 1
    letters = [frozenset(), frozenset("a")]
    words = [Lasso(list(p), list(c)) for n in range(3) for p in itertools.product(letters, repeat=n)
             for m in (1, 2) for c in itertools.product(letters, repeat=m)]
    gfa = parse("G F a")
    assert [accepts(aut, w) for w in words] == [holds(gfa, w) for w in words]


@pytest.mark.parametrize("names", [("a\\",), ('q"', "\\\\"), ('\\"x\\',)])
def test_proposition_names_with_escapes_round_trip(names):
    """A backslash or a quote in a name is written escaped and read back, also as the name's last
    character (hoa.lark's STRING: a backslash always escapes a next character)."""
    aut = Automaton(aps=names, num_states=1, initial=0, edges=[(0, 0, Label.true(), ())], num_sets=0)
    assert hoa.loads(hoa.dumps(aut)).aps == names


@pytest.mark.parametrize("count, names", [(MAX_HOA_APS + 1, 1), (1, MAX_HOA_APS + 1)])
def test_a_count_or_a_list_of_names_over_the_limit_is_refused_as_a_limit(count, names):
    """Either side of ``AP:`` over MAX_HOA_APS is refused as the limit (HOALimitError naming it), before
    the names are unquoted and counted: a count of 10 001 with one name, one with 10 001 names.
    (Survivor, seed 13: the ``or`` of the two tests made ``and``, which let either through to the
    plain count mismatch, an HOAError that is no limit error.)"""
    with pytest.raises(HOALimitError, match="MAX_HOA_APS") as info:
        hoa.loads(_with_aps(count, names))
    assert info.value.limit == "MAX_HOA_APS" and info.value.line == 4


# -- survivors of the unseen seed-17 and seed-18 samples ----------------------------------------------

_ONE_STATE = 'HOA: v1\n{headers}States: 1\nStart: 0\nAcceptance: {acceptance}\n--BODY--\nState: 0\n[t] 0 {{0}}\n--END--\n'


def test_a_negated_acceptance_set_is_refused_with_its_line():
    """``Inf(!0)`` is co-Büchi-like, not Büchi: refused, not read as ``Inf(0)``.  (Survivor, seed 18: the token
    type compared with ``is "NOT"``, never true for lark's types.)"""
    with pytest.raises(HOAError, match="negated acceptance sets") as info:
        hoa.loads(_ONE_STATE.format(headers="", acceptance="1 Inf(!0)"))
    assert info.value.line == 4


@pytest.mark.parametrize("names", [(), ("abcdefghij",), ("p" * 40, "q")])
def test_no_propositions_and_long_names_are_read(names):
    """``AP: 0`` declares no proposition, and a name's length has no limit (only the count has).
    (Survivor, seed 18: the limit tested on ``len(values[1])``, the first name, not the count.)"""
    quoted = "".join(f' "{n}"' for n in names)
    aut = hoa.loads(_ONE_STATE.format(headers=f"AP: {len(names)}{quoted}\n", acceptance="1 Inf(0)"))
    assert aut.aps == names


@pytest.mark.parametrize("header, name", [('name: "x"\n', "x"), ('name: "x" 1\n', "x"), ('name: 1 "y"\n', None),
                                          ("name:\n", None), ("", None)])
def test_the_name_is_the_first_value_when_it_is_a_string(header, name):
    """``name:`` is optional and its value a quoted string; another first value names nothing (the header is
    not an error, as other optional headers are not).  (Survivor, seed 18: the type read from ``values[-1]``.)"""
    assert hoa.loads(_ONE_STATE.format(headers=header, acceptance="1 Inf(0)")).name == name


@pytest.mark.parametrize("state_based", [True, False])
def test_the_properties_line_says_where_the_acceptance_is(state_based):
    """The HOA format's ``properties:`` ``state-acc`` (marks on states) and ``trans-acc`` (on edges): the
    written line names the automaton's own kind and not the other, as a reader that trusts the properties
    (Spot's) needs.  (Survivor, seed 201: ``state-acc if not aut.state_based``, which swapped them.)"""
    a = Label.literal(0)
    aut = Automaton(aps=("a",), num_states=2, initial=0, num_sets=1, state_based=state_based,
                    edges=[(0, 1, a, {0}), (1, 0, Label.true(), {0} if state_based else ())])
    (props,) = [line.split()[1:] for line in hoa.dumps(aut).splitlines() if line.startswith("properties:")]
    kind, other = ("state-acc", "trans-acc") if state_based else ("trans-acc", "state-acc")
    assert kind in props and other not in props
    assert hoa.loads(hoa.dumps(aut)).state_based == state_based


def test_a_stream_that_is_not_utf8_is_an_hoa_error_naming_it(tmp_path):
    """load and load_all read a text stream; one whose bytes are not UTF-8 raises HOAError naming the stream
    (its ``name``, or "the stream" without one), not the UnicodeDecodeError of ``read()``.  hoa.read(path)
    decodes through ltlkit.textfile and never reaches this handler.  (Survivor, seed 201: the ``except
    UnicodeDecodeError`` replaced, which let the decoding error through.)"""
    import io
    data = _ONE_STATE.format(headers='name: "\xe9"\n', acceptance="1 Inf(0)").encode("latin-1")
    path = tmp_path / "latin1.hoa"
    path.write_bytes(data)
    for read in (hoa.load, hoa.load_all):
        with open(path, encoding="utf-8") as stream, pytest.raises(HOAError) as info:
            read(stream)
        assert str(info.value).startswith(f"{path}: not UTF-8 text (invalid continuation byte)")
        with pytest.raises(HOAError, match="^the stream: not UTF-8 text .*HOA files are UTF-8"):
            read(io.TextIOWrapper(io.BytesIO(data), encoding="utf-8"))
    assert hoa.load(io.StringIO(data.decode("latin-1"))).name == "\xe9"


# -- survivors of the seed-301 and seed-302 draws (the final code) -----------------------------------

def test_the_boolean_labels_t_and_f_are_true_and_false():
    """``[t]`` is the true label and ``[f]`` the false one, whose edge no letter takes (the reader drops it).
    (Survivor, seed 302: ``str(c[0]) is not "t"``, which read ``[f]`` as true.)"""
    text = ('HOA: v1\nStates: 2\nStart: 0\nAP: 1 "a"\nAcceptance: 1 Inf(0)\n--BODY--\n'
            "State: 0\n[{}] 1 {{0}}\nState: 1\n[t] 1 {{0}}\n--END--\n")
    assert [(e.src, e.dst, e.label.is_true) for e in hoa.loads(text.format("t")).edges] == [(0, 1, True), (1, 1, True)]
    assert [(e.src, e.dst) for e in hoa.loads(text.format("f")).edges] == [(1, 1)]
    assert [(e.src, e.dst) for e in hoa.loads(text.format("t & f")).edges] == [(1, 1)]


@pytest.mark.parametrize("text", [
    "HOA: v1\nStart: {}\nAcceptance: 0 t\n--BODY--\nState: 0\n[t] 0\n--END--\n",
    "HOA: v1\nStates: 1\nStart: 0\nAcceptance: 0 t\n--BODY--\nState: {}\n[t] 0\n--END--\n"])
def test_a_state_number_above_the_limit_is_a_limit_error(text):
    """A state number (initial, or of a ``State:``) at or above ``MAX_HOA_STATES`` is refused as over the limit,
    not only the limit itself.  (Survivor, seed 302: ``int(tok) == MAX_HOA_STATES`` in _state_number.)"""
    for number in (MAX_HOA_STATES, MAX_HOA_STATES + 1, 10 * MAX_HOA_STATES):
        with pytest.raises(HOALimitError, match="beyond the limit"):
            hoa.loads(text.format(number))


@pytest.mark.parametrize("key", ["A", "AB", "AO", "APS", "Aa"])
def test_an_unknown_upper_case_header_near_ap_is_refused_with_its_line(key):
    # the spec makes an unknown header starting with an upper-case letter an error; one that sorts before
    # "AP" must not be read as AP (Survivor, seed 303: `key <= "AP"`.)
    text = f'HOA: v1\nStates: 1\nStart: 0\n{key}: 1 "x"\nAcceptance: 0 t\n--BODY--\nState: 0\n[t] 0\n--END--\n'
    with pytest.raises(HOAError, match=f"unsupported header {key}:") as info:
        hoa.loads(text)
    assert info.value.line == 4


@pytest.mark.parametrize("body, line", [
    ("State: 0\n[t] 5\nState: 5\n[t] 0\n", 7),  # first as an edge target (line 7), then defined (line 8)
    ("State: 5\n[t] 0\nState: 0\n[t] 5\n", 6),  # first defined (line 6), then a target (line 9)
])
def test_an_out_of_range_state_is_reported_where_it_first_appears(body, line):
    # (Survivor, seed 304: `s >= max_state` moved the line to the state's definition.)
    text = f"HOA: v1\nStates: 2\nStart: 0\nAcceptance: 0 t\n--BODY--\n{body}--END--\n"
    with pytest.raises(HOAError, match="state 5 is out of range: States: is 2") as info:
        hoa.loads(text)
    assert info.value.line == line


@pytest.mark.parametrize("text", [
    "HOA: v1\nStates: 2\nStart: 5\nAcceptance: 0 t\n--BODY--\nState: 0\n[t] 0\nState: 5\n[t] 5\n--END--\n",
    # the largest Start: first, whatever the order.  (Survivor, full run: the range check took the last
    # Start: line, not the largest state.)
    "HOA: v1\nStates: 2\nStart: 5\nStart: 0\nAcceptance: 0 t\n--BODY--\nState: 0\n[t] 0\n--END--\n",
])
def test_an_out_of_range_initial_state_is_reported_on_its_start_line(text):
    with pytest.raises(HOAError, match="state 5 is out of range: States: is 2") as info:
        hoa.loads(text)
    assert info.value.line == 3


# -- survivors of the full run of ltlkit/hoa.py (3568c9e) --------------------------------------------------

def test_several_automata_where_one_is_expected_are_reported_where_the_second_begins():
    # (Survivor: the error's line 1 turned into 0; the line is now the second automaton's first.)
    one = hoa.dumps(translate("G F a"))
    text = one + "\n/* and another */\n" + hoa.dumps(translate("F b"))
    with pytest.raises(HOAError, match="expected one automaton, found 2; the second begins here") as info:
        hoa.loads(text)
    assert info.value.line == one.count("\n") + 3
    assert [a.name for a in hoa.loads_all(text)] == ["GFa", "Fb"]


def test_the_deterministic_property_is_written_exactly_for_deterministic_automata():
    # (Survivor: `if not aut.is_deterministic()`.)
    nondet = Automaton(aps=["a"], num_states=2, initial=0, num_sets=1, state_based=True,
                       edges=[(0, 0, Label.true(), ()), (0, 1, Label.literal(0), ()), (1, 1, Label.true(), (0,))])
    for aut in (translate("G F a"), nondet):
        props = next(line for line in hoa.dumps(aut).splitlines() if line.startswith("properties:")).split()
        assert ("deterministic" in props) == aut.is_deterministic()
    assert not nondet.is_deterministic()


def test_bytes_are_refused_with_the_advice_to_decode_them_and_nothing_else_is():
    # (Survivor: the advice given to every type but bytes.)
    from ltlkit.errors import ArgumentTypeError

    with pytest.raises(ArgumentTypeError) as info:
        hoa.loads(b"HOA: v1")
    assert str(info.value) == "HOA text must be a str, not bytes; decode it first (data.decode('utf-8'))"
    with pytest.raises(ArgumentTypeError) as info:
        hoa.loads(5)
    assert str(info.value) == "HOA text must be a str, not int"


_HEAD = 'HOA: v1\nStates: 1\nStart: 0\nAP: 1 "a"\n'


def test_an_unknown_lower_case_header_is_optional_and_read_past():
    # by the spec, headers that begin with a lower-case letter may be ignored.  (Survivor: `or` for `and`,
    # which refused every header but acc-name, tool and properties.)
    aut = hoa.loads(_HEAD + "controllable-AP: 0\nspot-state-player: 0\nAcceptance: 1 Inf(0)\n--BODY--\n"
                    "State: 0 {0}\n[0] 0\n--END--")
    assert aut.num_states == 1 and aut.aps == ("a",)
    with pytest.raises(HOAError, match="unsupported header Controllable-AP:"):
        hoa.loads(_HEAD + "Controllable-AP: 0\nAcceptance: 1 Inf(0)\n--BODY--\nState: 0 {0}\n[0] 0\n--END--")


def test_three_hundred_distinct_acceptance_sets_are_distinct():
    # two counts of 300 are equal ints but not the same object.  (Survivor: len(set(sets)) is not len(sets).)
    cond = "&".join(f"Inf({i})" for i in range(300))
    marks = " ".join(map(str, range(300)))
    aut = hoa.loads(_HEAD + f"Acceptance: 300 {cond}\n--BODY--\nState: 0 {{{marks}}}\n[0] 0\n--END--")
    assert aut.num_sets == 300
    with pytest.raises(HOAError, match="acceptance sets must be distinct"):
        hoa.loads(_HEAD + f"Acceptance: 300 {cond}&Inf(0)\n--BODY--\nState: 0\n[0] 0\n--END--")


def test_an_ap_count_of_thousands_of_digits_is_a_limit_error_not_a_value_error():
    # int() refuses strings of more than 4,300 digits with a ValueError; the length test comes first.
    # (Survivor: len(values[0]) == 9 for > 9.)
    with pytest.raises(HOALimitError, match="MAX_HOA_APS"):
        hoa.loads(f"HOA: v1\nStates: 1\nStart: 0\nAP: {'9' * 5000}\nAcceptance: 0 t\n--BODY--\n--END--")


def test_a_label_may_not_name_the_proposition_one_past_the_last():
    # (Survivor: int(c[0]) > num_aps, which let [1] through with one proposition declared.)
    with pytest.raises(HOAError, match="label uses proposition 1 but only 1 are declared") as info:
        hoa.loads(_HEAD + "Acceptance: 0 t\n--BODY--\nState: 0\n[1] 0\n--END--")
    assert info.value.line == 8


def test_an_ap_header_of_9999_names_is_within_the_limit():
    # (Survivor: len(values) ^ 1 for len(values) - 1, which counted 10,001 names for the 9,999 given.)
    names = " ".join(f'"p{i}"' for i in range(9999))
    aut = hoa.loads(f"HOA: v1\nStates: 1\nStart: 0\nAP: 9999 {names}\nAcceptance: 0 t\n--BODY--\n"
                    "State: 0\n[t] 0\n--END--")
    assert len(aut.aps) == 9999 and aut.aps[-1] == "p9998"


def test_an_ap_header_naming_more_propositions_than_it_declares_is_refused():
    # (Survivor: len(names) < int(values[0]), which let more names than the count through.)
    with pytest.raises(HOAError, match="AP: declares 1 propositions but names 2") as info:
        hoa.loads('HOA: v1\nStates: 1\nStart: 0\nAP: 1 "a" "b"\nAcceptance: 0 t\n--BODY--\nState: 0\n[t] 0\n--END--')
    assert info.value.line == 4


def test_a_proposition_name_of_300_characters_round_trips():
    # the unquoting loop's index passes 256, where equal ints are other objects.  (Survivor: while i is not
    # len(body).)
    name = "p" * 150 + '\\"' + "q" * 150
    aut = hoa.loads(f'HOA: v1\nStates: 1\nStart: 0\nAP: 1 "{name}"\nAcceptance: 0 t\n--BODY--\nState: 0\n[0] 0\n'
                    "--END--")
    assert aut.aps == ("p" * 150 + '"' + "q" * 150,)
    assert hoa.loads(hoa.dumps(aut)).aps == aut.aps


def test_a_label_with_operators_nested_on_the_right_reads_its_own_operands():
    # the operands of each operator are the last values on the stack; a second conjunction and negations
    # under a disjunction sit above earlier values.  (Survivor: values[len(values) >> len(kids):].)
    aut = hoa.loads('HOA: v1\nStates: 1\nStart: 0\nAP: 2 "a" "b"\nAcceptance: 0 t\n--BODY--\nState: 0\n'
                    "[0&1 | !0&!1] 0\n--END--")
    (edge,) = aut.edges
    assert [edge.label.evaluate(m) for m in range(4)] == [True, False, False, True]


def test_the_edge_limit_holds_above_the_small_integer_cache(monkeypatch):
    # (Survivor: len(edges) is MAX_HOA_EDGES, which the existing limit of 3 (a cached int) let pass.)
    monkeypatch.setattr(hoa, "MAX_HOA_EDGES", int("300"))
    head = 'HOA: v1\nStart: 0\nAP: 1 "a"\nAcceptance: 0 t\n--BODY--\nState: 0\n'
    edges = "".join(f"[t] {q}\n" for q in range(301))
    assert len(hoa.loads(head + edges[:edges.index("[t] 300")] + "--END--").edges) == 300
    with pytest.raises(HOALimitError, match="MAX_HOA_EDGES") as info:
        hoa.loads(head + edges + "--END--")
    assert info.value.line == 7 + 300


def test_an_acceptance_other_than_inf_is_refused_whatever_its_name_sorts_as():
    # (Survivor: str(name) < "Inf", which refused Fin but read Zap(0) as Inf(0).)
    for name in ("Fin", "Zap", "inf"):
        with pytest.raises(HOAError, match=f"{name} acceptance is not supported") as info:
            hoa.loads(_HEAD + f"Acceptance: 1 {name}(0)\n--BODY--\nState: 0\n[0] 0\n--END--")
        assert info.value.line == 5


def test_an_edge_carries_its_states_marks_and_its_own():
    # (Survivor: marks ^ edge marks for marks | edge marks, which dropped a set given twice.)
    aut = hoa.loads(_HEAD + "Acceptance: 2 Inf(0)&Inf(1)\n--BODY--\nState: 0 {0}\n[0] 0 {0 1}\n[!0] 0 {1}\n"
                    "--END--")
    # both edges carry {0, 1}, so the automaton merges them into one edge labelled t
    assert [(e.label, e.marks) for e in aut.edges] == [(Label.true(), frozenset({0, 1}))]


def test_an_ap_header_naming_a_proposition_twice_is_refused_on_its_line():
    # (Survivor: len(set(names)) > len(names), which never holds; the automaton's own check then spoke.)
    with pytest.raises(HOAError, match="AP: names a proposition twice") as info:
        hoa.loads('HOA: v1\nStates: 1\nStart: 0\nAP: 2 "a" "a"\nAcceptance: 0 t\n--BODY--\nState: 0\n[t] 0\n--END--')
    assert info.value.line == 4


def test_a_state_number_of_thousands_of_digits_is_a_limit_error_not_a_value_error():
    # (Survivor: len(tok) == 9 for > 9: int() refuses more than 4,300 digits with a ValueError.)
    big = "9" * 5000
    with pytest.raises(HOALimitError, match="MAX_HOA_STATES") as info:
        hoa.loads(_HEAD + f"Acceptance: 0 t\n--BODY--\nState: 0\n[t] {big}\n--END--")
    assert info.value.line == 8
