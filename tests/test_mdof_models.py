"""Model files of several coordinates and the standard models of two and more DOF."""

import numpy as np
import pytest
import scipy.linalg
import sympy as sp

from symvib import FreeBody, ModelError, ModelFileError, System, coordinate, damper, spring, t
from symvib import models
from symvib.modelfile import load_model, read_model

x1, x2 = coordinate("x_1"), coordinate("x_2")
m, k = sp.symbols("m k", positive=True)

CHAIN = '''
[model]
coordinates = ["x_1", "x_2"]
mass = ["m_1", "m_2"]
[symbols]
m_1 = "positive"
m_2 = "positive"
k_1 = "positive"
k_2 = "positive"
c_2 = "positive"
[[forces]]
kind = "spring"
stiffness = "k_1"
on = "x_1"
[[forces]]
kind = "spring"
stiffness = "k_2"
on = "x_1"
to = "x_2"
[[forces]]
kind = "damper"
coefficient = "c_2"
on = "x_2"
to = "x_1"
'''


def test_a_file_of_two_coordinates_is_the_system_written_by_hand():
    m1, m2, k1, k2, c2 = sp.symbols("m_1 m_2 k_1 k_2 c_2", positive=True)
    body = read_model(CHAIN).body
    by_hand = System([FreeBody(m1, x1, [spring(k1, x1), spring(k2, x1 - x2)]),
                      FreeBody(m2, x2, [damper(c2, x2 - x1)])])
    assert body.mdof() == by_hand.mdof()
    assert body.mdof().C == sp.Matrix([[c2, -c2], [-c2, c2]])


def test_a_list_of_masses_on_one_coordinate_is_refused_not_summed():
    """It once summed silently; now the file must say which it means."""
    text = '[model]\nmass = ["m_1", "m_2"]\n[symbols]\nm_1 = "positive"\nm_2 = "positive"\n'
    with pytest.raises(ModelFileError, match=r"\[model\] mass: a list of 2 on the one coordinate "
                                             r"x\(t\); for one rigid body write their sum "
                                             r"\(mass = \"m_1 \+ m_2\"\), for a body on each "
                                             r"coordinate write coordinates = "):
        read_model(text, source="two.toml")


def _bad(text: str) -> str:
    return CHAIN.replace('on = "x_1"\nto = "x_2"', text, 1)


@pytest.mark.parametrize("text, match", [
    (CHAIN.replace('mass = ["m_1", "m_2"]', 'mass = ["m_1"]'),
     r"\[model\] mass: expected a list of 2 entries, the body on each of the coordinates x_1, x_2"),
    (CHAIN.replace('mass = ["m_1", "m_2"]', 'inertia = ["m_1", "m_2"]'),
     r"a mass moment of inertia needs angular coordinates"),
    (CHAIN.replace('mass = ["m_1", "m_2"]\n', ''), r"give one list of masses"),
    (CHAIN.replace('coordinates = ["x_1", "x_2"]', 'coordinates = ["x_1"]'),
     r"expected a list of 2 to 100 coordinate names"),
    (CHAIN.replace('coordinates = ["x_1", "x_2"]', 'coordinates = ["x_1", "x_1"]'),
     r"the coordinates must be distinct"),
    (CHAIN.replace('coordinates = ["x_1", "x_2"]', 'coordinates = ["x_1", "2x"]'),
     r"expected names like x_1 or theta_1, got '2x'"),
    (_bad('to = "x_2"'), r"\[\[forces\]\] #2: missing the required key 'on'"),
    (_bad('on = "x_3"'), r"#2 on: expected one of the coordinates x_1, x_2, got 'x_3'"),
    (_bad('on = "x_1"\nto = "x_1"'), r"#2 to: the element joins x_1 to itself"),
    (CHAIN + '[[forces]]\nkind = "weight"\nmass = "m_1"\ng = "k_1"\non = "x_1"\nto = "x_2"\n',
     r"#4 to: only a spring, damper, torsional_spring, torsional_damper joins two bodies"),
    (CHAIN + '[initial]\nx0 = [1]\n', r"\[initial\] x0: expected a list of 2 values"),
    (CHAIN + '[derive]\nlinearize_about = 0\n', r"linearize_about is for one coordinate"),
    (CHAIN + '[attached]\n', r"unknown table or key 'attached'"),
    (CHAIN.replace('[model]', '[model]\nangular = 1'), r"\[model\] angular: expected true or false"),
])
def test_bad_files_of_several_coordinates_are_named(text, match):
    with pytest.raises(ModelFileError, match=match):
        read_model(text, source="chain.toml")


def test_symbols_clash_message_for_a_coordinate_name():
    text = CHAIN.replace('c_2 = "positive"', 'c_2 = "positive"\nx_2 = "positive"')
    with pytest.raises(ModelFileError, match=r"'x_2' is reserved \(it is a coordinate\)"):
        read_model(text)


def test_the_chain_between_two_walls_by_hand():
    """det(K − ω²M) = (2k − mω²)² − k² = 0: ω² = k/m, 3k/m; shapes (1, 1) and (1, −1)."""
    model = models.chain_2dof().mdof()
    k_, m_ = sp.Integer(100), sp.Integer(1)
    assert model.natural_frequencies() == (sp.sqrt(k_ / m_), sp.sqrt(3 * k_ / m_))
    half = 1 / sp.sqrt(2 * m_)
    assert model.mode_shapes() == sp.Matrix([[half, half], [half, -half]])


def test_the_absorber_file_holds_the_main_mass_still():
    model = models.absorber().mdof()
    state = model.steady_state()
    assert state.amplitudes == (0, sp.Rational(1, 10))          # X_2 = F_0/k_2 = 10/100
    assert sp.numer(sp.together(model.frf()[0, 0])).subs(sp.Symbol("omega", positive=True), 10) == 0


def test_the_quarter_car_by_hand():
    """M = diag(m_s, m_u), K = [[k_s, −k_s], [−k_s, k_s + k_t]], the road force on the wheel."""
    model = load_model(models.MODELS["quarter_car"].path).body.mdof()
    ms, mu, ks, cs, kt, Y, W = sp.symbols("m_s m_u k_s c_s k_t Y Omega", positive=True)
    assert model.M == sp.diag(ms, mu)
    assert model.K == sp.Matrix([[ks, -ks], [-ks, ks + kt]])
    assert model.C == sp.Matrix([[cs, -cs], [-cs, cs]])
    assert model.forcing == sp.Matrix([0, kt * Y * sp.sin(W * t)])
    numeric = models.quarter_car().mdof()
    w = [float(v) for v in numeric.natural_frequencies()]
    lam = scipy.linalg.eigh([[16000, -16000], [-16000, 176000]], np.diag([250.0, 40.0]),
                            eigvals_only=True)
    np.testing.assert_allclose(w, np.sqrt(lam), rtol=1e-12)


@pytest.mark.parametrize("n", [1, 2, 3, 5, 12])
def test_shear_building_frequencies_against_the_closed_form_and_eigh(n):
    """Uniform fixed-free chain: ωⱼ = 2 sqrt(k/m) sin((2j − 1)π / (2(2n + 1)))."""
    building = models.shear_building(n, mass=1000, stiffness=10**6).mdof()
    numeric = building.to_numeric().modes()
    j = np.arange(1, n + 1)
    closed = 2 * np.sqrt(1000.0) * np.sin((2 * j - 1) * np.pi / (2 * (2 * n + 1)))
    np.testing.assert_allclose(numeric.frequencies, closed, rtol=1e-10)
    lam = scipy.linalg.eigh(np.array(building.K, dtype=float), np.array(building.M, dtype=float),
                            eigvals_only=True)
    np.testing.assert_allclose(numeric.frequencies**2, lam, rtol=1e-10)
    Phi = numeric.shapes
    np.testing.assert_allclose(Phi.T @ np.array(building.M, dtype=float) @ Phi, np.eye(n),
                               atol=1e-10)


def test_the_shipped_building_is_the_function_of_three_storeys():
    assert models.shear_building().mdof() == models.shear_building(
        3, mass=1, stiffness=1000).mdof()
    assert models.shear_building(2).mdof().K == sp.Matrix([[2 * k, -k], [-k, k]])


@pytest.mark.parametrize("storeys", [0, 1001, 2.0, True, "3"])
def test_shear_building_refuses_a_bad_number_of_storeys(storeys):
    with pytest.raises(ModelError, match=r"storeys must be a whole number from 1 to 1000"):
        models.shear_building(storeys)


def test_every_mdof_model_is_listed_and_builds_a_system():
    for name in ("chain_2dof", "absorber", "quarter_car", "shear_building"):
        assert isinstance(models.get_model(name).build(), System)


def test_two_discs_on_a_shaft_from_a_file_of_angular_coordinates():
    text = '''
[model]
coordinates = ["theta_1", "theta_2"]
angular = true
inertia = ["J_1", "J_2"]
[symbols]
J_1 = "positive"
J_2 = "positive"
k_1 = "positive"
k_2 = "positive"
[[forces]]
kind = "torsional_spring"
stiffness = "k_1"
on = "theta_1"
[[forces]]
kind = "torsional_spring"
stiffness = "k_2"
on = "theta_2"
to = "theta_1"
'''
    J1, J2, k1, k2 = sp.symbols("J_1 J_2 k_1 k_2", positive=True)
    model = read_model(text).body.mdof()
    assert model.M == sp.diag(J1, J2)
    assert model.K == sp.Matrix([[k1 + k2, -k2], [-k2, k2]])
    steps = [s.title for s in read_model(text).derive()]
    assert steps[:2] == ["Newton's second law for rotation, body 1",
                         "Newton's second law for rotation, body 2"]


def test_weights_on_a_hanging_chain_drop_out_about_the_static_equilibrium():
    """Two masses hanging on two springs: rest at x₁ = (m₁+m₂)g/k₁, x₂ = x₁ + m₂g/k₂."""
    text = CHAIN.replace('[[forces]]', '[[forces]]\nkind = "weight"\nmass = "m_1"\non = "x_1"\n'
                         '[[forces]]\nkind = "weight"\nmass = "m_2"\non = "x_2"\n[[forces]]', 1)
    text = text.replace('c_2 = "positive"', 'c_2 = "positive"\ng = "positive"')
    m1, m2, k1, k2, g = sp.symbols("m_1 m_2 k_1 k_2 g", positive=True)
    model = read_model(text)
    rest = model.body.static_equilibrium()
    assert sp.simplify(rest[x1] - (m1 + m2) * g / k1) == 0
    assert sp.simplify(rest[x2] - ((m1 + m2) * g / k1 + m2 * g / k2)) == 0
    assert model.body.mdof().forcing == sp.zeros(2, 1)
    equilibrium = {s.title: s for s in model.derive()}["Static equilibrium"].relation
    assert equilibrium.lhs == sp.Matrix([x1, x2])
    assert (equilibrium.rhs - sp.Matrix([rest[x1], rest[x2]])).applyfunc(sp.simplify) == \
        sp.zeros(2, 1)
