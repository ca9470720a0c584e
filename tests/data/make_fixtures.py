#!/usr/bin/env python3
"""Writes the small consistent test character "arm" into tests/data/.

A capped tube along +X with three joints (shoulder, elbow, wrist) whose bind frames are
rotated on purpose, so local coordinates differ from world offsets. Local coordinates are
computed from the bind pose (local = conj(q) * (x - p)), so the bind residual is ~1e-7.
Run from anywhere: python3 tests/data/make_fixtures.py. Output is deterministic.
"""
import math
import os
import struct

HERE = os.path.dirname(os.path.abspath(__file__))


def f32(x):
    return struct.unpack("f", struct.pack("f", x))[0]


def fmt(x):
    x = f32(x)
    return "0" if x == 0 else repr(x)


def qmul(a, b):  # (x, y, z, w)
    ax, ay, az, aw = a
    bx, by, bz, bw = b
    return (aw * bx + bw * ax + ay * bz - az * by,
            aw * by + bw * ay + az * bx - ax * bz,
            aw * bz + bw * az + ax * by - ay * bx,
            aw * bw - ax * bx - ay * by - az * bz)


def qconj(q):
    return (-q[0], -q[1], -q[2], q[3])


def qaxis(axis, deg):
    h = math.radians(deg) / 2
    n = math.sqrt(sum(c * c for c in axis))
    return tuple(c / n * math.sin(h) for c in axis) + (math.cos(h),)


def rot(q, p):
    r = qmul(qmul(q, (p[0], p[1], p[2], 0.0)), qconj(q))
    return r[:3]


NAMES = ["shoulder", "elbow", "wrist"]
PARENTS = [-1, 0, 1]
BIND_POS = [(0.0, 0.0, 0.0), (1.0, 0.0, 0.0), (2.0, 0.0, 0.0)]
BIND_ROT = [qaxis((0, 0, 1), 0), qaxis((1, 0, 0), 90), qaxis((0, 1, 1), 30)]
RING_STEP, RINGS, SEGMENTS, RADIUS = 0.25, 13, 8, 0.2


def weights_at(x):
    """Two-joint blend: shoulder..elbow over [0.75, 1.25], elbow..wrist over [1.75, 2.25]."""
    if x <= 0.75:
        return [(0, 1.0)]
    if x < 1.25:
        t = (x - 0.75) / 0.5
        return [(0, 1 - t), (1, t)]
    if x <= 1.75:
        return [(1, 1.0)]
    if x < 2.25:
        t = (x - 1.75) / 0.5
        return [(1, 1 - t), (2, t)]
    return [(2, 1.0)]


def mesh_lines():
    verts = []
    for r in range(RINGS):
        x = r * RING_STEP
        for s in range(SEGMENTS):
            a = 2 * math.pi * s / SEGMENTS
            verts.append((x, RADIUS * math.cos(a), RADIUS * math.sin(a), r / (RINGS - 1), s / SEGMENTS))
    verts.append((0.0, 0.0, 0.0, 0.0, 0.5))  # cap centres
    verts.append(((RINGS - 1) * RING_STEP, 0.0, 0.0, 1.0, 0.5))
    faces = []
    for r in range(RINGS - 1):
        for s in range(SEGMENTS):
            a, b = r * SEGMENTS + s, r * SEGMENTS + (s + 1) % SEGMENTS
            faces.append([a, b, b + SEGMENTS, a + SEGMENTS])  # quads, outward winding
    c0, c1 = len(verts) - 2, len(verts) - 1
    last = (RINGS - 1) * SEGMENTS
    for s in range(SEGMENTS):
        faces.append([c0, (s + 1) % SEGMENTS, s])
        faces.append([c1, last + s, last + (s + 1) % SEGMENTS])
    lines = ["AOFF", "# three-joint test arm, see make_fixtures.py", f"{len(verts)} {len(faces)} 0"]
    for (x, y, z, u, v) in verts:
        p = (f32(x), f32(y), f32(z))
        slots = weights_at(x)
        toks = [fmt(c) for c in p]
        for k in range(4):
            if k < len(slots):
                j, w = slots[k]
                d = tuple(p[i] - BIND_POS[j][i] for i in range(3))
                local = rot(qconj(BIND_ROT[j]), d)
                toks += [str(j), fmt(w)] + [fmt(c) for c in local]
            else:
                toks += ["0", "0", "0", "0", "0"]
        toks += [fmt(u), fmt(v)]
        lines.append(" ".join(toks))
    for f in faces:
        lines.append(" ".join(str(i) for i in [len(f)] + f))
    return lines


def skeleton_lines():
    lines = ["# name parent  bind: px py pz qx qy qz qw"]
    for n, p, pos, q in zip(NAMES, PARENTS, BIND_POS, BIND_ROT):
        lines.append(" ".join([n, str(p)] + [fmt(c) for c in pos] + [fmt(c) for c in q]))
    return lines


def pose(frame):
    """Local rotations: shoulder swings about Y, elbow bends about Z; FK from the bind."""
    local = [qaxis((0, 1, 0), 3 * frame), qaxis((0, 0, 1), 10 * frame), qaxis((1, 0, 0), 0)]
    # Each joint keeps its bind offset and rotation relative to its parent.
    world_p, world_q = [], []
    for j in range(3):
        if PARENTS[j] < 0:
            world_q.append(qmul(local[j], BIND_ROT[j]))
            world_p.append(BIND_POS[j])
        else:
            pj = PARENTS[j]
            rel_q = qmul(qconj(BIND_ROT[pj]), BIND_ROT[j])
            off = rot(qconj(BIND_ROT[pj]), tuple(BIND_POS[j][i] - BIND_POS[pj][i] for i in range(3)))
            q = qmul(qmul(world_q[pj], local[j]), rel_q)
            p = tuple(world_p[pj][i] + rot(world_q[pj], off)[i] for i in range(3))
            world_q.append(q)
            world_p.append(p)
    return world_p, world_q


def animation_lines(frames):
    lines = [f"{frames} 3"]
    for f in range(frames):
        ps, qs = pose(f)
        for p, q in zip(ps, qs):
            lines.append(" ".join(fmt(c) for c in tuple(p) + tuple(q)))
    return lines


def bind_lines():
    lines = ["1 3"]
    for p, q in zip(BIND_POS, BIND_ROT):
        lines.append(" ".join(fmt(c) for c in tuple(p) + tuple(q)))
    return lines


def write(name, lines):
    with open(os.path.join(HERE, name), "w", newline="\n") as f:
        f.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    write("arm.basemesh", mesh_lines())
    write("arm.skeleton", skeleton_lines())
    write("arm_bend.animation", animation_lines(10))
    write("arm_bind.animation", bind_lines())
    # The same mesh without a .skeleton beside it: flat joints, fitted bind pose.
    write("arm_flat.basemesh", mesh_lines())
