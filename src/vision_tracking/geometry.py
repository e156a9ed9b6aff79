"""Small rotation helpers. Quaternions are (x, y, z, w), as in ROS and PyBullet."""
import math

import numpy as np


def quat_to_matrix(q):
    """Rotation matrix (3, 3) of the unit quaternion ``q`` = (x, y, z, w)."""
    x, y, z, w = q
    n = x * x + y * y + z * z + w * w
    s = 2.0 / n if n > 0 else 0.0
    return np.array([
        [1 - s * (y * y + z * z), s * (x * y - z * w), s * (x * z + y * w)],
        [s * (x * y + z * w), 1 - s * (x * x + z * z), s * (y * z - x * w)],
        [s * (x * z - y * w), s * (y * z + x * w), 1 - s * (x * x + y * y)],
    ])


def matrix_to_quat(m):
    """Unit quaternion (x, y, z, w) of the rotation matrix ``m`` (3, 3)."""
    m = np.asarray(m, dtype=float)
    tr = m[0, 0] + m[1, 1] + m[2, 2]
    if tr > 0:
        s = math.sqrt(tr + 1.0) * 2
        w = 0.25 * s
        x = (m[2, 1] - m[1, 2]) / s
        y = (m[0, 2] - m[2, 0]) / s
        z = (m[1, 0] - m[0, 1]) / s
    elif m[0, 0] > m[1, 1] and m[0, 0] > m[2, 2]:
        s = math.sqrt(1.0 + m[0, 0] - m[1, 1] - m[2, 2]) * 2
        w = (m[2, 1] - m[1, 2]) / s
        x = 0.25 * s
        y = (m[0, 1] + m[1, 0]) / s
        z = (m[0, 2] + m[2, 0]) / s
    elif m[1, 1] > m[2, 2]:
        s = math.sqrt(1.0 + m[1, 1] - m[0, 0] - m[2, 2]) * 2
        w = (m[0, 2] - m[2, 0]) / s
        x = (m[0, 1] + m[1, 0]) / s
        y = 0.25 * s
        z = (m[1, 2] + m[2, 1]) / s
    else:
        s = math.sqrt(1.0 + m[2, 2] - m[0, 0] - m[1, 1]) * 2
        w = (m[1, 0] - m[0, 1]) / s
        x = (m[0, 2] + m[2, 0]) / s
        y = (m[1, 2] + m[2, 1]) / s
        z = 0.25 * s
    q = np.array([x, y, z, w])
    return q / np.linalg.norm(q)


def rpy_to_matrix(roll, pitch, yaw):
    """Rotation matrix of fixed-axis roll, pitch, yaw (rad): R = Rz(yaw) Ry(pitch) Rx(roll)."""
    cr, sr = math.cos(roll), math.sin(roll)
    cp, sp = math.cos(pitch), math.sin(pitch)
    cy, sy = math.cos(yaw), math.sin(yaw)
    return np.array([
        [cy * cp, cy * sp * sr - sy * cr, cy * sp * cr + sy * sr],
        [sy * cp, sy * sp * sr + cy * cr, sy * sp * cr - cy * sr],
        [-sp, cp * sr, cp * cr],
    ])


def rpy_to_quat(roll, pitch, yaw):
    """Quaternion (x, y, z, w) of fixed-axis roll, pitch, yaw (rad)."""
    return matrix_to_quat(rpy_to_matrix(roll, pitch, yaw))


def matrix_to_rpy(m):
    """(roll, pitch, yaw) in rad of the rotation matrix ``m`` (3, 3)."""
    pitch = math.asin(max(-1.0, min(1.0, -m[2, 0])))
    roll = math.atan2(m[2, 1], m[2, 2])
    yaw = math.atan2(m[1, 0], m[0, 0])
    return roll, pitch, yaw


def yaw_of_quat(q):
    """Yaw (rad) of quaternion ``q`` = (x, y, z, w)."""
    x, y, z, w = q
    return math.atan2(2.0 * (w * z + x * y), 1.0 - 2.0 * (y * y + z * z))


def wrap_angle(a):
    """Angle ``a`` (rad) wrapped to [-pi, pi)."""
    return (a + math.pi) % (2.0 * math.pi) - math.pi


class Transform(object):
    """A rigid transform: p_parent = R @ p_child + t. R (3, 3), t (3,), metres."""

    __slots__ = ('R', 't')

    def __init__(self, R=None, t=None):
        self.R = np.eye(3) if R is None else np.asarray(R, dtype=float)
        self.t = np.zeros(3) if t is None else np.asarray(t, dtype=float)

    @classmethod
    def from_quat(cls, t, q):
        """Transform from translation ``t`` (3,) and quaternion ``q`` (x, y, z, w)."""
        return cls(quat_to_matrix(q), t)

    def __mul__(self, other):
        return Transform(self.R @ other.R, self.R @ other.t + self.t)

    def inverse(self):
        """The inverse transform."""
        return Transform(self.R.T, -self.R.T @ self.t)

    def apply(self, points):
        """Points (N, 3) or (3,) in the child frame, expressed in the parent frame."""
        return np.asarray(points) @ self.R.T + self.t

    def quat(self):
        """Rotation as a quaternion (x, y, z, w)."""
        return matrix_to_quat(self.R)
