"""symvib's errors: one base, the right built-in, and whole through pickle."""

import importlib
import pickle
import pkgutil

import pytest
import sympy as sp

import symvib
from symvib import DampingCase, IndeterminateSolutionError, NoSolutionError
from symvib.errors import (
    CheckTimeout, IndeterminateCaseError, NonHarmonicForcingError, NonlinearModelError,
    SymvibError,
)

for _module in pkgutil.walk_packages(symvib.__path__, "symvib."):
    importlib.import_module(_module.name)        # every module's error classes, plots' too


def _subclasses(cls):
    for sub in cls.__subclasses__():
        yield sub
        yield from _subclasses(sub)


#: Every SymvibError class of the package (not the tests' own).
CLASSES = sorted({c for c in [SymvibError, *_subclasses(SymvibError)]
                  if c.__module__.startswith("symvib")}, key=lambda c: c.__qualname__)

c, k, m, t = sp.symbols("c k m t", positive=True)
x = sp.Function("x")(t)
#: Errors whose __init__ takes more than a message, built as symvib builds them.
BUILT = {
    NonlinearModelError: lambda: NonlinearModelError(x**3),
    IndeterminateCaseError: lambda: IndeterminateCaseError(
        c**2 - 4 * k * m, {DampingCase.UNDERDAMPED: c < 2 * sp.sqrt(k * m),
                           DampingCase.UNDAMPED: False}),
    NonHarmonicForcingError: lambda: NonHarmonicForcingError(t**2, t**2 + sp.sin(t)),
    NoSolutionError: lambda: NoSolutionError(
        "no admissible solution for k", rejected=((-m / 9, "not positive"),)),
    IndeterminateSolutionError: lambda: IndeterminateSolutionError(
        "cannot decide whether the root is positive", solutions=(m,),
        undecided=((k - m, "is it positive?"),)),
}


def _example(cls):
    if cls in BUILT:
        return BUILT[cls]()
    if "__init__" in vars(cls):
        pytest.fail(f"{cls.__qualname__} has its own __init__: add an example to BUILT")
    if issubclass(cls, ImportError):
        return cls("install matplotlib", name="matplotlib", path="/nowhere")
    return cls(f"the parameter of {cls.__name__} must be positive, got -1")


def test_the_walk_finds_the_errors():
    names = {cls.__name__ for cls in CLASSES}
    assert {"SymvibError", "CheckTimeout", "ParseError", "PlotError",
            "MatplotlibMissingError", "NonlinearModelError"} <= names


@pytest.mark.parametrize("cls", CLASSES, ids=lambda cls: cls.__qualname__)
def test_error_pickles_whole(cls):
    error = _example(cls)
    error.add_note("a note added later")
    again = pickle.loads(pickle.dumps(error, protocol=pickle.HIGHEST_PROTOCOL))
    assert type(again) is cls
    assert again.args == error.args and str(again) == str(error)
    assert vars(again) == vars(error)
    if isinstance(error, ImportError):
        assert (again.name, again.path) == ("matplotlib", "/nowhere")


def test_error_attributes_survive_pickle():
    again = pickle.loads(pickle.dumps(BUILT[IndeterminateCaseError]()))
    assert again.discriminant == c**2 - 4 * k * m
    assert again.conditions == {DampingCase.UNDERDAMPED: c < 2 * sp.sqrt(k * m),
                                DampingCase.UNDAMPED: False}
    assert "(underdamped if c < 2*sqrt(k)*sqrt(m))" in str(again)
    again = pickle.loads(pickle.dumps(BUILT[NonlinearModelError]()))
    assert again.term == x**3


def test_check_timeout_is_a_timeout_error_after_pickle():
    again = pickle.loads(pickle.dumps(CheckTimeout("the check took longer than 1 s")))
    assert isinstance(again, TimeoutError) and isinstance(again, SymvibError)
    assert str(again) == "the check took longer than 1 s" and again.errno is None
