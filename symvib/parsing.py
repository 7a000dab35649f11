"""Text and LaTeX to SymPy, without ``eval``, within size and depth bounds.

A student types ``m x'' + c x' + k x = 0`` or pastes
``m\\ddot{x} + c\\dot{x} + kx = 0``; :func:`parse` turns either into the same
SymPy equation. Nothing of the text is ever executed: SymPy's ``sympify`` and
``parse_expr`` call ``eval`` and are never used. The pipeline:

1. *bounds*: length, number of tokens, bracket nesting, literal sizes -- checked
   by a linear scan before anything is parsed, so hostile sizes are refused at
   once (the bounds are :class:`~symvib.bounds.Limits`);
2. *front end*: plain text is tokenized (implicit multiplication made explicit,
   ``^`` read as power, primes as derivatives) and parsed by Python's
   :func:`ast.parse` in ``eval`` mode; LaTeX is read by a small recursive-descent
   parser of the notation textbooks and SymPy's printer use
   (:mod:`symvib.parsing_text`, :mod:`symvib.parsing_latex`). Both produce a
   Python :mod:`ast` tree;
3. *whitelist*: every node of that tree must be a number, a name, an arithmetic
   operator, a relation or a call of a known function; anything else (attribute
   access, subscripts, lambdas, comprehensions, keyword arguments, ...) is refused
   with a message naming it (:mod:`symvib.parsing_tree`);
4. *builder*: SymPy objects are built directly from the tree, with each power
   and each number checked before SymPy computes it, and the result checked so
   that nothing in it can hang later in an obvious way (huge powers, products
   that expand to millions of terms). SymPy evaluates as it builds, and decides
   the sign of ``Abs(sin(exp(10**7)))`` by computing millions of digits; so each
   power and function is first applied to low-precision estimates of its
   constant arguments (:class:`~symvib.bounds._Magnitudes`) and refused past the size bounds
   of :class:`Limits`. These bounds need no clock: a CPU budget
   (:mod:`symvib._budget`) interrupts only between bytecodes, so one SymPy call
   that decides a sign from millions of digits would run to its end first. Building
   is also bounded by ``Limits.seconds`` of the thread's CPU time, checked between nodes. Whatever Python
   or SymPy still raises on hostile input (``RecursionError``, ``OverflowError``,
   ...) is reported as a :class:`~symvib.errors.ParseError`.

Why not SymPy's own LaTeX parser: ``parse_latex(..., backend="lark")`` (SymPy
1.14) evaluates while it builds, so ``9^{9^{9}}`` hangs inside it before any
bound can be applied; it returns a raw ``lark.Tree('_ambig', ...)`` for
``\\sin x + y`` and ``2\\sin x\\cos x``; it rejects half of symvib's own
:func:`~symvib.latex.relation_latex` output (implicit products after a power or
a square root, ``\\omega^{2} \\sin``, ``\\sqrt{k} t``, ``\\pi``, ``\\Delta``,
``\\operatorname{atan_{2}}``, ``\\frac{d^{2}}{d t^{2}} x``); its Earley parser
takes 1--3 s for 200--400 characters; and its symbols are named by ``lark``
tokens. The ANTLR backend needs antlr4 4.11 exactly.
"""

from __future__ import annotations

from collections.abc import Iterable, Mapping

import sympy as sp

# the bounds live in symvib.bounds; the names stay importable from here
from .bounds import (  # noqa: F401
    MODEL_NODES, MODEL_TERMS, Limits, _boundary, _check_growth, _check_power, _check_result,
    _Magnitudes, estimate_terms, guarded, require_bounded, require_terms,
)
from .errors import ParseError, SymvibTypeError
from .parsing_latex import _LatexParser, _latex_tree  # noqa: F401
from .parsing_text import _text_tree
# the vocabulary, the whitelist and the builder live in symvib.parsing_tree
from .parsing_tree import _FUNCTIONS, _SPECIAL, NAME, _Builder, _check_tree  # noqa: F401
from .symbols import t

__all__ = ["parse", "Limits"]


def parse(
    text: str,
    *,
    symbols: Mapping[str, sp.Basic] | Iterable[sp.Basic] | None = None,
    coordinate: str | sp.Basic | Iterable[str | sp.Basic] | None = None,
    latex: bool | None = None,
    imaginary_unit: str | None = "i",
    limits: Limits | None = None,
) -> sp.Basic:
    r"""Parse plain-text math or LaTeX into a SymPy expression, relation or tuple.

    Parameters
    ----------
    text : str
        A formula, e.g. ``"X*exp(-zeta*omega_n*t)*sin(omega_d*t + phi)"`` or
        ``r"X e^{-\zeta\omega_n t}\sin(\omega_d t + \phi)"``. ``=`` makes an
        equation (``Eq``); ``<``, ``<=``, ``>``, ``>=``, ``!=`` the other
        relations; commas at the top level a ``Tuple``.
    symbols : mapping or iterable, optional
        The symbols that names stand for, so that a candidate takes a
        reference's symbols with their assumptions: a mapping from name to
        ``Symbol`` (or to a coordinate ``x(t)``), or an iterable of them keyed by
        their own names, such as ``reference.free_symbols``.
    coordinate : str, applied function or iterable of them, optional
        The coordinates, e.g. ``"x"`` or ``symvib.coordinate("x")``: then ``x``,
        ``x(t)``, ``x'``, ``xdot``, ``\dot{x}``, ``diff(x, t)`` all mean ``x(t)``
        or its derivatives. A single-letter or Greek name written with a prime
        or a dot, called with ``(t)`` or a number (``x(0)``), or differentiated
        with respect to ``t`` is a coordinate without being listed; so are
        ``x`` and ``xdot`` written side by side.
    latex : bool, optional
        Read the text as LaTeX (True) or plain text (False); by default it is
        LaTeX when it holds a backslash, a brace or a ``$``.
    imaginary_unit : str or None, default "i"
        The name read as the imaginary unit (SymPy prints ``I`` as ``i``; the
        lecture note writes ``s = -zeta*omega_n ± i*omega_d``); ``"j"`` for electrical
        habits, ``None`` to make every name a symbol. LaTeX ``\mathrm{i}`` is
        always the imaginary unit.
    limits : Limits, optional
        Size bounds; see :class:`Limits`.

    Returns
    -------
    sympy.Basic
        An expression, a relation (``Eq`` and the like, unevaluated), or a
        ``Tuple`` of them.

    Raises
    ------
    ParseError
        For text that is not a formula, holds anything but numbers, names,
        arithmetic, relations and known functions, or exceeds the limits.
    SymvibTypeError
        For a ``text``, ``symbols`` or ``coordinate`` of the wrong type.

    Notes
    -----
    Names are symbols, as engineers use them: ``e`` (eccentricity), ``E``,
    ``I``, ``S``, ``N``, ``Q``, ``O``, ``beta``, ``gamma``, ``lambda``, ``zeta``,
    ``omega_n``. ``pi`` is π; Euler's number is written ``exp(...)`` -- in
    LaTeX also ``e^{...}`` and ``\mathrm{e}``, the textbook notation SymPy's
    printer uses, while a bare ``e`` stays a symbol. ``t``, ``s``, ``zeta``,
    ``omega_n``, ``omega_d``, ``omega`` and ``r`` are :mod:`symvib.symbols`'
    (time real, ζ nonnegative, frequencies positive) unless ``symbols`` says
    otherwise; other names are plain symbols. Floats are exact rationals of
    their decimal text (``0.1`` is ``1/10``).

    Implicit multiplication: in plain text a run of letters and digits is one
    name (``omega_n``, ``mg`` is the symbol ``mg``), and ``2x``, ``2 m``,
    ``k x``, ``2(x + 1)``, ``(a + b)(c + d)``, ``sin(x) cos(x)`` and, for a
    single-letter or Greek name, ``m(g + a)`` are products. In LaTeX every
    letter is a symbol (``kx`` is k·x) except commands, ``\mathrm{...}`` and the
    function names ``sin``, ``cos``, ... written without a backslash.

    Examples
    --------
    >>> parse("m*x'' + c*x' + k*x = 0")
    Eq(c*Derivative(x(t), t) + k*x(t) + m*Derivative(x(t), (t, 2)), 0)
    >>> parse(r"m\ddot{x} + c\dot{x} + kx = 0") == parse("m x'' + c x' + k x = 0")
    True
    >>> parse(r"\omega_n = \sqrt{\frac{k}{m}}")
    Eq(omega_n, sqrt(k/m))
    >>> parse("0.1*e + E*I + 2lambda")
    E*I + e/10 + 2*lambda
    >>> parse(r"X e^{-\zeta\omega_n t}", symbols={"X": sp.Symbol("X", positive=True)})
    X*exp(-omega_n*t*zeta)
    >>> parse("__import__('os').system('ls')")
    Traceback (most recent call last):
    ...
    symvib.errors.ParseError: the name '__import__' is not allowed: names are letters and digits with optional _subscripts, like omega_n or F_0
    """
    if not isinstance(text, str):
        raise SymvibTypeError(f"text must be a string, got {type(text).__name__} {text!r}")
    limits = Limits() if limits is None else limits
    if not isinstance(limits, Limits):
        raise SymvibTypeError(f"limits must be a symvib.parsing.Limits, got {limits!r}")
    if len(text) > limits.length:
        raise ParseError(f"the text is {len(text)} characters long; at most {limits.length} "
                         "are accepted")
    table, coordinates, time = _symbol_table(symbols, coordinate)
    if imaginary_unit is not None and not NAME.match(imaginary_unit):
        raise SymvibTypeError(f"imaginary_unit must be a name like 'i' or 'j', "
                              f"got {imaginary_unit!r}")
    if latex is None:
        latex = any(mark in text for mark in "\\{}$")
    with _boundary(text):
        tree = _latex_tree(text, limits) if latex else _text_tree(text, limits)
        _check_tree(tree, limits)
        builder = _Builder(table, coordinates, time, imaginary_unit, limits)
        builder.infer_coordinates(tree)
        result = builder.build_root(tree.body)
        _check_result(result, limits)
    return result


# --------------------------------------------------------------------------- options

def _symbol_table(symbols, coordinate):
    """Return (name -> Symbol, name -> coordinate x(t), time symbol) from the options."""
    table: dict[str, sp.Symbol] = {}
    coordinates: dict[str, sp.Basic] = {}
    if symbols is None:
        items = []
    elif isinstance(symbols, Mapping):
        items = list(symbols.items())
    elif isinstance(symbols, (str, bytes)) or not isinstance(symbols, Iterable):
        raise SymvibTypeError("symbols must be a mapping from names to SymPy symbols or an "
                              f"iterable of symbols, got {type(symbols).__name__} {symbols!r}")
    else:            # keyed by their own names; names nobody can type are left out
        items = [(name, value) for value in symbols
                 if NAME.match(name := _own_name(value))]
    for name, value in items:
        if not isinstance(name, str) or not NAME.match(name):
            raise SymvibTypeError(f"symbols: {name!r} is not a name like omega_n or F_0")
        if isinstance(value, sp.Symbol):
            table[name] = value
        elif _is_applied(value):
            coordinates[name] = value
        else:
            raise SymvibTypeError(f"symbols[{name!r}] must be a SymPy Symbol or a coordinate "
                                  f"like x(t), got {type(value).__name__} {value!r}")
    time = table.get("t")
    if time is None:
        args = {value.args[0] for value in coordinates.values()}
        time = args.pop() if len(args) == 1 and isinstance(next(iter(args)), sp.Symbol) else t
    if coordinate is not None:
        wanted = [coordinate] if isinstance(coordinate, (str, sp.Basic)) else coordinate
        if not isinstance(wanted, Iterable):
            raise SymvibTypeError("coordinate must be a name, a coordinate like x(t), or an "
                                  f"iterable of them, got {coordinate!r}")
        for value in wanted:
            if isinstance(value, str) and NAME.match(value):
                coordinates[value] = sp.Function(value)(time)
            elif _is_applied(value):
                coordinates[value.func.__name__] = value
            else:
                raise SymvibTypeError(f"coordinate must be a name like 'x' or a coordinate "
                                      f"like x(t), got {value!r}")
    return table, coordinates, time


def _is_applied(value) -> bool:
    return isinstance(value, sp.core.function.AppliedUndef) and len(value.args) == 1


def _own_name(value) -> str:
    if isinstance(value, sp.Symbol):
        return value.name
    if _is_applied(value):
        return value.func.__name__
    raise SymvibTypeError("symbols must hold SymPy symbols or coordinates like x(t), got "
                          f"{type(value).__name__} {value!r}")


