#!/usr/bin/env python3
"""Writes the mapping benchmark rigs (*.rig) of this folder.

Each rig is one naming/structure convention written from public knowledge of it (joint names, hierarchy,
typical proportions, rest pose, which bones deform). Run it from anywhere: it writes next to itself.
The .rig files are committed; the test and the benchmark only read them.

.rig format (UTF-8, one record per line, '#' starts a comment line):
    convention <free text>
    heldout yes             (optional: a held-out rig, reported apart by the benchmark)
    weights yes|no          (no: the rig has no skinned mesh, like a BVH import)
    bone<TAB>name<TAB>parent or -<TAB>tx ty tz<TAB>ground-truth type or -<TAB>w|u
The ground-truth type is one of the 55 (the 21 seed types, or a second-tier bone: finger phalanges, eyes, jaw).
Translations are relative to the parent (rest pose, identity rotations, file units). 'w' bones carry skin
weights, 'u' bones do not; 'wN' bones carry a weight of N (a phalanx carries 1: a fingertip that deforms a little
is w0.02). Bones are listed parents first; the listed order is the skin's joints order.
"""

import math
import os

HERE = os.path.dirname(os.path.abspath(__file__))


class Rig:
    def __init__(self, key, convention, height=1.8, pose="T", orient="yup+z", weights=True, jitter=0.0):
        self.key, self.convention, self.h, self.pose = key, convention, height, pose
        self.orient, self.weights, self.jitter = orient, weights, jitter
        self.bones = []  # name, parent, world (canonical: Y up, +Z forward, +X = character's left), type, w
        self.pos = {}

    def add(self, name, parent, p, gt="-", w=True):
        assert name not in self.pos, name
        assert parent is None or parent in self.pos, (name, parent)
        self.bones.append((name, parent, p, gt, w))
        self.pos[name] = p
        return name

    # ---- canonical landmarks, as fractions of the height -------------------------------------------------
    def v(self, x, y, z):
        s = 1.0 + self.jitter
        return (x * self.h * s, self.ymap(y) * self.h, z * self.h)

    def ymap(self, y):
        return y

    def arm_dir(self):
        a = math.radians({"T": 0, "A": 40, "D": 75}[self.pose])
        return math.cos(a), -math.sin(a)

    def arm_point(self, side, along):
        """A point on the arm, `along` (fraction of height) from the shoulder socket."""
        dx, dy = self.arm_dir()
        sx, sy = 0.11 + along * dx, 0.815 + along * dy
        return self.v(side * sx, sy, -0.01)

    def leg_point(self, side, name):
        spread = 0.0 if self.pose == "T" else 0.012
        table = {"socket": (0.09, 0.50, 0.0), "knee": (0.095 + spread, 0.28, 0.012), "ankle": (0.10 + 2 * spread, 0.045, -0.01),
                 "ball": (0.105 + 2 * spread, 0.012, 0.10), "toe_end": (0.105 + 2 * spread, 0.010, 0.15),
                 "heel": (0.10 + 2 * spread, 0.0, -0.04)}
        x, y, z = table[name]
        return self.v(side * x, y, z)

    def lerp(self, a, b, t):
        return tuple(a[i] + (b[i] - a[i]) * t for i in range(3))

    # ---- reusable parts ---------------------------------------------------------------------------------
    def fingers(self, side, parent, name, fingers=("thumb", "index", "middle", "ring", "pinky"), count=3,
                metacarpal=None, nub=False, w=True, truth=None, palm=0.04, nub_weight=None):
        """name(finger, k) -> bone name; k = 0 for a metacarpal, 1..count phalanges, count+1 the nub.
        truth(finger, k) -> second-tier type or "-", when the last three phalanges are not the humanoid ones.
        palm: how far from the wrist the fingers other than the thumb start (fraction of the height).
        nub_weight: the nub deforms a little (this weight) instead of nothing."""
        wrist = self.pos[parent]
        dx, dy = self.arm_dir()
        spread = {"thumb": 0.035, "index": 0.02, "middle": 0.005, "ring": -0.01, "pinky": -0.024}
        for f in fingers:
            at = parent
            base_along = palm if f != "thumb" else 0.015
            z = spread[f] * self.h
            if metacarpal and f != "thumb":
                at = self.add(metacarpal(f), at, (wrist[0] + side * 0.012 * self.h * dx, wrist[1] + 0.012 * self.h * dy,
                                                   wrist[2] + z * 0.5), "-", w)
            for k in range(1, count + 2 if nub else count + 1):
                along = base_along + 0.022 * (k - 1)
                p = (wrist[0] + side * along * self.h * dx, wrist[1] + along * self.h * dy, wrist[2] + z)
                gt = truth(f, k) if truth else finger_truth(f, k, count, side)
                weight = w and k <= count
                if w and k > count and nub_weight is not None:
                    weight = nub_weight
                at = self.add(name(f, k), at, p, gt, weight)

    def write(self):
        path = os.path.join(HERE, self.key + ".rig")
        self.bones = [(n, pa, p, FACE_TRUTH.get((self.key, n), gt), w) for n, pa, p, gt, w in self.bones]
        with open(path, "w", encoding="utf-8") as out:
            out.write("# Generated by generate_rigs.py: %s\n" % self.convention)
            out.write("convention %s\n" % self.convention)
            out.write("weights %s\n" % ("yes" if self.weights else "no"))
            for name, parent, p, gt, w in self.bones:
                world = orient(p, self.orient)
                base = orient(self.pos[parent], self.orient) if parent else (0.0, 0.0, 0.0)
                t = tuple(world[i] - base[i] for i in range(3))
                flag = ("w%g" % w) if isinstance(w, float) else ("w" if w else "u")
                out.write("bone\t%s\t%s\t%.5f %.5f %.5f\t%s\t%s\n" % (name, parent or "-", t[0], t[1], t[2], gt, flag))


def finger_truth(finger, k, count, side):
    """Second-tier truth of phalanx k (1-based) of a finger with `count` phalanges: the last three are the
    humanoid bones (VRM 1.0: thumb metacarpal/proximal/distal, other fingers proximal/intermediate/distal)."""
    first = count - 3 + 1
    if count < 3 or k < first or k > count:
        return "-"
    segments = ("metacarpal", "proximal", "distal") if finger == "thumb" else ("proximal", "intermediate", "distal")
    return "%s-%s-%s" % ("little" if finger == "pinky" else finger, segments[k - first], "left" if side > 0 else "right")


# Eyes and jaw of the rigs that have them (deforming bones under the head; unweighted controllers excluded).
FACE_TRUTH = {
    ("arkit_body", "jaw_joint"): "jaw", ("arkit_body", "left_eye_joint"): "eye-left",
    ("arkit_body", "right_eye_joint"): "eye-right",
    ("autorig_pro", "jawbone.x"): "jaw",
    ("azure_kinect", "EYE_LEFT"): "eye-left", ("azure_kinect", "EYE_RIGHT"): "eye-right",
    ("cc4", "CC_Base_JawRoot"): "jaw", ("cc4", "CC_Base_L_Eye"): "eye-left", ("cc4", "CC_Base_R_Eye"): "eye-right",
    ("daz_genesis8", "lEye"): "eye-left", ("daz_genesis8", "rEye"): "eye-right", ("daz_genesis8", "lowerJaw"): "jaw",
    ("daz_genesis9", "l_eye"): "eye-left", ("daz_genesis9", "r_eye"): "eye-right", ("daz_genesis9", "lowerjaw"): "jaw",
    ("godot", "LeftEye"): "eye-left", ("godot", "RightEye"): "eye-right", ("godot", "Jaw"): "jaw",
    ("makehuman", "jaw"): "jaw", ("makehuman", "eye.L"): "eye-left", ("makehuman", "eye.R"): "eye-right",
    ("metahuman_body", "FACIAL_C_Jaw"): "jaw", ("metahuman_body", "FACIAL_L_Eye"): "eye-left",
    ("metahuman_body", "FACIAL_R_Eye"): "eye-right",
    ("mmd", "左目"): "eye-left", ("mmd", "右目"): "eye-right",
    ("chinese_names", "左眼"): "eye-left", ("chinese_names", "右眼"): "eye-right",
    ("spanish_names", "mandibula"): "jaw", ("spanish_names", "ojo_izq"): "eye-left",
    ("spanish_names", "ojo_der"): "eye-right",
    ("metarig_chibi", "eye.L"): "eye-left", ("metarig_chibi", "eye.R"): "eye-right",
    ("second_life_bento", "mEyeLeft"): "eye-left", ("second_life_bento", "mEyeRight"): "eye-right",
    ("unity_starter", "Jaw"): "jaw", ("unity_starter", "Left_Eye"): "eye-left",
    ("unity_starter", "Right_Eye"): "eye-right",
    ("vroid", "J_Adj_L_FaceEye"): "eye-left", ("vroid", "J_Adj_R_FaceEye"): "eye-right",
}


def orient(p, how):
    x, y, z = p
    return {"yup+z": (x, y, z), "yup-z": (-x, y, -z), "zup-y": (x, -z, y), "zup+y": (-x, z, y)}[how]


SIDES = ((1, "L", "left"), (-1, "R", "right"))


def spine_points(r, n, top=0.745, bottom=0.56):
    return [r.v(0, bottom + (top - bottom) * i / max(n - 1, 1), -0.005) for i in range(n)]


def neck_points(r, n):
    return [r.v(0, 0.835 + 0.03 * i / max(n, 1), 0.0) for i in range(n)]


# ---- conventions ------------------------------------------------------------------------------------------

def mixamo(key="mixamo", convention="Mixamo (mixamorig: namespace, nubs, 4-joint fingers)", p="mixamorig:",
           height=1.8, pose="T", eyes=False, palm=0.04, nub_weight=None):
    """Mixamo's skeleton; Ready Player Me exports the same names without the namespace (see ready_player_me)."""
    r = Rig(key, convention, height, pose, "yup+z")
    r.add(p + "Hips", None, r.v(0, 0.53, 0), "hips")
    sp = spine_points(r, 3)
    r.add(p + "Spine", p + "Hips", sp[0], "spine")
    r.add(p + "Spine1", p + "Spine", sp[1])
    r.add(p + "Spine2", p + "Spine1", sp[2], "chest")
    r.add(p + "Neck", p + "Spine2", neck_points(r, 1)[0], "neck")
    r.add(p + "Head", p + "Neck", r.v(0, 0.9, 0.01), "head")
    r.add(p + "HeadTop_End", p + "Head", r.v(0, 1.0, 0.01), "-", False)
    for s, L, side in SIDES:
        S = "Left" if s > 0 else "Right"
        if eyes:
            r.add(p + S + "Eye", p + "Head", r.v(s * 0.03, 0.93, 0.06), "eye-" + side)
        r.add(p + S + "Shoulder", p + "Spine2", r.v(s * 0.025, 0.8, 0.0), "shoulder-" + side)
        r.add(p + S + "Arm", p + S + "Shoulder", r.arm_point(s, 0), "upper-arm-" + side)
        r.add(p + S + "ForeArm", p + S + "Arm", r.arm_point(s, 0.165), "forearm-" + side)
        r.add(p + S + "Hand", p + S + "ForeArm", r.arm_point(s, 0.315), "hand-" + side)
        r.fingers(s, p + S + "Hand", lambda f, k: "%s%sHand%s%d" % (p, S, f.capitalize(), k), nub=True, palm=palm,
                  nub_weight=nub_weight)
        r.add(p + S + "UpLeg", p + "Hips", r.leg_point(s, "socket"), "thigh-" + side)
        r.add(p + S + "Leg", p + S + "UpLeg", r.leg_point(s, "knee"), "shin-" + side)
        r.add(p + S + "Foot", p + S + "Leg", r.leg_point(s, "ankle"), "foot-" + side)
        r.add(p + S + "ToeBase", p + S + "Foot", r.leg_point(s, "ball"), "toe-" + side)
        r.add(p + S + "Toe_End", p + S + "ToeBase", r.leg_point(s, "toe_end"), "-", False)
    return r


def ready_player_me():
    # Mixamo's names without the namespace, eyes, long palms (the knuckles 0.6 of a forearm from the wrist, as on
    # Soldier) and four-bone digits whose tips carry a little weight: the tip is no phalanx.
    return mixamo("ready_player_me", "Ready Player Me (Mixamo names, no namespace, weighted fingertips, long palms)", "",
                  1.75, "A", eyes=True, palm=0.093, nub_weight=0.02)


def ue_leaf_tips():
    # UE-style names with weighted `_leaf` tips on the head and every digit (Mesh2Motion's human, CC0): a leaf is never
    # the head or a phalanx while its parent chain has the bones the type needs. The name tells it; so does its small
    # weight, for the anonymised variants.
    r = Rig("ue_leaf_tips", "UE-style names with weighted _leaf tips (pelvis, spine_01..03, head_leaf, index_04_leaf_l)",
            1.8, "T", "yup+z")
    r.add("root", None, r.v(0, 0, 0), "-", False)
    r.add("pelvis", "root", r.v(0, 0.53, 0), "hips")
    sp = spine_points(r, 3)
    r.add("spine_01", "pelvis", sp[0], "spine")
    r.add("spine_02", "spine_01", sp[1])
    r.add("spine_03", "spine_02", sp[2], "chest")
    r.add("neck_01", "spine_03", neck_points(r, 1)[0], "neck")
    r.add("head", "neck_01", r.v(0, 0.9, 0.01), "head")
    r.add("head_leaf", "head", r.v(0, 0.94, 0.01), "-", 0.1)
    for s, L, side in SIDES:
        l = "_" + L.lower()
        r.add("clavicle" + l, "spine_03", r.v(s * 0.025, 0.8, 0.0), "shoulder-" + side)
        r.add("upperarm" + l, "clavicle" + l, r.arm_point(s, 0), "upper-arm-" + side)
        r.add("lowerarm" + l, "upperarm" + l, r.arm_point(s, 0.165), "forearm-" + side)
        r.add("hand" + l, "lowerarm" + l, r.arm_point(s, 0.315), "hand-" + side)
        r.fingers(s, "hand" + l, lambda f, k: "%s_%02d%s%s" % (f, k, "_leaf" if k == 4 else "", l), nub=True,
                  nub_weight=0.1)
        r.add("thigh" + l, "pelvis", r.leg_point(s, "socket"), "thigh-" + side)
        r.add("calf" + l, "thigh" + l, r.leg_point(s, "knee"), "shin-" + side)
        r.add("foot" + l, "calf" + l, r.leg_point(s, "ankle"), "foot-" + side)
        r.add("ball" + l, "foot" + l, r.leg_point(s, "ball"), "toe-" + side)
        r.add("ball_leaf" + l, "ball" + l, r.leg_point(s, "toe_end"), "-", True)
    return r


def unreal(version):
    ue5 = version == 5
    r = Rig("ue5_manny" if ue5 else "ue4_mannequin",
            "Unreal %s mannequin (pelvis, twist leaves, ik_* bones%s)" % ("UE5" if ue5 else "UE4",
                                                                            ", metacarpals, 5 spine" if ue5 else ""),
            180.0, "A", "zup+y" if not ue5 else "zup-y", jitter=0.03)
    r.add("root", None, r.v(0, 0, 0), "-", False)
    r.add("pelvis", "root", r.v(0, 0.53, 0), "hips")
    n = 5 if ue5 else 3
    sp = spine_points(r, n)
    prev = "pelvis"
    for i in range(n):
        prev = r.add("spine_%02d" % (i + 1), prev, sp[i], "spine" if i == 0 else ("chest" if i == n - 1 else "-"))
    chest = prev
    necks = 2 if ue5 else 1
    nk = neck_points(r, necks)
    prev = chest
    for i in range(necks):
        prev = r.add("neck_%02d" % (i + 1), prev, nk[i], "neck" if i == 0 else "-")
    r.add("head", prev, r.v(0, 0.9, 0.01), "head")
    for s, L, side in SIDES:
        l = L.lower()
        r.add("clavicle_" + l, chest, r.v(s * 0.02, 0.8, 0.01), "shoulder-" + side)
        r.add("upperarm_" + l, "clavicle_" + l, r.arm_point(s, 0), "upper-arm-" + side)
        r.add("lowerarm_" + l, "upperarm_" + l, r.arm_point(s, 0.165), "forearm-" + side)
        r.add("hand_" + l, "lowerarm_" + l, r.arm_point(s, 0.315), "hand-" + side)
        for i in range(2 if ue5 else 1):
            r.add("upperarm_twist_%02d_%s" % (i + 1, l), "upperarm_" + l, r.arm_point(s, 0.05 + 0.06 * i))
            r.add("lowerarm_twist_%02d_%s" % (i + 1, l), "lowerarm_" + l, r.arm_point(s, 0.25 - 0.05 * i))
        r.fingers(s, "hand_" + l, lambda f, k: "%s_%02d_%s" % (f, k, l),
                  metacarpal=(lambda f: "%s_metacarpal_%s" % (f, l)) if ue5 else None)
        r.add("thigh_" + l, "pelvis", r.leg_point(s, "socket"), "thigh-" + side)
        r.add("thigh_twist_01_" + l, "thigh_" + l, r.lerp(r.leg_point(s, "socket"), r.leg_point(s, "knee"), 0.4))
        r.add("calf_" + l, "thigh_" + l, r.leg_point(s, "knee"), "shin-" + side)
        r.add("calf_twist_01_" + l, "calf_" + l, r.lerp(r.leg_point(s, "knee"), r.leg_point(s, "ankle"), 0.5))
        r.add("foot_" + l, "calf_" + l, r.leg_point(s, "ankle"), "foot-" + side)
        r.add("ball_" + l, "foot_" + l, r.leg_point(s, "ball"), "toe-" + side)
    r.add("ik_foot_root", "root", r.v(0, 0, 0), "-", False)
    r.add("ik_hand_root", "root", r.v(0, 0, 0), "-", False)
    r.add("ik_hand_gun", "ik_hand_root", r.arm_point(-1, 0.315), "-", False)
    for s, L, side in SIDES:
        r.add("ik_foot_" + L.lower(), "ik_foot_root", r.leg_point(s, "ankle"), "-", False)
        r.add("ik_hand_" + L.lower(), "ik_hand_gun", r.arm_point(s, 0.315), "-", False)
    if ue5:
        r.add("interaction", "root", r.v(0, 0.5, 0.3), "-", False)
        r.add("center_of_mass", "root", r.v(0, 0.55, 0), "-", False)
    return r


def rigify():
    r = Rig("rigify", "Blender Rigify DEF- bones (spine.NNN, segmented limbs, sided pelvis helpers)", 1.75, "A", "zup-y",
            jitter=-0.02)
    names = ["DEF-spine", "DEF-spine.001", "DEF-spine.002", "DEF-spine.003", "DEF-spine.004", "DEF-spine.005",
             "DEF-spine.006"]
    ys = [0.53, 0.6, 0.67, 0.745, 0.835, 0.86, 0.9]
    gts = ["hips", "spine", "-", "chest", "neck", "-", "head"]
    prev = None
    for n, y, g in zip(names, ys, gts):
        prev = r.add(n, prev, r.v(0, y, 0), g)
    for s, L, side in SIDES:
        sfx = "." + L
        r.add("DEF-pelvis" + sfx, "DEF-spine", r.v(s * 0.05, 0.53, 0.03))
        r.add("DEF-breast" + sfx, "DEF-spine.003", r.v(s * 0.06, 0.72, 0.06))
        r.add("DEF-shoulder" + sfx, "DEF-spine.003", r.v(s * 0.02, 0.8, 0.02), "shoulder-" + side)
        r.add("DEF-upper_arm" + sfx, "DEF-shoulder" + sfx, r.arm_point(s, 0), "upper-arm-" + side)
        r.add("DEF-upper_arm" + sfx + ".001", "DEF-upper_arm" + sfx, r.arm_point(s, 0.08))
        r.add("DEF-forearm" + sfx, "DEF-upper_arm" + sfx + ".001", r.arm_point(s, 0.165), "forearm-" + side)
        r.add("DEF-forearm" + sfx + ".001", "DEF-forearm" + sfx, r.arm_point(s, 0.24))
        r.add("DEF-hand" + sfx, "DEF-forearm" + sfx + ".001", r.arm_point(s, 0.315), "hand-" + side)
        pal = {"index": "01", "middle": "02", "ring": "03", "pinky": "04"}
        fname = {"thumb": "thumb", "index": "f_index", "middle": "f_middle", "ring": "f_ring", "pinky": "f_pinky"}
        r.fingers(s, "DEF-hand" + sfx, lambda f, k: "DEF-%s.%02d%s" % (fname[f], k, sfx),
                  metacarpal=lambda f: "DEF-palm.%s%s" % (pal[f], sfx))
        r.add("DEF-thigh" + sfx, "DEF-spine", r.leg_point(s, "socket"), "thigh-" + side)
        r.add("DEF-thigh" + sfx + ".001", "DEF-thigh" + sfx, r.lerp(r.leg_point(s, "socket"), r.leg_point(s, "knee"), 0.5))
        r.add("DEF-shin" + sfx, "DEF-thigh" + sfx + ".001", r.leg_point(s, "knee"), "shin-" + side)
        r.add("DEF-shin" + sfx + ".001", "DEF-shin" + sfx, r.lerp(r.leg_point(s, "knee"), r.leg_point(s, "ankle"), 0.5))
        r.add("DEF-foot" + sfx, "DEF-shin" + sfx + ".001", r.leg_point(s, "ankle"), "foot-" + side)
        r.add("DEF-toe" + sfx, "DEF-foot" + sfx, r.leg_point(s, "ball"), "toe-" + side)
    return r


def vroid():
    r = Rig("vroid", "VRoid / VRM (J_Bip_*, J_Sec_* spring bones, faces -Z)", 1.55, "T", "yup-z")
    r.add("Root", None, r.v(0, 0, 0), "-", False)
    r.add("J_Bip_C_Hips", "Root", r.v(0, 0.53, 0), "hips")
    r.add("J_Bip_C_Spine", "J_Bip_C_Hips", r.v(0, 0.58, 0), "spine")
    r.add("J_Bip_C_Chest", "J_Bip_C_Spine", r.v(0, 0.66, 0))
    r.add("J_Bip_C_UpperChest", "J_Bip_C_Chest", r.v(0, 0.745, 0), "chest")
    r.add("J_Bip_C_Neck", "J_Bip_C_UpperChest", r.v(0, 0.835, 0), "neck")
    r.add("J_Bip_C_Head", "J_Bip_C_Neck", r.v(0, 0.88, 0), "head")
    for s, L, side in SIDES:
        r.add("J_Adj_%s_FaceEye" % L, "J_Bip_C_Head", r.v(s * 0.03, 0.93, 0.05))
        r.add("J_Sec_%s_Bust1" % L, "J_Bip_C_UpperChest", r.v(s * 0.05, 0.72, 0.04))
        r.add("J_Sec_%s_Bust2" % L, "J_Sec_%s_Bust1" % L, r.v(s * 0.05, 0.71, 0.08))
    for i in range(1, 7):
        prev = "J_Bip_C_Head"
        for k in range(1, 5):
            a = math.radians(i * 60)
            prev = r.add("J_Sec_Hair%d_%02d" % (i, k), prev, r.v(0.05 * math.cos(a), 0.97 - 0.05 * k, 0.05 * math.sin(a)))
    for i, (sx, sz) in enumerate(((0.06, 0.05), (-0.06, 0.05), (0.06, -0.05), (-0.06, -0.05))):
        prev = "J_Bip_C_Hips"
        for k in range(1, 4):
            prev = r.add("J_Sec_Skirt%d_%02d" % (i, k), prev, r.v(sx * (1 + 0.2 * k), 0.5 - 0.06 * k, sz * (1 + 0.3 * k)))
    for s, L, side in SIDES:
        b = "J_Bip_%s_" % L
        r.add(b + "Shoulder", "J_Bip_C_UpperChest", r.v(s * 0.02, 0.8, 0), "shoulder-" + side)
        r.add(b + "UpperArm", b + "Shoulder", r.arm_point(s, 0), "upper-arm-" + side)
        r.add(b + "LowerArm", b + "UpperArm", r.arm_point(s, 0.165), "forearm-" + side)
        r.add(b + "Hand", b + "LowerArm", r.arm_point(s, 0.315), "hand-" + side)
        fn = {"thumb": "Thumb", "index": "Index", "middle": "Middle", "ring": "Ring", "pinky": "Little"}
        r.fingers(s, b + "Hand", lambda f, k: "%s%s%d" % (b, fn[f], k))
        r.add(b + "UpperLeg", "J_Bip_C_Hips", r.leg_point(s, "socket"), "thigh-" + side)
        r.add(b + "LowerLeg", b + "UpperLeg", r.leg_point(s, "knee"), "shin-" + side)
        r.add(b + "Foot", b + "LowerLeg", r.leg_point(s, "ankle"), "foot-" + side)
        r.add(b + "ToeBase", b + "Foot", r.leg_point(s, "ball"), "toe-" + side)
    return r


def daz():
    r = Rig("daz_genesis8", "Daz Genesis 8 (hip/pelvis, Bend/Twist limbs, carpals, metatarsals; cm)", 172.0, "A",
            "yup+z", jitter=0.02)
    r.add("Genesis8Female", None, r.v(0, 0, 0), "-", False)
    r.add("hip", "Genesis8Female", r.v(0, 0.53, 0), "hips")
    r.add("pelvis", "hip", r.v(0, 0.52, -0.005))
    r.add("abdomenLower", "hip", r.v(0, 0.57, 0), "spine")
    r.add("abdomenUpper", "abdomenLower", r.v(0, 0.63, 0))
    r.add("chestLower", "abdomenUpper", r.v(0, 0.69, 0))
    r.add("chestUpper", "chestLower", r.v(0, 0.745, 0), "chest")
    r.add("neckLower", "chestUpper", r.v(0, 0.835, 0), "neck")
    r.add("neckUpper", "neckLower", r.v(0, 0.86, 0))
    r.add("head", "neckUpper", r.v(0, 0.895, 0), "head")
    for s, L, side in SIDES:
        l = L.lower()
        r.add(l + "Eye", "head", r.v(s * 0.03, 0.93, 0.06))
        r.add(l + "Pectoral", "chestUpper", r.v(s * 0.06, 0.72, 0.06))
    r.add("lowerJaw", "head", r.v(0, 0.89, 0.03))
    for s, L, side in SIDES:
        l = L.lower()
        r.add(l + "Collar", "chestUpper", r.v(s * 0.02, 0.8, 0.01), "shoulder-" + side)
        r.add(l + "ShldrBend", l + "Collar", r.arm_point(s, 0), "upper-arm-" + side)
        r.add(l + "ShldrTwist", l + "ShldrBend", r.arm_point(s, 0.07))
        r.add(l + "ForearmBend", l + "ShldrTwist", r.arm_point(s, 0.165), "forearm-" + side)
        r.add(l + "ForearmTwist", l + "ForearmBend", r.arm_point(s, 0.24))
        r.add(l + "Hand", l + "ForearmTwist", r.arm_point(s, 0.315), "hand-" + side)
        fn = {"thumb": "Thumb", "index": "Index", "middle": "Mid", "ring": "Ring", "pinky": "Pinky"}
        carp = {"index": "1", "middle": "2", "ring": "3", "pinky": "4"}
        r.fingers(s, l + "Hand", lambda f, k: "%s%s%d" % (l, fn[f], k), metacarpal=lambda f: "%sCarpal%s" % (l, carp[f]))
        r.add(l + "ThighBend", "pelvis", r.leg_point(s, "socket"), "thigh-" + side)
        r.add(l + "ThighTwist", l + "ThighBend", r.lerp(r.leg_point(s, "socket"), r.leg_point(s, "knee"), 0.35))
        r.add(l + "Shin", l + "ThighTwist", r.leg_point(s, "knee"), "shin-" + side)
        r.add(l + "Foot", l + "Shin", r.leg_point(s, "ankle"), "foot-" + side)
        mid = r.lerp(r.leg_point(s, "ankle"), r.leg_point(s, "ball"), 0.45)
        r.add(l + "Metatarsals", l + "Foot", (mid[0], r.h * 0.035, mid[2]))
        r.add(l + "Toe", l + "Metatarsals", r.leg_point(s, "ball"), "toe-" + side)
        r.add(l + "BigToe", l + "Toe", r.leg_point(s, "toe_end"))
    return r


def character_creator():
    r = Rig("cc4", "Reallusion Character Creator CC3/CC4 (CC_Base_, Hip > Pelvis > thighs, NeckTwist; cm)", 175.0, "A",
            "yup+z", jitter=-0.03)
    b = "CC_Base_"
    r.add(b + "BoneRoot", None, r.v(0, 0, 0), "-", False)
    r.add(b + "Hip", b + "BoneRoot", r.v(0, 0.53, 0), "hips")
    r.add(b + "Pelvis", b + "Hip", r.v(0, 0.52, 0))
    r.add(b + "Waist", b + "Hip", r.v(0, 0.58, 0), "spine")
    r.add(b + "Spine01", b + "Waist", r.v(0, 0.66, 0))
    r.add(b + "Spine02", b + "Spine01", r.v(0, 0.745, 0), "chest")
    r.add(b + "NeckTwist01", b + "Spine02", r.v(0, 0.835, 0), "neck")
    r.add(b + "NeckTwist02", b + "NeckTwist01", r.v(0, 0.86, 0))
    r.add(b + "Head", b + "NeckTwist02", r.v(0, 0.895, 0), "head")
    r.add(b + "FacialBone", b + "Head", r.v(0, 0.895, 0.01))
    r.add(b + "JawRoot", b + "FacialBone", r.v(0, 0.89, 0.03))
    for s, L, side in SIDES:
        r.add(b + "%s_Eye" % L, b + "FacialBone", r.v(s * 0.03, 0.93, 0.06))
    for s, L, side in SIDES:
        p = b + L + "_"
        r.add(p + "RibsTwist", b + "Spine02", r.v(s * 0.06, 0.72, 0.03))
        r.add(p + "Breast", b + "Spine02", r.v(s * 0.06, 0.72, 0.06))
        r.add(p + "Clavicle", b + "Spine02", r.v(s * 0.02, 0.8, 0.01), "shoulder-" + side)
        r.add(p + "Upperarm", p + "Clavicle", r.arm_point(s, 0), "upper-arm-" + side)
        r.add(p + "UpperarmTwist01", p + "Upperarm", r.arm_point(s, 0.04))
        r.add(p + "UpperarmTwist02", p + "Upperarm", r.arm_point(s, 0.1))
        r.add(p + "Forearm", p + "Upperarm", r.arm_point(s, 0.165), "forearm-" + side)
        r.add(p + "ForearmTwist01", p + "Forearm", r.arm_point(s, 0.2))
        r.add(p + "ForearmTwist02", p + "Forearm", r.arm_point(s, 0.27))
        r.add(p + "ElbowShareBone", p + "Forearm", r.arm_point(s, 0.165))
        r.add(p + "Hand", p + "Forearm", r.arm_point(s, 0.315), "hand-" + side)
        fn = {"thumb": "Thumb", "index": "Index", "middle": "Mid", "ring": "Ring", "pinky": "Pinky"}
        r.fingers(s, p + "Hand", lambda f, k: "%s%s%d" % (p, fn[f], k))
        r.add(p + "Thigh", b + "Pelvis", r.leg_point(s, "socket"), "thigh-" + side)
        r.add(p + "ThighTwist01", p + "Thigh", r.lerp(r.leg_point(s, "socket"), r.leg_point(s, "knee"), 0.3))
        r.add(p + "Calf", p + "Thigh", r.leg_point(s, "knee"), "shin-" + side)
        r.add(p + "KneeShareBone", p + "Calf", r.leg_point(s, "knee"))
        r.add(p + "CalfTwist01", p + "Calf", r.lerp(r.leg_point(s, "knee"), r.leg_point(s, "ankle"), 0.4))
        r.add(p + "Foot", p + "Calf", r.leg_point(s, "ankle"), "foot-" + side)
        r.add(p + "ToeBase", p + "Foot", r.leg_point(s, "ball"), "toe-" + side)
        r.add(p + "BigToe1", p + "ToeBase", r.leg_point(s, "toe_end"))
    return r


def biped():
    r = Rig("max_biped", "3ds Max Biped (Bip01, thighs under Spine, clavicles under Neck, Nub ends; Z-up)", 70.0, "T",
            "zup-y", jitter=0.01)
    r.add("Bip01", None, r.v(0, 0.53, 0), "-", False)
    r.add("Bip01 Footsteps", "Bip01", r.v(0, 0, 0), "-", False)
    r.add("Bip01 Pelvis", "Bip01", r.v(0, 0.53, 0), "hips")
    r.add("Bip01 Spine", "Bip01 Pelvis", r.v(0, 0.56, -0.005), "spine")
    r.add("Bip01 Spine1", "Bip01 Spine", r.v(0, 0.65, -0.005))
    r.add("Bip01 Spine2", "Bip01 Spine1", r.v(0, 0.735, -0.005), "chest")
    r.add("Bip01 Neck", "Bip01 Spine2", r.v(0, 0.815, 0), "neck")
    r.add("Bip01 Head", "Bip01 Neck", r.v(0, 0.88, 0.01), "head")
    r.add("Bip01 HeadNub", "Bip01 Head", r.v(0, 1.0, 0.01), "-", False)
    for s, L, side in SIDES:
        p = "Bip01 %s " % L
        r.add(p + "Clavicle", "Bip01 Neck", r.v(s * 0.015, 0.815, 0.0), "shoulder-" + side)
        r.add(p + "UpperArm", p + "Clavicle", r.arm_point(s, 0), "upper-arm-" + side)
        r.add(p + "Forearm", p + "UpperArm", r.arm_point(s, 0.165), "forearm-" + side)
        r.add(p + "ForeTwist", p + "Forearm", r.arm_point(s, 0.24))
        r.add(p + "Hand", p + "Forearm", r.arm_point(s, 0.315), "hand-" + side)
        order = ["thumb", "index", "middle", "ring", "pinky"]
        r.fingers(s, p + "Hand", lambda f, k: "%sFinger%d%s" % (p, order.index(f), "" if k == 1 else
                                                                ("Nub" if k == 4 else str(k - 1))), nub=True)
        r.add(p + "Thigh", "Bip01 Spine", r.leg_point(s, "socket"), "thigh-" + side)
        r.add(p + "Calf", p + "Thigh", r.leg_point(s, "knee"), "shin-" + side)
        r.add(p + "Foot", p + "Calf", r.leg_point(s, "ankle"), "foot-" + side)
        r.add(p + "Toe0", p + "Foot", r.leg_point(s, "ball"), "toe-" + side)
        r.add(p + "Toe0Nub", p + "Toe0", r.leg_point(s, "toe_end"), "-", False)
    r.add("Bip01 Prop1", "Bip01 R Hand", r.arm_point(-1, 0.36), "-", False)
    return r


def godot():
    r = Rig("godot", "Godot SkeletonProfileHumanoid (Root, UpperChest, Proximal/Intermediate/Distal)", 1.7, "T", "yup+z")
    r.add("Root", None, r.v(0, 0, 0), "-", False)
    r.add("Hips", "Root", r.v(0, 0.53, 0), "hips")
    r.add("Spine", "Hips", r.v(0, 0.58, 0), "spine")
    r.add("Chest", "Spine", r.v(0, 0.66, 0))
    r.add("UpperChest", "Chest", r.v(0, 0.745, 0), "chest")
    r.add("Neck", "UpperChest", r.v(0, 0.835, 0), "neck")
    r.add("Head", "Neck", r.v(0, 0.89, 0), "head")
    r.add("LeftEye", "Head", r.v(0.03, 0.93, 0.06))
    r.add("RightEye", "Head", r.v(-0.03, 0.93, 0.06))
    r.add("Jaw", "Head", r.v(0, 0.89, 0.03))
    for s, L, side in SIDES:
        S = "Left" if s > 0 else "Right"
        r.add(S + "Shoulder", "UpperChest", r.v(s * 0.02, 0.8, 0), "shoulder-" + side)
        r.add(S + "UpperArm", S + "Shoulder", r.arm_point(s, 0), "upper-arm-" + side)
        r.add(S + "LowerArm", S + "UpperArm", r.arm_point(s, 0.165), "forearm-" + side)
        r.add(S + "Hand", S + "LowerArm", r.arm_point(s, 0.315), "hand-" + side)
        seg = {1: "Proximal", 2: "Intermediate", 3: "Distal"}
        tseg = {1: "Metacarpal", 2: "Proximal", 3: "Distal"}
        fn = {"thumb": "Thumb", "index": "Index", "middle": "Middle", "ring": "Ring", "pinky": "Little"}
        r.fingers(s, S + "Hand", lambda f, k: "%s%s%s" % (S, fn[f], (tseg if f == "thumb" else seg)[k]))
        r.add(S + "UpperLeg", "Hips", r.leg_point(s, "socket"), "thigh-" + side)
        r.add(S + "LowerLeg", S + "UpperLeg", r.leg_point(s, "knee"), "shin-" + side)
        r.add(S + "Foot", S + "LowerLeg", r.leg_point(s, "ankle"), "foot-" + side)
        r.add(S + "Toes", S + "Foot", r.leg_point(s, "ball"), "toe-" + side)
    return r


def unity_starter():
    r = Rig("unity_starter", "Unity Starter Assets armature (Left_UpperArm, Left_Toes, no clavicle helpers)", 1.8, "T",
            "yup+z", jitter=0.02)
    r.add("Hips", None, r.v(0, 0.53, 0), "hips")
    r.add("Spine", "Hips", r.v(0, 0.6, 0), "spine")
    r.add("Chest", "Spine", r.v(0, 0.745, 0), "chest")
    r.add("Neck", "Chest", r.v(0, 0.835, 0), "neck")
    r.add("Head", "Neck", r.v(0, 0.89, 0), "head")
    r.add("Jaw", "Head", r.v(0, 0.89, 0.03))
    for s, L, side in SIDES:
        S = "Left_" if s > 0 else "Right_"
        r.add(S + "Eye", "Head", r.v(s * 0.03, 0.93, 0.06))
    for s, L, side in SIDES:
        S = "Left_" if s > 0 else "Right_"
        r.add(S + "Shoulder", "Chest", r.v(s * 0.02, 0.8, 0), "shoulder-" + side)
        r.add(S + "UpperArm", S + "Shoulder", r.arm_point(s, 0), "upper-arm-" + side)
        r.add(S + "LowerArm", S + "UpperArm", r.arm_point(s, 0.165), "forearm-" + side)
        r.add(S + "Hand", S + "LowerArm", r.arm_point(s, 0.315), "hand-" + side)
        seg = {1: "Proximal", 2: "Intermediate", 3: "Distal"}
        fn = {"thumb": "Thumb", "index": "Index", "middle": "Middle", "ring": "Ring", "pinky": "Little"}
        seg[4] = "Distal_end"
        r.fingers(s, S + "Hand", lambda f, k: "%s%s%s" % (S, fn[f], seg[k]), nub=True, w=True)
        r.add(S + "UpperLeg", "Hips", r.leg_point(s, "socket"), "thigh-" + side)
        r.add(S + "LowerLeg", S + "UpperLeg", r.leg_point(s, "knee"), "shin-" + side)
        r.add(S + "Foot", S + "LowerLeg", r.leg_point(s, "ankle"), "foot-" + side)
        r.add(S + "Toes", S + "Foot", r.leg_point(s, "ball"), "toe-" + side)
        r.add(S + "Toes_end", S + "Toes", r.leg_point(s, "toe_end"), "-", False)
    return r


def humanik():
    r = Rig("maya_humanik", "Maya HumanIK (Character1_ prefix, Reference root, Roll bones; A-pose)", 180.0, "A", "yup+z")
    p = "Character1_"
    r.add(p + "Reference", None, r.v(0, 0, 0), "-", False)
    r.add(p + "Hips", p + "Reference", r.v(0, 0.53, 0), "hips")
    sp = spine_points(r, 4)
    prev = p + "Hips"
    for i in range(4):
        prev = r.add(p + ("Spine" if i == 0 else "Spine%d" % i), prev, sp[i], "spine" if i == 0 else ("chest" if i == 3 else "-"))
    r.add(p + "Neck", prev, r.v(0, 0.835, 0), "neck")
    r.add(p + "Head", p + "Neck", r.v(0, 0.89, 0), "head")
    for s, L, side in SIDES:
        S = p + ("Left" if s > 0 else "Right")
        r.add(S + "Shoulder", prev, r.v(s * 0.02, 0.8, 0), "shoulder-" + side)
        r.add(S + "Arm", S + "Shoulder", r.arm_point(s, 0), "upper-arm-" + side)
        r.add(S + "ArmRoll", S + "Arm", r.arm_point(s, 0.08))
        r.add(S + "ForeArm", S + "Arm", r.arm_point(s, 0.165), "forearm-" + side)
        r.add(S + "ForeArmRoll", S + "ForeArm", r.arm_point(s, 0.24))
        r.add(S + "Hand", S + "ForeArm", r.arm_point(s, 0.315), "hand-" + side)
        r.fingers(s, S + "Hand", lambda f, k: "%sHand%s%d" % (S, f.capitalize(), k), nub=True)
        r.add(S + "UpLeg", p + "Hips", r.leg_point(s, "socket"), "thigh-" + side)
        r.add(S + "UpLegRoll", S + "UpLeg", r.lerp(r.leg_point(s, "socket"), r.leg_point(s, "knee"), 0.5))
        r.add(S + "Leg", S + "UpLeg", r.leg_point(s, "knee"), "shin-" + side)
        r.add(S + "LegRoll", S + "Leg", r.lerp(r.leg_point(s, "knee"), r.leg_point(s, "ankle"), 0.5))
        r.add(S + "Foot", S + "Leg", r.leg_point(s, "ankle"), "foot-" + side)
        r.add(S + "ToeBase", S + "Foot", r.leg_point(s, "ball"), "toe-" + side)
    return r


def cmu():
    r = Rig("cmu_bvh", "CMU motion capture BVH (LHipJoint, LowerBack, LThumb, End sites; no mesh)", 17.0, "T", "yup+z",
            weights=False)
    r.add("Hips", None, r.v(0, 0.53, 0), "hips")
    r.add("LowerBack", "Hips", r.v(0, 0.56, -0.005), "spine")
    r.add("Spine", "LowerBack", r.v(0, 0.65, -0.005))
    r.add("Spine1", "Spine", r.v(0, 0.745, -0.005), "chest")
    r.add("Neck", "Spine1", r.v(0, 0.835, 0), "neck")
    r.add("Neck1", "Neck", r.v(0, 0.86, 0))
    r.add("Head", "Neck1", r.v(0, 0.89, 0), "head")
    for s, L, side in SIDES:
        S = "Left" if s > 0 else "Right"
        r.add(L + "HipJoint", "Hips", r.v(0, 0.53, 0))
        r.add(S + "UpLeg", L + "HipJoint", r.leg_point(s, "socket"), "thigh-" + side)
        r.add(S + "Leg", S + "UpLeg", r.leg_point(s, "knee"), "shin-" + side)
        r.add(S + "Foot", S + "Leg", r.leg_point(s, "ankle"), "foot-" + side)
        r.add(S + "ToeBase", S + "Foot", r.leg_point(s, "ball"), "toe-" + side)
        r.add(S + "ToeBase_End", S + "ToeBase", r.leg_point(s, "toe_end"))
        r.add(S + "Shoulder", "Spine1", r.v(s * 0.02, 0.8, 0), "shoulder-" + side)
        r.add(S + "Arm", S + "Shoulder", r.arm_point(s, 0), "upper-arm-" + side)
        r.add(S + "ForeArm", S + "Arm", r.arm_point(s, 0.165), "forearm-" + side)
        r.add(S + "Hand", S + "ForeArm", r.arm_point(s, 0.315), "hand-" + side)
        r.add(S + "FingerBase", S + "Hand", r.arm_point(s, 0.345))
        r.add(S + "HandIndex1", S + "FingerBase", r.arm_point(s, 0.37))
        r.add(S + "HandIndex1_End", S + "HandIndex1", r.arm_point(s, 0.39))
        r.add(L + "Thumb", S + "Hand", r.lerp(r.arm_point(s, 0.33), r.v(0, 0, 0.03), 0.02))
        r.add(L + "Thumb_End", L + "Thumb", r.lerp(r.arm_point(s, 0.35), r.v(0, 0, 0.05), 0.03))
    r.add("Head_End", "Head", r.v(0, 1.0, 0))
    return r


def smpl():
    r = Rig("smpl", "SMPL body model (L_Hip = thigh, L_Ankle = foot, L_Foot = toe, L_Shoulder = upper arm)", 1.7, "T",
            "yup+z")
    r.add("Pelvis", None, r.v(0, 0.53, 0), "hips")
    for s, L, side in SIDES:
        r.add(L + "_Hip", "Pelvis", r.leg_point(s, "socket"), "thigh-" + side)
    r.add("Spine1", "Pelvis", r.v(0, 0.6, -0.01), "spine")
    for s, L, side in SIDES:
        r.add(L + "_Knee", L + "_Hip", r.leg_point(s, "knee"), "shin-" + side)
    r.add("Spine2", "Spine1", r.v(0, 0.67, -0.01))
    for s, L, side in SIDES:
        r.add(L + "_Ankle", L + "_Knee", r.leg_point(s, "ankle"), "foot-" + side)
    r.add("Spine3", "Spine2", r.v(0, 0.745, -0.005), "chest")
    for s, L, side in SIDES:
        r.add(L + "_Foot", L + "_Ankle", r.leg_point(s, "ball"), "toe-" + side)
    r.add("Neck", "Spine3", r.v(0, 0.835, 0), "neck")
    for s, L, side in SIDES:
        r.add(L + "_Collar", "Spine3", r.v(s * 0.03, 0.8, 0), "shoulder-" + side)
    r.add("Head", "Neck", r.v(0, 0.89, 0.01), "head")
    for s, L, side in SIDES:
        r.add(L + "_Shoulder", L + "_Collar", r.arm_point(s, 0), "upper-arm-" + side)
    for s, L, side in SIDES:
        r.add(L + "_Elbow", L + "_Shoulder", r.arm_point(s, 0.165), "forearm-" + side)
    for s, L, side in SIDES:
        r.add(L + "_Wrist", L + "_Elbow", r.arm_point(s, 0.315), "hand-" + side)
    for s, L, side in SIDES:
        r.add(L + "_Hand", L + "_Wrist", r.arm_point(s, 0.39))
    return r


def mmd():
    r = Rig("mmd", "MikuMikuDance (Japanese names, 左/右, センター, 腕捩 twists, ＩＫ bones; faces -Z)", 20.0, "A", "yup-z")
    r.add("全ての親", None, r.v(0, 0, 0), "-", False)
    r.add("センター", "全ての親", r.v(0, 0.45, 0), "hips", False)
    r.add("上半身", "センター", r.v(0, 0.56, 0), "spine")
    r.add("上半身2", "上半身", r.v(0, 0.745, 0), "chest")
    r.add("首", "上半身2", r.v(0, 0.835, 0), "neck")
    r.add("頭", "首", r.v(0, 0.88, 0), "head")
    r.add("両目", "頭", r.v(0, 0.93, 0.06), "-", False)
    r.add("下半身", "センター", r.v(0, 0.55, 0))
    for s, L, side in SIDES:
        J = "左" if s > 0 else "右"
        r.add(J + "目", "頭", r.v(s * 0.03, 0.93, 0.06))
        r.add(J + "肩", "上半身2", r.v(s * 0.02, 0.8, 0), "shoulder-" + side)
        r.add(J + "腕", J + "肩", r.arm_point(s, 0), "upper-arm-" + side)
        r.add(J + "腕捩", J + "腕", r.arm_point(s, 0.08))
        r.add(J + "ひじ", J + "腕捩", r.arm_point(s, 0.165), "forearm-" + side)
        r.add(J + "手捩", J + "ひじ", r.arm_point(s, 0.24))
        r.add(J + "手首", J + "手捩", r.arm_point(s, 0.315), "hand-" + side)
        jf = {"thumb": "親指", "index": "人指", "middle": "中指", "ring": "薬指", "pinky": "小指"}
        digits = "０１２３"
        r.fingers(s, J + "手首", lambda f, k: J + jf[f] + digits[k])
        r.add("腰キャンセル" + J, "下半身", r.leg_point(s, "socket"), "-", False)
        r.add(J + "足", "腰キャンセル" + J, r.leg_point(s, "socket"), "thigh-" + side)
        r.add(J + "ひざ", J + "足", r.leg_point(s, "knee"), "shin-" + side)
        r.add(J + "足首", J + "ひざ", r.leg_point(s, "ankle"), "foot-" + side)
        r.add(J + "つま先", J + "足首", r.leg_point(s, "ball"), "-", False)
        r.add(J + "足ＩＫ", "全ての親", r.leg_point(s, "ankle"), "-", False)
        r.add(J + "つま先ＩＫ", J + "足ＩＫ", r.leg_point(s, "ball"), "-", False)
    return r


def mblab():
    r = Rig("mblab", "MB-Lab / ManuelBastioniLAB (pelvis, spine01-03, *_twist_L, toes_L; Z-up)", 1.7, "A", "zup-y",
            jitter=0.04)
    r.add("root", None, r.v(0, 0, 0), "-", False)
    r.add("pelvis", "root", r.v(0, 0.53, 0), "hips")
    r.add("spine01", "pelvis", r.v(0, 0.6, 0), "spine")
    r.add("spine02", "spine01", r.v(0, 0.67, 0))
    r.add("spine03", "spine02", r.v(0, 0.745, 0), "chest")
    r.add("neck", "spine03", r.v(0, 0.835, 0), "neck")
    r.add("head", "neck", r.v(0, 0.89, 0), "head")
    for s, L, side in SIDES:
        sfx = "_" + L
        r.add("breast" + sfx, "spine03", r.v(s * 0.06, 0.72, 0.06))
        r.add("clavicle" + sfx, "spine03", r.v(s * 0.02, 0.8, 0.01), "shoulder-" + side)
        r.add("upperarm" + sfx, "clavicle" + sfx, r.arm_point(s, 0), "upper-arm-" + side)
        r.add("upperarm_twist" + sfx, "upperarm" + sfx, r.arm_point(s, 0.08))
        r.add("lowerarm" + sfx, "upperarm" + sfx, r.arm_point(s, 0.165), "forearm-" + side)
        r.add("lowerarm_twist" + sfx, "lowerarm" + sfx, r.arm_point(s, 0.24))
        r.add("hand" + sfx, "lowerarm" + sfx, r.arm_point(s, 0.315), "hand-" + side)
        r.fingers(s, "hand" + sfx, lambda f, k: "%s%02d%s" % (f, k, sfx),
                  metacarpal=lambda f: "%s00%s" % (f, sfx))
        r.add("thigh" + sfx, "pelvis", r.leg_point(s, "socket"), "thigh-" + side)
        r.add("thigh_twist" + sfx, "thigh" + sfx, r.lerp(r.leg_point(s, "socket"), r.leg_point(s, "knee"), 0.5))
        r.add("calf" + sfx, "thigh" + sfx, r.leg_point(s, "knee"), "shin-" + side)
        r.add("calf_twist" + sfx, "calf" + sfx, r.lerp(r.leg_point(s, "knee"), r.leg_point(s, "ankle"), 0.5))
        r.add("foot" + sfx, "calf" + sfx, r.leg_point(s, "ankle"), "foot-" + side)
        r.add("toes" + sfx, "foot" + sfx, r.leg_point(s, "ball"), "toe-" + side)
    return r


def makehuman():
    r = Rig("makehuman", "MakeHuman default skeleton (spine05..01, shoulder01 helper, 01/02 limb segments, pelvis.L)",
            1.75, "A", "yup+z", jitter=-0.01)
    r.add("root", None, r.v(0, 0.53, 0), "hips")
    prev = "root"
    ys = [0.57, 0.62, 0.67, 0.71, 0.745]
    for i, y in enumerate(ys):
        prev = r.add("spine%02d" % (5 - i), prev, r.v(0, y, 0), "spine" if i == 0 else ("chest" if i == 4 else "-"))
    r.add("neck01", prev, r.v(0, 0.835, 0), "neck")
    r.add("neck02", "neck01", r.v(0, 0.85, 0))
    r.add("neck03", "neck02", r.v(0, 0.87, 0))
    r.add("head", "neck03", r.v(0, 0.89, 0), "head")
    r.add("jaw", "head", r.v(0, 0.89, 0.03))
    for s, L, side in SIDES:
        sfx = "." + L
        r.add("eye" + sfx, "head", r.v(s * 0.03, 0.93, 0.06))
        r.add("breast" + sfx, "spine01", r.v(s * 0.06, 0.72, 0.06))
        r.add("clavicle" + sfx, "spine01", r.v(s * 0.02, 0.8, 0.01), "shoulder-" + side)
        r.add("shoulder01" + sfx, "clavicle" + sfx, r.v(s * 0.1, 0.815, -0.01))
        r.add("upperarm01" + sfx, "shoulder01" + sfx, r.arm_point(s, 0), "upper-arm-" + side)
        r.add("upperarm02" + sfx, "upperarm01" + sfx, r.arm_point(s, 0.08))
        r.add("lowerarm01" + sfx, "upperarm02" + sfx, r.arm_point(s, 0.165), "forearm-" + side)
        r.add("lowerarm02" + sfx, "lowerarm01" + sfx, r.arm_point(s, 0.24))
        r.add("wrist" + sfx, "lowerarm02" + sfx, r.arm_point(s, 0.315), "hand-" + side)
        order = ["thumb", "index", "middle", "ring", "pinky"]
        r.fingers(s, "wrist" + sfx, lambda f, k: "finger%d-%d%s" % (order.index(f) + 1, k, sfx),
                  metacarpal=lambda f: "metacarpal%d%s" % (order.index(f), sfx))
        r.add("pelvis" + sfx, "root", r.v(s * 0.05, 0.52, 0))
        r.add("upperleg01" + sfx, "pelvis" + sfx, r.leg_point(s, "socket"), "thigh-" + side)
        r.add("upperleg02" + sfx, "upperleg01" + sfx, r.lerp(r.leg_point(s, "socket"), r.leg_point(s, "knee"), 0.5))
        r.add("lowerleg01" + sfx, "upperleg02" + sfx, r.leg_point(s, "knee"), "shin-" + side)
        r.add("lowerleg02" + sfx, "lowerleg01" + sfx, r.lerp(r.leg_point(s, "knee"), r.leg_point(s, "ankle"), 0.5))
        r.add("foot" + sfx, "lowerleg02" + sfx, r.leg_point(s, "ankle"), "foot-" + side)
        r.add("toe1-1" + sfx, "foot" + sfx, r.leg_point(s, "ball"), "toe-" + side)
        r.add("toe1-2" + sfx, "toe1-1" + sfx, r.leg_point(s, "toe_end"))
    return r


def simple_game():
    r = Rig("simple_no_clavicle", "Low-poly game rig without clavicles or fingers, one spine bone, Blender .L/.R", 1.0,
            "T", "zup-y")
    r.add("Hips", None, r.v(0, 0.53, 0), "hips")
    r.add("Spine", "Hips", r.v(0, 0.65, 0), "spine")
    r.add("Neck", "Spine", r.v(0, 0.835, 0), "neck")
    r.add("Head", "Neck", r.v(0, 0.89, 0), "head")
    r.add("Head_end", "Head", r.v(0, 1.0, 0), "-", False)
    for s, L, side in SIDES:
        sfx = "." + L
        r.add("UpperArm" + sfx, "Spine", r.arm_point(s, 0), "upper-arm-" + side)
        r.add("LowerArm" + sfx, "UpperArm" + sfx, r.arm_point(s, 0.165), "forearm-" + side)
        r.add("Hand" + sfx, "LowerArm" + sfx, r.arm_point(s, 0.315), "hand-" + side)
        r.add("Hand_end" + sfx, "Hand" + sfx, r.arm_point(s, 0.4), "-", False)
        r.add("UpperLeg" + sfx, "Hips", r.leg_point(s, "socket"), "thigh-" + side)
        r.add("LowerLeg" + sfx, "UpperLeg" + sfx, r.leg_point(s, "knee"), "shin-" + side)
        r.add("Foot" + sfx, "LowerLeg" + sfx, r.leg_point(s, "ankle"), "foot-" + side)
        r.add("Foot_end" + sfx, "Foot" + sfx, r.leg_point(s, "ball"), "-", False)
        r.add("IK_Foot" + sfx, None if False else "Hips", r.leg_point(s, "ankle"), "-", False)
        r.add("Pole_Knee" + sfx, "Hips", r.lerp(r.leg_point(s, "knee"), r.v(0, 0.28, 0.5), 0.5), "-", False)
    r.add("Sword", "Hand.R", r.arm_point(-1, 0.33), "-", True)
    r.add("Sword_tip", "Sword", r.arm_point(-1, 0.6), "-", False)
    return r


def quadruped():
    r = Rig("quadruped", "Quadruped (Fox-like b_ names; arm-named front legs): only the centre chain is humanoid", 1.0,
            "T", "yup+z")
    r.add("b_Root", None, r.v(0, 0, 0), "-", False)
    r.add("b_Hip", "b_Root", r.v(0, 0.5, -0.3), "hips")
    r.add("b_Spine01", "b_Hip", r.v(0, 0.52, -0.1), "spine")
    r.add("b_Spine02", "b_Spine01", r.v(0, 0.53, 0.15), "chest")
    r.add("b_Neck", "b_Spine02", r.v(0, 0.6, 0.3), "neck")
    r.add("b_Head", "b_Neck", r.v(0, 0.7, 0.4), "head")
    prev = "b_Hip"
    for k, (y, z) in enumerate(((0.5, -0.45), (0.48, -0.6), (0.45, -0.75))):
        prev = r.add("b_Tail%02d" % (k + 1), prev, r.v(0, y, z))
    for s, L, side in SIDES:
        S = "Left" if s > 0 else "Right"
        prev = "b_Spine02"
        for name, (y, z) in zip(("UpperArm", "ForeArm", "Hand"), ((0.45, 0.15), (0.28, 0.16), (0.08, 0.15))):
            prev = r.add("b_%s%s" % (S, name), prev, r.v(s * 0.1, y, z))
        prev = "b_Hip"
        for name, (y, z) in zip(("Leg01", "Leg02", "Foot01", "Foot02"), ((0.45, -0.3), (0.28, -0.25), (0.12, -0.32),
                                                                          (0.02, -0.28))):
            prev = r.add("b_%s%s" % (S, name), prev, r.v(s * 0.1, y, z))
    return r


def kinect():
    r = Rig("kinect_v2", "Kinect v2 body tracking (ShoulderLeft = upper arm, HipLeft = thigh, FootLeft = toe; no mesh)",
            1.75, "A", "yup-z", weights=False)
    r.add("SpineBase", None, r.v(0, 0.53, 0), "hips")
    r.add("SpineMid", "SpineBase", r.v(0, 0.64, -0.01), "spine")
    r.add("SpineShoulder", "SpineMid", r.v(0, 0.8, -0.01), "chest")
    r.add("Neck", "SpineShoulder", r.v(0, 0.84, 0), "neck")
    r.add("Head", "Neck", r.v(0, 0.91, 0.01), "head")
    for s, L, side in SIDES:
        S = "Left" if s > 0 else "Right"
        r.add("Shoulder" + S, "SpineShoulder", r.arm_point(s, 0), "upper-arm-" + side)
        r.add("Elbow" + S, "Shoulder" + S, r.arm_point(s, 0.165), "forearm-" + side)
        r.add("Wrist" + S, "Elbow" + S, r.arm_point(s, 0.315), "hand-" + side)
        r.add("Hand" + S, "Wrist" + S, r.arm_point(s, 0.35))
        r.add("HandTip" + S, "Hand" + S, r.arm_point(s, 0.41))
        r.add("Thumb" + S, "Hand" + S, r.lerp(r.arm_point(s, 0.35), r.v(0, 0.8, 0.06), 0.1))
        r.add("Hip" + S, "SpineBase", r.leg_point(s, "socket"), "thigh-" + side)
        r.add("Knee" + S, "Hip" + S, r.leg_point(s, "knee"), "shin-" + side)
        r.add("Ankle" + S, "Knee" + S, r.leg_point(s, "ankle"), "foot-" + side)
        r.add("Foot" + S, "Ankle" + S, r.leg_point(s, "ball"), "toe-" + side)
    return r


def autorig_pro():
    r = Rig("autorig_pro", "Blender Auto-Rig Pro deform bones (.x/.l/.r, *_stretch, c_ controllers unweighted)", 1.8,
            "A", "zup-y", jitter=0.02)
    r.add("c_traj", None, r.v(0, 0, 0), "-", False)
    r.add("root.x", "c_traj", r.v(0, 0.53, 0), "hips")
    r.add("spine_01.x", "root.x", r.v(0, 0.6, 0), "spine")
    r.add("spine_02.x", "spine_01.x", r.v(0, 0.67, 0))
    r.add("spine_03.x", "spine_02.x", r.v(0, 0.745, 0), "chest")
    r.add("neck.x", "spine_03.x", r.v(0, 0.835, 0), "neck")
    r.add("head.x", "neck.x", r.v(0, 0.89, 0), "head")
    r.add("jawbone.x", "head.x", r.v(0, 0.89, 0.03))
    for s, L, side in SIDES:
        l = "." + L.lower()
        r.add("c_eye" + l, "head.x", r.v(s * 0.03, 0.93, 0.06), "-", False)
        r.add("shoulder" + l, "spine_03.x", r.v(s * 0.02, 0.8, 0.01), "shoulder-" + side)
        r.add("arm_stretch" + l, "shoulder" + l, r.arm_point(s, 0), "upper-arm-" + side)
        r.add("arm_twist" + l, "arm_stretch" + l, r.arm_point(s, 0.05))
        r.add("forearm_stretch" + l, "arm_stretch" + l, r.arm_point(s, 0.165), "forearm-" + side)
        r.add("forearm_twist" + l, "forearm_stretch" + l, r.arm_point(s, 0.27))
        r.add("hand" + l, "forearm_stretch" + l, r.arm_point(s, 0.315), "hand-" + side)
        r.fingers(s, "hand" + l, lambda f, k: "c_%s%d%s" % (f, k, l))
        r.add("thigh_stretch" + l, "root.x", r.leg_point(s, "socket"), "thigh-" + side)
        r.add("thigh_twist" + l, "thigh_stretch" + l, r.lerp(r.leg_point(s, "socket"), r.leg_point(s, "knee"), 0.2))
        r.add("leg_stretch" + l, "thigh_stretch" + l, r.leg_point(s, "knee"), "shin-" + side)
        r.add("leg_twist" + l, "leg_stretch" + l, r.lerp(r.leg_point(s, "knee"), r.leg_point(s, "ankle"), 0.8))
        r.add("foot" + l, "leg_stretch" + l, r.leg_point(s, "ankle"), "foot-" + side)
        r.add("toes_01" + l, "foot" + l, r.leg_point(s, "ball"), "toe-" + side)
        r.add("c_foot_ik" + l, "c_traj", r.leg_point(s, "ankle"), "-", False)
        r.add("c_leg_pole" + l, "c_traj", r.lerp(r.leg_point(s, "knee"), r.v(0, 0.28, 0.4), 0.6), "-", False)
    return r


def valve_biped():
    r = Rig("valve_biped", "Source engine ValveBiped (ValveBiped.Bip01_*, Spine4, Neck1, Head1; inches, Z-up +Y)", 72.0,
            "T", "zup+y")
    p = "ValveBiped.Bip01_"
    r.add(p + "Pelvis", None, r.v(0, 0.53, 0), "hips")
    r.add(p + "Spine", p + "Pelvis", r.v(0, 0.57, 0), "spine")
    r.add(p + "Spine1", p + "Spine", r.v(0, 0.63, 0))
    r.add(p + "Spine2", p + "Spine1", r.v(0, 0.69, 0))
    r.add(p + "Spine4", p + "Spine2", r.v(0, 0.745, 0), "chest")
    r.add(p + "Neck1", p + "Spine4", r.v(0, 0.835, 0), "neck")
    r.add(p + "Head1", p + "Neck1", r.v(0, 0.89, 0), "head")
    for s, L, side in SIDES:
        q = p + L + "_"
        r.add(q + "Clavicle", p + "Spine4", r.v(s * 0.02, 0.8, 0), "shoulder-" + side)
        r.add(q + "UpperArm", q + "Clavicle", r.arm_point(s, 0), "upper-arm-" + side)
        r.add(q + "Forearm", q + "UpperArm", r.arm_point(s, 0.165), "forearm-" + side)
        r.add(q + "Hand", q + "Forearm", r.arm_point(s, 0.315), "hand-" + side)
        r.add(q + "Ulna", q + "Forearm", r.arm_point(s, 0.24))
        r.add(q + "Wrist", q + "Forearm", r.arm_point(s, 0.31))
        order = ["thumb", "index", "middle", "ring", "pinky"]
        r.fingers(s, q + "Hand", lambda f, k: "%sFinger%d%s" % (q, order.index(f), "" if k == 1 else str(k - 1)))
        r.add(q + "Thigh", p + "Pelvis", r.leg_point(s, "socket"), "thigh-" + side)
        r.add(q + "Calf", q + "Thigh", r.leg_point(s, "knee"), "shin-" + side)
        r.add(q + "Foot", q + "Calf", r.leg_point(s, "ankle"), "foot-" + side)
        r.add(q + "Toe0", q + "Foot", r.leg_point(s, "ball"), "toe-" + side)
    r.add("ValveBiped.weapon_bone", p + "R_Hand", r.arm_point(-1, 0.34))
    return r


class ChibiRig(Rig):
    """Stylised proportions: legs at 60% of their length, a head twice as tall."""

    def ymap(self, y):
        if y <= 0.53:
            return y * 0.6
        if y <= 0.835:
            return 0.318 + (y - 0.53)
        return 0.623 + (y - 0.835) * 2.0


def blender_metarig_chibi():
    r = ChibiRig("metarig_chibi", "Blender human metarig names (spine.00N, upper_arm.L, shin.L), stylised chibi "
                 "proportions, arms nearly down", 1.2, "D", "zup-y")
    names = ["spine", "spine.001", "spine.002", "spine.003", "spine.004", "spine.005", "spine.006"]
    ys = [0.53, 0.6, 0.67, 0.745, 0.835, 0.86, 0.9]
    gts = ["hips", "spine", "-", "chest", "neck", "-", "head"]
    prev = None
    for n, y, g in zip(names, ys, gts):
        prev = r.add(n, prev, r.v(0, y, 0), g)
    r.add("face", "spine.006", r.v(0, 0.9, 0.02))
    for s, L, side in SIDES:
        sfx = "." + L
        r.add("eye" + sfx, "face", r.v(s * 0.03, 0.93, 0.06))
        r.add("breast" + sfx, "spine.003", r.v(s * 0.06, 0.72, 0.06))
        r.add("pelvis" + sfx, "spine", r.v(s * 0.05, 0.53, 0.03))
        r.add("shoulder" + sfx, "spine.003", r.v(s * 0.02, 0.8, 0.02), "shoulder-" + side)
        r.add("upper_arm" + sfx, "shoulder" + sfx, r.arm_point(s, 0), "upper-arm-" + side)
        r.add("forearm" + sfx, "upper_arm" + sfx, r.arm_point(s, 0.165), "forearm-" + side)
        r.add("hand" + sfx, "forearm" + sfx, r.arm_point(s, 0.315), "hand-" + side)
        pal = {"index": "01", "middle": "02", "ring": "03", "pinky": "04"}
        fname = {"thumb": "thumb", "index": "f_index", "middle": "f_middle", "ring": "f_ring", "pinky": "f_pinky"}
        r.fingers(s, "hand" + sfx, lambda f, k: "%s.%02d%s" % (fname[f], k, sfx),
                  metacarpal=lambda f: "palm.%s%s" % (pal[f], sfx))
        r.add("thigh" + sfx, "spine", r.leg_point(s, "socket"), "thigh-" + side)
        r.add("shin" + sfx, "thigh" + sfx, r.leg_point(s, "knee"), "shin-" + side)
        r.add("foot" + sfx, "shin" + sfx, r.leg_point(s, "ankle"), "foot-" + side)
        r.add("toe" + sfx, "foot" + sfx, r.leg_point(s, "ball"), "toe-" + side)
        r.add("heel.02" + sfx, "shin" + sfx, r.leg_point(s, "heel"), "-", False)
    return r


ALL = [mixamo, lambda: unreal(4), lambda: unreal(5), rigify, vroid, daz, character_creator, biped, godot,
       unity_starter, humanik, cmu, smpl, mmd, mblab, makehuman, simple_game, quadruped, kinect, autorig_pro, valve_biped, blender_metarig_chibi,
       ready_player_me, ue_leaf_tips]

if __name__ == "__main__":
    for make in ALL:
        rig = make()
        rig.write()
        print("wrote", rig.key, len(rig.bones), "bones")
