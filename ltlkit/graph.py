"""Accepting-lasso search on explicit or on-the-fly graphs with acceptance marks.

This is the one emptiness engine of ltlkit: automata, automaton × word
products and system × automaton products all call :func:`accepting_lasso`.
Strongly connected components come from an iterative Tarjan search on small
graphs and from :mod:`scipy.sparse.csgraph` on large ones.
"""

from __future__ import annotations

from collections import deque
from typing import Any, Callable, Hashable, Iterable

import numpy as np
from scipy.sparse import csr_matrix
from scipy.sparse.csgraph import connected_components

__all__ = ["accepting_lasso", "strongly_connected"]

Successors = Callable[[Hashable], Iterable[tuple[Hashable, Iterable[int], Any]]]


def strongly_connected(num_nodes: int, src, dst) -> np.ndarray:
    """SCC label of every node of the graph with edges ``src[i] -> dst[i]``.

    The labels are ``0 .. k-1`` for ``k`` components.  Small graphs (most
    automata) are decomposed by an iterative Tarjan search, which costs less
    than building scipy's sparse matrix; large ones by scipy.

    >>> strongly_connected(4, [0, 1, 2], [1, 0, 3]).tolist()
    [0, 0, 2, 1]
    """
    if num_nodes == 0:
        return np.zeros(0, dtype=np.int32)
    if len(src) <= _SMALL_GRAPH:
        return np.array(_tarjan(num_nodes, src, dst), dtype=np.int32)
    src = np.asarray(src, dtype=np.int64)
    dst = np.asarray(dst, dtype=np.int64)
    g = csr_matrix((np.ones(len(src), dtype=np.int8), (src, dst)), shape=(num_nodes, num_nodes))
    return connected_components(g, directed=True, connection="strong")[1]


_SMALL_GRAPH = 4096  # edges


def predecessor_path(pred: np.ndarray, target: int) -> list[int]:
    """The path to ``target`` in a shortest-path tree given by predecessors.

    Parameters
    ----------
    pred : numpy.ndarray
        ``pred[v]`` is ``v``'s predecessor, negative at the tree's root (scipy's
        ``dijkstra(..., return_predecessors=True)`` leaves -9999 there and on
        unreached nodes).
    target : int

    Returns
    -------
    list of int
        The nodes from the root to ``target``, both included.

    Examples
    --------
    >>> predecessor_path(np.array([-9999, 0, 1, -9999]), 2)
    [0, 1, 2]
    """
    out = [int(target)]
    while pred[out[-1]] >= 0:
        out.append(int(pred[out[-1]]))
    return out[::-1]


def _tarjan(n: int, src, dst) -> list[int]:
    """Tarjan's SCC algorithm with an explicit stack; components numbered as they close."""
    succ: list[list[int]] = [[] for _ in range(n)]
    for u, v in zip(src, dst):
        succ[int(u)].append(int(v))
    index = [-1] * n
    low = [0] * n
    comp = [-1] * n
    stack: list[int] = []
    counter = found = 0
    for root in range(n):
        if index[root] >= 0:
            continue
        index[root] = low[root] = counter
        counter += 1
        stack.append(root)
        calls = [(root, iter(succ[root]))]
        while calls:
            u, it = calls[-1]
            for v in it:
                if index[v] < 0:
                    index[v] = low[v] = counter
                    counter += 1
                    stack.append(v)
                    calls.append((v, iter(succ[v])))
                    break
                if comp[v] < 0 and index[v] < low[u]:
                    low[u] = index[v]
            else:
                calls.pop()
                if calls:
                    parent = calls[-1][0]
                    if low[u] < low[parent]:
                        low[parent] = low[u]
                if low[u] == index[u]:
                    while True:
                        w = stack.pop()
                        comp[w] = found
                        if w == u:
                            break
                    found += 1
    return comp


def accepting_lasso(initial: Iterable[Hashable], successors: Successors, num_sets: int):
    """Find a reachable cycle that visits every acceptance mark.

    Parameters
    ----------
    initial : iterable of hashable
        Initial nodes.
    successors : callable
        ``successors(node)`` yields ``(next_node, marks, payload)``; ``marks``
        is an iterable of mark numbers, or an ``int`` bit mask (bit ``k`` for
        mark ``k``).
    num_sets : int
        The marks ``0 .. num_sets-1`` must all be visited infinitely often.

    Returns
    -------
    (prefix, cycle) or None
        Lists of ``(node, next_node, payload)`` steps: the prefix leads from an
        initial node to the cycle's first node; the cycle returns to it.  The
        accepting component chosen is the one closest to the initial nodes.
    """
    full = (1 << num_sets) - 1
    index: dict[Hashable, int] = {}
    nodes: list[Hashable] = []
    parent: list[int] = []
    src: list[int] = []
    dst: list[int] = []
    emask: list[int] = []
    payload: list[Any] = []
    queue: deque[int] = deque()
    for s in initial:
        if s not in index:
            index[s] = len(nodes)
            nodes.append(s)
            parent.append(-1)
            queue.append(index[s])
    out: list[list[int]] = []
    masks: dict[frozenset, int] = {}  # each distinct mark set converted once
    while queue:
        u = queue.popleft()
        while len(out) <= u:
            out.append([])
        for v, marks, data in successors(nodes[u]):
            vi = index.get(v)
            if vi is None:
                vi = index[v] = len(nodes)
                nodes.append(v)
                parent.append(len(src))
                queue.append(vi)
            if isinstance(marks, int):
                m = marks
            else:
                m = masks.get(marks) if isinstance(marks, frozenset) else None
                if m is None:
                    m = 0
                    for k in marks:
                        m |= 1 << k
                    if isinstance(marks, frozenset):
                        masks[marks] = m
            out[u].append(len(src))
            src.append(u)
            dst.append(vi)
            emask.append(m)
            payload.append(data)
    n = len(nodes)
    while len(out) < n:
        out.append([])
    if n == 0:
        return None
    comp = strongly_connected(n, src, dst).tolist()
    seen_marks: dict[int, int] = {}
    for e in range(len(src)):
        c = comp[src[e]]
        if c == comp[dst[e]]:
            seen_marks[c] = seen_marks.get(c, 0) | emask[e]
    accepting = {c for c, m in seen_marks.items() if m & full == full}
    if not accepting:
        return None
    entry = next(i for i in range(n) if comp[i] in accepting)  # nodes are in BFS order
    c = comp[entry]

    def step(e: int):
        return (nodes[src[e]], nodes[dst[e]], payload[e])

    prefix = []
    v = entry
    while parent[v] >= 0:
        prefix.append(parent[v])
        v = src[parent[v]]
    prefix.reverse()

    def inside(e: int) -> bool:
        return comp[dst[e]] == c

    def search(start: int, goal: Callable[[int], bool]) -> list[int]:
        # BFS inside the component for the first edge satisfying goal
        back = {start: -1}
        q = deque([start])
        while q:
            u = q.popleft()
            for e in out[u]:
                if not inside(e):
                    continue
                if goal(e):
                    path = [e]
                    w = u
                    while back[w] >= 0:
                        path.append(back[w])
                        w = src[back[w]]
                    return path[::-1]
                if dst[e] not in back:
                    back[dst[e]] = e
                    q.append(dst[e])
        raise AssertionError("component search failed")  # pragma: no cover

    cycle: list[int] = []
    needed, cur = full, entry
    while needed:
        path = search(cur, lambda e: bool(emask[e] & needed))
        cycle += path
        for e in path:
            needed &= ~emask[e]
        cur = dst[path[-1]]
    if not cycle or cur != entry:
        cycle += search(cur, lambda e: dst[e] == entry)
    return [step(e) for e in prefix], [step(e) for e in cycle]
