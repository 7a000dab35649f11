"""The per-process caches of the library return what the computation returns, and keep no errors.

``symvib.body._LINEARIZED`` keeps the first-order Taylor polynomials of a linearization
(reading a model file with ``linearize_about`` linearizes it, and deriving it does again);
``symvib.laplace._SOLVED`` keeps the verified Laplace solutions (a support's absolute
acceleration is built on the response just solved); ``symvib.forced._PROVED`` keeps the
residuals of the steady states proved zero by the general check.
"""

import pytest
import sympy as sp

from symvib import (SDOF, FreeBody, ModelError, NoEquilibriumError, VerificationError,
                    coordinate, t)
from symvib import body as body_module
from symvib import forced, laplace
from symvib.loads import rectangular_pulse
from symvib.support import support_motion

m, g, l, k, a = sp.symbols("m g l k a", positive=True)
theta = coordinate("theta", angular=True)


def _pendulum():
    return FreeBody(m * l**2, theta, [-m * g * l * sp.sin(theta),
                                      -k * a**2 * sp.sin(theta) * sp.cos(theta)])


def test_a_remembered_linearization_equals_the_computed_one():
    body_module._LINEARIZED.clear()
    first = _pendulum().linearized()
    assert body_module._LINEARIZED                     # it was kept
    again = _pendulum().linearized()                   # an equal body: from the cache
    assert again == first
    assert again.equation_of_motion() == sp.Eq(
        m * l**2 * theta.diff(t, 2), -g * l * m * theta - a**2 * k * theta)
    computed = [body_module._first_order_computed(f.expr, theta, sp.Integer(0))
                for f in _pendulum().forces]
    assert [f.expr for f in again.forces] == computed
    assert again.linearized_from[0] == _pendulum() and again.linearized_from[1] == 0


def test_the_linearization_cache_keeps_no_error_and_is_bounded():
    body_module._LINEARIZED.clear()
    with pytest.raises(NoEquilibriumError, match=r"theta\(t\) = pi/2 is not an equilibrium"):
        _pendulum().linearized(about=sp.pi / 2)
    x = coordinate("x")
    with pytest.raises(ModelError, match="forces may hold the coordinate and its velocity only"):
        FreeBody(m, x, [-k * x - m * x.diff(t, 2)]).linearized()
    assert not any(key[0] == "first order" and key[1].has(sp.Derivative(x, (t, 2)))
                   for key in body_module._LINEARIZED)
    for i in range(body_module._LINEARIZED.size + 1):
        body_module._remembered(("test", i), lambda: i)
    assert len(body_module._LINEARIZED) <= body_module._LINEARIZED.size


def test_a_remembered_laplace_solution_equals_the_computed_one():
    laplace._SOLVED.clear()
    model = SDOF(1, 0, 4, rectangular_pulse(8, 1))
    first = laplace.response(model, 0, 0)
    assert len(laplace._SOLVED) == 1
    assert laplace.response(model, 0, 0) == first
    assert len(laplace._SOLVED) == 1
    key, = laplace._SOLVED
    computed = laplace._solve_computed(*key[:7], generic=key[7])   # its τ is a fresh Dummy
    assert computed.expression() == laplace._SOLVED[key].expression() == first.rhs
    assert first.rhs == (2 * sp.cos(2 * t - 2) - 2) * sp.Heaviside(t - 1, 1) \
        - 2 * sp.cos(2 * t) + 2


def test_the_absolute_acceleration_is_built_on_the_remembered_response():
    laplace._SOLVED.clear()
    motion = support_motion(1, 0, 4, 8 * sp.Heaviside(t, 1))
    z = motion.response(0, 0).rhs
    assert motion.absolute_acceleration(0, 0) == sp.expand(-4 * z) == 8 - 8 * sp.cos(2 * t)
    assert len(laplace._SOLVED) == 1


def test_a_residual_is_proved_once_and_a_wrong_residual_never_kept(monkeypatch):
    """``symvib.forced._PROVED`` keeps proofs only: a steady state's residual proved by the
    general check is kept, and a residual that is not zero raises every time."""
    forced._PROVED.clear()
    model = SDOF(2, sp.Rational(1, 3), 5, 3 * sp.sin(2 * t))
    first = model.steady_state()
    assert model.steady_state() == first
    x = first.expression
    residual = 2 * x.diff(t, 2) + x.diff(t) / 3 + 5 * x - 3 * sp.sin(2 * t)
    assert residual != 0                                          # not zero as written
    forced._require_zero(residual, what="the steady state")
    assert residual in forced._PROVED
    with monkeypatch.context() as patch:                         # remembered: not proved again
        patch.setattr(forced, "_require_zero_computed", lambda *_, **__: pytest.fail("again"))
        forced._require_zero(residual, what="the steady state")
    for _ in range(2):
        with pytest.raises(VerificationError, match=r"^wrong: the residual .* is not zero$"):
            forced._require_zero(residual + sp.sin(t), what="wrong")
    assert residual + sp.sin(t) not in forced._PROVED
