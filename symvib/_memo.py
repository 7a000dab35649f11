"""Bounded per-process memos of exact results that cost seconds to recompute.

A derivation asks again for what an earlier step (or an earlier call) derived:
the equilibria of a balance, a linearization, a verified Laplace solution, a
residual proved zero. Each such result is an immutable SymPy object keyed by its
exact arguments, so it is kept in a :class:`Memo`; errors are never kept (a
caller that wants a failure remembered stores it as a value itself).
"""

from __future__ import annotations

from collections.abc import Callable, Hashable

__all__ = ["Memo", "clear_memos"]

_EVERY: list["Memo"] = []


class Memo(dict):
    """A dict of at most ``size`` results, emptied when full.

    Examples
    --------
    >>> squares = Memo(2)
    >>> squares.get_or(3, lambda: 9), squares.get_or(3, lambda: 0)
    (9, 9)
    >>> squares.get_or(4, lambda: 16), squares.get_or(5, lambda: 25), len(squares)
    (16, 25, 1)
    """

    def __init__(self, size: int) -> None:
        super().__init__()
        self.size = size
        _EVERY.append(self)

    def get_or(self, key: Hashable, compute: Callable[[], object]):
        """The result kept for ``key``, or ``compute()`` kept (when it returns) and returned."""
        if key not in self:
            value = compute()
            if len(self) >= self.size:
                self.clear()
            self[key] = value
        return self[key]


def clear_memos() -> None:
    """Empty every :class:`Memo` of the process (a benchmark that starts cold)."""
    for memo in _EVERY:
        memo.clear()
