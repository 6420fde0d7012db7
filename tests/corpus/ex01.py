"""Slips in ex01 (homogeneous coordinates), written from exercises/01_homogeneous_coordinates.ipynb."""

from ._corpus import Slip

SLIPS = [
    # ------------------------------------------------------------------ translate
    Slip("translate", "translation in the bottom row", '''
def translate(dx, dy, dz):
    T = np.eye(4)
    T[3, :3] = [dx, dy, dz]
    return T
''', named="translation in the bottom row"),
    Slip("translate", "offsets negated", '''
def translate(dx, dy, dz):
    T = np.eye(4)
    T[:3, 3] = [-dx, -dy, -dz]
    return T
''', named="translation negated"),
    # ------------------------------------------------------------------ rot_x / rot_y / rot_z
    Slip("rot_x", "sine signs swapped", '''
def rot_x(theta):
    c, s = np.cos(theta), np.sin(theta)
    return np.array([[1, 0, 0, 0], [0, c, s, 0], [0, -s, c, 0], [0, 0, 0, 1.0]])
''', named="transposed rotation"),
    Slip("rot_x", "degrees", '''
def rot_x(theta):
    c, s = np.cos(np.radians(theta)), np.sin(np.radians(theta))
    return np.array([[1, 0, 0, 0], [0, c, -s, 0], [0, s, c, 0], [0, 0, 0, 1.0]])
''', named="degrees"),
    Slip("rot_x", "rot_z's block pasted (wrong axis)", '''
def rot_x(theta):
    c, s = np.cos(theta), np.sin(theta)
    return np.array([[c, -s, 0, 0], [s, c, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1.0]])
''', named="rotation about the wrong axis"),
    Slip("rot_y", "same sign pattern as rot_x and rot_z (transposed)", '''
def rot_y(theta):
    c, s = math.cos(theta), math.sin(theta)
    return np.array([[c, 0, -s, 0], [0, 1, 0, 0], [s, 0, c, 0], [0, 0, 0, 1.0]])
''', named="transposed rotation"),
    Slip("rot_y", "degrees", '''
def rot_y(theta):
    t = math.radians(theta)
    c, s = math.cos(t), math.sin(t)
    return np.array([[c, 0, s, 0], [0, 1, 0, 0], [-s, 0, c, 0], [0, 0, 0, 1.0]])
''', named="degrees"),
    Slip("rot_y", "3x3 instead of 4x4", '''
def rot_y(theta):
    c, s = math.cos(theta), math.sin(theta)
    return np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]])
''', named="3x3 instead of 4x4"),
    Slip("rot_z", "the slides' form", '''
def rot_z(theta):
    c, s = math.cos(theta), math.sin(theta)
    return np.array([[c, s, 0, 0], [-s, c, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1.0]])
''', named="transposed rotation (slides' form)"),
    Slip("rot_z", "3x3 instead of 4x4", '''
def rot_z(theta):
    c, s = math.cos(theta), math.sin(theta)
    return np.array([[c, -s, 0], [s, c, 0], [0, 0, 1.0]])
''', named="3x3 instead of 4x4"),
    Slip("rot_z", "cos and sin swapped", '''
def rot_z(theta):
    s, c = math.cos(theta), math.sin(theta)
    return np.array([[c, -s, 0, 0], [s, c, 0, 0], [0, 0, 1, 0], [0, 0, 0, 1.0]])
''', named="cos and sin swapped"),
    # ------------------------------------------------------------------ rotate_about
    Slip("rotate_about", "order reversed", '''
def rotate_about(p, theta):
    px, py, pz = p
    return translate(-px, -py, -pz) @ rot_z(theta) @ translate(px, py, pz)
''', named="multiplication order reversed"),
    Slip("rotate_about", "about the origin", '''
def rotate_about(p, theta):
    return rot_z(theta)
''', named="rotates about the origin"),
    Slip("rotate_about", "the slides' RotZ inside", '''
def rotate_about(p, theta):
    px, py, pz = p
    return translate(px, py, pz) @ rot_z(theta).T @ translate(-px, -py, -pz)
''', named="transposed rotation (slides' form)"),
    Slip("rotate_about", "only the move to the origin", '''
def rotate_about(p, theta):
    px, py, pz = p
    return rot_z(theta) @ translate(-px, -py, -pz)
''', named="only one translation"),
    # ------------------------------------------------------------------ to_cartesian
    Slip("to_cartesian", "no division by w", '''
def to_cartesian(v):
    v = np.asarray(v, dtype=float).reshape(4)
    if v[3] == 0:
        raise ValueError("direction")
    return v[:3]
''', named="did not divide by w"),
    Slip("to_cartesian", "returns the 4-vector", '''
def to_cartesian(v):
    v = np.asarray(v, dtype=float).reshape(4)
    if v[3] == 0:
        raise ValueError("direction")
    return v / v[3]
''', named="kept w"),
    Slip("to_cartesian", "column input stays a column", '''
def to_cartesian(v):
    v = np.asarray(v, dtype=float)
    if v[3] == 0:
        raise ValueError("direction")
    return v[:3] / v[3]
''', named="column returned"),
    Slip("to_cartesian", "returns None for a direction", '''
def to_cartesian(v):
    v = np.asarray(v, dtype=float).reshape(4)
    if v[3] == 0:
        return None
    return v[:3] / v[3]
''', named="no ValueError at w == 0"),
    Slip("to_cartesian", "ZeroDivisionError instead of ValueError", '''
def to_cartesian(v):
    x, y, z, w = (float(a) for a in np.asarray(v, dtype=float).reshape(4))
    return np.array([x / w, y / w, z / w])
''', named="wrong exception type"),
    Slip("to_cartesian", "raises for any |w| < 1e-6", '''
def to_cartesian(v):
    v = np.asarray(v, dtype=float).reshape(4)
    if abs(v[3]) < 1e-6:
        raise ValueError("w is (nearly) zero")
    return v[:3] / v[3]
''', named="raises for a small non-zero w"),
    Slip("to_cartesian", "divides by |w|", '''
def to_cartesian(v):
    v = np.asarray(v, dtype=float).reshape(4)
    if v[3] == 0:
        raise ValueError("direction")
    return v[:3] / abs(v[3])
''', named="divided by |w|"),
    Slip("to_cartesian", "divides the caller's array in place", '''
def to_cartesian(v):
    if not isinstance(v, np.ndarray):
        v = np.asarray(v, dtype=float)
    flat = v.reshape(4)
    if flat[3] == 0:
        raise ValueError("direction")
    flat /= flat[3]
    return flat[:3].copy()
''', named="argument changed in place"),
    Slip("to_cartesian", "no division and a column kept (two slips)", '''
def to_cartesian(v):
    v = np.asarray(v, dtype=float)
    if v.reshape(4)[3] == 0:
        raise ValueError("direction")
    return v[:3]
''', named="did not divide by w"),
    Slip("to_cartesian", "keeps w and divides a direction by zero (two slips)", '''
def to_cartesian(v):
    v = np.asarray(v, dtype=float).reshape(4)
    with np.errstate(divide="ignore", invalid="ignore"):
        return v / v[3]
''', named="kept w"),
    # ------------------------------------------------------------------ invert_transform
    Slip("invert_transform", "transpose of the whole matrix", '''
def invert_transform(T):
    return np.asarray(T, dtype=float).T
''', named="transposed the whole matrix"),
    Slip("invert_transform", "translation only negated", '''
def invert_transform(T):
    T = np.asarray(T, dtype=float)
    out = np.eye(4)
    out[:3, :3] = T[:3, :3].T
    out[:3, 3] = -T[:3, 3]
    return out
''', named="translation not rotated"),
    Slip("invert_transform", "translation rotated by R", '''
def invert_transform(T):
    T = np.asarray(T, dtype=float)
    out = np.eye(4)
    out[:3, :3] = T[:3, :3].T
    out[:3, 3] = -T[:3, :3] @ T[:3, 3]
    return out
''', named="translation rotated by R"),
    Slip("invert_transform", "minus sign forgotten", '''
def invert_transform(T):
    T = np.asarray(T, dtype=float)
    out = np.eye(4)
    out[:3, :3] = T[:3, :3].T
    out[:3, 3] = T[:3, :3].T @ T[:3, 3]
    return out
''', named="translation sign"),
    Slip("invert_transform", "rotation not transposed", '''
def invert_transform(T):
    T = np.asarray(T, dtype=float)
    out = np.eye(4)
    out[:3, :3] = T[:3, :3]
    out[:3, 3] = -T[:3, :3].T @ T[:3, 3]
    return out
''', named="rotation not transposed"),
    Slip("invert_transform", "overwrites T with its inverse", '''
def invert_transform(T):
    if not isinstance(T, np.ndarray):
        T = np.asarray(T, dtype=float)
    R = T[:3, :3].T.copy()
    t = -R @ T[:3, 3]
    T[:3, :3] = R
    T[:3, 3] = t
    return T
''', named="argument changed in place"),
    Slip("invert_transform", "nested list not accepted", '''
def invert_transform(T):
    R, t = T[:3, :3], T[:3, 3]
    out = np.eye(4)
    out[:3, :3] = R.T
    out[:3, 3] = -R.T @ t
    return out
''', named="nested list not accepted"),
]
