"""kinelib.transforms, kinelib.dh and kinelib.frames against hand-written truth.

The expected matrices here are written out as numbers (or built from a tiny
numpy helper of this file), never from kinelib itself, so a sign or order
mistake in kinelib cannot hide behind the same mistake in the test.
"""

import math

import numpy as np
import pytest
import sympy as sp

import kinelib as K

RNG_SEED = 20240511
C3, S3 = 0.955336489125606, 0.29552020666133955  # cos(0.3), sin(0.3)
PI = math.pi


def close(a, b, atol=1e-12):
    return np.allclose(np.asarray(a, dtype=float), np.asarray(b, dtype=float), atol=atol, rtol=0)


# --------------------------------------------------------------------- truth
def test_rot_z_course_convention():
    assert close(K.rot_z(PI / 2) @ [1, 0, 0, 1], [0, 1, 0, 1])


@pytest.mark.parametrize(
    "f, images",
    [
        # rotation by +90 deg: where each basis vector goes (right-handed, active)
        ("rot_x", {(1, 0, 0): (1, 0, 0), (0, 1, 0): (0, 0, 1), (0, 0, 1): (0, -1, 0)}),
        ("rot_y", {(1, 0, 0): (0, 0, -1), (0, 1, 0): (0, 1, 0), (0, 0, 1): (1, 0, 0)}),
        ("rot_z", {(1, 0, 0): (0, 1, 0), (0, 1, 0): (-1, 0, 0), (0, 0, 1): (0, 0, 1)}),
        ("rot_z_slides", {(1, 0, 0): (0, -1, 0), (0, 1, 0): (1, 0, 0), (0, 0, 1): (0, 0, 1)}),
    ],
)
def test_rotations_on_basis_vectors(f, images):
    R = getattr(K, f)(PI / 2)
    assert R.shape == (4, 4) and R.dtype == float
    for v, img in images.items():
        assert close(R @ [*v, 1], [*img, 1])  # a point
        assert close(R @ [*v, 0], [*img, 0])  # a direction
    assert close(getattr(K, f)(90, deg=True), R)


def test_rotations_written_out():
    assert close(K.rot_x(0.3), [[1, 0, 0, 0], [0, C3, -S3, 0], [0, S3, C3, 0], [0, 0, 0, 1]])
    assert close(K.rot_y(0.3), [[C3, 0, S3, 0], [0, 1, 0, 0], [-S3, 0, C3, 0], [0, 0, 0, 1]])
    assert close(K.rot_z(0.3), [[C3, -S3, 0, 0], [S3, C3, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]])
    assert close(K.rot_z_slides(0.3), [[C3, S3, 0, 0], [-S3, C3, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]])
    assert close(K.rot_z(-0.3), K.rot_z_slides(0.3))


def test_translate_scale_written_out():
    assert close(K.translate(1, 2, 3), [[1, 0, 0, 1], [0, 1, 0, 2], [0, 0, 1, 3], [0, 0, 0, 1]])
    assert close(K.translate(1, 2, 3) @ [4, 5, 6, 1], [5, 7, 9, 1])
    assert close(K.translate(1, 2, 3) @ [4, 5, 6, 0], [4, 5, 6, 0])  # directions do not move
    assert close(K.scale(2), np.diag([2, 2, 2, 1]))
    assert close(K.scale(2, 3, 4), np.diag([2, 3, 4, 1]))
    assert close(K.scale(2, 3, 4) @ [1, 1, 1, 1], [2, 3, 4, 1])


def test_general_xy_written_out():
    G = K.general_xy(0.3, 1, 2, 3, s=2)
    assert close(G, [[C3, -S3, 0, 1], [S3, C3, 0, 2], [0, 0, 1, 3], [0, 0, 0, 2]])
    v = G @ [1, 0, 0, 1]
    assert close(v, [C3 + 1, S3 + 2, 3, 2])
    assert close(K.to_cartesian(v), [(C3 + 1) / 2, (S3 + 2) / 2, 1.5])
    assert close(K.general_xy(0.3), K.rot_z(0.3))


def test_rotate_about_written_out():
    # Translate(p)·RotZ(90°)·Translate(−p) with p = (1, 2, 5): t = p − R p = (1, 2) − (−2, 1) = (3, 1)
    M = K.rotate_about((1, 2, 5), PI / 2)
    assert close(M, [[0, -1, 0, 3], [1, 0, 0, 1], [0, 0, 1, 0], [0, 0, 0, 1]])
    assert close(M @ [1, 2, 5, 1], [1, 2, 5, 1])  # p itself is fixed
    assert close(M @ [2, 2, 0, 1], [1, 3, 0, 1])  # one unit along +x of p goes to +y of p
    assert close(K.rotate_about((1, 0, 0), 90, deg=True), K.rotate_about((1, 0, 0), PI / 2))


def test_invert_transform_written_out():
    T = [[0, -1, 0, 1], [1, 0, 0, 2], [0, 0, 1, 3], [0, 0, 0, 1]]  # Translate(1,2,3)·RotZ(90°)
    assert close(K.translate(1, 2, 3) @ K.rot_z(PI / 2), T)
    assert close(K.invert_transform(T), [[0, 1, 0, -2], [-1, 0, 0, 1], [0, 0, 1, -3], [0, 0, 0, 1]])
    # the classic wrong answer (transposing the whole matrix) is not what it returns
    assert not close(K.invert_transform(T), np.transpose(T))


def test_point_direction_to_cartesian():
    assert close(K.point(1, 2, 3), [1, 2, 3, 1]) and K.point(1, 2, 3).shape == (4,)
    assert close(K.direction(1, 2, 3), [1, 2, 3, 0])
    assert close(K.to_cartesian([2, 4, 6, 2]), [1, 2, 3])
    assert close(K.to_cartesian(np.array([[2], [4], [6], [2]])), [1, 2, 3])
    assert K.to_cartesian(np.array([[2], [4], [6], [2]])).shape == (3,)
    stack = np.array([[2, 4, 6, 2], [1, 1, 1, 1], [-3, 0, 3, -1.5]])
    assert close(K.to_cartesian(stack), [[1, 2, 3], [1, 1, 1], [2, 0, -2]])
    x, y, z, w = sp.symbols("x y z w")
    assert K.to_cartesian(sp.Matrix([x, y, z, w])) == sp.Matrix([x / w, y / w, z / w])
    assert K.point(x, y, z) == sp.Matrix([x, y, z, 1])
    assert K.direction(x, y, z) == sp.Matrix([x, y, z, 0])


# -------------------------------------------------------------- DH and chains
def rz(t):
    c, s = math.cos(t), math.sin(t)
    return np.array([[c, -s, 0, 0], [s, c, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1.0]])


def rx(t):
    c, s = math.cos(t), math.sin(t)
    return np.array([[1, 0, 0, 0], [0, c, -s, 0], [0, s, c, 0], [0, 0, 0, 1.0]])


def tz(d):
    return np.array([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, d], [0, 0, 0, 1.0]])


def tx(r):
    return np.array([[1, 0, 0, r], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1.0]])


def my_dh(d, theta, r, alpha):
    return rz(theta) @ tz(d) @ tx(r) @ rx(alpha)


def test_dh_matrix_written_out():
    # d = 2, θ = 90°, r = 5, α = 90°: x1 = y0, y1 = z0, z1 = x0, origin (0, 5, 2)
    assert close(K.dh_matrix(2, PI / 2, 5, PI / 2), [[0, 0, 1, 0], [1, 0, 0, 5], [0, 1, 0, 2], [0, 0, 0, 1]])
    # θ = 0.3, α = −0.3: RotZ·TransZ·TransX·RotX with the numbers multiplied out by hand
    RZ = np.array([[C3, -S3, 0, 0], [S3, C3, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]])
    TZ = np.array([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 7], [0, 0, 0, 1]])
    TX = np.array([[1, 0, 0, -4], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]])
    RX = np.array([[1, 0, 0, 0], [0, C3, S3, 0], [0, -S3, C3, 0], [0, 0, 0, 1]])
    assert close(K.dh_matrix(7, 0.3, -4, -0.3), RZ @ TZ @ TX @ RX)
    assert close(
        K.dh_matrix(7, 0.3, -4, -0.3),
        [[C3, -S3 * C3, -S3 * S3, -4 * C3], [S3, C3 * C3, C3 * S3, -4 * S3], [0, -S3, C3, 7], [0, 0, 0, 1]],
    )


def test_dh_matrix_random_against_own_product():
    rng = np.random.default_rng(RNG_SEED)
    for _ in range(50):
        d, r = rng.uniform(-200, 200, 2)
        theta, alpha = rng.uniform(-PI, PI, 2)
        assert close(K.dh_matrix(d, theta, r, alpha), my_dh(d, theta, r, alpha), atol=1e-10)


def test_chain_fk_written_out():
    # the 2-link planar arm, L1 = 10, L2 = 5: the chain's tip is the last link frame
    rows = [(0, 0, 0, 0), (0, 0, 10, 0), (0, 0, 5, 0)]
    T = K.chain_fk(rows, [PI / 2, -PI / 2, 0])
    assert close(T, [[1, 0, 0, 5], [0, 1, 0, 10], [0, 0, 1, 0], [0, 0, 0, 1]])
    T = K.chain_fk(rows[:2], [PI / 2, 0])
    assert close(T @ [0, 0, 0, 1], [0, 10, 0, 1])
    assert close(K.chain_fk([], []), np.eye(4))


def test_chain_fk_random_against_own_product():
    rng = np.random.default_rng(RNG_SEED + 1)
    for n in range(1, 7):
        rows = [tuple(rng.uniform(-100, 100, 4) * [1, 0.03, 1, 0.03]) for _ in range(n)]
        q = rng.uniform(-PI, PI, n)
        expected = np.eye(4)
        for (d, theta, r, alpha), qi in zip(rows, q):
            expected = expected @ my_dh(d, theta, r, alpha) @ rz(qi)
        assert close(K.chain_fk(rows, q), expected, atol=1e-9)


def test_frame_to_frame_written_out():
    #        base
    #       /    \
    #     a (+x 1)  b (+y 2, turned 90° about z)
    #     |
    #     c (+z 3)
    parent = {"base": None, "a": "base", "b": "base", "c": "a"}
    to_parent = {
        "a": [[1, 0, 0, 1], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]],
        "b": [[0, -1, 0, 0], [1, 0, 0, 2], [0, 0, 1, 0], [0, 0, 0, 1]],
        "c": [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 3], [0, 0, 0, 1]],
    }
    f2f = K.frame_to_frame
    # c's origin is (1, 0, 3) in base; in b (x_b = y_base, y_b = −x_base, origin (0, 2, 0)) it is (−2, −1, 3)
    assert close(f2f(parent, to_parent, "c", "base") @ [0, 0, 0, 1], [1, 0, 3, 1])
    assert close(f2f(parent, to_parent, "c", "b") @ [0, 0, 0, 1], [-2, -1, 3, 1])
    assert close(f2f(parent, to_parent, "c", "b"), [[0, 1, 0, -2], [-1, 0, 0, -1], [0, 0, 1, 3], [0, 0, 0, 1]])
    assert close(f2f(parent, to_parent, "b", "c"), np.linalg.inv(f2f(parent, to_parent, "c", "b")))
    assert close(f2f(parent, to_parent, "base", "c") @ [0, 0, 0, 1], [-1, 0, -3, 1])
    assert close(f2f(parent, to_parent, "a", "a"), np.eye(4))
    assert K.common_ancestor(parent, "c", "b") == "base"
    assert K.common_ancestor(parent, "c", "a") == "a"
    with pytest.raises(KeyError, match="nowhere"):
        f2f(parent, to_parent, "c", "nowhere")
    with pytest.raises(ValueError, match="different trees"):
        K.common_ancestor({"r1": None, "r2": None}, "r1", "r2")
    with pytest.raises(ValueError, match="cycle"):
        K.common_ancestor({"x": "y", "y": "x"}, "x", "x")


def test_frame_to_frame_random_tree_against_own_walk():
    rng = np.random.default_rng(RNG_SEED + 2)
    names = [f"f{i}" for i in range(12)]
    parent = {"f0": None}
    to_parent = {}
    for i in range(1, 12):
        parent[names[i]] = names[rng.integers(0, i)]
        to_parent[names[i]] = my_dh(*rng.uniform(-50, 50, 4) * [1, 0.06, 1, 0.06])

    def to_root(f):
        T = np.eye(4)
        while parent[f] is not None:
            T = to_parent[f] @ T
            f = parent[f]
        return T

    for _ in range(40):
        i, j = rng.choice(names, 2)
        expected = np.linalg.inv(to_root(j)) @ to_root(i)
        assert close(K.frame_to_frame(parent, to_parent, i, j), expected, atol=1e-9)


# -------------------------------------- numeric == batched == lambdified symbolic
N = 7


def _args(rng, kinds):
    """Random values for argument kinds: 'a' angle, 'l' length, 's' scale factor."""
    gen = {"a": lambda: rng.uniform(-PI, PI, N), "l": lambda: rng.uniform(-100, 100, N),
           "s": lambda: rng.uniform(0.5, 3, N)}
    return [gen[k]() for k in kinds]


CASES = {
    # name: (function of positional scalars, argument kinds)
    "translate": (K.translate, "lll"),
    "rot_x": (K.rot_x, "a"),
    "rot_y": (K.rot_y, "a"),
    "rot_z": (K.rot_z, "a"),
    "rot_x_deg": (lambda t: K.rot_x(t, deg=True), "l"),
    "rot_y_deg": (lambda t: K.rot_y(t, deg=True), "l"),
    "rot_z_deg": (lambda t: K.rot_z(t, deg=True), "l"),
    "rot_z_slides": (K.rot_z_slides, "a"),
    "rot_z_slides_deg": (lambda t: K.rot_z_slides(t, deg=True), "l"),
    "scale_uniform": (K.scale, "s"),
    "scale": (K.scale, "sss"),
    "general_xy": (K.general_xy, "allls"),
    "rotate_about": (lambda px, py, pz, t: K.rotate_about((px, py, pz), t), "llla"),
    "rotate_about_deg": (lambda px, py, pz, t: K.rotate_about((px, py, pz), t, deg=True), "llll"),
    "dh_matrix": (K.dh_matrix, "lala"),
    "chain_fk": (lambda q0, q1, q2: K.chain_fk([(10, 0.2, 3, PI / 2), (0, 0, 50, 0), (1, -0.4, 30, -PI / 2)],
                                               [q0, q1, q2]), "aaa"),
    "invert_transform": (lambda t, u, x, y, z: K.invert_transform(K.translate(x, y, z) @ K.rot_z(t) @ K.rot_x(u)
                                                                  if not isinstance(t, sp.Basic) else
                                                                  K.translate(x, y, z) * K.rot_z(t) * K.rot_x(u)),
                         "aalll"),
}


@pytest.mark.parametrize("name", list(CASES))
def test_numeric_batched_symbolic_agree(name):
    f, kinds = CASES[name]
    rng = np.random.default_rng([RNG_SEED, *name.encode()])
    args = _args(rng, kinds)
    batched = f(*args)
    assert isinstance(batched, np.ndarray) and batched.shape == (N, 4, 4)
    singles = np.array([f(*(float(a[k]) for a in args)) for k in range(N)])
    assert singles.shape == (N, 4, 4)
    assert close(batched, singles, atol=1e-10)
    symbols = sp.symbols(f"x0:{len(kinds)}")
    M = f(*symbols)
    assert isinstance(M, sp.MatrixBase) and M.shape == (4, 4)
    fn = sp.lambdify(symbols, M, "numpy")
    lam = np.array([np.asarray(fn(*(float(a[k]) for a in args)), dtype=float) for k in range(N)])
    assert close(lam, singles, atol=1e-9)


def test_scalar_args_mixed_with_batched_broadcast():
    t = np.linspace(-1, 1, 5)
    T = K.rot_z(t)
    assert T.shape == (5, 4, 4)
    assert close(T[:, 2, 2], np.ones(5)) and close(T[:, 3, 3], np.ones(5))
    assert close(K.translate(t, 1, 2)[:, :3, 3], np.stack([t, np.ones(5), 2 * np.ones(5)], axis=1))
    assert close(K.dh_matrix(3, t, 4, 0.5), [my_dh(3, ti, 4, 0.5) for ti in t])
    assert close(K.rotate_about((1, 2, 3), t), [K.rotate_about((1, 2, 3), ti) for ti in t])


def test_point_direction_batched():
    x = np.arange(4.0)
    P = K.point(x, 2 * x, 3)
    assert P.shape == (4, 4)
    assert close(P, [[xi, 2 * xi, 3, 1] for xi in x])
    assert close(K.direction(x, 0, 1), [[xi, 0, 1, 0] for xi in x])
    assert close(K.to_cartesian(P), P[:, :3])


def test_frame_to_frame_batched():
    rng = np.random.default_rng(RNG_SEED + 3)
    t = rng.uniform(-PI, PI, N)
    parent = {"r": None, "a": "r", "b": "a", "c": "r"}
    to_parent = {"a": K.rot_z(t), "b": K.translate(t, 1, 2), "c": K.dh_matrix(1, 0.5, 2, 0.7)}
    T = K.frame_to_frame(parent, to_parent, "b", "c")
    assert T.shape == (N, 4, 4)
    for k in range(N):
        single = {"a": K.rot_z(t[k]), "b": K.translate(t[k], 1, 2), "c": to_parent["c"]}
        assert close(T[k], K.frame_to_frame(parent, single, "b", "c"), atol=1e-10)


def test_frame_to_frame_symbolic():
    t, u = sp.symbols("t u")
    parent = {"r": None, "a": "r", "b": "a", "c": "r"}
    to_parent = {"a": K.rot_z(t), "b": K.translate(u, 1, 2), "c": K.dh_matrix(1, 0.5, 2, 0.7)}
    M = K.frame_to_frame(parent, to_parent, "b", "c")
    fn = sp.lambdify((t, u), M, "numpy")
    for tv, uv in [(0.3, -2.0), (-1.2, 5.0)]:
        numeric = {"a": K.rot_z(tv), "b": K.translate(uv, 1, 2), "c": to_parent["c"]}
        assert close(np.asarray(fn(tv, uv), dtype=float), K.frame_to_frame(parent, numeric, "b", "c"), atol=1e-10)


# ------------------------------------------------------------------ inverses
def random_rigid(rng, n=None):
    shape = () if n is None else (n,)
    a, b, c = (rng.uniform(-PI, PI, shape) for _ in range(3))
    x, y, z = (rng.uniform(-500, 500, shape) for _ in range(3))
    if n is None:
        a, b, c, x, y, z = map(float, (a, b, c, x, y, z))
    return K.translate(x, y, z) @ K.rot_z(a) @ K.rot_y(b) @ K.rot_x(c)


def test_rigid_inverse_single():
    rng = np.random.default_rng(RNG_SEED + 4)
    for _ in range(100):
        T = random_rigid(rng)
        Ti = K.invert_transform(T)
        assert close(T @ Ti, np.eye(4), atol=1e-10)
        assert close(Ti @ T, np.eye(4), atol=1e-10)
        assert close(Ti, np.linalg.inv(T), atol=1e-9)


def test_rigid_inverse_batched():
    rng = np.random.default_rng(RNG_SEED + 5)
    T = random_rigid(rng, 500)
    Ti = K.invert_transform(T)
    assert Ti.shape == (500, 4, 4)
    assert close(T @ Ti, np.broadcast_to(np.eye(4), T.shape), atol=1e-10)
    assert close(Ti, np.array([K.invert_transform(Tk) for Tk in T]), atol=1e-12)
    assert close(Ti, np.linalg.inv(T), atol=1e-9)


def test_rigid_inverse_symbolic_simplifies_to_identity():
    a, b, x, y, z, d, th, r, al = sp.symbols("a b x y z d theta r alpha", real=True)
    for T in (K.translate(x, y, z) * K.rot_z(a) * K.rot_x(b), K.dh_matrix(d, th, r, al),
              K.rotate_about((x, y, z), a)):
        Ti = K.invert_transform(T)
        assert isinstance(Ti, sp.MatrixBase)
        assert sp.simplify(T * Ti) == sp.eye(4)
        assert sp.simplify(Ti * T) == sp.eye(4)


def test_invert_transform_nested_list():
    T = (K.translate(1, 2, 3) @ K.rot_y(0.4)).tolist()
    assert close(np.asarray(T) @ K.invert_transform(T), np.eye(4), atol=1e-12)


@pytest.mark.parametrize(
    "M",
    [
        np.diag([2.0, 2, 2, 1]),  # scale
        np.diag([1.0, 1, 1, 2]),  # w scaling (general_xy with s = 2)
        np.diag([1.0, 1, -1, 1]),  # a reflection: orthogonal, det −1
        np.array([[1, 0.5, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1.0]]),  # shear
        np.array([[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1, 0], [0, 0, 1, 1.0]]),  # projective bottom row
    ],
    ids=["scale", "w", "reflection", "shear", "projective"],
)
def test_invert_transform_refuses_non_rigid(M):
    with pytest.raises(ValueError, match="rigid"):
        K.invert_transform(M)
    batch = np.stack([np.eye(4), M, np.eye(4)])
    with pytest.raises(ValueError, match="rigid"):
        K.invert_transform(batch)
    K.invert_transform(M, check=False)  # the caller may opt out


def test_invert_transform_refuses_general_xy_with_s():
    with pytest.raises(ValueError):
        K.invert_transform(K.general_xy(0.3, 1, 2, 3, s=2))
    with pytest.raises(ValueError):
        K.invert_transform(K.scale(2))


# ------------------------------------------------------------------ errors
def test_to_cartesian_w_zero():
    with pytest.raises(ValueError, match="w == 0"):
        K.to_cartesian([1, 2, 3, 0])
    with pytest.raises(ValueError, match="w == 0"):
        K.to_cartesian(K.direction(1, 0, 0))
    with pytest.raises(ValueError, match="w == 0"):
        K.to_cartesian(np.array([[1, 2, 3, 1], [1, 2, 3, 0]]))
    with pytest.raises(ValueError, match="w == 0"):
        K.to_cartesian(sp.Matrix([sp.Symbol("x"), 0, 0, 0]))


@pytest.mark.parametrize("v", [[1, 2, 3], np.zeros((4, 2)), np.ones((2, 3, 4)), np.ones(5)], ids=str)
def test_to_cartesian_wrong_shape(v):
    with pytest.raises(ValueError, match="shape"):
        K.to_cartesian(v)


def test_to_cartesian_symbolic_wrong_length():
    with pytest.raises(ValueError):
        K.to_cartesian(sp.Matrix(sp.symbols("a b c")))


@pytest.mark.parametrize("T", [np.eye(3), np.zeros((4, 3)), np.zeros((2, 2, 4, 4)), np.zeros(16)], ids=str)
def test_invert_transform_wrong_shape(T):
    with pytest.raises(ValueError, match="shape"):
        K.invert_transform(T)


def test_invert_transform_symbolic_wrong_shape():
    with pytest.raises(ValueError):
        K.invert_transform(sp.eye(3) * sp.Symbol("a"))


def test_chain_fk_mismatched_lengths():
    with pytest.raises(ValueError, match="one joint value per DH row"):
        K.chain_fk([(0, 0, 1, 0), (0, 0, 1, 0)], [0.1])
    with pytest.raises(ValueError, match="one joint value per DH row"):
        K.chain_fk([(0, 0, 1, 0)], [0.1, 0.2])
    with pytest.raises(ValueError, match="DH row 1"):
        K.chain_fk([(0, 0, 1, 0), (0, 0, 1)], [0.1, 0.2])


@pytest.mark.parametrize(
    "call",
    [
        lambda: K.rot_z(np.zeros((3, 2))),
        lambda: K.translate(np.zeros((2, 2)), 0, 0),
        lambda: K.dh_matrix(0, np.zeros((1, 1)), 0, 0),
        lambda: K.translate(np.zeros(2), np.zeros(3), 0),  # batch sizes disagree
        lambda: K.dh_matrix(np.zeros(4), np.zeros(5), 0, 0),
        lambda: K.rotate_about((1, 2), 0.3),
        lambda: K.rotate_about((1, 2, 3, 4), 0.3),
        lambda: K.rot_z("abc"),
        lambda: K.translate(1, None, 2),
        lambda: K.rot_x(True),
        lambda: K.scale(2, [[1]], 1),
        lambda: K.rot_z("0.5"),  # numpy would read it as 0.5
        lambda: K.dh_matrix(0, np.array(["0.1", "0.2"]), 0, 0),
        lambda: K.rot_y([0.1, None]),  # numpy would read None as nan
        lambda: K.rot_z(np.array([True, False])),
        lambda: K.point(1, None, 2),
        lambda: K.point(np.zeros(2), np.zeros(3), 0),
        lambda: K.direction(np.zeros((2, 2)), 0, 0),
    ],
    ids=["rot_z(3,2)", "translate(2,2)", "dh(1,1)", "translate-batch", "dh-batch", "about-2", "about-4",
         "rot_z-str", "translate-None", "rot_x-bool", "scale-(1,1)", "rot_z-numeric-str", "dh-str-array",
         "rot_y-None-in-list", "rot_z-bool-array", "point-None", "point-batch", "direction-(2,2)"],
)
def test_transforms_reject_bad_inputs(call):
    with pytest.raises((ValueError, TypeError)):
        call()


def test_bad_input_messages_name_the_argument():
    with pytest.raises(ValueError, match="theta"):
        K.rot_z(np.zeros((3, 2)))
    with pytest.raises(TypeError, match="dy"):
        K.translate(1, "abc", 2)
    with pytest.raises(ValueError, match="disagree"):
        K.translate(np.zeros(2), np.zeros(3), 0)
    with pytest.raises(ValueError, match="3 coordinates"):
        K.rotate_about((1, 2), 0.3)
