#!/usr/bin/env python3
"""Writes assets/robots/ur10.urdf and assets/robots/robotiq_3f.urdf from the published numbers.

Run from anywhere: python3 assets/robots/generate_urdfs.py. Plain Python (no numpy). Every number
used here is listed in assets/robots/README.md with where it came from. The URDF joint origins are
built so that walking the URDF reproduces the UR10's standard DH forward kinematics exactly:
link frame L_i = DH frame (i-1) rotated by q_i about its z, and the origin of joint i+1 in L_i is
Tz(d_i) Tx(a_i) Rx(alpha_i).
"""
import math
import os

HERE = os.path.dirname(os.path.abspath(__file__))

# ---------------------------------------------------------------- UR10 (CB3) published numbers
D = [0.1273, 0.0, 0.0, 0.163941, 0.1157, 0.0922]
A = [0.0, -0.612, -0.5723, 0.0, 0.0, 0.0]
ALPHA = [math.pi / 2, 0.0, 0.0, math.pi / 2, -math.pi / 2, 0.0]
JOINTS = [  # name, limit (rad), velocity (rad/s), effort (N m)
    ("shoulder_pan_joint", 2 * math.pi, math.radians(120), 330.0),
    ("shoulder_lift_joint", 2 * math.pi, math.radians(120), 330.0),
    ("elbow_joint", math.pi, math.radians(180), 150.0),
    ("wrist_1_joint", 2 * math.pi, math.radians(180), 56.0),
    ("wrist_2_joint", 2 * math.pi, math.radians(180), 56.0),
    ("wrist_3_joint", 2 * math.pi, math.radians(180), 56.0),
]
LINKS = ["shoulder_link", "upper_arm_link", "forearm_link", "wrist_1_link", "wrist_2_link",
         "wrist_3_link"]
# mass (kg), centre of mass in DH frame i (UR's "parameters for calculations of kinematics and
# dynamics"), inertia cylinder radius (m) and length (m), cylinder axis in the URDF link frame.
MASS = [7.1, 12.7, 4.27, 2.0, 2.0, 0.365]
COM_DH = [(0.021, 0.0, 0.027), (0.38, 0.0, 0.158), (0.24, 0.0, 0.068), (0.0, 0.007, 0.018),
          (0.0, 0.007, 0.018), (0.0, 0.0, -0.026)]
INERTIA_R = [0.075, 0.075, 0.075, 0.075, 0.075, 0.045]
INERTIA_L = [0.1273, 0.612, 0.5723, 0.1157, 0.0922, 0.0922]
INERTIA_AXIS = ["z", "x", "x", "z", "z", "z"]
BASE_MASS = 4.0

# ---------------------------------------------------------------- small linear algebra


def matmul(a, b):
    return [[sum(a[i][k] * b[k][j] for k in range(3)) for j in range(3)] for i in range(3)]


def matvec(a, v):
    return tuple(sum(a[i][k] * v[k] for k in range(3)) for i in range(3))


def rx(t):
    c, s = math.cos(t), math.sin(t)
    return [[1, 0, 0], [0, c, -s], [0, s, c]]


def rpy_of(R):
    """roll, pitch, yaw with R = Rz(yaw) Ry(pitch) Rx(roll) (URDF's convention)."""
    pitch = math.asin(max(-1.0, min(1.0, -R[2][0])))
    if abs(math.cos(pitch)) > 1e-9:
        roll = math.atan2(R[2][1], R[2][2])
        yaw = math.atan2(R[1][0], R[0][0])
    else:
        roll = 0.0
        yaw = math.atan2(-R[0][1], R[1][1])
    return roll, pitch, yaw


def f(x):
    """Shortest text that reads back as the same double; -0 printed as 0."""
    if abs(x) < 1e-15:
        return "0"
    return repr(float(x))


def origin(xyz, rpy=(0.0, 0.0, 0.0)):
    return '<origin xyz="%s %s %s" rpy="%s %s %s"/>' % tuple(f(v) for v in (*xyz, *rpy))


def cylinder_inertia(m, r, L, axis):
    ia = m * r * r / 2.0
    ip = m * (3 * r * r + L * L) / 12.0
    d = {"x": (ia, ip, ip), "y": (ip, ia, ip), "z": (ip, ip, ia)}[axis]
    return d


def box_inertia(m, s):
    x, y, z = s
    return (m * (y * y + z * z) / 12.0, m * (x * x + z * z) / 12.0, m * (x * x + y * y) / 12.0)


def inertial(m, com, diag, indent="    "):
    return (f'{indent}<inertial>\n{indent}  {origin(com)}\n{indent}  <mass value="{f(m)}"/>\n'
            f'{indent}  <inertia ixx="{f(diag[0])}" ixy="0" ixz="0" iyy="{f(diag[1])}" iyz="0" '
            f'izz="{f(diag[2])}"/>\n{indent}</inertial>\n')


def shape_xml(kind, dims, xyz, rpy, indent="    "):
    if kind == "cyl":
        g = f'<cylinder radius="{f(dims[0])}" length="{f(dims[1])}"/>'
    else:
        g = '<box size="%s %s %s"/>' % tuple(f(v) for v in dims)
    out = ""
    for tag in ("visual", "collision"):
        out += (f"{indent}<{tag}>\n{indent}  {origin(xyz, rpy)}\n{indent}  <geometry>{g}</geometry>\n"
                f"{indent}</{tag}>\n")
    return out


def cyl_z(r, z0, z1, x=0.0, y=0.0):
    return ("cyl", (r, z1 - z0), (x, y, (z0 + z1) / 2), (0, 0, 0))


def cyl_x(r, x0, x1, z=0.0, y=0.0):
    return ("cyl", (r, x1 - x0), ((x0 + x1) / 2, y, z), (0, math.pi / 2, 0))


# Our own geometry for the arm, in each URDF link frame (metres). Sized like the real UR10:
# base 190 mm across, shoulder and elbow housings 150 mm / 120 mm across, upper-arm tube 120 mm,
# forearm tube and wrists 90 mm. The tubes sit at the offsets along the joint axes that the
# centres of mass imply (upper arm 0.176 m, forearm 0.049 m; they sum with the wrist 1 offset to
# d4 = 0.163941 m).
d4, d5, d6 = D[3], D[4], D[5]
a2, a3 = A[1], A[2]
GEOM = {
    "base_link": [cyl_z(0.095, 0.0, 0.038), cyl_z(0.075, 0.038, 0.086)],
    "shoulder_link": [cyl_z(0.075, 0.086, 0.2)],
    "upper_arm_link": [cyl_z(0.075, 0.095, 0.255), cyl_x(0.06, a2 + 0.06, -0.07, z=0.176),
                       cyl_z(0.06, 0.11, 0.236, x=a2)],
    "forearm_link": [cyl_z(0.06, -0.01, 0.11), cyl_x(0.045, a3 + 0.045, -0.06, z=0.049),
                     cyl_z(0.045, 0.005, 0.105, x=a3)],
    "wrist_1_link": [cyl_z(0.045, d4 - 0.06, d4 + 0.045)],
    "wrist_2_link": [cyl_z(0.045, 0.01, d5 + 0.045)],
    "wrist_3_link": [cyl_z(0.045, 0.046, d6 - 0.002)],
    "flange": [cyl_z(0.0315, -0.002, 0.0)],
}


def write_ur10():
    out = ['<?xml version="1.0"?>\n',
           '<!-- UR10 (CB3) written by kittwin from the published DH table, limits, masses and\n'
           '     centres of mass; geometry our own. Generated by generate_urdfs.py: do not edit.\n'
           '     Frames: base_link = DH frame 0 (z up, on the mount); link i = DH frame i-1\n'
           '     rotated by q_i; flange = DH frame 6 (z out of the flange, as UR defines it). -->\n',
           '<robot name="ur10">\n']

    def link(name, m, com, diag):
        s = f'  <link name="{name}">\n'
        if m > 0:
            s += inertial(m, com, diag)
        for kind, dims, xyz, rpy in GEOM.get(name, []):
            s += shape_xml(kind, dims, xyz, rpy)
        s += "  </link>\n"
        return s

    # base: a solid cylinder r 0.075 m, 0.086 m tall (our estimate), mass about 4.0 kg
    out.append(link("base_link", BASE_MASS, (0, 0, 0.043),
                    cylinder_inertia(BASE_MASS, 0.075, 0.086, "z")))
    parent = "base_link"
    prev_origin = ((0.0, 0.0, 0.0), (0.0, 0.0, 0.0))
    for i in range(6):
        # centre of mass: DH frame i is L_i * T(a_i, 0, d_i) * Rx(alpha_i)
        c = matvec(rx(ALPHA[i]), COM_DH[i])
        com = (A[i] + c[0], c[1], D[i] + c[2])
        diag = cylinder_inertia(MASS[i], INERTIA_R[i], INERTIA_L[i], INERTIA_AXIS[i])
        out.append(link(LINKS[i], MASS[i], com, diag))
        name, lim, vel, eff = JOINTS[i]
        out.append(f'  <joint name="{name}" type="revolute">\n'
                   f'    <parent link="{parent}"/>\n    <child link="{LINKS[i]}"/>\n'
                   f'    {origin(*prev_origin)}\n    <axis xyz="0 0 1"/>\n'
                   f'    <limit lower="{f(-lim)}" upper="{f(lim)}" effort="{f(eff)}" '
                   f'velocity="{f(vel)}"/>\n    <dynamics damping="0" friction="0"/>\n'
                   f'  </joint>\n')
        parent = LINKS[i]
        prev_origin = ((A[i], 0.0, D[i]), (ALPHA[i], 0.0, 0.0))
    out.append(link("flange", 0.0, None, None))
    out.append(f'  <joint name="flange_fixed_joint" type="fixed">\n'
               f'    <parent link="{parent}"/>\n    <child link="flange"/>\n'
               f'    {origin(*prev_origin)}\n  </joint>\n')
    out.append("</robot>\n")
    with open(os.path.join(HERE, "ur10.urdf"), "w") as fh:
        fh.write("".join(out))


# ---------------------------------------------------------------- Robotiq 3-finger
PALM_MASS = 1.3
PALM_BOX = (0.15, 0.10, 0.10)   # x (finger A <-> fingers B, C), y (approach), z (B <-> C)
PALM_BOX_Y = -0.01              # centre of the palm box along the palm's y (top face at 0.04)
PALM_Z_IN_FLANGE = 0.07         # palm origin along the flange z: 0.01 coupling + 0.06 (box)
TOOL_Y = 0.0875                 # tool point out of the palm, along the palm's y
FINGER_BASE = {"A": (0.0455, 0.0214, 0.0), "B": (-0.0455, 0.0214, 0.036),
               "C": (-0.0455, 0.0214, -0.036)}
SCISSOR = (-0.1784, 0.192)
PROXIMAL = (0.0495, 1.2218)
MIDDLE = (0.0, 1.5708)
DISTAL = (-1.2217, -0.0523)
LINK_MASS = (0.05, 0.15, 0.15, 0.05)
KNUCKLE = 0.020                 # link_0: scissor axis to proximal axis (our estimate)
PROX_LEN, PROX_OFF, PROX_BEND = 0.050, -0.028, -0.52
MID_LEN = 0.039
# The distal joint's zero pose bends the tip back by the proximal bend, so that at p = 0 the distal
# pad is parallel to the proximal link (vertical). With the data sheet's counter-rotating distal
# (-(70/140) deg x p against the proximal's (70/148) deg x p) the pad then stays within 4 deg of
# vertical up to p = 140 and meets a part's side face flat, not its top edge (our choice).
DIST_BEND = -PROX_BEND
DIST_LEN = 0.033                # our estimate
FINGER_W = 0.030                # finger width along the finger's z (our estimate)
FINGER_T = 0.018                # phalanx thickness along the finger's y (our estimate)
CAMERA_XYZ = (0.0, 0.095, 0.035)  # X_FC translation (CONTRACTS.md), identity rotation
CAMERA_BOX = (0.18, 0.025, 0.035)  # Carmine body: width (C x), height (C y), depth (C z)
CAMERA_MASS = 0.2               # unverified estimate


def write_gripper():
    out = ['<?xml version="1.0"?>\n',
           '<!-- Robotiq 3-finger adaptive gripper and the Carmine 1.09 on the wrist, written by\n'
           '     kittwin from the data sheet; geometry our own. Generated by generate_urdfs.py:\n'
           '     do not edit. Root link gripper_base coincides with the UR10 flange frame F (z out of\n'
           '     the flange). palm: y along the approach (= F z), x towards finger A.\n'
           '     Finger frames: x along the phalanx, y towards the palm centre (closing), z = x cross y;\n'
           '     positive joint angles close. tool_point: X_FT = (0, 0, 0.1575) m, identity.\n'
           '     camera: X_FC = (0, 0.095, 0.035) m, identity (OpenCV axes: z forward). -->\n',
           '<robot name="robotiq_3f">\n',
           '  <link name="gripper_base"/>\n']

    def fixed(name, parent, child, xyz, rpy):
        return (f'  <joint name="{name}" type="fixed">\n    <parent link="{parent}"/>\n'
                f'    <child link="{child}"/>\n    {origin(xyz, rpy)}\n  </joint>\n')

    def revolute(name, parent, child, xyz, rpy, axis, lim, effort, vel):
        return (f'  <joint name="{name}" type="revolute">\n    <parent link="{parent}"/>\n'
                f'    <child link="{child}"/>\n    {origin(xyz, rpy)}\n'
                '    <axis xyz="%s %s %s"/>\n' % tuple(f(v) for v in axis) +
                f'    <limit lower="{f(lim[0])}" upper="{f(lim[1])}" effort="{f(effort)}" '
                f'velocity="{f(vel)}"/>\n  </joint>\n')

    def box_link(name, m, size, centre):
        return (f'  <link name="{name}">\n' + inertial(m, centre, box_inertia(m, size)) +
                shape_xml("box", size, centre, (0, 0, 0)) + '  </link>\n')

    # palm
    out.append(box_link("palm", PALM_MASS, PALM_BOX, (0.0, PALM_BOX_Y, 0.0)))
    out.append(fixed("palm_joint", "gripper_base", "palm", (0, 0, PALM_Z_IN_FLANGE),
                     (math.pi / 2, 0, 0)))
    # tool point: TOOL_Y out of the palm, axes as the flange's (palm = F Rx(pi/2))
    out.append('  <link name="tool_point"/>\n')
    out.append(fixed("tool_point_joint", "palm", "tool_point", (0, TOOL_Y, 0), (-math.pi / 2, 0, 0)))
    # camera (Carmine body centred behind its optical centre so the front face is at C)
    out.append(box_link("camera_body", CAMERA_MASS, CAMERA_BOX, (0, 0, -CAMERA_BOX[2] / 2)))
    out.append(fixed("camera_joint", "gripper_base", "camera_body", CAMERA_XYZ, (0, 0, 0)))
    out.append('  <link name="camera"/>\n')
    out.append(fixed("camera_optical_joint", "camera_body", "camera", (0, 0, 0), (0, 0, 0)))

    # fingers: finger frame x = palm +y (out), y = towards the palm centre along palm x
    for fname in ("A", "B", "C"):
        base = FINGER_BASE[fname]
        if fname == "A":  # x=(0,1,0), y=(-1,0,0), z=(0,0,1)
            R = [[0, -1, 0], [1, 0, 0], [0, 0, 1]]
        else:             # x=(0,1,0), y=(1,0,0), z=(0,0,-1)
            R = [[0, 1, 0], [1, 0, 0], [0, 0, -1]]
        rpy = rpy_of(R)
        l0, l1, l2, l3 = (f"finger_{fname.lower()}_link_{k}" for k in range(4))
        out.append(box_link(l0, LINK_MASS[0], (KNUCKLE, FINGER_T, FINGER_W), (KNUCKLE / 2, 0, 0)))
        if fname == "A":
            out.append(fixed("palm_finger_a_joint", "palm", l0, base, rpy))
        else:
            # positive scissor angle turns B and C towards each other (pinch): B about its +x,
            # C about its -x (C's finger z is the palm's -z, so the same sense as B in space)
            axis = (1, 0, 0) if fname == "B" else (-1, 0, 0)
            out.append(revolute(f"palm_finger_{fname.lower()}_joint", "palm", l0, base, rpy, axis,
                                SCISSOR, 10.0, 1.0))
        # phalanges: boxes from just past the joint to the next joint
        out.append(box_link(l1, LINK_MASS[1], (PROX_LEN - 0.004, FINGER_T, FINGER_W),
                            (0.002 + (PROX_LEN - 0.004) / 2, 0, 0)))
        out.append(revolute(f"finger_{fname.lower()}_joint_1", l0, l1, (KNUCKLE, 0, 0), (0, 0, 0),
                            (0, 0, 1), PROXIMAL, 20.0, 2.0))
        out.append(box_link(l2, LINK_MASS[2], (MID_LEN - 0.004, FINGER_T, FINGER_W),
                            (0.002 + (MID_LEN - 0.004) / 2, 0, 0)))
        out.append(revolute(f"finger_{fname.lower()}_joint_2", l1, l2, (PROX_LEN, PROX_OFF, 0),
                            (0, 0, PROX_BEND), (0, 0, 1), MIDDLE, 20.0, 2.0))
        out.append(box_link(l3, LINK_MASS[3], (DIST_LEN - 0.002, FINGER_T, FINGER_W),
                            (0.002 + (DIST_LEN - 0.002) / 2, 0, 0)))
        out.append(revolute(f"finger_{fname.lower()}_joint_3", l2, l3, (MID_LEN, 0, 0),
                            (0, 0, DIST_BEND), (0, 0, 1), DISTAL, 20.0, 2.0))
    out.append("</robot>\n")
    with open(os.path.join(HERE, "robotiq_3f.urdf"), "w") as fh:
        fh.write("".join(out))


if __name__ == "__main__":
    write_ur10()
    write_gripper()
