"""What a model file holds once read: its :class:`Parameter` symbols and the :class:`ModelFile`.

:func:`symvib.modelfile.load_model` and :func:`~symvib.modelfile.read_model`
check a file and build these; a :class:`ModelFile` then gives the free body with
or without the parameters' values, the initial conditions, the derivation and
the document of it.
"""

from __future__ import annotations

from collections.abc import Callable, Mapping
from dataclasses import dataclass, field

import sympy as sp

from ._budget import untrusted
from .body import FreeBody
from .decimals import DEFAULT_DIGITS, check_digits, with_decimals
from .derivation import Derivation, derive
from .latex import parameter_latex
from .mdof_derivation import is_several
from .units import as_written

__all__ = ["ModelFile", "Parameter"]


@dataclass(frozen=True)
class Parameter:
    """A declared parameter symbol of a model file.

    Attributes
    ----------
    symbol : Symbol
        The symbol, with its assumption.
    assumption : str
        ``"positive"``, ``"nonnegative"`` or ``"real"`` (see :data:`ASSUMPTIONS`).
    value : Expr or None
        Its exact numeric value, if the file gives one.
    unit : str or None
        Its unit, as written (``"N/m"``, ``"lbf/in"``; read by :mod:`symvib.units`).
    description : str or None
        What it is (``"spring stiffness"``); for display only.
    system_value : Expr or None
        The value in the model's coherent unit system (:func:`symvib.units.system_for`),
        the one derivations substitute: ``value`` itself when the unit is already
        coherent (N/m with kg, lbf/in with lbf·s²/in) or not given.
    """

    symbol: sp.Symbol
    assumption: str
    value: sp.Expr | None = None
    unit: str | None = None
    description: str | None = None
    system_value: sp.Expr | None = field(default=None, compare=False)

    def describe(self) -> str:
        """Return ``name = value unit`` (or ``name``) as one line of text.

        Examples
        --------
        >>> Parameter(sp.Symbol("k", positive=True), "positive", sp.Integer(400), "N/m").describe()
        'k = 400 N/m'
        """
        text = self.symbol.name
        if self.value is not None:
            text += f" = {self.value}" + (f" {self.unit}" if self.unit else "")
        return text


@dataclass(frozen=True)
class ModelFile:
    """A model read from a file: the free body, its parameters, what to derive.

    Attributes
    ----------
    title, figure : str, str or None
        What the model is ([model] title, by default "Model <file name>", and figure).
    source : str
        Where it was read from (a path, or the ``source`` given to :func:`read_model`).
    body : FreeBody
        The free body as written, in its symbols; a :class:`~symvib.System`
        for a file of several coordinates (:mod:`symvib.modelfile_mdof`).
    numeric_body : FreeBody or System
        The free body with the parameters' numeric values substituted (the same
        as ``body`` when no value is given).
    parameters : tuple of Parameter
        The declared symbols, in the file's order.
    x0, v0 : Expr or None
        The initial conditions ([initial]), if given.
    substitute : bool
        Whether :meth:`derive` substitutes the numeric values by default
        ([derive] substitute, true unless the file says otherwise).
    linearize_about : Expr or None
        The equilibrium about which :meth:`free_body` linearizes the body
        ([derive] linearize_about), if the file asks for it; ``body`` and
        ``numeric_body`` stay as written.
    loss_factor : Expr or None
        The loss factor β of hysteretic damping (a ``hysteretic_damping``
        element), which :meth:`derive` gives the model, ``SDOF(...,
        loss_factor=β)``; it is no force of the free body.
    """

    title: str
    figure: str | None
    source: str
    body: FreeBody
    numeric_body: FreeBody
    parameters: tuple[Parameter, ...]
    x0: sp.Expr | None = None
    v0: sp.Expr | None = None
    substitute: bool = True
    linearize_about: sp.Expr | None = None
    loss_factor: sp.Expr | None = None
    _assemble: Callable[[Mapping], FreeBody] | None = field(default=None, repr=False,
                                                             compare=False)

    @property
    def values(self) -> dict[sp.Symbol, sp.Expr]:
        """The numeric values the file gives, ``{symbol: value}``."""
        return {p.symbol: p.value if p.system_value is None else p.system_value
                for p in self.parameters if p.value is not None}

    def substituted(self, *, substitute: bool | None = None, keep=()) -> dict:
        """Return the values that are substituted: ``{symbol: value}``.

        Parameters
        ----------
        substitute : bool, optional
            Substitute the numeric values (default: the file's [derive] option);
            if false, nothing is substituted.
        keep : iterable of str or Symbol
            Parameters kept as symbols even so (by name).

        Examples
        --------
        >>> from symvib.modelfile import example_path, load_model
        >>> model = load_model(example_path("harmonic"))
        >>> model.substituted(keep=["k", "m"])
        {c: 32, F_0: 34, omega: 5}
        >>> model.substituted(substitute=False)
        {}
        """
        substitute = self.substitute if substitute is None else substitute
        kept = {name if isinstance(name, str) else getattr(name, "name", None) for name in keep}
        return {symbol: value for symbol, value in self.values.items()
                if substitute and symbol.name not in kept}

    def free_body(self, *, substitute: bool | None = None, keep=(),
                  linearized: bool = True) -> FreeBody:
        """Return the free body, with the numeric values substituted or not.

        Parameters
        ----------
        substitute : bool, optional
            Substitute the numeric values (default: the file's [derive] option).
        keep : iterable of str or Symbol
            Parameters left as symbols while the others take their values: the
            body a symbolic answer written in those parameters is compared with.
        linearized : bool
            Linearize about the file's [derive] linearize_about, if it gives one
            (:meth:`FreeBody.linearized <symvib.FreeBody.linearized>`); false
            gives the body as written.

        Examples
        --------
        >>> from symvib.modelfile import example_path, load_model
        >>> model = load_model(example_path("harmonic"))
        >>> model.free_body().equation_of_motion()
        Eq(4*Derivative(x(t), (t, 2)), -400*x(t) + 34*sin(5*t) - 32*Derivative(x(t), t))
        >>> model.free_body(keep=["k", "m"]).equation_of_motion()
        Eq(m*Derivative(x(t), (t, 2)), -k*x(t) + 34*sin(5*t) - 32*Derivative(x(t), t))
        """
        values = self.substituted(substitute=substitute, keep=keep)
        if len(values) == len(self.values) and values:
            body = self.numeric_body
        elif not values or self._assemble is None:
            body = self.body
        else:
            body = self._assemble(values)
        if linearized and self.linearize_about is not None:
            body = body.linearized(about=self.linearize_about.xreplace(values))
        return body

    def initial_conditions(self, *, substitute: bool | None = None, keep=()) -> tuple:
        """Return ``(x0, v0)`` from [initial] (None where not given), with the values as for
        :meth:`free_body`.

        Examples
        --------
        >>> from symvib.modelfile import example_path, load_model
        >>> load_model(example_path("harmonic")).initial_conditions()
        (0, 0)
        """
        values = self.substituted(substitute=substitute, keep=keep)
        return tuple(None if v is None else v.xreplace(values) for v in (self.x0, self.v0))

    def derive(self, *, substitute: bool | None = None, x0=None, v0=None,
               digits: int = DEFAULT_DIGITS, cross_check: bool = False) -> Derivation:
        """Return :func:`symvib.derive` of the model, step by step.

        Parameters
        ----------
        substitute : bool, optional
            Substitute the numeric values (default: the file's [derive] option).
        x0, v0 : expression, optional
            Initial conditions, overriding the file's [initial] ones (in the
            model's coherent units, like the file's: m and m/s in SI).
        digits : int
            Significant figures of the decimals a numeric model's results also
            get, with their units (:func:`symvib.decimals.with_decimals`).
        cross_check : bool
            Also compare each free response with ``sympy.dsolve``'s, as
            :func:`symvib.derive` does with ``cross_check=True``.

        Raises
        ------
        NonlinearModelError
            If a force is not linear in the coordinate and its velocity (the term
            is named); if the derivation takes more than
            :data:`symvib._budget.UNTRUSTED_SECONDS` (5 s) of CPU time, as the file
            comes from outside the program (``with symvib.time_limit(60):`` gives
            60 s); and the other errors of :func:`symvib.derive`.

        Examples
        --------
        >>> from symvib.modelfile import example_path, load_model
        >>> model = load_model(example_path("harmonic"))
        >>> [step.relation.rhs for step in model.derive() if step.title == "Steady-state amplitude"]
        [1/10]
        """
        substitute = self.substitute if substitute is None else substitute
        initial = self.initial_conditions(substitute=substitute)
        conditions = {name: value for name, value in
                      (("x0", initial[0] if x0 is None else x0),
                       ("v0", initial[1] if v0 is None else v0)) if value is not None}
        body = self.free_body(substitute=substitute)
        check_digits(digits)
        with untrusted():          # a file's model: 5 s of derivation unless a time_limit says
            if self.loss_factor is not None:
                beta = self.loss_factor.xreplace(self.substituted(substitute=substitute))
                derivation = derive(body.sdof().replace(loss_factor=beta),
                                    cross_check=cross_check, **conditions)
            else:
                derivation = derive(body, cross_check=cross_check, **conditions)
        if not substitute or not self.values or is_several(body):
            return derivation       # several coordinates: the MDOF steps carry their decimals
        return with_decimals(derivation, self, digits=digits)

    def heading(self) -> str:
        """Return the title, with the figure if there is one: ``"Rotating unbalance (Fig. 10)"``."""
        return f"{self.title} ({self.figure})" if self.figure else self.title

    def to_document(self, derivation: Derivation | None = None) -> str:
        """Return the LaTeX article of the derivation, with the model's title and parameters.

        The document is :meth:`Derivation.to_document` under the model's title,
        with a list of the declared parameters (value, unit, description) after
        the title. It compiles with pdflatex.
        """
        derivation = self.derive() if derivation is None else derivation
        source = derivation.to_document(title=self.heading())
        items = [f"\\item {_parameter(p)}"
                 for p in self.parameters]
        if not items:
            return source
        kept = "" if self.substitute or not self.values else " (kept as symbols)"
        block = "\n".join([r"\section*{Parameters}" + kept, r"\begin{itemize}", *items,
                           r"\end{itemize}"])
        return source.replace("\\maketitle\n", "\\maketitle\n" + block + "\n", 1)


def _parameter(p: Parameter) -> str:
    """One parameter as LaTeX text, its value as written (386.09, 8·10¹⁰)."""
    value = None if p.value is None else as_written(p.value)
    return parameter_latex(p.symbol, value, p.unit, p.description)
