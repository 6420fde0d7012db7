"""Slips in ex01 (homogeneous coordinates), written from exercises/01_homogeneous_coordinates.ipynb."""

from ._corpus import Slip

SLIPS = [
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
]
