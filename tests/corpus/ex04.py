"""Slips in ex04 (Cozmo's forward kinematics), written from exercises/04_cozmo_forward_kinematics.ipynb."""

from ._corpus import Slip

SLIPS = [
    # ------------------------------------------------------------------ lift_angle
    Slip("lift_angle", "no range check (np.arcsin)", '''
def lift_angle(height):
    return float(np.arcsin((height - 45) / 66))
''', named="NaN from arcsin"),
    Slip("lift_angle", "range check excludes the ends", '''
def lift_angle(height):
    if not 32 < height < 92:
        raise ValueError("out of range")
    return math.asin((height - 45) / 66)
''', named="ends of the range excluded"),
    Slip("lift_angle", "degrees", '''
def lift_angle(height):
    if not 32 <= height <= 92:
        raise ValueError("out of range")
    return math.degrees(math.asin((height - 45) / 66))
''', named="degrees"),
    Slip("lift_angle", "21 mm pivot (cozmo-tools' d)", '''
def lift_angle(height):
    if not 32 <= height <= 92:
        raise ValueError("out of range")
    return math.asin((height - 21) / 66)
''', named="pivot at 21 mm"),
    Slip("lift_angle", "acos for asin", '''
def lift_angle(height):
    if not 32 <= height <= 92:
        raise ValueError("out of range")
    return math.acos((height - 45) / 66)
''', named="acos instead of asin"),
    Slip("lift_angle", "returns None outside the range", '''
def lift_angle(height):
    if not 32 <= height <= 92:
        return None
    return math.asin((height - 45) / 66)
''', named="None instead of ValueError"),
    Slip("lift_angle", "assert for the range", '''
def lift_angle(height):
    assert 32 <= height <= 92, "lift height out of range"
    return math.asin((height - 45) / 66)
''', named="wrong exception type"),
    Slip("lift_angle", "clips into the range", '''
def lift_angle(height):
    h = min(max(height, 32), 92)
    return math.asin((h - 45) / 66)
''', named="no range check"),
    Slip("lift_angle", "relies on math.asin to raise", '''
def lift_angle(height):
    return math.asin((height - 45) / 66)
''', named="no range check"),
    Slip("lift_angle", "only the upper end checked", '''
def lift_angle(height):
    if height > 92:
        raise ValueError("too high")
    return math.asin((height - 45) / 66)
''', named="no range check"),
    Slip("lift_angle", "degrees and the ends excluded (two slips)", '''
def lift_angle(height):
    if not 32 < height < 92:
        raise ValueError("out of range")
    return math.degrees(math.asin((height - 45) / 66))
''', named="degrees"),
    # ------------------------------------------------------------------ lift_height
    Slip("lift_height", "degrees", '''
def lift_height(angle):
    return 45 + 66 * math.sin(math.radians(angle))
''', named="degrees"),
    Slip("lift_height", "21 mm pivot", '''
def lift_height(angle):
    return 21 + 66 * math.sin(angle)
''', named="pivot at 21 mm"),
    Slip("lift_height", "cos for sin", '''
def lift_height(angle):
    return 45 + 66 * math.cos(angle)
''', named="cos instead of sin"),
    Slip("lift_height", "45 and 66 swapped", '''
def lift_height(angle):
    return 66 + 45 * math.sin(angle)
''', named="45 and 66 swapped"),
    # ------------------------------------------------------------------ lift_attach_in_cor
    Slip("lift_attach_in_cor", "four-bar ignored", '''
def lift_attach_in_cor(shoulder):
    shoulder_to_base = dh_matrix(21.0, 0.0, -39.0, math.pi / 2) @ rot_z(shoulder)
    lift_to_shoulder = dh_matrix(0.0, 0.0, 66.0, 0.0)
    return invert_transform(dh_matrix(0.0, 0.0, -19.0, 0.0)) @ shoulder_to_base @ lift_to_shoulder
''', named="four-bar ignored"),
    Slip("lift_attach_in_cor", "four-bar with +shoulder", '''
def lift_attach_in_cor(shoulder):
    shoulder_to_base = dh_matrix(21.0, 0.0, -39.0, math.pi / 2) @ rot_z(shoulder)
    lift_to_shoulder = dh_matrix(0.0, 0.0, 66.0, 0.0) @ rot_z(shoulder)
    return invert_transform(dh_matrix(0.0, 0.0, -19.0, 0.0)) @ shoulder_to_base @ lift_to_shoulder
''', named="four-bar the wrong way"),
    Slip("lift_attach_in_cor", "cor's matrix not inverted", '''
def lift_attach_in_cor(shoulder):
    shoulder_to_base = dh_matrix(21.0, 0.0, -39.0, math.pi / 2) @ rot_z(shoulder)
    lift_to_shoulder = dh_matrix(0.0, 0.0, 66.0, 0.0) @ rot_z(-shoulder)
    return dh_matrix(0.0, 0.0, -19.0, 0.0) @ shoulder_to_base @ lift_to_shoulder
''', named="cor the wrong way"),
    Slip("lift_attach_in_cor", "stops at base", '''
def lift_attach_in_cor(shoulder):
    shoulder_to_base = dh_matrix(21.0, 0.0, -39.0, math.pi / 2) @ rot_z(shoulder)
    lift_to_shoulder = dh_matrix(0.0, 0.0, 66.0, 0.0) @ rot_z(-shoulder)
    return shoulder_to_base @ lift_to_shoulder
''', named="base frame, not cor"),
    Slip("lift_attach_in_cor", "chain multiplied in reverse", '''
def lift_attach_in_cor(shoulder):
    shoulder_to_base = dh_matrix(21.0, 0.0, -39.0, math.pi / 2) @ rot_z(shoulder)
    lift_to_shoulder = dh_matrix(0.0, 0.0, 66.0, 0.0) @ rot_z(-shoulder)
    return lift_to_shoulder @ shoulder_to_base @ invert_transform(dh_matrix(0.0, 0.0, -19.0, 0.0))
''', named="product in reverse order"),
    Slip("lift_attach_in_cor", "shoulder alpha -pi/2", '''
def lift_attach_in_cor(shoulder):
    shoulder_to_base = dh_matrix(21.0, 0.0, -39.0, -math.pi / 2) @ rot_z(shoulder)
    lift_to_shoulder = dh_matrix(0.0, 0.0, 66.0, 0.0) @ rot_z(-shoulder)
    return invert_transform(dh_matrix(0.0, 0.0, -19.0, 0.0)) @ shoulder_to_base @ lift_to_shoulder
''', named="shoulder's α sign"),
    Slip("lift_attach_in_cor", "degrees", '''
def lift_attach_in_cor(shoulder):
    q = math.radians(shoulder)
    shoulder_to_base = dh_matrix(21.0, 0.0, -39.0, math.pi / 2) @ rot_z(q)
    lift_to_shoulder = dh_matrix(0.0, 0.0, 66.0, 0.0) @ rot_z(-q)
    return invert_transform(dh_matrix(0.0, 0.0, -19.0, 0.0)) @ shoulder_to_base @ lift_to_shoulder
''', named="degrees"),
    # ------------------------------------------------------------------ camera_in_base
    Slip("camera_in_base", "degrees", '''
def camera_in_base(head):
    q = math.radians(head)
    return (dh_matrix(35.0, 0.0, -10.0, math.pi / 2) @ rot_z(q)
            @ dh_matrix(0.0, -math.pi / 2, 7.5, -math.pi / 2) @ dh_matrix(15.0, -math.pi / 2, 0.0, 0.0))
''', named="degrees"),
    Slip("camera_in_base", "camera and dummy swapped", '''
def camera_in_base(head):
    return (dh_matrix(35.0, 0.0, -10.0, math.pi / 2) @ rot_z(head)
            @ dh_matrix(15.0, -math.pi / 2, 0.0, 0.0) @ dh_matrix(0.0, -math.pi / 2, 7.5, -math.pi / 2))
''', named="fixed frames in reverse order"),
    Slip("camera_in_base", "in the head frame", '''
def camera_in_base(head):
    return dh_matrix(0.0, -math.pi / 2, 7.5, -math.pi / 2) @ dh_matrix(15.0, -math.pi / 2, 0.0, 0.0)
''', named="camera in the head frame"),
    Slip("camera_in_base", "head joint left out", '''
def camera_in_base(head):
    return (dh_matrix(35.0, 0.0, -10.0, math.pi / 2)
            @ dh_matrix(0.0, -math.pi / 2, 7.5, -math.pi / 2) @ dh_matrix(15.0, -math.pi / 2, 0.0, 0.0))
''', named="head angle never applied"),
    Slip("camera_in_base", "base in camera (inverse)", '''
def camera_in_base(head):
    return invert_transform(dh_matrix(35.0, 0.0, -10.0, math.pi / 2) @ rot_z(head)
                            @ dh_matrix(0.0, -math.pi / 2, 7.5, -math.pi / 2)
                            @ dh_matrix(15.0, -math.pi / 2, 0.0, 0.0))
''', named="base into camera"),
    Slip("camera_in_base", "head angle negated", '''
def camera_in_base(head):
    return (dh_matrix(35.0, 0.0, -10.0, math.pi / 2) @ rot_z(-head)
            @ dh_matrix(0.0, -math.pi / 2, 7.5, -math.pi / 2) @ dh_matrix(15.0, -math.pi / 2, 0.0, 0.0))
''', named="the slides' transposed RotZ"),
    Slip("camera_in_base", "head joint after the fixed frames", '''
def camera_in_base(head):
    return (dh_matrix(35.0, 0.0, -10.0, math.pi / 2)
            @ dh_matrix(0.0, -math.pi / 2, 7.5, -math.pi / 2) @ dh_matrix(15.0, -math.pi / 2, 0.0, 0.0)
            @ rot_z(head))
''', named="RotZ(head) after the fixed frames"),
    # ------------------------------------------------------------------ bounding_box
    Slip("bounding_box", "max corner first", '''
def bounding_box(parts, shoulder, head):
    lo, hi = _box(parts, shoulder, head)
    return np.array([hi, lo])

def _box(parts, shoulder, head):
    to_base = {"base": np.eye(4), "cor": dh_matrix(0.0, 0.0, -19.0, 0.0),
               "shoulder": dh_matrix(21.0, 0.0, -39.0, math.pi / 2) @ rot_z(shoulder),
               "lift_attach": dh_matrix(0.0, 0.0, -19.0, 0.0) @ lift_attach_in_cor(shoulder),
               "head": dh_matrix(35.0, 0.0, -10.0, math.pi / 2) @ rot_z(head), "camera": camera_in_base(head)}
    pts = np.vstack([(np.c_[np.asarray(p, float).reshape(-1, 3), np.ones(len(p))] @ to_base[f].T)[:, :3]
                     for f, p in parts.items()])
    return pts.min(axis=0), pts.max(axis=0)
''', named="corners swapped"),
    Slip("bounding_box", "3x2 (min and max as columns)", '''
def bounding_box(parts, shoulder, head):
    lo, hi = _box(parts, shoulder, head)
    return np.array([lo, hi]).T

def _box(parts, shoulder, head):
    to_base = {"base": np.eye(4), "cor": dh_matrix(0.0, 0.0, -19.0, 0.0),
               "shoulder": dh_matrix(21.0, 0.0, -39.0, math.pi / 2) @ rot_z(shoulder),
               "lift_attach": dh_matrix(0.0, 0.0, -19.0, 0.0) @ lift_attach_in_cor(shoulder),
               "head": dh_matrix(35.0, 0.0, -10.0, math.pi / 2) @ rot_z(head), "camera": camera_in_base(head)}
    pts = np.vstack([(np.c_[np.asarray(p, float).reshape(-1, 3), np.ones(len(p))] @ to_base[f].T)[:, :3]
                     for f, p in parts.items()])
    return pts.min(axis=0), pts.max(axis=0)
''', named="box transposed"),
    Slip("bounding_box", "points not moved", '''
def bounding_box(parts, shoulder, head):
    pts = np.vstack([np.asarray(p, float).reshape(-1, 3) for p in parts.values()])
    return np.array([pts.min(axis=0), pts.max(axis=0)])
''', named="points not transformed"),
    Slip("bounding_box", "cor points taken as base points", '''
def bounding_box(parts, shoulder, head):
    to_base = {"base": np.eye(4), "cor": np.eye(4),
               "shoulder": dh_matrix(21.0, 0.0, -39.0, math.pi / 2) @ rot_z(shoulder),
               "lift_attach": dh_matrix(0.0, 0.0, -19.0, 0.0) @ lift_attach_in_cor(shoulder),
               "head": dh_matrix(35.0, 0.0, -10.0, math.pi / 2) @ rot_z(head), "camera": camera_in_base(head)}
    pts = np.vstack([(np.c_[np.asarray(p, float).reshape(-1, 3), np.ones(len(p))] @ to_base[f].T)[:, :3]
                     for f, p in parts.items()])
    return np.array([pts.min(axis=0), pts.max(axis=0)])
''', named="cor points not moved"),
    Slip("bounding_box", "lift_attach in cor coordinates taken as base", '''
def bounding_box(parts, shoulder, head):
    to_base = {"base": np.eye(4), "cor": dh_matrix(0.0, 0.0, -19.0, 0.0),
               "shoulder": dh_matrix(21.0, 0.0, -39.0, math.pi / 2) @ rot_z(shoulder),
               "lift_attach": lift_attach_in_cor(shoulder),
               "head": dh_matrix(35.0, 0.0, -10.0, math.pi / 2) @ rot_z(head), "camera": camera_in_base(head)}
    pts = np.vstack([(np.c_[np.asarray(p, float).reshape(-1, 3), np.ones(len(p))] @ to_base[f].T)[:, :3]
                     for f, p in parts.items()])
    return np.array([pts.min(axis=0), pts.max(axis=0)])
''', named="lift_attach points left in cor"),
    Slip("bounding_box", "head points moved with the camera", '''
def bounding_box(parts, shoulder, head):
    to_base = {"base": np.eye(4), "cor": dh_matrix(0.0, 0.0, -19.0, 0.0),
               "shoulder": dh_matrix(21.0, 0.0, -39.0, math.pi / 2) @ rot_z(shoulder),
               "lift_attach": dh_matrix(0.0, 0.0, -19.0, 0.0) @ lift_attach_in_cor(shoulder),
               "head": camera_in_base(head), "camera": camera_in_base(head)}
    pts = np.vstack([(np.c_[np.asarray(p, float).reshape(-1, 3), np.ones(len(p))] @ to_base[f].T)[:, :3]
                     for f, p in parts.items()])
    return np.array([pts.min(axis=0), pts.max(axis=0)])
''', named="head points moved as camera points"),
    Slip("bounding_box", "only the last part counted", '''
def bounding_box(parts, shoulder, head):
    to_base = {"base": np.eye(4), "cor": dh_matrix(0.0, 0.0, -19.0, 0.0),
               "shoulder": dh_matrix(21.0, 0.0, -39.0, math.pi / 2) @ rot_z(shoulder),
               "lift_attach": dh_matrix(0.0, 0.0, -19.0, 0.0) @ lift_attach_in_cor(shoulder),
               "head": dh_matrix(35.0, 0.0, -10.0, math.pi / 2) @ rot_z(head), "camera": camera_in_base(head)}
    for f, p in parts.items():
        pts = (np.c_[np.asarray(p, float).reshape(-1, 3), np.ones(len(p))] @ to_base[f].T)[:, :3]
    return np.array([pts.min(axis=0), pts.max(axis=0)])
''', named="only the last part counted"),
    Slip("bounding_box", "moved points written into parts", '''
def bounding_box(parts, shoulder, head):
    to_base = {"base": np.eye(4), "cor": dh_matrix(0.0, 0.0, -19.0, 0.0),
               "shoulder": dh_matrix(21.0, 0.0, -39.0, math.pi / 2) @ rot_z(shoulder),
               "lift_attach": dh_matrix(0.0, 0.0, -19.0, 0.0) @ lift_attach_in_cor(shoulder),
               "head": dh_matrix(35.0, 0.0, -10.0, math.pi / 2) @ rot_z(head), "camera": camera_in_base(head)}
    for f in parts:
        p = np.asarray(parts[f], float).reshape(-1, 3)
        parts[f] = (np.c_[p, np.ones(len(p))] @ to_base[f].T)[:, :3]
    pts = np.vstack(list(parts.values()))
    return np.array([pts.min(axis=0), pts.max(axis=0)])
''', named="argument changed in place"),
    Slip("bounding_box", "a list of triples not accepted", '''
def bounding_box(parts, shoulder, head):
    to_base = {"base": np.eye(4), "cor": dh_matrix(0.0, 0.0, -19.0, 0.0),
               "shoulder": dh_matrix(21.0, 0.0, -39.0, math.pi / 2) @ rot_z(shoulder),
               "lift_attach": dh_matrix(0.0, 0.0, -19.0, 0.0) @ lift_attach_in_cor(shoulder),
               "head": dh_matrix(35.0, 0.0, -10.0, math.pi / 2) @ rot_z(head), "camera": camera_in_base(head)}
    pts = np.vstack([(np.c_[p, np.ones(p.shape[0])] @ to_base[f].T)[:, :3] for f, p in parts.items()])
    return np.array([pts.min(axis=0), pts.max(axis=0)])
''', named="list of triples not accepted"),
    Slip("bounding_box", "four-bar ignored for lift_attach", '''
def bounding_box(parts, shoulder, head):
    to_base = {"base": np.eye(4), "cor": dh_matrix(0.0, 0.0, -19.0, 0.0),
               "shoulder": dh_matrix(21.0, 0.0, -39.0, math.pi / 2) @ rot_z(shoulder),
               "lift_attach": dh_matrix(21.0, 0.0, -39.0, math.pi / 2) @ rot_z(shoulder)
                              @ dh_matrix(0.0, 0.0, 66.0, 0.0),
               "head": dh_matrix(35.0, 0.0, -10.0, math.pi / 2) @ rot_z(head), "camera": camera_in_base(head)}
    pts = np.vstack([(np.c_[np.asarray(p, float).reshape(-1, 3), np.ones(len(p))] @ to_base[f].T)[:, :3]
                     for f, p in parts.items()])
    return np.array([pts.min(axis=0), pts.max(axis=0)])
''', named="four-bar ignored"),
]
