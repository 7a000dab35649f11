"""The damped vibration absorber: Den Hartog's optimal tuning, derived from the fixed points.

A main mass m on a spring k carries an absorber of mass μ m on a spring k_a and
a damper c_a. Every curve of the main mass's amplitude against the forcing
frequency passes through two points whatever the damping (the fixed points);
Den Hartog's optimum makes them equally high and the curve flat there. The
derivation below works on the receptance of :meth:`symvib.MDOF.frf`.
"""

from __future__ import annotations

from dataclasses import dataclass, field

import sympy as sp
from sympy.polys.polyfuncs import symmetrize

from ._sympify import sympify_strict
from .errors import ModelError
from .mdof import MDOF, _complex_parts, _J
from .symbols import omega

__all__ = ["MU", "DenHartogTuning", "den_hartog"]

#: The absorber's mass ratio μ = m_a/m, the default of :func:`den_hartog`.
MU = sp.Symbol("mu", positive=True)


@dataclass(frozen=True)
class DenHartogTuning:
    """The optimal damped absorber of mass ratio μ, as the fixed-point derivation gives it.

    ``frequency_ratio`` f = ω_a/ω_n, ``damping_ratio`` ζ = c/(2 m_a ω_n),
    ``fixed_points`` the two frequency ratios g = ω/ω_n where |X₁ k/F₀| does
    not depend on ζ, ``height`` their common |X₁ k/F₀| at the optimum, and
    ``fixed_point_damping`` (ζ_P², ζ_Q²) that make the curve flat at each.
    """

    mass_ratio: sp.Expr
    frequency_ratio: sp.Expr
    damping_ratio: sp.Expr
    fixed_points: tuple
    height: sp.Expr
    fixed_point_damping: tuple
    receptance_squared: sp.Expr = field(repr=False)
    symbols: tuple = field(repr=False)


def den_hartog(mu=None) -> DenHartogTuning:
    """Derive Den Hartog's optimal tuning of a damped vibration absorber.

    The main mass m on k carries an absorber μm on k_a and c_a (x_st = F₀/k,
    ω_n = sqrt(k/m), f = ω_a/ω_n, g = ω/ω_n, ζ = c_a/(2 μ m ω_n)). From the
    main mass's receptance H₁₁ of :meth:`MDOF.frf`, |H₁₁ k|² = (A + ζ² B)/(C + ζ² D):

    1. the fixed points, where A/C = B/D, are the roots g² of A D - B C = 0;
    2. equal heights B/D there, through Vieta's sums of those roots, fix f;
    3. the slope of |H₁₁ k|² vanishes at a fixed point for the ζ² that solves
       (A' + ζ² B') - (B/D)(C' + ζ² D') = 0 (linear there); the optimum takes
       the mean of the two (Brock's rule).

    Parameters
    ----------
    mu : expression, optional
        The mass ratio μ = m_a/m > 0; the symbol ``MU`` (μ) by default.

    Returns
    -------
    DenHartogTuning
        f = 1/(1 + μ) and ζ = sqrt(3μ/(8(1 + μ)³)) as the derivation gives them.

    Examples
    --------
    >>> tuning = den_hartog()
    >>> tuning.frequency_ratio, tuning.damping_ratio
    (1/(mu + 1), sqrt(6)*sqrt(mu)/(4*(mu + 1)**(3/2)))
    """
    mu = MU if mu is None else sympify_strict(mu, what="mass ratio mu")
    if mu.is_positive is False:
        raise ModelError(f"the mass ratio mu must be positive, got {mu}")
    f, g, z, G = sp.symbols("f g zeta G", positive=True)
    c = 2 * z * mu
    model = MDOF([[1, 0], [0, mu]], [[c, -c], [-c, c]],
                 [[1 + mu * f**2, -mu * f**2], [-mu * f**2, mu * f**2]])
    num, den = sp.fraction(sp.together(model.frf()[0, 0].subs(omega, g)))
    size2 = [sum(p**2 for p in _complex_parts(e.subs(sp.I, _J))) for e in (num, den)]
    (A, B), (Cc, D) = ([sp.expand(s_).coeff(z, 0), sp.expand(s_).coeff(z, 2)] for s_ in size2)
    A, B, Cc, D = (sp.expand(e.subs(g, sp.sqrt(G))) for e in (A, B, Cc, D))
    fixed = sp.Poly(sp.factor(A * D - B * Cc), G)
    quadratic = next(p for p, _ in fixed.factor_list()[1] if p.degree() == 2 and p.has(f))
    a2, a1, a0 = quadratic.all_coeffs()
    height = sp.cancel(B / D)
    G1, G2 = sp.symbols("G_1 G_2")
    equal = sp.numer(sp.cancel((height.subs(G, G1) - height.subs(G, G2)) / (G1 - G2)))
    symmetric, remainder, defs = symmetrize(sp.expand(equal), G1, G2, formal=True)
    if remainder != 0:
        raise ModelError("the equal-height condition is not symmetric in the fixed points")
    condition = symmetric.subs({defs[0][0]: -a1 / a2, defs[1][0]: a0 / a2})
    tunings = [s_ for s_ in sp.solve(sp.numer(sp.factor(condition)), f) if s_.is_positive]
    if len(tunings) != 1:
        raise ModelError(f"the equal-height condition has {len(tunings)} positive tunings")
    f_opt = sp.factor(tunings[0])
    q_opt = sp.Poly(sp.cancel(quadratic.as_expr().subs(f, f_opt)), G)
    b2, b1, b0 = (sp.factor(c_) for c_ in q_opt.all_coeffs())
    centre, spread = sp.factor(-b1 / (2 * b2)), sp.sqrt(sp.factor((b1**2 - 4 * b2 * b0) / (4 * b2**2)))
    points = (centre - spread, centre + spread)            # P below Q (the root is positive)
    # ζ² that flattens the curve at a fixed point: a rational function of G there,
    # reduced modulo the fixed-point quadratic to α + β G (no radicals), so that the
    # mean over the two fixed points is 2α + β (G_P + G_Q) = 2α - β a1/a2 (Vieta)
    h = height.subs(f, f_opt)
    slope = [sp.diff(e, G).subs(f, f_opt) for e in (A, B, Cc, D)]
    top, bottom = sp.fraction(sp.cancel(-(slope[0] - h * slope[2]) / (slope[1] - h * slope[3])))
    domain = sp.QQ.frac_field(*sorted(mu.free_symbols, key=str)) if mu.free_symbols else sp.QQ
    top, bottom, q_opt = (sp.Poly(e, G, domain=domain) for e in (top, bottom, q_opt.as_expr()))
    reduced = (top * sp.invert(bottom, q_opt)).rem(q_opt)
    alpha, beta = (reduced.as_expr().coeff(G, 0), reduced.as_expr().coeff(G, 1))
    flat = tuple(sp.factor(alpha) + sp.factor(beta) * p_ for p_ in points)
    zeta_opt = sp.sqrt(sp.factor(sp.cancel((2 * alpha - beta * b1 / b2) / 2)))
    ratio = sp.sqrt(sp.factor(sp.cancel(height.subs(f, f_opt).subs(G, points[0]))))
    return DenHartogTuning(mu, f_opt, zeta_opt, tuple(sp.sqrt(p) for p in points), ratio,
                           flat, sp.cancel((A + z**2 * B) / (Cc + z**2 * D)), (f, G, z))
