"""Tests of symvib._verify: the zero checks every derived result passes before it is returned."""

import pytest
import sympy as sp

import symvib._verify as verify
from symvib import SDOF, VerificationError, t
from symvib._verify import is_identically_zero, require_zero

m, c, k, zeta, w, x0, v0 = sp.symbols("m c k zeta omega x_0 v_0", positive=True)
u = sp.Symbol("u", positive=True)


class _NoSimplify:
    """SymPy as seen by symvib._verify, with ``simplify`` forbidden."""

    def __getattr__(self, name):
        if name == "simplify":
            raise AssertionError("simplify was called")
        return getattr(sp, name)


@pytest.mark.parametrize("expr", [
    sp.Integer(0),
    (u + 1) ** 2 - u**2 - 2 * u - 1,                                     # expansion
    sp.sin(u) ** 2 + sp.cos(u) ** 2 - 1,                                 # simplification
    sp.sqrt(4 * k * m - 4 * k * m * zeta**2) - 2 * sp.sqrt(k * m) * sp.sqrt(1 - zeta**2),
    sp.exp(u) * (u / sp.sqrt(u + 1) + 1 / sp.sqrt(u + 1) - sp.sqrt(u + 1)),   # one denominator
])
def test_zero(expr):
    """Expressions that are zero, by each stage of the check."""
    assert is_identically_zero(expr)
    require_zero(expr, what="this")


@pytest.mark.parametrize("expr", [
    sp.Integer(1), u, sp.sin(u) ** 2 - sp.cos(u) ** 2, sp.sqrt(u**2 - 1) - u,
    sp.exp(-u * t) * (sp.sqrt(k) - sp.sqrt(k + 1)),
])
def test_not_zero(expr):
    """Nonzero expressions are not reported as zero."""
    assert not is_identically_zero(expr)


@pytest.mark.parametrize("expr", [
    sp.nan, sp.zoo, sp.oo, u + sp.nan, 0 * sp.zoo, sp.Piecewise((0, u < 0)),
])
def test_undefined_is_never_zero(expr):
    """nan, infinities, and expressions undefined at every test point are not zero."""
    assert not is_identically_zero(expr)
    with pytest.raises(VerificationError, match="this: the residual .* is not zero"):
        require_zero(expr, what="this")


#: exp(exp(exp(exp(exp(exp(u)))))): at 40 digits, seconds of CPU at any positive point.
TOWER = sp.exp(sp.exp(sp.exp(sp.exp(sp.exp(sp.exp(u))))))


def test_a_witness_too_slow_to_evaluate_is_no_witness():
    """The nonzero witness gives an evaluation its own budget: the tower, which would hold a
    check's whole exact stage, is inconclusive there (False) instead."""
    from symvib._budget import budget

    assert verify._clearly_nonzero(u + 1)
    with budget(verify._WITNESS_SECONDS * 10):        # returns well within ten times its own
        assert not verify._clearly_nonzero(TOWER - u)


def test_the_caller_s_budget_still_stops_the_witness():
    """A caller's budget that runs out during the witness's evaluation is the caller's."""
    from symvib._budget import OutOfTime, budget

    with pytest.raises(OutOfTime):
        with budget(verify._WITNESS_SECONDS / 4):
            verify._clearly_nonzero(TOWER - u)


def test_require_zero_names_the_residual():
    """require_zero raises VerificationError naming what failed and the residual."""
    message = r"x\(0\) of the thing: the residual u \+ 1 is not zero"
    with pytest.raises(VerificationError, match=message):
        require_zero(u + 1, what="x(0) of the thing")


def test_numeric_fallback_only_when_allowed(monkeypatch):
    """With numeric=False, what SymPy cannot prove exactly is not accepted."""
    monkeypatch.setattr(verify, "sp", _NoSimplify())
    with pytest.raises(AssertionError, match="simplify was called"):
        is_identically_zero(sp.sin(u) ** 2 + sp.cos(u) ** 2 - 1)
    monkeypatch.undo()
    monkeypatch.setattr(sp, "simplify", lambda expr, **kw: expr)        # SymPy "cannot" prove it
    assert is_identically_zero(sp.sin(u) ** 2 + sp.cos(u) ** 2 - 1)    # ... numbers can
    assert not is_identically_zero(sp.sin(u) ** 2 + sp.cos(u) ** 2 - 1, numeric=False)
    assert not is_identically_zero(sp.sin(u) ** 2 + sp.cos(u) ** 2 - 1 + sp.Rational(1, 10**6))


def test_radicals_spelled_differently_need_no_simplify(monkeypatch):
    """The term-wise stage proves radicals equal however SymPy spells them, cheaply."""
    monkeypatch.setattr(verify, "sp", _NoSimplify())
    a = sp.sqrt(4 * k * m - 4 * k * m * zeta**2) / (2 * m)
    b = sp.sqrt(k) * sp.sqrt(1 - zeta**2) / sp.sqrt(m)
    assert is_identically_zero(sp.exp(-zeta * t) * (sp.sin(a * t) / a - sp.sin(b * t) / b))


@pytest.mark.parametrize("case", ["underdamped", "critically damped", "overdamped"])
@pytest.mark.parametrize("form", ["standard", "amplitude_phase"])
def test_free_response_in_zeta_is_verified_without_simplify(monkeypatch, case, form):
    """The free responses of ẍ + 2ζωẋ + ω²x = 0 pass verification without simplify (fast)."""
    model = SDOF(m, 2 * zeta * sp.sqrt(k * m), k)
    monkeypatch.setattr(verify, "sp", _NoSimplify())
    response = model.free_response(x0, v0, case=case, form=form)
    assert response.rhs.has(t)
