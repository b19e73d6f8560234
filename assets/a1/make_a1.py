#!/usr/bin/env python3
"""Writes assets/a1/a1.urdf and the simple visual meshes in assets/a1/meshes/ (our own geometry).

Parameters: Unitree A1, parameter set A of ../shared/a1/A1-FACTS.md §2.1-2.2 (unitree_ros
robots/a1_description/xacro/const.xacro and leg.xacro @ master, 2022-02 "reconfirm inertia
params"): hip at (+-0.1805, +-0.047, 0), thigh offset +-0.0838, thigh and calf 0.2 m, foot sphere
r 0.02; joint limits hip +-0.802851, thigh -1.047198..4.188790, calf -2.696534..-0.916298 rad;
33.5 N m and 21 rad/s on every joint. Total mass 12.78 kg.
Run: python3 assets/a1/make_a1.py  (from the source root); the output is committed.
"""
import math, os

HERE = os.path.dirname(os.path.abspath(__file__))
MESH = os.path.join(HERE, "meshes")


def write_stl(name, verts, faces):
    """Binary STL (assimp reads it ~50x faster than OBJ)."""
    import struct
    with open(os.path.join(MESH, name), "wb") as f:
        f.write(b"ptnav A1 visual mesh (assets/a1/make_a1.py), metres".ljust(80, b" "))
        f.write(struct.pack("<I", len(faces)))
        for t in faces:
            a, b, c = (verts[i] for i in t)
            u = [b[k] - a[k] for k in range(3)]
            w = [c[k] - a[k] for k in range(3)]
            n = [u[1] * w[2] - u[2] * w[1], u[2] * w[0] - u[0] * w[2], u[0] * w[1] - u[1] * w[0]]
            norm = math.sqrt(sum(x * x for x in n)) or 1.0
            f.write(struct.pack("<3f", *(x / norm for x in n)))
            for p in (a, b, c):
                f.write(struct.pack("<3f", *p))
            f.write(struct.pack("<H", 0))


def box(sx, sy, sz):
    hx, hy, hz = sx / 2, sy / 2, sz / 2
    v = [(x, y, z) for x in (-hx, hx) for y in (-hy, hy) for z in (-hz, hz)]
    # index = 4*ix + 2*iy + iz
    quads = [(0, 1, 3, 2), (4, 6, 7, 5), (0, 4, 5, 1), (2, 3, 7, 6), (0, 2, 6, 4), (1, 5, 7, 3)]
    faces = []
    for a, b, c, d in quads:
        faces += [(a, b, c), (a, c, d)]
    return v, faces


def cylinder(r, l, n=16):
    """Axis along z, centred."""
    v = []
    for z in (-l / 2, l / 2):
        for k in range(n):
            a = 2 * math.pi * k / n
            v.append((r * math.cos(a), r * math.sin(a), z))
    v += [(0, 0, -l / 2), (0, 0, l / 2)]
    faces = []
    for k in range(n):
        k2 = (k + 1) % n
        faces += [(k, k2, n + k2), (k, n + k2, n + k)]
        faces += [(2 * n, k2, k), (2 * n + 1, n + k, n + k2)]
    return v, faces


def sphere(r, n_lat=6, n_lon=10):
    v = [(0, 0, -r)]
    for i in range(1, n_lat):
        th = math.pi * i / n_lat - math.pi / 2
        for k in range(n_lon):
            a = 2 * math.pi * k / n_lon
            v.append((r * math.cos(th) * math.cos(a), r * math.cos(th) * math.sin(a), r * math.sin(th)))
    v.append((0, 0, r))
    faces = []
    top = len(v) - 1
    for k in range(n_lon):
        k2 = (k + 1) % n_lon
        faces.append((0, 1 + k2, 1 + k))
        faces.append((top, 1 + (n_lat - 2) * n_lon + k, 1 + (n_lat - 2) * n_lon + k2))
    for i in range(n_lat - 2):
        for k in range(n_lon):
            k2 = (k + 1) % n_lon
            a, b = 1 + i * n_lon + k, 1 + i * n_lon + k2
            c, d = a + n_lon, b + n_lon
            faces += [(a, b, d), (a, d, c)]
    return v, faces


def main():
    os.makedirs(MESH, exist_ok=True)
    write_stl("trunk.stl", *box(0.267, 0.194, 0.114))
    write_stl("hip.stl", *cylinder(0.046, 0.04))
    write_stl("thigh.stl", *box(0.034, 0.0245, 0.2))
    write_stl("calf.stl", *box(0.016, 0.016, 0.2))
    write_stl("foot.stl", *sphere(0.02))

    def inertial(mass, com, I):
        ixx, ixy, ixz, iyy, iyz, izz = I
        return ('    <inertial>\n      <origin xyz="%g %g %g" rpy="0 0 0"/>\n      <mass value="%g"/>\n'
                '      <inertia ixx="%g" ixy="%g" ixz="%g" iyy="%g" iyz="%g" izz="%g"/>\n    </inertial>\n'
                % (com + (mass, ixx, ixy, ixz, iyy, iyz, izz)))

    def vis_col(mesh, xyz, rpy, col_geom, color, col_xyz=None):
        cx = col_xyz if col_xyz is not None else xyz
        return ('    <visual>\n      <origin xyz="%g %g %g" rpy="%g %g %g"/>\n'
                '      <geometry><mesh filename="meshes/%s"/></geometry>\n'
                '      <material name="%s"/>\n    </visual>\n'
                '    <collision>\n      <origin xyz="%g %g %g" rpy="%g %g %g"/>\n'
                '      <geometry>%s</geometry>\n    </collision>\n'
                % (xyz + rpy + (mesh, color) + cx + rpy + (col_geom,)))

    out = ['<?xml version="1.0"?>',
           '<!-- Unitree A1 for ptnav, written by us from the published parameters (parameter set A,',
           '     ../shared/a1/A1-FACTS.md §2; see assets/a1/make_a1.py, which generates this file). -->',
           '<robot name="a1">',
           '  <material name="dark"><color rgba="0.15 0.15 0.17 1"/></material>',
           '  <material name="silver"><color rgba="0.7 0.7 0.72 1"/></material>',
           '  <material name="black"><color rgba="0.05 0.05 0.05 1"/></material>',
           '  <link name="trunk">',
           inertial(6.0, (0.0, 0.0041, -0.0005),
                    (0.0158533, -0.0000366, -0.0000611, 0.0377999, -0.0000275, 0.0456542)).rstrip('\n'),
           vis_col("trunk.stl", (0, 0, 0), (0, 0, 0), '<box size="0.267 0.194 0.114"/>', "silver").rstrip('\n'),
           '  </link>']
    legs = [("FR", 1, -1), ("FL", 1, 1), ("RR", -1, -1), ("RL", -1, 1)]
    for name, fh, mi in legs:
        hx, hy = 0.1805 * fh, 0.047 * mi
        hip_I = (0.000402747, -0.000008709 * mi * fh, -0.000000297 * fh, 0.000691123, -0.000000545 * mi, 0.000487919)
        thigh_I = (0.005251806, -0.000002168 * mi, 0.000346889, 0.005000475, -0.000028174 * mi, 0.001110200)
        calf_I = (0.002344758, 0.0, -0.000141275, 0.002360755, 0.0, 0.000031158)
        out += [
            '  <joint name="%s_hip_joint" type="revolute">' % name,
            '    <origin xyz="%g %g 0" rpy="0 0 0"/>' % (hx, hy),
            '    <parent link="trunk"/>\n    <child link="%s_hip"/>' % name,
            '    <axis xyz="1 0 0"/>',
            '    <limit lower="-0.802851" upper="0.802851" effort="33.5" velocity="21"/>',
            '  </joint>',
            '  <link name="%s_hip">' % name,
            inertial(0.595, (-0.003875 * fh, 0.001622 * mi, 0.000042), hip_I).rstrip('\n'),
            vis_col("hip.stl", (0, 0, 0), (math.pi / 2, 0, 0), '<cylinder radius="0.046" length="0.04"/>', "dark").rstrip('\n'),
            '  </link>',
            '  <joint name="%s_thigh_joint" type="revolute">' % name,
            '    <origin xyz="0 %g 0" rpy="0 0 0"/>' % (0.0838 * mi),
            '    <parent link="%s_hip"/>\n    <child link="%s_thigh"/>' % (name, name),
            '    <axis xyz="0 1 0"/>',
            '    <limit lower="-1.047198" upper="4.188790" effort="33.5" velocity="21"/>',
            '  </joint>',
            '  <link name="%s_thigh">' % name,
            inertial(0.888, (-0.003574, -0.019529 * mi, -0.030323), thigh_I).rstrip('\n'),
            vis_col("thigh.stl", (0, 0, -0.1), (0, 0, 0), '<box size="0.034 0.0245 0.2"/>', "dark").rstrip('\n'),
            '  </link>',
            '  <joint name="%s_calf_joint" type="revolute">' % name,
            '    <origin xyz="0 0 -0.2" rpy="0 0 0"/>',
            '    <parent link="%s_thigh"/>\n    <child link="%s_calf"/>' % (name, name),
            '    <axis xyz="0 1 0"/>',
            '    <limit lower="-2.696534" upper="-0.916298" effort="33.5" velocity="21"/>',
            '  </joint>',
            '  <link name="%s_calf">' % name,
            inertial(0.151, (0.007105, -0.000239, -0.096933), calf_I).rstrip('\n'),
            # the collision box stops 4 cm short of the foot so that only the foot sphere meets the ground
            vis_col("calf.stl", (0, 0, -0.1), (0, 0, 0), '<box size="0.016 0.016 0.16"/>', "black",
                    col_xyz=(0, 0, -0.08)).rstrip('\n'),
            '  </link>',
            '  <joint name="%s_foot_fixed" type="fixed">' % name,
            '    <origin xyz="0 0 -0.2" rpy="0 0 0"/>',
            '    <parent link="%s_calf"/>\n    <child link="%s_foot"/>' % (name, name),
            '  </joint>',
            '  <link name="%s_foot">' % name,
            inertial(0.06, (0.0, 0.0, 0.0), (9.6e-6, 0, 0, 9.6e-6, 0, 9.6e-6)).rstrip('\n'),
            vis_col("foot.stl", (0, 0, 0), (0, 0, 0), '<sphere radius="0.02"/>', "black").rstrip('\n'),
            '  </link>',
        ]
    out.append('</robot>')
    with open(os.path.join(HERE, "a1.urdf"), "w") as f:
        f.write("\n".join(out) + "\n")


if __name__ == "__main__":
    main()
