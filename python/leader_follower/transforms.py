"""Quaternions and rigid transforms (x, y, z, w order, as ROS), without rospy or tf.

A transform is a pair (translation, rotation): a 3-vector and a unit quaternion, mapping
child-frame coordinates into the parent frame.
"""
import math

import numpy as np


def quaternion_from_euler(roll, pitch, yaw):
    """Quaternion of the static-axes x-y-z rotation (tf.transformations' 'sxyz')."""
    cr, sr = math.cos(roll / 2), math.sin(roll / 2)
    cp, sp = math.cos(pitch / 2), math.sin(pitch / 2)
    cy, sy = math.cos(yaw / 2), math.sin(yaw / 2)
    return (sr * cp * cy - cr * sp * sy,
            cr * sp * cy + sr * cp * sy,
            cr * cp * sy - sr * sp * cy,
            cr * cp * cy + sr * sp * sy)


def quaternion_from_yaw(yaw):
    return (0.0, 0.0, math.sin(yaw / 2), math.cos(yaw / 2))


def normalize_quaternion(q):
    """The unit quaternion of q; ValueError for a zero or non-finite one."""
    values = [float(v) for v in q]
    if not all(math.isfinite(v) for v in values):
        raise ValueError('quaternion %s is not finite' % (values,))
    norm = math.hypot(*values)  # no overflow for huge components
    if norm < 1e-9:
        raise ValueError('quaternion %s has zero length' % (values,))
    return tuple(v / norm for v in values)


def quaternion_multiply(a, b):
    ax, ay, az, aw = a
    bx, by, bz, bw = b
    return (aw * bx + ax * bw + ay * bz - az * by,
            aw * by - ax * bz + ay * bw + az * bx,
            aw * bz + ax * by - ay * bx + az * bw,
            aw * bw - ax * bx - ay * by - az * bz)


def quaternion_conjugate(q):
    return (-q[0], -q[1], -q[2], q[3])


def rotation_matrix(q):
    x, y, z, w = normalize_quaternion(q)
    return np.array([
        [1 - 2 * (y * y + z * z), 2 * (x * y - z * w), 2 * (x * z + y * w)],
        [2 * (x * y + z * w), 1 - 2 * (x * x + z * z), 2 * (y * z - x * w)],
        [2 * (x * z - y * w), 2 * (y * z + x * w), 1 - 2 * (x * x + y * y)]])


def quaternion_from_matrix(m):
    """Unit quaternion of a 3x3 rotation matrix (Shepperd's method)."""
    m = np.asarray(m, dtype=float)
    trace = m[0, 0] + m[1, 1] + m[2, 2]
    if trace > 0:
        s = 2 * math.sqrt(trace + 1)
        q = ((m[2, 1] - m[1, 2]) / s, (m[0, 2] - m[2, 0]) / s, (m[1, 0] - m[0, 1]) / s, s / 4)
    elif m[0, 0] > m[1, 1] and m[0, 0] > m[2, 2]:
        s = 2 * math.sqrt(1 + m[0, 0] - m[1, 1] - m[2, 2])
        q = (s / 4, (m[0, 1] + m[1, 0]) / s, (m[0, 2] + m[2, 0]) / s, (m[2, 1] - m[1, 2]) / s)
    elif m[1, 1] > m[2, 2]:
        s = 2 * math.sqrt(1 + m[1, 1] - m[0, 0] - m[2, 2])
        q = ((m[0, 1] + m[1, 0]) / s, s / 4, (m[1, 2] + m[2, 1]) / s, (m[0, 2] - m[2, 0]) / s)
    else:
        s = 2 * math.sqrt(1 + m[2, 2] - m[0, 0] - m[1, 1])
        q = ((m[0, 2] + m[2, 0]) / s, (m[1, 2] + m[2, 1]) / s, s / 4, (m[1, 0] - m[0, 1]) / s)
    return normalize_quaternion(q)


def yaw_of(q):
    x, y, z, w = q
    return math.atan2(2 * (w * z + x * y), 1 - 2 * (y * y + z * z))


def normalize_angle(angle):
    return math.atan2(math.sin(angle), math.cos(angle))


def compose(a, b):
    """a * b: b's child frame expressed in a's parent frame."""
    ta, qa = a
    tb, qb = b
    t = np.asarray(ta, dtype=float) + rotation_matrix(qa) @ np.asarray(tb, dtype=float)
    return tuple(t), normalize_quaternion(quaternion_multiply(qa, qb))


def inverse(a):
    t, q = a
    qi = quaternion_conjugate(normalize_quaternion(q))
    return tuple(-(rotation_matrix(qi) @ np.asarray(t, dtype=float))), qi


def planar_matrix(x, y, yaw):
    """The 4x4 homogeneous matrix of a pose in the plane (the renderer's form of a pose)."""
    pose = np.eye(4)
    c, s = math.cos(yaw), math.sin(yaw)
    pose[:2, :2] = [[c, -s], [s, c]]
    pose[0, 3], pose[1, 3] = x, y
    return pose
