"""Slips in ex02 (symbolic transforms), written from exercises/02_symbolic_transforms.ipynb.

Each source is a sympy function, as a student writes it; the grader calls it with symbols and
evaluates the answer at the spec's points (``selfcheck.grade_in_process``).  The notebook's helpers
``T_``, ``Rz_`` and ``Rx_`` are in scope, as in the notebook.
"""

from ._corpus import Slip

SLIPS = [
    # ------------------------------------------------------------------ rotate_about_sym
    Slip("rotate_about_sym", "order reversed", '''
def rotate_about_sym(px, py, theta):
    return sp.simplify(T_(-px, -py, 0) * Rz_(theta) * T_(px, py, 0))
''', named="multiplication order reversed"),
    Slip("rotate_about_sym", "the slides' RotZ", '''
def rotate_about_sym(px, py, theta):
    return sp.simplify(T_(px, py, 0) * Rz_(theta).T * T_(-px, -py, 0))
''', named="transposed rotation (slides' form)"),
    Slip("rotate_about_sym", "about the origin", '''
def rotate_about_sym(px, py, theta):
    return Rz_(theta)
''', named="rotates about the origin"),
    Slip("rotate_about_sym", "math.cos on a symbol", '''
def rotate_about_sym(px, py, theta):
    c, s = math.cos(theta), math.sin(theta)
    R = sp.Matrix([[c, -s, 0, 0], [s, c, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1]])
    return sp.simplify(T_(px, py, 0) * R * T_(-px, -py, 0))
''', named="math.cos on a symbol"),
    Slip("rotate_about_sym", "the notebook's own symbols", '''
P_X, P_Y, THETA = sp.symbols("p_x p_y theta", real=True)

def rotate_about_sym(px, py, theta):
    return sp.simplify(T_(P_X, P_Y, 0) * Rz_(THETA) * T_(-P_X, -P_Y, 0))
''', named="other symbols than the arguments"),
    Slip("rotate_about_sym", "px and py swapped", '''
def rotate_about_sym(px, py, theta):
    return sp.simplify(T_(py, px, 0) * Rz_(theta) * T_(-py, -px, 0))
''', named="px and py swapped"),
    # ------------------------------------------------------------------ dh_sym
    Slip("dh_sym", "product reversed", '''
def dh_sym(d, theta, r, alpha):
    return Rx_(alpha) * T_(r, 0, 0) * T_(0, 0, d) * Rz_(theta)
''', named="multiplication order reversed"),
    Slip("dh_sym", "theta and alpha swapped", '''
def dh_sym(d, theta, r, alpha):
    return Rz_(alpha) * T_(0, 0, d) * T_(r, 0, 0) * Rx_(theta)
''', named="θ and α swapped"),
    Slip("dh_sym", "the slides' RotZ", '''
def dh_sym(d, theta, r, alpha):
    return Rz_(theta).T * T_(0, 0, d) * T_(r, 0, 0) * Rx_(alpha)
''', named="transposed RotZ (slides' form)"),
    Slip("dh_sym", "RotX transposed", '''
def dh_sym(d, theta, r, alpha):
    return Rz_(theta) * T_(0, 0, d) * T_(r, 0, 0) * Rx_(alpha).T
''', named="transposed RotX"),
    Slip("dh_sym", "d and r swapped", '''
def dh_sym(d, theta, r, alpha):
    return Rz_(theta) * T_(0, 0, r) * T_(d, 0, 0) * Rx_(alpha)
''', named="d and r swapped"),
    # ------------------------------------------------------------------ dh_inverse_sym
    Slip("dh_inverse_sym", "factor inverses in the same order", '''
def dh_inverse_sym(d, theta, r, alpha):
    return sp.simplify(Rz_(-theta) * T_(0, 0, -d) * T_(-r, 0, 0) * Rx_(-alpha))
''', named="inverses in the same order"),
    Slip("dh_inverse_sym", "the transpose", '''
def dh_inverse_sym(d, theta, r, alpha):
    return sp.simplify((Rz_(theta) * T_(0, 0, d) * T_(r, 0, 0) * Rx_(alpha)).T)
''', named="transposed the whole matrix"),
    Slip("dh_inverse_sym", "order reversed, factors not inverted", '''
def dh_inverse_sym(d, theta, r, alpha):
    return sp.simplify(Rx_(alpha) * T_(r, 0, 0) * T_(0, 0, d) * Rz_(theta))
''', named="factors not inverted"),
    Slip("dh_inverse_sym", "translation not rotated", '''
def dh_inverse_sym(d, theta, r, alpha):
    M = Rz_(theta) * T_(0, 0, d) * T_(r, 0, 0) * Rx_(alpha)
    out = sp.eye(4)
    out[:3, :3] = M[:3, :3].T
    out[:3, 3] = -M[:3, 3]
    return sp.simplify(out)
''', named="translation not rotated"),
    Slip("dh_inverse_sym", "angles not negated", '''
def dh_inverse_sym(d, theta, r, alpha):
    return sp.simplify(Rx_(alpha) * T_(-r, 0, 0) * T_(0, 0, -d) * Rz_(theta))
''', named="rotations not inverted"),
    # ------------------------------------------------------------------ fk_2link_sym
    Slip("fk_2link_sym", "a 1x2 row", '''
def fk_2link_sym(theta0, theta1, L1, L2):
    tip = Rz_(theta0) * T_(L1, 0, 0) * Rz_(theta1) * T_(L2, 0, 0) * sp.Matrix([0, 0, 0, 1])
    return sp.simplify(sp.Matrix([[tip[0], tip[1]]]))
''', named="row instead of column"),
    Slip("fk_2link_sym", "the homogeneous 4-vector", '''
def fk_2link_sym(theta0, theta1, L1, L2):
    return sp.simplify(Rz_(theta0) * T_(L1, 0, 0) * Rz_(theta1) * T_(L2, 0, 0) * sp.Matrix([0, 0, 0, 1]))
''', named="homogeneous tip returned"),
    Slip("fk_2link_sym", "x, y, z", '''
def fk_2link_sym(theta0, theta1, L1, L2):
    tip = Rz_(theta0) * T_(L1, 0, 0) * Rz_(theta1) * T_(L2, 0, 0) * sp.Matrix([0, 0, 0, 1])
    return sp.simplify(tip[:3, 0])
''', named="homogeneous tip returned"),
    Slip("fk_2link_sym", "theta1 taken as absolute", '''
def fk_2link_sym(theta0, theta1, L1, L2):
    return sp.Matrix([L1 * sp.cos(theta0) + L2 * sp.cos(theta1), L1 * sp.sin(theta0) + L2 * sp.sin(theta1)])
''', named="second angle absolute"),
    Slip("fk_2link_sym", "cos and sin swapped", '''
def fk_2link_sym(theta0, theta1, L1, L2):
    return sp.Matrix([L1 * sp.sin(theta0) + L2 * sp.sin(theta0 + theta1),
                      L1 * sp.cos(theta0) + L2 * sp.cos(theta0 + theta1)])
''', named="sin and cos swapped"),
    Slip("fk_2link_sym", "translation before rotation in each link", '''
def fk_2link_sym(theta0, theta1, L1, L2):
    tip = T_(L1, 0, 0) * Rz_(theta0) * T_(L2, 0, 0) * Rz_(theta1) * sp.Matrix([0, 0, 0, 1])
    return sp.simplify(sp.Matrix([tip[0], tip[1]]))
''', named="translation before rotation"),
    Slip("fk_2link_sym", "a row and theta1 absolute (two slips)", '''
def fk_2link_sym(theta0, theta1, L1, L2):
    return sp.Matrix([[L1 * sp.cos(theta0) + L2 * sp.cos(theta1), L1 * sp.sin(theta0) + L2 * sp.sin(theta1)]])
''', named="second angle absolute"),
    # ------------------------------------------------------------------ rotation_center_sym
    Slip("rotation_center_sym", "cotangent sign slip", '''
def rotation_center_sym(dx, dy, theta):
    k = sp.cot(theta / 2)
    return sp.Matrix([(dx + dy * k) / 2, (dy - dx * k) / 2])
''', named="cotangent sign"),
    Slip("rotation_center_sym", "half forgotten", '''
def rotation_center_sym(dx, dy, theta):
    k = sp.cot(theta / 2)
    return sp.Matrix([dx - dy * k, dy + dx * k])
''', named="factor 1/2 left out"),
    Slip("rotation_center_sym", "M = RotZ . Translate", '''
def rotation_center_sym(dx, dy, theta):
    cx, cy = sp.symbols("c_x c_y", real=True)
    moved = Rz_(theta) * T_(dx, dy, 0) * sp.Matrix([cx, cy, 0, 1])
    s = sp.solve([moved[0] - cx, moved[1] - cy], [cx, cy], dict=True)[0]
    return sp.simplify(sp.Matrix([s[cx], s[cy]]))
''', named="multiplication order reversed"),
    Slip("rotation_center_sym", "tan for cot", '''
def rotation_center_sym(dx, dy, theta):
    k = sp.tan(theta / 2)
    return sp.Matrix([(dx - dy * k) / 2, (dy + dx * k) / 2])
''', named="tan for cot"),
    Slip("rotation_center_sym", "the slides' RotZ", '''
def rotation_center_sym(dx, dy, theta):
    cx, cy = sp.symbols("c_x c_y", real=True)
    moved = T_(dx, dy, 0) * Rz_(theta).T * sp.Matrix([cx, cy, 0, 1])
    s = sp.solve([moved[0] - cx, moved[1] - cy], [cx, cy], dict=True)[0]
    return sp.simplify(sp.Matrix([s[cx], s[cy]]))
''', named="cotangent sign"),
    Slip("rotation_center_sym", "a 1x2 row", '''
def rotation_center_sym(dx, dy, theta):
    k = sp.cot(theta / 2)
    return sp.Matrix([[(dx - dy * k) / 2, (dy + dx * k) / 2]])
''', named="row instead of column"),
]
