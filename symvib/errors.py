"""Errors raised by symvib.

Every error raised on bad input derives from :class:`SymvibError` and also from
the built-in exception that fits it, so ``except ValueError`` keeps working.
Messages name the parameter, what was received and what was expected.
"""

from __future__ import annotations

__all__ = [
    "SymvibError",
    "SymvibTypeError",
    "ModelError",
    "NonlinearModelError",
    "TimeVaryingModelError",
    "NoEquilibriumError",
    "IndeterminateCaseError",
    "VerificationError",
    "UnsupportedForcingError",
    "NonHarmonicForcingError",
    "ResonanceError",
    "ParseError",
    "ModelFileError",
    "UnitError",
    "EvaluatorError",
    "CheckTimeout",
]


def _restore(cls: type, args: tuple) -> SymvibError:
    """The error ``cls`` with ``args``, built without running its ``__init__`` (for pickle)."""
    return cls.__new__(cls, *args)


class SymvibError(Exception):
    """Base of every error symvib raises on bad input.

    Errors pickle whole: the class, the message and the attributes a subclass
    sets (``term``, ``discriminant``, ...) come back as they were, so an error
    raised in the checker's worker process reaches the caller unchanged.

    Examples
    --------
    >>> import pickle
    >>> error = pickle.loads(pickle.dumps(NonlinearModelError("x**3")))
    >>> type(error).__name__, error.term
    ('NonlinearModelError', 'x**3')
    """

    def __reduce__(self):
        # the default, ``cls(*args)``, would call a subclass's __init__ with the
        # message where it expects its own arguments (NonlinearModelError(term))
        state = dict(self.__dict__)
        if isinstance(self, ImportError):       # name and path are not in __dict__
            state.update(name=self.name, path=self.path)
        return _restore, (type(self), self.args), state or None


class SymvibTypeError(SymvibError, TypeError):
    """A value of the wrong type: a string where an expression belongs, ..."""


class ModelError(SymvibError, ValueError):
    """A model that is not physical or not of the form symvib handles."""


class NonlinearModelError(ModelError):
    """The equation of motion has a term that is not linear in x, x', x''."""

    def __init__(self, term, message: str | None = None) -> None:
        self.term = term
        super().__init__(
            message
            or f"the equation of motion is nonlinear: the term {term} is not linear "
            "in the coordinate and its derivatives"
        )


class TimeVaryingModelError(ModelError):
    """A coefficient of x, x' or x'' depends on time."""


class NoEquilibriumError(ModelError):
    """The constant loads admit no (unique) static equilibrium."""


class IndeterminateCaseError(SymvibError, ValueError):
    """The damping case cannot be decided from the numbers or assumptions given."""

    def __init__(self, discriminant, conditions=None) -> None:
        self.discriminant = discriminant
        self.conditions = conditions or {}
        stated = "; ".join(
            f"{case.value} if {cond}" for case, cond in self.conditions.items() if cond is not False
            and str(cond) != "False"
        )
        super().__init__(
            f"cannot decide the damping case: the sign of the discriminant {discriminant} "
            "is not known from the values or assumptions given"
            + (f" ({stated})" if stated else "")
            + "; pass values=..., give the symbols assumptions, or choose case=..."
        )


class IndeterminateStabilityError(SymvibError, ValueError):
    """The stability cannot be decided: the signs of the damping or stiffness are unknown."""


class UnstableModelError(ModelError):
    """A question that has no answer for an unstable model (its damping case, say)."""


class VerificationError(SymvibError, ArithmeticError):
    """A derived result failed its own check (substitution into its equation).

    This signals a defect in symvib or an input outside what it supports; it is
    raised instead of returning a result that has not been verified.
    """


class UnsupportedForcingError(ModelError):
    """A forcing outside what an exact evaluation supports (the term is named).

    Raised by :func:`symvib.excitation.duhamel_response` for a forcing that is
    not a sum of ``t**n * exp(a*t) * (sin or cos)(b*t)`` terms.
    """


class NonHarmonicForcingError(ModelError):
    """A forcing term that is not a constant or a sinusoid of ω t + ψ (the term is named).

    Raised by :meth:`SDOF.steady_state` and :meth:`SDOF.response`.
    """

    def __init__(self, term, forcing=None) -> None:
        self.term = term
        self.forcing = forcing
        within = f" of the forcing {forcing}" if forcing is not None and forcing != term else ""
        super().__init__(
            f"the term {term}{within} is not harmonic: the steady state needs a constant "
            "plus terms F0*sin(omega*t + psi) or F0*cos(omega*t + psi); for a general "
            "forcing use the convolution (Duhamel) integral"
        )


class ResonanceError(ModelError):
    """An undamped system driven at its natural frequency, where no steady state exists."""


class ParseError(SymvibError, ValueError):
    """Text that :func:`symvib.parse` refuses: not a formula, unsafe, or too large.

    The message names the problem (the construct, the name or the bound) and,
    where it helps, the position in the text.
    """


class ModelFileError(ModelError):
    """A model file symvib cannot read: missing, not TOML, an unknown key or kind, ...

    The message starts with the file and the place in it (the table and key, or
    the line and column of a TOML syntax error), then names the problem and what
    is allowed. Raised by :func:`symvib.modelfile.load_model`.
    """


class UnitError(SymvibError, ValueError):
    """A unit or quantity that cannot be read, or units that do not agree ("kg" for a stiffness)."""


class EvaluatorError(SymvibError, ValueError):
    """A numeric evaluator that cannot be built or called as asked.

    Free symbols of the expression missing from its arguments, an argument
    named twice, or values whose shapes do not broadcast together (the
    message names them). Raised by :func:`symvib.numeric.evaluator`.
    """


class CheckTimeout(SymvibError, TimeoutError):
    """A check that did not finish within its time limit (or its CPU or memory limit).

    Raised by :func:`symvib.check` and :func:`symvib.check_steps`; the worker
    process that ran the check is stopped, so nothing keeps running.
    """
