#!/usr/bin/env python3
"""Writes every robot and object model file in models/ from one set of facts.

The Panda facts (modified DH, Gaz et al. 2019 inertias, datasheet limits) come from
DESIGN.md section 3. The URDF (controller side) and the MJCF scene (simulator side) are
generated from the same numbers so the two cannot drift apart; tests/ checks that they agree.
usage: python3 tools/gen_models.py [--out DIR]   (default: models/ beside this script)
"""
import math
import os
import sys

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "models")

# ---------------------------------------------------------------- Panda facts
MDH_A = [0, 0, 0, 0.0825, -0.0825, 0, 0.088]
MDH_D = [0.333, 0, 0.316, 0, 0.384, 0, 0]
MDH_ALPHA = [0, -math.pi / 2, math.pi / 2, math.pi / 2, -math.pi / 2, math.pi / 2, math.pi / 2]
FLANGE_D = 0.107
HAND_YAW = -math.pi / 4
TCP_Z = 0.1034          # fingertip centre beyond the flange
FINGER_BASE_Z = 0.0584  # finger joints sit this far beyond the flange
FINGER_TRAVEL = 0.04

Q_MIN = [-2.8973, -1.7628, -2.8973, -3.0718, -2.8973, -0.0175, -2.8973]
Q_MAX = [2.8973, 1.7628, 2.8973, -0.0698, 2.8973, 3.7525, 2.8973]
QD_MAX = [2.175, 2.175, 2.175, 2.175, 2.61, 2.61, 2.61]
TAU_MAX = [87, 87, 87, 87, 12, 12, 12]
# Reflected rotor inertia. MuJoCo adds it to the mass matrix diagonal; the controller's robot
# model adds the same number (RobotModel::kArmature) and a test checks they match.
ARMATURE = 0.1

LINK_MASS = [4.970684, 0.646926, 3.228604, 3.587895, 1.225946, 1.666555, 0.735522]
LINK_COM = [
    (0.003875, 0.002081, -0.04762),
    (-0.003141, -0.02872, 0.003495),
    (0.027518, 0.039252, -0.066502),
    (-0.05317, 0.104419, 0.027454),
    (-0.011953, 0.041065, -0.038437),
    (0.060149, -0.014117, -0.010517),
    (0.010517, -0.004252, 0.061597),
]
# xx yy zz xy xz yz
LINK_INERTIA = [
    (0.70337, 0.70661, 0.009117, -1.39e-4, 0.006772, 0.019169),
    (0.007962, 0.02811, 0.025995, -0.003925, 0.010254, 7.04e-4),
    (0.037242, 0.036155, 0.01083, -0.004761, -0.011396, -0.012805),
    (0.025853, 0.019552, 0.028323, 0.007796, -0.001332, 0.008641),
    (0.035549, 0.029474, 0.008627, -0.002117, -0.004037, 2.29e-4),
    (0.001964, 0.004354, 0.005433, 1.09e-4, -0.001158, 3.41e-4),
    (0.012516, 0.010027, 0.004815, -4.28e-4, -0.001196, -7.41e-4),
]
HAND_MASS = 0.73
HAND_COM = (-0.01, 0, 0.03)
HAND_INERTIA = (0.001, 0.0025, 0.0017, 0, 0, 0)
FINGER_MASS = 0.015
FINGER_INERTIA = (2.5e-6, 2.5e-6, 1e-6, 0, 0, 0)
# Finger servo: stiff position loop whose force saturates at the grip force (Franka Hand ~70 N).
FINGER_KP = 20000.0
FINGER_DAMPING = 300.0
FINGER_ARMATURE = 1.0  # models the hand's self-locking gear train: fingers do not back-drive easily
GRIP_FORCE = 70.0

# Start posture ("ready"): hand pointing down, fingers along the world y axis.
Q_READY = [0.0, -0.785398, 0.0, -2.356194, 0.0, 1.570796, 0.785398]

# Dual-arm layout: both bases on the table top, side by side, facing +x.
BASES = {"left": (0.0, 0.45, 0.0), "right": (0.0, -0.45, 0.0)}
OBJECT_START = (0.5, 0.0, 0.0)


# ---------------------------------------------------------------- small maths
def matmul(a, b):
    return [[sum(a[i][k] * b[k][j] for k in range(3)) for j in range(3)] for i in range(3)]


def rot_x(t):
    c, s = math.cos(t), math.sin(t)
    return [[1, 0, 0], [0, c, -s], [0, s, c]]


def rot_y(t):
    c, s = math.cos(t), math.sin(t)
    return [[c, 0, s], [0, 1, 0], [-s, 0, c]]


def rot_z(t):
    c, s = math.cos(t), math.sin(t)
    return [[c, -s, 0], [s, c, 0], [0, 0, 1]]


def quat_of(r):
    """Rotation matrix -> unit quaternion (w, x, y, z), w >= 0."""
    tr = r[0][0] + r[1][1] + r[2][2]
    if tr > 0:
        s = math.sqrt(tr + 1.0) * 2
        q = (0.25 * s, (r[2][1] - r[1][2]) / s, (r[0][2] - r[2][0]) / s, (r[1][0] - r[0][1]) / s)
    elif r[0][0] > r[1][1] and r[0][0] > r[2][2]:
        s = math.sqrt(1.0 + r[0][0] - r[1][1] - r[2][2]) * 2
        q = ((r[2][1] - r[1][2]) / s, 0.25 * s, (r[0][1] + r[1][0]) / s, (r[0][2] + r[2][0]) / s)
    elif r[1][1] > r[2][2]:
        s = math.sqrt(1.0 + r[1][1] - r[0][0] - r[2][2]) * 2
        q = ((r[0][2] - r[2][0]) / s, (r[0][1] + r[1][0]) / s, 0.25 * s, (r[1][2] + r[2][1]) / s)
    else:
        s = math.sqrt(1.0 + r[2][2] - r[0][0] - r[1][1]) * 2
        q = ((r[1][0] - r[0][1]) / s, (r[0][2] + r[2][0]) / s, (r[1][2] + r[2][1]) / s, 0.25 * s)
    if q[0] < 0:
        q = tuple(-v for v in q)
    return q


def f(*v):
    return " ".join("%.10g" % x for x in v)


def link_transform(i):
    """Pose of link i+1's frame in link i's frame (modified DH, joint at zero)."""
    a, d, al = MDH_A[i], MDH_D[i], MDH_ALPHA[i]
    pos = (a, -math.sin(al) * d, math.cos(al) * d)
    return pos, rot_x(al)


# ---------------------------------------------------------------- arm geometry
# Collision capsules per link, written in the world frame with the arm at q = 0 (arm straight
# up, which is how the Panda's shape is usually drawn) and converted to each link frame below.
CAPSULES_Q0 = {
    1: [((0, 0, 0.14), (0, 0, 0.29), 0.065)],
    2: [((0, 0, 0.333), (0, 0, 0.45), 0.065)],
    3: [((0, 0, 0.47), (0, 0, 0.60), 0.06), ((0, 0, 0.649), (0.0825, 0, 0.649), 0.055)],
    4: [((0.0825, 0, 0.69), (0.0825, 0, 0.78), 0.055)],
    5: [((0, 0, 0.80), (0, 0, 0.99), 0.05)],
    6: [((0, 0, 1.033), (0.088, 0, 1.033), 0.05)],
    7: [((0.088, 0, 1.0), (0.088, 0, 0.95), 0.045)],
}


def frames_q0():
    """World pose (pos, R) of link frames 1..7 at q = 0, base at the origin."""
    out = {}
    p, r = (0.0, 0.0, 0.0), [[1, 0, 0], [0, 1, 0], [0, 0, 1]]
    for i in range(7):
        lp, lr = link_transform(i)
        p = tuple(p[k] + sum(r[k][j] * lp[j] for j in range(3)) for k in range(3))
        r = matmul(r, lr)
        out[i + 1] = (p, r)
    return out


def to_local(frame, pw):
    p, r = frame
    d = [pw[k] - p[k] for k in range(3)]
    return tuple(sum(r[j][k] * d[j] for j in range(3)) for k in range(3))


# ---------------------------------------------------------------- URDF
def urdf_inertial(mass, com, inertia, indent="    "):
    xx, yy, zz, xy, xz, yz = inertia
    return (f'{indent}<inertial>\n'
            f'{indent}  <origin xyz="{f(*com)}" rpy="0 0 0"/>\n'
            f'{indent}  <mass value="{mass:.10g}"/>\n'
            f'{indent}  <inertia ixx="{xx:.10g}" iyy="{yy:.10g}" izz="{zz:.10g}" '
            f'ixy="{xy:.10g}" ixz="{xz:.10g}" iyz="{yz:.10g}"/>\n'
            f'{indent}</inertial>\n')


def write_urdf():
    s = ['<?xml version="1.0"?>\n',
         '<!-- Generated by tools/gen_models.py from DESIGN.md section 3. Do not edit. -->\n',
         '<!-- Franka Emika Panda + Franka Hand. Frames follow the modified DH convention; the\n'
         '     tool point (panda_tcp) is the fingertip centre. Armature (reflected rotor inertia,\n'
         f'     {ARMATURE} kg m^2 per joint) is not expressible in URDF: see RobotModel. -->\n',
         '<robot name="panda">\n', '  <link name="panda_link0"/>\n']
    for i in range(7):
        pos, _ = link_transform(i)
        parent = "panda_link%d" % i
        child = "panda_link%d" % (i + 1)
        s.append(f'  <joint name="panda_joint{i + 1}" type="revolute">\n'
                 f'    <parent link="{parent}"/>\n    <child link="{child}"/>\n'
                 f'    <origin xyz="{f(*pos)}" rpy="{f(MDH_ALPHA[i], 0, 0)}"/>\n'
                 f'    <axis xyz="0 0 1"/>\n'
                 f'    <limit lower="{Q_MIN[i]}" upper="{Q_MAX[i]}" velocity="{QD_MAX[i]}" effort="{TAU_MAX[i]}"/>\n'
                 f'  </joint>\n')
        s.append(f'  <link name="{child}">\n' + urdf_inertial(LINK_MASS[i], LINK_COM[i], LINK_INERTIA[i]) + '  </link>\n')
    s.append('  <joint name="panda_flange_joint" type="fixed">\n'
             '    <parent link="panda_link7"/>\n    <child link="panda_link8"/>\n'
             f'    <origin xyz="0 0 {FLANGE_D}" rpy="0 0 0"/>\n  </joint>\n'
             '  <link name="panda_link8"/>\n')
    s.append('  <joint name="panda_hand_joint" type="fixed">\n'
             '    <parent link="panda_link8"/>\n    <child link="panda_hand"/>\n'
             f'    <origin xyz="0 0 0" rpy="0 0 {HAND_YAW:.10g}"/>\n  </joint>\n')
    s.append('  <link name="panda_hand">\n' + urdf_inertial(HAND_MASS, HAND_COM, HAND_INERTIA) + '  </link>\n')
    for side, sign in (("left", 1), ("right", -1)):
        s.append(f'  <joint name="panda_finger_joint_{side}" type="prismatic">\n'
                 f'    <parent link="panda_hand"/>\n    <child link="panda_finger_{side}"/>\n'
                 f'    <origin xyz="0 0 {FINGER_BASE_Z}" rpy="0 0 0"/>\n'
                 f'    <axis xyz="0 {sign} 0"/>\n'
                 f'    <limit lower="0" upper="{FINGER_TRAVEL}" velocity="0.2" effort="{GRIP_FORCE}"/>\n'
                 f'  </joint>\n')
        s.append(f'  <link name="panda_finger_{side}">\n' +
                 urdf_inertial(FINGER_MASS, (0, sign * 0.011, 0.025), FINGER_INERTIA) + '  </link>\n')
    s.append('  <joint name="panda_tcp_joint" type="fixed">\n'
             '    <parent link="panda_hand"/>\n    <child link="panda_tcp"/>\n'
             f'    <origin xyz="0 0 {TCP_Z}" rpy="0 0 0"/>\n  </joint>\n'
             '  <link name="panda_tcp"/>\n</robot>\n')
    with open(os.path.join(ROOT, "panda.urdf"), "w") as fh:
        fh.write("".join(s))


# ---------------------------------------------------------------- MJCF arms
def mj_inertial(mass, com, inertia):
    return f'<inertial pos="{f(*com)}" mass="{mass:.10g}" fullinertia="{f(*inertia)}"/>'


def mj_arm(side):
    base = BASES[side]
    fr = frames_q0()
    p = side[0]  # name prefix l_ / r_
    out = [f'    <body name="{p}_link0" pos="{f(*base)}">\n',
           f'      <geom class="arm_{p}" type="cylinder" size="0.07 0.07" pos="0 0 0.07"/>\n']
    indent = "      "
    for i in range(7):
        pos, r = link_transform(i)
        q = quat_of(r)
        out.append(f'{indent}<body name="{p}_link{i + 1}" pos="{f(*pos)}" quat="{f(*q)}">\n')
        indent += "  "
        out.append(f'{indent}{mj_inertial(LINK_MASS[i], LINK_COM[i], LINK_INERTIA[i])}\n')
        out.append(f'{indent}<joint name="{p}_joint{i + 1}" class="arm" range="{Q_MIN[i]} {Q_MAX[i]}"/>\n')
        for a, b, rad in CAPSULES_Q0[i + 1]:
            la, lb = to_local(fr[i + 1], a), to_local(fr[i + 1], b)
            out.append(f'{indent}<geom class="arm_{p}" type="capsule" size="{rad}" fromto="{f(*la, *lb)}"/>\n')
    # Hand at the flange, rotated about z. Its origin carries the wrist F/T sensor site.
    hq = quat_of(rot_z(HAND_YAW))
    out.append(f'{indent}<body name="{p}_hand" pos="0 0 {FLANGE_D}" quat="{f(*hq)}">\n')
    indent += "  "
    out.append(f'{indent}{mj_inertial(HAND_MASS, HAND_COM, HAND_INERTIA)}\n')
    out.append(f'{indent}<site name="{p}_ft" size="0.01" rgba="1 0 0 0.3"/>\n')
    out.append(f'{indent}<site name="{p}_tcp" pos="0 0 {TCP_Z}" size="0.006" rgba="0 1 0 0.5"/>\n')
    out.append(f'{indent}<geom class="hand" type="box" size="0.025 0.1 0.027" pos="0 0 0.031"/>\n')
    for fs, sign in (("a", 1), ("b", -1)):
        out.append(f'{indent}<body name="{p}_finger_{fs}" pos="0 0 {FINGER_BASE_Z}">\n')
        ii = indent + "  "
        out.append(f'{ii}{mj_inertial(FINGER_MASS, (0, sign * 0.011, 0.025), FINGER_INERTIA)}\n')
        out.append(f'{ii}<joint name="{p}_finger_{fs}" class="finger" axis="0 {sign} 0"/>\n')
        # Finger body recessed 3 mm behind the pad so only the pad touches what is held.
        out.append(f'{ii}<geom class="hand" type="box" size="0.01 0.008 0.025" pos="0 {sign * 0.011:.4g} 0.025"/>\n')
        out.append(f'{ii}<geom name="{p}_pad_{fs}" class="pad" type="box" size="0.01 0.0015 0.01" '
                   f'pos="0 {sign * 0.0015:.4g} {TCP_Z - FINGER_BASE_Z:.4g}"/>\n')
        out.append(f'{indent}</body>\n')
    indent = indent[:-2]
    out.append(f'{indent}</body>\n')
    for i in range(7, 0, -1):
        indent = indent[:-2]
        out.append(f'{indent}</body>\n')
    out.append('    </body>\n')
    return "".join(out)


def write_dual_panda():
    s = ['<!-- Generated by tools/gen_models.py from DESIGN.md section 3. Do not edit. -->\n',
         '<!-- Two torque-controlled Panda arms with Franka Hands over a table. Included by the\n'
         '     per-object scene files. Contact bits: left arm links contype 2, conaffinity 5;\n'
         '     right arm links contype 4, conaffinity 3: links touch the table, objects, hands\n'
         '     and the other arm\'s links, but not links of their own arm (neighbouring capsules\n'
         '     overlap at the joints). Hands, pads, table and objects (contype 1, conaffinity 1)\n'
         '     touch everything. -->\n',
         '<mujoco model="dual_panda">\n',
         '  <compiler angle="radian" autolimits="true" inertiafromgeom="auto"/>\n',
         # noslip: without it a heavy pinched object creeps out of the pads (DESIGN section 1).
         # Euler: the only stiff parts (finger servo, joint damping) are stable at 1 ms, and
         # MuJoCo 2.2's implicit integrator costs ~30 us a step here.
         '  <option timestep="0.001" integrator="Euler" cone="elliptic" impratio="10"\n'
         '          noslip_iterations="20" gravity="0 0 -9.81"/>\n',
         '  <size nconmax="200" njmax="800"/>\n',
         '  <visual><global offwidth="1280" offheight="960"/></visual>\n',
         '  <default>\n',
         f'    <joint limited="true" damping="0" armature="{ARMATURE}"/>\n',
         '    <geom contype="1" conaffinity="1" condim="3" friction="0.8 0.005 0.0001" rgba="0.7 0.7 0.7 1"/>\n',
         f'    <default class="arm"><joint axis="0 0 1"/><geom rgba="0.95 0.95 0.95 1"/>\n',
         f'      <default class="arm_l"><geom contype="2" conaffinity="5"/></default>\n',
         f'      <default class="arm_r"><geom contype="4" conaffinity="3"/></default>\n',
         f'    </default>\n',
         f'    <default class="finger"><joint type="slide" range="0 {FINGER_TRAVEL}" damping="{FINGER_DAMPING}" armature="{FINGER_ARMATURE}"/></default>\n',
         '    <default class="hand"><geom rgba="0.2 0.2 0.2 1"/></default>\n',
         '    <default class="pad"><geom condim="4" friction="1 0.005 0.0001" solref="0.005 1" rgba="0.1 0.5 0.1 1"/></default>\n',
         '    <default class="object"><geom group="2" condim="3" friction="1 0.005 0.0001" rgba="0.6 0.45 0.3 1"/></default>\n',
         '  </default>\n',
         '  <worldbody>\n',
         '    <light pos="0.5 0 2.5" dir="0 0 -1" directional="true"/>\n',
         '    <geom name="floor" type="plane" size="3 3 0.1" pos="0 0 -0.75" rgba="0.3 0.3 0.35 1"/>\n',
         '    <geom name="table" type="box" size="0.7 0.9 0.375" pos="0.35 0 -0.375" rgba="0.55 0.45 0.35 1"/>\n',
         mj_arm("left"), mj_arm("right"),
         '  </worldbody>\n',
         '  <contact>\n']
    for p in ("l", "r"):
        s.append(f'    <exclude body1="{p}_finger_a" body2="{p}_finger_b"/>\n')
        s.append(f'    <exclude body1="{p}_link0" body2="{p}_link1"/>\n')
    s.append('  </contact>\n  <actuator>\n')
    for p in ("l", "r"):
        for i in range(7):
            s.append(f'    <motor name="{p}_tau{i + 1}" joint="{p}_joint{i + 1}" ctrlrange="{-TAU_MAX[i]} {TAU_MAX[i]}"/>\n')
    for p in ("l", "r"):
        for fs in ("a", "b"):
            s.append(f'    <position name="{p}_finger_{fs}" joint="{p}_finger_{fs}" kp="{FINGER_KP}" '
                     f'ctrlrange="0 {FINGER_TRAVEL}" forcerange="{-GRIP_FORCE} {GRIP_FORCE}"/>\n')
    s.append('  </actuator>\n  <sensor>\n')
    for p in ("l", "r"):
        s.append(f'    <force name="{p}_ft_force" site="{p}_ft"/>\n    <torque name="{p}_ft_torque" site="{p}_ft"/>\n')
    s.append('  </sensor>\n')
    s.append('</mujoco>\n')
    with open(os.path.join(ROOT, "dual_panda.xml"), "w") as fh:
        fh.write("".join(s))


# ---------------------------------------------------------------- objects
# Each object: primitive geoms (type, size, pos, euler xyz or None, share of the mass) in the
# object frame (origin at the centre of its footprint on the table, z up), and grasp pairs
# (tool-point pose of the left and right hand in the object frame).
# Hand orientations used by the grasps:
#   TOP_Y : pointing down, fingers closing along the object's y axis (pinch a wall normal to y);
#           the hand's x axis along +x, as at the ready posture, so no half turn of joint 7
#   TOP_X : pointing down, fingers closing along x (pinch a plate normal to x); TOP_X_R, the
#           same grasp half a turn about the hand's axis (the gripper is symmetric). With TOP_X
#           the right wrist turns +2.06 rad from the ready posture (the left's +1.08): on the
#           plan's approach faster than joint 7's 2.61 rad/s, and to 0.05 rad of its limit. The
#           laptop's and the stockpot's right hands take TOP_X_R (-1.08 rad); the monitor keeps
#           TOP_X, measured better there (docs/controller.md, "The laptop's right wrist", "The
#           stockpot's right wrist")
#   SIDE_L/SIDE_R : horizontal, pointing at the object from +y / -y, fingers closing along z
TOP_Y = rot_x(math.pi)
TOP_X = matmul(rot_x(math.pi), rot_z(math.pi / 2))
TOP_X_R = matmul(rot_x(math.pi), rot_z(-math.pi / 2))
SIDE_L = rot_x(math.pi / 2)
SIDE_R = rot_x(-math.pi / 2)


def box(sx, sy, sz, x, y, z, share, euler=None):
    return ("box", (sx / 2, sy / 2, sz / 2), (x, y, z), euler, share)


def cap(r, a, b, share):
    return ("capsule_fromto", (r,), (a, b), None, share)


def octagon_wall(radius, height, wall, z0, share):
    parts = []
    side = 2 * radius * math.tan(math.pi / 8)
    for k in range(8):
        ang = k * math.pi / 4
        parts.append(("box", (wall / 2, side / 2 + 0.001, height / 2),
                      (radius * math.cos(ang), radius * math.sin(ang), z0 + height / 2),
                      (0, 0, ang), share / 8))
    return parts


RIM = 0.012  # pad centre sits this far below the top edge it pinches

OBJECTS = {}

# Crate: open box 0.30 x 0.40 x 0.25 m, 1 cm walls; pinch the left/right walls at the rim.
# The walls stand on the bottom plate (from z = 2 mm) so only the plate touches the table:
# four contacts instead of twenty, which is most of the step time at rest.
OBJECTS["crate"] = dict(
    geoms=[box(0.30, 0.01, 0.248, 0, 0.195, 0.126, 0.22), box(0.30, 0.01, 0.248, 0, -0.195, 0.126, 0.22),
           box(0.01, 0.38, 0.248, 0.145, 0, 0.126, 0.17), box(0.01, 0.38, 0.248, -0.145, 0, 0.126, 0.17),
           box(0.28, 0.38, 0.01, 0, 0, 0.005, 0.22)],
    grasps=[((0.0, 0.195, 0.25 - RIM), TOP_Y, (0.0, -0.195, 0.25 - RIM), TOP_Y),
            ((0.06, 0.195, 0.25 - RIM), TOP_Y, (0.06, -0.195, 0.25 - RIM), TOP_Y)])

# Stockpot: octagonal pot, radius 0.15 m, 0.22 m tall, with a flat handle on each side sticking
# out along y (1 cm thick in x, 2.5 cm tall), pinched from above with the fingers closing along
# x. Each hand's weak axis (rotation about its pinch axis) is then across the line between the
# hands, which the other hand blocks: pinching along y would let the pot swing about that line.
_pot = octagon_wall(0.15, 0.22, 0.006, 0.006, 0.62) + [("cylinder", (0.15, 0.003), (0, 0, 0.003), None, 0.26)]
for _s in (1, -1):
    _pot += [box(0.01, 0.07, 0.025, 0, _s * 0.18, 0.1975, 0.06)]
OBJECTS["stockpot"] = dict(
    geoms=_pot,
    grasps=[((0.0, 0.19, 0.20), TOP_X, (0.0, -0.19, 0.20), TOP_X_R),
            ((0.0, 0.18, 0.20), TOP_X, (0.0, -0.18, 0.20), TOP_X_R)])

# Laptop: 0.22 x 0.32 x 0.02 m base, lid opened 70 degrees (leaning 20 degrees forward of
# vertical); lifted by the lid's top edge. At this angle the centre of mass sits almost under
# that edge, so the laptop hangs level: a two-hand pinch only resists turning about the line
# between the hands through its 2 cm pads (~1.4 Nm per hand at 70 N), far less than a 5 kg
# body's weight would need at a 10 cm offset.
_lid_lean = math.radians(20)
_lid_h = 0.21
_lid_dir = (math.sin(_lid_lean), math.cos(_lid_lean))  # (x, z) along the lid, hinge to top edge
_lid_c = (-0.11 + _lid_dir[0] * _lid_h / 2, 0.02 + _lid_dir[1] * _lid_h / 2)
_lid_top = (-0.11 + _lid_dir[0] * (_lid_h - RIM), 0.02 + _lid_dir[1] * (_lid_h - RIM))
_lid_rot = matmul(rot_y(_lid_lean), TOP_X)
_lid_rot_r = matmul(rot_y(_lid_lean), TOP_X_R)
OBJECTS["laptop"] = dict(
    geoms=[box(0.22, 0.32, 0.02, 0, 0, 0.01, 0.55),
           ("box", (0.004, 0.16, _lid_h / 2), (_lid_c[0], 0, _lid_c[1]), (0, _lid_lean, 0), 0.45)],
    grasps=[((_lid_top[0], 0.12, _lid_top[1]), _lid_rot, (_lid_top[0], -0.12, _lid_top[1]), _lid_rot_r),
            ((_lid_top[0], 0.14, _lid_top[1]), _lid_rot, (_lid_top[0], -0.14, _lid_top[1]), _lid_rot_r)])

# Monitor: 0.55 x 0.33 m panel, 3 cm thick, on a neck and a foot; pinched at the panel's top edge.
OBJECTS["monitor"] = dict(
    geoms=[box(0.22, 0.22, 0.015, -0.02, 0, 0.0075, 0.3), box(0.02, 0.06, 0.25, -0.025, 0, 0.14, 0.1),
           box(0.03, 0.55, 0.33, 0.0, 0, 0.285, 0.6)],
    grasps=[((0.0, 0.2, 0.45 - RIM), TOP_X, (0.0, -0.2, 0.45 - RIM), TOP_X),
            ((0.0, 0.24, 0.45 - RIM), TOP_X, (0.0, -0.24, 0.45 - RIM), TOP_X)])

# Stool: square seat (0.34 m, 3 cm thick) at 0.45 m on four splayed round legs; side grasps
# with one finger above and one below the seat edge. (A round seat was tried: MuJoCo 2.2's
# cylinder-box contacts push the pads out along the radius, 2 cm against the hand's stiffness.)
_legs = []
for _k in range(4):
    _a = math.pi / 4 + _k * math.pi / 2
    _legs.append(cap(0.015, (0.15 * math.cos(_a), 0.15 * math.sin(_a), 0.42),
                     (0.2 * math.cos(_a), 0.2 * math.sin(_a), 0.015), 0.1))
_seat = 0.17 - RIM
OBJECTS["stool"] = dict(
    geoms=[box(0.34, 0.34, 0.03, 0, 0, 0.435, 0.6)] + _legs,
    grasps=[((0.0, _seat, 0.435), SIDE_L, (0.0, -_seat, 0.435), SIDE_R),
            ((0.05, _seat, 0.435), SIDE_L, (0.05, -_seat, 0.435), SIDE_R)])

# Chair: 0.40 x 0.40 m seat at 0.45 m, four legs, 0.40 m backrest. Side grasps at the seat
# edges: pair 0 through the centre of mass (5.3 cm behind the seat's middle: the backrest pulls
# it back), pair 1 at the seat's middle. A pinch on the backrest's top edge was tried and drops the chair: its line is
# 0.4 m above and 0.15 m behind the centre of mass, far beyond what the pads can hold.
_chair = [box(0.40, 0.40, 0.03, 0, 0, 0.435, 0.4), box(0.02, 0.40, 0.40, -0.19, 0, 0.65, 0.28)]
for _x in (0.18, -0.18):
    for _y in (0.18, -0.18):
        _chair.append(cap(0.015, (_x, _y, 0.42), (_x, _y, 0.015), 0.08))  # round legs: one contact each
OBJECTS["chair"] = dict(
    geoms=_chair,
    grasps=[((-0.053, 0.2 - RIM, 0.435), SIDE_L, (-0.053, -0.2 + RIM, 0.435), SIDE_R),
            ((0.0, 0.2 - RIM, 0.435), SIDE_L, (0.0, -0.2 + RIM, 0.435), SIDE_R)])


def write_object(name, spec):
    total = sum(g[4] for g in spec["geoms"])
    s = [f'<!-- Generated by tools/gen_models.py. {name}: primitive geoms, masses for 1 kg in all\n'
         '     (the simulator scales mass and inertia to the requested mass at load). -->\n',
         '<mujoco>\n',
         f'  <body name="object" pos="{f(*OBJECT_START)}">\n',
         '    <freejoint name="object_free"/>\n',
         '    <site name="object_origin" size="0.01" rgba="0 0 1 0.5"/>\n']
    for gtype, size, pos, euler, share in spec["geoms"]:
        mass = share / total
        if gtype == "capsule_fromto":
            a, b = pos
            s.append(f'    <geom class="object" type="capsule" size="{f(*size)}" fromto="{f(*a, *b)}" mass="{mass:.10g}"/>\n')
            continue
        rot = "" if euler is None else f' euler="{f(*euler)}"'
        s.append(f'    <geom class="object" type="{gtype}" size="{f(*size)}" pos="{f(*pos)}"{rot} mass="{mass:.10g}"/>\n')
    s.append('  </body>\n</mujoco>\n')
    with open(os.path.join(ROOT, "objects", name + ".xml"), "w") as fh:
        fh.write("".join(s))
    with open(os.path.join(ROOT, "scene_" + name + ".xml"), "w") as fh:
        fh.write(f'<!-- Generated by tools/gen_models.py: both arms and the {name}. -->\n'
                 f'<mujoco model="dual_panda_{name}">\n  <include file="dual_panda.xml"/>\n'
                 f'  <worldbody>\n    <include file="objects/{name}.xml"/>\n  </worldbody>\n'
                 f'  <keyframe>\n    <key name="start" qpos="{start_qpos()}"/>\n  </keyframe>\n</mujoco>\n')


def start_qpos():
    """Arms at Q_READY with open hands, then the object's free joint at OBJECT_START."""
    arm = f(*Q_READY) + " " + f(FINGER_TRAVEL, FINGER_TRAVEL)
    return f"{arm} {arm} {f(*OBJECT_START)} 1 0 0 0"


def write_grasps():
    s = ["# Generated by tools/gen_models.py. Grasp pairs: tool-point pose of each hand in the\n",
         "# object frame (origin at the footprint centre on the table, z up).\n",
         "# object pair side x y z qw qx qy qz\n"]
    for name, spec in OBJECTS.items():
        for k, (pl, rl, pr, rr) in enumerate(spec["grasps"]):
            s.append(f"{name} {k} left {f(*pl)} {f(*quat_of(rl))}\n")
            s.append(f"{name} {k} right {f(*pr)} {f(*quat_of(rr))}\n")
    with open(os.path.join(ROOT, "grasps.txt"), "w") as fh:
        fh.write("".join(s))


def main():
    global ROOT
    if len(sys.argv) == 2 and sys.argv[1] in ("-h", "--help"):
        print(__doc__.strip())
        sys.exit(0)
    if len(sys.argv) == 3 and sys.argv[1] == "--out":
        ROOT = sys.argv[2]
    elif len(sys.argv) != 1:
        sys.exit("usage: gen_models.py [--out DIR]")
    os.makedirs(os.path.join(ROOT, "objects"), exist_ok=True)
    write_urdf()
    write_dual_panda()
    for name, spec in OBJECTS.items():
        write_object(name, spec)
    write_grasps()


if __name__ == "__main__":
    main()
