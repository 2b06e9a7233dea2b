#!/usr/bin/env python3
"""Writes every thesis case of docs/model.md section 5 as a spacecraft file under data/.

The files are the source of truth once written; this script keeps the ~90 of them
consistent (same SFU, Shuttle and array data everywhere) and records how each number was
derived. Run from the repository root: scripts/make-data.py
"""
import math
import os

ROOT = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "data")
PERIOD_MIN = 90.0
K1 = 1.87510407  # first cantilever root


def fmt(v):
    if isinstance(v, bool):
        return "true" if v else "false"
    if isinstance(v, str):
        return '"' + v + '"'
    if isinstance(v, (list, tuple)):
        return "[" + ", ".join(fmt(x) for x in v) + "]"
    if isinstance(v, int):
        return str(v)
    r = repr(float(v))
    if "e" not in r and "." not in r:
        r += ".0"
    return r


def table(name, keys, comments=None, array=False):
    out = ["", ("[[%s]]" if array else "[%s]") % name]
    for k, v in keys.items():
        line = "%s = %s" % (k, fmt(v))
        if comments and k in comments:
            line += "  # " + comments[k]
        out.append(line)
    return out


class Case:
    def __init__(self, path, title, notes=()):
        self.path, self.title, self.notes = path, title, list(notes)
        self.lines = []

    def add(self, lines):
        self.lines += lines

    def write(self):
        text = ["# " + self.title] + ["# " + n for n in self.notes]
        text += ["", "title = " + fmt(self.title)] + self.lines
        full = os.path.join(ROOT, self.path)
        os.makedirs(os.path.dirname(full), exist_ok=True)
        with open(full, "w") as f:
            f.write("\n".join(text) + "\n")


def orbit(e=0.0, period=PERIOD_MIN, theta0=None):
    k = {"eccentricity": e, "period_min": period}
    if theta0 is not None:
        k["true_anomaly_deg"] = theta0
    return table("orbit", k)


def body(m, J, length=None, reference=None, comment=None):
    k = {"mass_kg": m, "j1_kgm2": J[0], "j2_kgm2": J[1], "j3_kgm2": J[2]}
    if length is not None:
        k["length_m"] = length
    c = {}
    if reference is not None:
        k["reference"] = reference
        if comment:
            c["reference"] = comment
    return table("central_body", k, c)


def appendage(keys, slews=None, deployment=None, comments=None):
    # Every thesis case is the thesis' model: no stress stiffening (docs/model.md section 2.3).
    items = list(keys.items())
    at = [k for k, _ in items].index("type") + 1
    keys = dict(items[:at] + [("geometric_stiffening", False)] + items[at:])
    comments = dict(comments or {})
    comments["geometric_stiffening"] = "the thesis' model, no stress stiffening (docs/model.md section 2.3)"
    out = table("appendage", keys, comments, array=True)
    for ax, s in (slews or {}).items():
        out += table("appendage.slew_" + ax, s)
    if deployment:
        out += table("appendage.deployment", deployment)
    return out


def initial(**kv):
    return table("initial", kv) if kv else []


def run(**kv):
    return table("run", kv)


def minutes_of_anomaly(deg):
    """Circular orbit: true anomaly is proportional to time."""
    return deg / 360.0 * PERIOD_MIN


# ---------------------------------------------------------------- Chapter 3 and 4
def test_config1_plates(m, l, d, L):
    """Two identical rigid rectangular plates (docs/model.md section 5, Ch. 3): along +-x0 at +-L,
    width 2d along y0 at alpha = 0, each free to rotate about its long axis z_i."""
    out = []
    for side, name in ((+1, "plate+"), (-1, "plate-")):
        out += appendage(
            {"name": name, "type": "plate", "mass_kg": m, "length_m": l, "width_m": 2 * d,
             "hinge_m": [side * L, 0.0, 0.0], "z_axis": "+x0" if side > 0 else "-x0",
             "y_axis": "+y0", "plate_modes": []},
            slews={"z": {"mode": "free"}})
    return out


ORIENT = {  # docs/model.md section 5: body axes x0, y0, z0 along the orbital axes
    "a": ["+X", "+Y", "+Z"], "b": ["+X", "+Z", "-Y"], "c": ["+Y", "-X", "+Z"],
    "d": ["+Y", "+Z", "+X"], "e": ["-Z", "+X", "-Y"], "f": ["+Z", "+Y", "-X"],
}

# Parameter sets of Chapter 4: (J01, J02, J03 [kg m^2], m [kg], l [m], d [m], L [m]).
# The thesis' values are in its lost diagrams; these are [choice]s that meet or violate the
# stability conditions, checked through the stiffness matrix K by tests/io/data_files_test.cpp.
NOMINAL = (500.0, 600.0, 700.0, 20.0, 3.0, 0.5, 1.0)      # Test Config 1 of data/ch3
YAW_WEAK = (500.0, 700.0, 680.0, 20.0, 2.0, 1.5, 1.0)     # (a): J03 < J02, wide plates
SHORT_WIDE_C = (600.0, 500.0, 700.0, 5.0, 0.5, 1.5, 1.0)  # (c) stable
SHORT_WIDE_E = (700.0, 500.0, 600.0, 5.0, 0.5, 1.5, 1.0)  # (e) stable
SHORT_WIDE_F = (700.0, 600.0, 500.0, 5.0, 0.5, 1.5, 1.0)  # (f): body stable, plates not


def ch4_case(path, title, orient, params, init, orbits, notes=()):
    J1, J2, J3, m, l, d, L = params
    notes = list(notes) + ["[choice] parameters: J0 = %g, %g, %g kg m^2, plates m = %g kg, l = %g m, 2d = %g m, L = %g m."
                           % (J1, J2, J3, m, l, 2 * d, L)]
    c = Case(path, title, notes)
    c.add(orbit())
    c.add(body(1000.0, [J1, J2, J3], reference=ORIENT[orient],
               comment="orientation (%s): x0, y0, z0 along these orbital axes" % orient))
    c.add(test_config1_plates(m, l, d, L))
    c.add(initial(**init))
    c.add(run(orbits=orbits, step_deg=1.0))
    c.write()


def write_ch3():
    c = Case("ch3/config1.toml", "Test Configuration 1 (Section 3.1): central body and two rigid plates free to rotate about x0",
             ["5 DOF: yaw, roll, pitch, alpha1_z, alpha2_z; circular orbit; a small roll disturbance."])
    c.add(orbit())
    c.add(body(1000.0, [500.0, 600.0, 700.0]))
    c.add(test_config1_plates(20.0, 3.0, 0.5, 1.0))
    c.add(initial(roll_deg=1.0))
    c.add(run(orbits=2, step_deg=1.0))
    c.write()

    # Test Configuration 2: cylinder (J02 = J03) with two beams at its end centres along
    # x0 (the local vertical), first cantilever mode in the orbit plane (along y0).
    m0, L, m, l = 1000.0, 1.5, 10.0, 10.0
    rs = 20.0  # clamped cantilever frequency / orbital rate [choice]
    n = 2 * math.pi / (PERIOD_MIN * 60)
    ei = rs ** 2 * n ** 2 * m * l ** 3 / K1 ** 4
    c = Case("ch3/config2.toml", "Test Configuration 2 (Section 3.2): cylinder with two beams, planar pitch and in-plane vibration, elliptic orbit",
             ["[choice] m0 1000 kg, J0 = 200, 800, 800 kg m^2, L 1.5 m, beams 10 kg, 10 m,",
              "first-mode frequency 20 x orbital rate: EI = rs^2 n^2 m l^3 / k1^4 = %.6g N m^2; e = 0.1." % ei])
    c.add(orbit(e=0.1))
    c.add(body(m0, [200.0, 800.0, 800.0], length=2 * L))
    for side, name in ((+1, "beam1"), (-1, "beam2")):
        c.add(appendage({"name": name, "type": "beam", "mass_kg": m, "length_m": l,
                         "ei_x_nm2": ei, "ei_y_nm2": ei, "hinge_m": [side * L, 0.0, 0.0],
                         "z_axis": "+x0" if side > 0 else "-x0", "y_axis": "+z0" if side > 0 else "-z0",
                         "modes_x": 1, "modes_y": 0},
                        comments={"modes_x": "x_i = +y0: in the orbit plane"}))
    c.add(initial(u1_x1_m=0.1))
    c.add(run(orbits=1, step_deg=1.0))
    c.write()


def write_ch4():
    dist = {"roll_deg": 3.0, "pitch_deg": 3.0, "alpha1_z_deg": 3.0}
    dist_note = "[choice] initial roll = pitch = alpha1 = 3 deg (the thesis names no disturbance here)."
    ch4_case("ch4/orientation-a-stable.toml", "Figure 4-2: stable response about orientation (a)", "a",
             NOMINAL, {"roll_deg": 3.0, "alpha1_z_deg": 3.0}, 3,
             ["Both conditions (4.17) met; initial roll = alpha1 = 3 deg (thesis)."])
    ch4_case("ch4/orientation-a-unstable.toml", "Figure 4-3: unstable response about orientation (a)", "a",
             YAW_WEAK, {"roll_deg": 3.0}, 2,
             ["Second condition (4.17) violated (J03 < J02 with wide plates): unstable in yaw;",
              "initial roll 3 deg (thesis)."])
    ch4_case("ch4/orientation-b.toml", "Figure 4-4: unstable response about orientation (b)", "b",
             YAW_WEAK, {"roll_deg": 3.0}, 2,
             ["Always unstable; parameters as in Figure 4-3 (thesis); initial roll 3 deg [choice]."])
    ch4_case("ch4/orientation-c-stable.toml", "Figure 4-5: stable response about orientation (c), short and wide plates", "c",
             SHORT_WIDE_C, dist, 2, [dist_note])
    ch4_case("ch4/orientation-c-unstable.toml", "Figure 4-6: unstable (pitch) response about orientation (c)", "c",
             (600.0, 500.0, 700.0, 20.0, 3.0, 0.5, 1.0), dist, 2,
             ["First condition (4.20) violated by larger, heavier plates.", dist_note])
    ch4_case("ch4/orientation-d.toml", "Figure 4-7: unstable response about orientation (d)", "d",
             NOMINAL, dist, 2, ["Always unstable.", dist_note])
    ch4_case("ch4/orientation-e-stable.toml", "Figure 4-8: stable response about orientation (e), short and wide plates", "e",
             SHORT_WIDE_E, dist, 2, [dist_note])
    ch4_case("ch4/orientation-e-unstable.toml", "Figure 4-9: unstable response about orientation (e)", "e",
             NOMINAL, dist, 3, ["Conditions (4.23) not met.", dist_note])
    ch4_case("ch4/orientation-f.toml", "Figure 4-10: unstable response about orientation (f)", "f",
             SHORT_WIDE_F, dist, 2,
             ["Always unstable; with these parameters only the plate rotations are.", dist_note])


# ---------------------------------------------------------------- Chapter 5
CH5 = {  # case: (eps_m, Dtheta deg, eps_l, Dalpha deg, r_s, alpha0 deg, psi0 deg, U(0) = 2 u1_x1 / l), figure
    1: ((0.02, 10.0, 3.0, 30.0, 60.0, 0.0, 0.0, 0.0), "5-2"),
    2: ((0.02, 10.0, 3.0, 30.0, 60.0, 0.0, 5.7, 0.1), "5-3"),
    3: ((0.02, 5.0, 2.0, 30.0, 120.0, 0.0, 0.0, 0.0), "5-4"),
    4: ((0.02, 5.0, 2.0, 30.0, 120.0, 0.0, 5.7, 0.1), "5-5"),
    5: ((0.02, 10.0, 5.0, 30.0, 60.0, 0.0, 5.7, 0.1), "5-6"),
    6: ((0.02, 10.0, 3.0, 30.0, 60.0, 60.0, 0.0, 0.1), "5-7"),
    7: ((0.02, 10.0, 3.0, 45.0, 60.0, 0.0, 5.7, 0.1), "5-8"),
    8: ((0.02, 5.0, 3.0, 30.0, 60.0, 0.0, 5.7, 0.1), "5-9"),
}


CH5_U_NOTES = [  # why u1_x1(0) = U(0) l / 2 (issue 15 section 1, docs/butenin.md "The thesis' U")
    "[reading] u(0) = 0.1 is the thesis' printed U(0) = 2 u1_x1 / l (tip deflection / l): u1_x1_m = U(0) l / 2.",
    "The prose says U = u1 / l, 'half the tip deflection over its length' (lines 2270-2272), but every",
    "printed U number is twice u1_x1 / l while the pitch terms and frequencies agree, and the pitch response",
    "to the initial deflection (which does not depend on how U is scaled) decides it: Case 2 after the slew",
    "(lines 2657-2658) 'psi = -0.0798 + 0.1257 sin(1.4376 theta ..) - 0.0082 sin(..)', 'U = .. 0.0821 sin(..)'",
    "is dsdsa-butenin's 0.1259 / 1.4373 / 0.0078 / U 0.0808 with u1_x1(0) = 0.05 l, against 0.1358 / 1.4355 /",
    "0.0174 / U 0.1798 with 0.1 l; Case 4 (lines 2735-2736: 0.1157 / 1.4332 / 0.0043 / 0.0783) gives",
    "0.1152 / 1.4332 / 0.0041 / 0.0778 with 0.05 l, 0.1206 / 1.4323 / 0.0092 / 0.1754 with 0.1 l.",
]


def write_ch5():
    m0, L = 1000.0, 1.0
    n = 2 * math.pi / (PERIOD_MIN * 60)
    for case, ((em, dth, el, da, rs, a0, psi0, u0), fig) in CH5.items():
        m1, l = em * m0, el * L
        ei = rs ** 2 * n ** 2 * m1 * l ** 3 / K1 ** 4
        T = minutes_of_anomaly(dth)
        c = Case("ch5/case%d.toml" % case,
                 "Figure %s: Chapter 5 Case %d (slewing beam, Butenin comparison)" % (fig, case),
                 ["eps_m %g, Dtheta %g deg, eps_l %g, Dalpha %g deg, r_s %g, alpha0 %g deg, psi(0) %g deg, u(0) = U(0) %g."
                  % (em, dth, el, da, rs, a0, psi0, u0),
                  "[choice] m0 = 1000 kg, L = 1 m: J0 = (0.1, 0.5, 0.6) m0 L^2; m1 = eps_m m0; period 90 min.",
                  "EI = r_s^2 n^2 m1 l^3 / k1^4 with n = 2 pi / 5400 s, k1 = 1.87510407.",
                  "Slew over Dtheta of true anomaly = %g min (circular orbit)." % T]
                 + (CH5_U_NOTES if u0 else []))
        c.add(orbit())
        c.add(body(m0, [0.1 * m0 * L * L, 0.5 * m0 * L * L, 0.6 * m0 * L * L], length=2 * L))
        c.add(appendage({"name": "beam", "type": "beam", "mass_kg": m1, "length_m": l,
                         "ei_x_nm2": ei, "ei_y_nm2": ei, "hinge_m": [L, 0.0, 0.0],
                         "z_axis": "+x0", "y_axis": "+z0", "modes_x": 1, "modes_y": 0},
                        slews={"y": {"mode": "prescribed", "profile": "sinusoidal", "from_deg": a0,
                                     "to_deg": a0 + da, "start_min": 0.0, "duration_min": T}},
                        comments={"y_axis": "x_i = +y0: in-plane deflection; slew about y_i = +z0",
                                  "ei_x_nm2": "r_s = %g" % rs}))
        init = {}
        if psi0:
            init["pitch_deg"] = psi0
        if u0:
            init["u1_x1_m"] = 0.5 * u0 * l  # U(0) l / 2: CH5_U_NOTES
        c.add(initial(**init))
        c.add(run(theta_end_deg=360.0, step_deg=0.25))
        c.write()


# ---------------------------------------------------------------- Chapter 6
SFU_BODY = (4000.0, [4250.0, 9290.0, 11150.0], 5.0)
SFU_EI = 6572.0
SFU_WIDTH = 2.4
SFU_NOTES = ["SFU (Section 6.3): body 4000 kg, J0 4250, 9290, 11150 kg m^2, 5 m; paddles 60 kg, 10 m, 2.4 m,",
             "EI 6572 N m^2 given as the plate's D = EI / width = %.6g N m [choice]; one mode uniform across" % (SFU_EI / SFU_WIDTH),
             "the width; circular orbit, 90 min; starts at perigee at rest in the orbital frame [choice].",
             "Appendage 1 is the lower paddle (u1, toward the Earth), 2 the upper (u2), as in the thesis."]
SFU_FRAMES = {  # orientation: ((z, y) of the lower paddle, (z, y) of the upper paddle)
    # A: plates in the orbit plane (x_i = +z0 for both: a positive slew swings both toward +z0, a V).
    "A": (("-x0", "+y0"), ("+x0", "-y0")),
    # B and C: plates in the x0-z0 plane, hinge lines along z0: a positive slew turns both
    # the same sense about +z0 (a Z).
    "B": (("-x0", "+z0"), ("+x0", "+z0")),
    "C": (("-x0", "+z0"), ("+x0", "+z0")),
}
SFU_REFERENCE = {"A": None, "B": None, "C": ["-Z", "+Y", "+X"]}


def sfu_case(path, title, orient, notes=(), deploy=None, slew=None, failed_deploy=(), failed_slew=(),
             init=None, theta_end=360.0, step=1.0, length=10.0):
    """deploy = (from_m, to_m, minutes); slew = (from_deg, to_deg, minutes);
    failed_* name the paddles ("lower", "upper") whose maneuver fails."""
    c = Case(path, title, list(notes) + SFU_NOTES)
    c.add(orbit())
    m, J, blen = SFU_BODY
    ref = SFU_REFERENCE[orient]
    c.add(body(m, J, length=blen, reference=ref,
               comment="Orientation C: the SFU rolled 90 deg from B (x0 along -Z)" if ref else None))
    for k, name in enumerate(("lower", "upper")):
        z, y = SFU_FRAMES[orient][k]
        keys = {"name": name, "type": "plate", "mass_kg": 60.0, "length_m": 10.0, "width_m": SFU_WIDTH,
                "d_nm": SFU_EI / SFU_WIDTH, "hinge_m": [(-1 if k == 0 else 1) * 2.5, 0.0, 0.0],
                "z_axis": z, "y_axis": y, "plate_modes": [[1, 0]]}
        if not deploy and length != 10.0:
            keys["deployed_m"] = length
        slews = None
        if slew:
            slews = {"y": {"mode": "prescribed", "profile": "sinusoidal", "from_deg": slew[0],
                           "to_deg": slew[1], "start_min": 0.0, "duration_min": slew[2]}}
            if name in failed_slew:
                slews["y"]["failed"] = True
        dep = None
        if deploy:
            dep = {"from_m": deploy[0], "to_m": deploy[1], "start_min": 0.0, "duration_min": deploy[2]}
            if name in failed_deploy:
                dep["failed"] = True
        c.add(appendage(keys, slews=slews, deployment=dep))
    c.add(initial(**(init or {})))
    c.add(run(theta_end_deg=theta_end, step_deg=step))
    c.write()


def write_sfu():
    d = "ch6/sfu/"
    for p, T in (("a", 15.0), ("b", 7.5), ("c", 2.5)):
        sfu_case(d + "fig6-06%s.toml" % p, "Figure 6-6(%s): SFU Orientation A, both paddles deploy 1 -> 10 m in %g min" % (p, T),
                 "A", deploy=(1.0, 10.0, T), theta_end=180.0)
    sfu_case(d + "fig6-07.toml", "Figure 6-7: SFU Orientation A, only the upper paddle deploys (15 min)", "A",
             deploy=(1.0, 10.0, 15.0), failed_deploy=("lower",), theta_end=270.0)
    for p, r in (("a", 1.0), ("b", 5.0), ("c", 10.0)):
        sfu_case(d + "fig6-08%s.toml" % p, "Figure 6-8(%s): SFU Orientation A, deployment in 15 min with initial roll %g deg" % (p, r),
                 "A", deploy=(1.0, 10.0, 15.0), init={"roll_deg": r}, theta_end=720.0)
    for p, T in (("a", 15.0), ("b", 2.5)):
        sfu_case(d + "fig6-09%s.toml" % p, "Figure 6-9(%s): SFU Orientation B, both paddles deploy in %g min" % (p, T),
                 "B", deploy=(1.0, 10.0, T), theta_end=180.0, step=0.25)
    sfu_case(d + "fig6-10.toml", "Figure 6-10: SFU Orientation B, deployment in 15 min with initial roll 1 deg", "B",
             deploy=(1.0, 10.0, 15.0), init={"roll_deg": 1.0}, theta_end=360.0)
    sfu_case(d + "fig6-11.toml", "Figure 6-11: SFU Orientation B, retrieval 10 -> 1 m in 15 min", "B",
             deploy=(10.0, 1.0, 15.0), theta_end=180.0)
    sfu_case(d + "fig6-12a.toml", "Figure 6-12(a): SFU Orientation C, retrieval in 12 min, no disturbance", "C",
             ["The caption says 12 min (the prose 15); the caption is followed."],
             deploy=(10.0, 1.0, 12.0), theta_end=180.0)
    sfu_case(d + "fig6-12b.toml", "Figure 6-12(b): SFU Orientation C, retrieval in 12 min, initial yaw 3 deg", "C",
             ["The caption says 12 min (the prose 15); the caption is followed."],
             deploy=(10.0, 1.0, 12.0), init={"yaw_deg": 3.0}, theta_end=180.0)
    # Slews of the fully deployed paddles (docs/model.md section 5 [choice]: -30 -> +30 nominal).
    sfu_case(d + "fig6-15.toml", "Figure 6-15: SFU Orientation A, both paddles slew -30 -> +30 deg in 15 min (a V)", "A",
             slew=(-30.0, 30.0, 15.0))
    sfu_case(d + "fig6-16.toml", "Figure 6-16: SFU Orientation A, both paddles slew -30 -> +30 deg in 1 min", "A",
             slew=(-30.0, 30.0, 1.0))
    sfu_case(d + "fig6-17.toml", "Figure 6-17: SFU Orientation A, slew in 15 min, upper paddle fails to slew", "A",
             slew=(-30.0, 30.0, 15.0), failed_slew=("upper",))
    sfu_case(d + "fig6-18.toml", "Figure 6-18: SFU Orientation A, lower paddle slews in 1 min, upper failed", "A",
             slew=(-30.0, 30.0, 1.0), failed_slew=("upper",))
    sfu_case(d + "fig6-19a.toml", "Figure 6-19(a): SFU Orientation B, both paddles slew -30 -> +30 deg in 15 min (a Z)", "B",
             slew=(-30.0, 30.0, 15.0))
    sfu_case(d + "fig6-19b.toml", "Figure 6-19(b): SFU Orientation B, lower paddle slews, upper failed", "B",
             slew=(-30.0, 30.0, 15.0), failed_slew=("upper",))
    sfu_case(d + "fig6-20a.toml", "Figure 6-20(a): SFU Orientation B, both paddles slew 0 -> 60 deg in 15 min", "B",
             slew=(0.0, 60.0, 15.0))
    sfu_case(d + "fig6-20b.toml", "Figure 6-20(b): SFU Orientation B, 0 -> 60 deg slew, upper paddle failed", "B",
             slew=(0.0, 60.0, 15.0), failed_slew=("upper",))
    # Combined deployment and slew.
    for p, T in (("a", 15.0), ("b", 2.5)):
        sfu_case(d + "fig6-21%s.toml" % p, "Figure 6-21(%s): SFU Orientation A, deployment 1 -> 10 m and slew -30 -> +30 deg in %g min" % (p, T),
                 "A", deploy=(1.0, 10.0, T), slew=(-30.0, 30.0, T))
        sfu_case(d + "fig6-22%s.toml" % p, "Figure 6-22(%s): SFU Orientation A, deployment and slew in %g min, upper paddle fails to slew" % (p, T),
                 "A", deploy=(1.0, 10.0, T), slew=(-30.0, 30.0, T), failed_slew=("upper",))
        sfu_case(d + "fig6-23%s.toml" % p, "Figure 6-23(%s): SFU Orientation B, deployment 1 -> 10 m and slew -30 -> +30 deg in %g min" % (p, T),
                 "B", deploy=(1.0, 10.0, T), slew=(-30.0, 30.0, T))
        sfu_case(d + "fig6-24%s.toml" % p, "Figure 6-24(%s): SFU Orientation B, deployment and slew in %g min, upper paddle fails to slew" % (p, T),
                 "B", deploy=(1.0, 10.0, T), slew=(-30.0, 30.0, T), failed_slew=("upper",))
    sfu_case(d + "fig6-25.toml", "Figure 6-25: SFU Orientation B, deployment and 0 -> 60 deg slew in 15 min", "B",
             deploy=(1.0, 10.0, 15.0), slew=(0.0, 60.0, 15.0))


SHUTTLE_NOTES = ["Shuttle (Section 6.4): Orbiter 79,710 kg, Ixx 1,077,195, Iyy 8,284,868, Izz 8,662,178 kg m^2,",
                 "Lagrange orientation; beam 129 kg, 33 m, EI 436 N m^2 both ways, two modes each way;",
                 "e = 0.1, period 90 min; starts at perigee at rest in the orbital frame [choice];",
                 "hinge at the Orbiter's centre of mass [choice]. u1_x = deflection along x_i, u1_y along y_i."]


def shuttle_case(path, title, notes=(), axes=None, orientation=None, deploy=None, slew=None, init=None,
                 orbits=2):
    c = Case(path, title, list(notes) + SHUTTLE_NOTES)
    c.add(orbit(e=0.1))
    c.add(body(79710.0, [1077195.0, 8284868.0, 8662178.0]))
    keys = {"name": "beam", "type": "beam", "mass_kg": 129.0, "length_m": 33.0, "ei_x_nm2": 436.0,
            "ei_y_nm2": 436.0, "hinge_m": [0.0, 0.0, 0.0]}
    if orientation:
        keys["orientation_deg"] = orientation
    else:
        keys["z_axis"], keys["y_axis"] = axes or ("+z0", "+y0")
    keys["modes_x"] = 2
    keys["modes_y"] = 2
    slews = None
    if slew:
        slews = {"y": {"mode": "prescribed", "profile": "sinusoidal", "from_deg": 0.0, "to_deg": 90.0,
                       "start_min": 0.0, "duration_min": slew}}
    dep = {"from_m": 3.0, "to_m": 33.0, "start_min": 0.0, "duration_min": deploy} if deploy else None
    c.add(appendage(keys, slews=slews, deployment=dep))
    c.add(initial(**(init or {})))
    c.add(run(orbits=orbits, step_deg=1.0))
    c.write()


def write_shuttle():
    d = "ch6/shuttle/"
    along_on = ["Beam along the orbit normal: z_i = +z0, x_i = +x0 (local vertical), y_i = +y0 (local horizontal)."]
    shuttle_case(d + "reference.toml", "Figure 6-26: Shuttle with the 33 m beam along the orbit normal, eccentricity forcing only",
                 along_on + ["The thesis: only pitch is excited, about 12 deg within five orbits."], orbits=5)
    shuttle_case(d + "fig6-27.toml", "Figure 6-27: Shuttle beam deploys 3 -> 33 m along the orbit normal in 45 min",
                 along_on, deploy=45.0)
    shuttle_case(d + "fig6-28.toml", "Figure 6-28(a-c): Shuttle beam deploys in 45 min with a 0.4 m first-mode tip deflection along the local vertical",
                 along_on + ["Tip 0.4 m = 2 u: u1_x1_m = 0.2. Panels (a) librations, (b) vibrations, (c) tip path: one run."],
                 deploy=45.0, init={"u1_x1_m": 0.2})
    shuttle_case(d + "fig6-29a.toml", "Figure 6-29(a): Shuttle beam deploys in 45 min at 30 deg to the orbit normal in the local vertical plane",
                 ["orientation_deg = [0, 30, 0]: z_i tilted from +z0 toward +x0 (local vertical)."],
                 orientation=[0.0, 30.0, 0.0], deploy=45.0)
    shuttle_case(d + "fig6-29b.toml", "Figure 6-29(b): Shuttle beam deploys in 45 min at 30 deg to the orbit normal in the local horizontal plane",
                 ["orientation_deg = [-30, 0, 0]: z_i tilted from +z0 toward +y0 (local horizontal)."],
                 orientation=[-30.0, 0.0, 0.0], deploy=45.0)
    shuttle_case(d + "fig6-29c.toml", "Figure 6-29(c): Shuttle beam deploys in 7.5 min at 30 deg to the orbit normal in the local horizontal plane",
                 ["orientation_deg = [-30, 0, 0]: z_i tilted from +z0 toward +y0 (local horizontal)."],
                 orientation=[-30.0, 0.0, 0.0], deploy=7.5)
    lv = ["Beam from the local vertical (z_i = +x0) to the orbit normal: slew 0 -> 90 deg about y_i = -y0",
          "(the local horizontal); x_i = +z0 at the start (u1_x normal to the orbit plane), y_i along -y0."]
    lh = ["Beam from the local horizontal (z_i = +y0) to the orbit normal: slew 0 -> 90 deg about y_i = +x0",
          "(the local vertical); x_i = +z0 at the start, y_i along +x0."]
    shuttle_case(d + "fig6-30a.toml", "Figure 6-30(a,b): Shuttle beam slews 90 deg in the local vertical plane in 45 min",
                 lv, axes=("+x0", "-y0"), slew=45.0)
    shuttle_case(d + "fig6-30c.toml", "Figure 6-30(c): Shuttle beam slews 90 deg in the local vertical plane in 7.5 min",
                 lv, axes=("+x0", "-y0"), slew=7.5)
    shuttle_case(d + "fig6-31a.toml", "Figure 6-31(a): Shuttle beam slews 90 deg in the local horizontal plane in 45 min",
                 lh, axes=("+y0", "+x0"), slew=45.0)
    shuttle_case(d + "fig6-31b.toml", "Figure 6-31(b): Shuttle beam slews 90 deg in the local horizontal plane in 7.5 min",
                 lh, axes=("+y0", "+x0"), slew=7.5)
    shuttle_case(d + "fig6-32a.toml", "Figure 6-32(a), 6-33(a): Shuttle beam deploys 3 -> 33 m and slews from the local vertical to the orbit normal in 45 min",
                 lv, axes=("+x0", "-y0"), slew=45.0, deploy=45.0)
    shuttle_case(d + "fig6-32b.toml", "Figure 6-32(b), 6-33(b): Shuttle beam deploys 3 -> 33 m and slews from the local horizontal to the orbit normal in 45 min",
                 lh, axes=("+y0", "+x0"), slew=45.0, deploy=45.0)


ARRAY_NOTES = ["Deployable array (Section 6.5) on the SFU body (4000 kg, J0 4250, 9290, 11150 kg m^2): 90 kg,",
               "6 m square, D = 1643 N m, first cantilever plate mode; [choice] a diamond hinged at a corner,",
               "diagonal 6 sqrt 2 = 8.485 m along z_i, hinge 2.5 m from the body's centre of mass; circular",
               "orbit, 90 min; starts at rest in the orbital frame. Tip 0.4 m = 2 u: u1_x1_m = 0.2."]
DIAG = 6.0 * math.sqrt(2.0)
ARRAY_FRAMES = {  # orientation: (hinge, z_axis, y_axis, slew axis) ; the slew is about y_i
    "B": ([-2.5, 0.0, 0.0], "-x0", "+y0"),  # orbit plane, diagonal toward the Earth, slew about LH
    "C": ([-2.5, 0.0, 0.0], "-x0", "+z0"),  # LV-ON plane, diagonal toward the Earth, slew about ON
    "D": ([0.0, 2.5, 0.0], "+y0", "+x0"),   # orbit plane, diagonal along LH, slew about LV
    "E": ([0.0, 2.5, 0.0], "+y0", "+z0"),   # LH-ON plane, diagonal along LH, slew about ON
}


def array_case(path, title, orient, notes=(), slew=None, tip=False, orbits=1):
    c = Case(path, title, list(notes) + ARRAY_NOTES)
    c.add(orbit())
    m, J, blen = SFU_BODY
    if orient == "A":
        c.add(body(m, J, length=blen, reference=["+Z", "+X", "+Y"],
                   comment="[choice] x0 (minor axis) along the orbit normal, z0 (major) along the local horizontal"))
        hinge, z, y = [2.5, 0.0, 0.0], "+x0", "+y0"
        slews = {"z": {"mode": "prescribed", "profile": "rotation", "from_deg": 0.0,
                       "rate_deg_per_min": -4.0, "start_min": 0.0}}
    else:
        c.add(body(m, J, length=blen))
        hinge, z, y = ARRAY_FRAMES[orient]
        slews = {"y": {"mode": "prescribed", "profile": "sinusoidal", "from_deg": slew[0], "to_deg": slew[1],
                       "start_min": 0.0, "duration_min": slew[2]}}
    c.add(appendage({"name": "array", "type": "plate", "planform": "diamond", "mass_kg": 90.0,
                     "length_m": DIAG, "width_m": DIAG, "d_nm": 1643.0, "hinge_m": hinge,
                     "z_axis": z, "y_axis": y, "plate_modes": [[1, 0]]}, slews=slews))
    c.add(initial(**({"u1_x1_m": 0.2} if tip else {})))
    c.add(run(orbits=orbits, step_deg=1.0))
    c.write()


def write_array():
    d = "ch6/array/"
    sun = ["Orientation A: array in the LV-ON plane at the start, diagonal along the orbit normal, turning about",
           "it at -4 deg/min relative to the body: fixed in inertial space, tracking the sun [choice of sign]."]
    array_case(d + "fig6-37a.toml", "Figure 6-37(a): array Orientation A, sun tracking at 4 deg/min", "A", sun, orbits=2)
    array_case(d + "fig6-37b.toml", "Figure 6-37(b): array Orientation A, sun tracking with a 0.4 m initial tip deflection", "A",
               sun, tip=True, orbits=2)
    array_case(d + "fig6-38a.toml", "Figure 6-38(a): array Orientation B, slew -30 -> +30 deg about the local horizontal in 15 min", "B",
               slew=(-30.0, 30.0, 15.0))
    array_case(d + "fig6-38b.toml", "Figure 6-38(b): array Orientation B, slew -30 -> +30 deg with a 0.4 m initial tip deflection", "B",
               slew=(-30.0, 30.0, 15.0), tip=True)
    array_case(d + "fig6-39a.toml", "Figure 6-39(a): array Orientation B, 90 deg slew from the LH-ON plane back to B in 15 min", "B",
               slew=(90.0, 0.0, 15.0))
    array_case(d + "fig6-39b.toml", "Figure 6-39(b): array Orientation B, 90 deg slew back to B in 1 min", "B",
               slew=(90.0, 0.0, 1.0))
    array_case(d + "fig6-40a.toml", "Figure 6-40(a): array Orientation C, in-plane slew -30 -> +30 deg in 15 min", "C",
               slew=(-30.0, 30.0, 15.0))
    array_case(d + "fig6-40b.toml", "Figure 6-40(b), 6-41(a): array Orientation C, slew -90 -> 0 deg (from the LH-ON plane) in 15 min", "C",
               slew=(-90.0, 0.0, 15.0))
    array_case(d + "fig6-41b.toml", "Figure 6-41(b): array Orientation C, -90 -> 0 deg slew in 15 min with a 0.4 m initial tip deflection", "C",
               slew=(-90.0, 0.0, 15.0), tip=True)
    array_case(d + "fig6-41c.toml", "Figure 6-41(c): array Orientation C, -90 -> 0 deg slew in 1 min", "C",
               slew=(-90.0, 0.0, 1.0))
    array_case(d + "fig6-42a.toml", "Figure 6-42(a): array Orientation D, slew -30 -> +30 deg about the local vertical in 15 min", "D",
               slew=(-30.0, 30.0, 15.0))
    array_case(d + "fig6-42b.toml", "Figure 6-42(b): array Orientation D, 90 deg slew from the LV-ON plane back to D in 15 min", "D",
               slew=(90.0, 0.0, 15.0))
    array_case(d + "fig6-43a.toml", "Figure 6-43(a): array Orientation D, 90 deg slew in 15 min with a 0.4 m initial tip deflection", "D",
               slew=(90.0, 0.0, 15.0), tip=True)
    array_case(d + "fig6-43b.toml", "Figure 6-43(b): array Orientation D, 90 deg slew in 1 min", "D",
               slew=(90.0, 0.0, 1.0))
    array_case(d + "fig6-44a.toml", "Figure 6-44(a), 6-45(a): array Orientation E, in-plane slew -30 -> +30 deg in 15 min", "E",
               slew=(-30.0, 30.0, 15.0))
    array_case(d + "fig6-44b.toml", "Figure 6-44(b): array Orientation E, 90 deg slew from the LV-ON plane back to E in 15 min", "E",
               slew=(90.0, 0.0, 15.0))
    array_case(d + "fig6-45b.toml", "Figure 6-45(b): array Orientation E, slew -30 -> +30 deg with a 0.4 m initial tip deflection", "E",
               slew=(-30.0, 30.0, 15.0), tip=True)
    array_case(d + "fig6-45c.toml", "Figure 6-45(c): array Orientation E, slew -30 -> +30 deg in 1 min", "E",
               slew=(-30.0, 30.0, 1.0))


def write_modi_ng():
    # Figure 6-3: Modi and Ng's satellite, two beams along the local vertical, first mode,
    # disturbed by u_x1(0) = 0.5 and u_y1(0) = 0.025 (the OCR's "U:,(0) = 0.5 and 2140) =
    # 0.025"; the geometry and stiffness are in their paper, not here).
    m0, L, m, l = 1000.0, 1.5, 10.0, 10.0
    rs = 20.0
    n = 2 * math.pi / (PERIOD_MIN * 60)
    ei = rs ** 2 * n ** 2 * m * l ** 3 / K1 ** 4
    c = Case("ch6/modi-ng/fig6-03.toml", "Figure 6-3: two beams along the local vertical (Modi and Ng), first-mode excitation",
             ["[choice] the system of data/ch3/config2.toml in a circular orbit, one mode each way; disturbance",
              "u1_x1(0) = 0.5 m and u1_y1(0) = 0.025 m read from the OCR; Modi and Ng's own data are not in the thesis text."])
    c.add(orbit())
    c.add(body(m0, [200.0, 800.0, 800.0], length=2 * L))
    for side, name in ((+1, "beam1"), (-1, "beam2")):
        c.add(appendage({"name": name, "type": "beam", "mass_kg": m, "length_m": l,
                         "ei_x_nm2": ei, "ei_y_nm2": ei, "hinge_m": [side * L, 0.0, 0.0],
                         "z_axis": "+x0" if side > 0 else "-x0", "y_axis": "+z0" if side > 0 else "-z0",
                         "modes_x": 1, "modes_y": 1}))
    c.add(initial(u1_x1_m=0.5, u1_y1_m=0.025))
    c.add(run(orbits=4, step_deg=1.0))
    c.write()


def write_ch6():
    write_modi_ng()
    write_sfu()
    write_shuttle()
    write_array()


# ---------------------------------------------------------------- beyond the thesis (issue 17)
def write_beyond_floquet():
    """A rigid body in an elliptic orbit: the Floquet chart of its periodic pitch libration
    (dsdsa-equilibria --periodic --chart; scripts/reproduce.py's PERIODIC_CHARTS)."""
    c = Case("beyond/rigid-pitch.toml",
             "Beyond the thesis: rigid body in an elliptic orbit, periodic pitch libration (Floquet chart)",
             ["Not a thesis case (issue 17): the classic eccentricity against inertia-ratio chart of the",
              "pitch libration (Zlatoustov et al. 1964; Modi and Brereton), here with the full three-axis",
              "Floquet verdict. Lagrange orientation: x0 (minor axis) along the local vertical, z0 (major)",
              "along the orbit normal; the chart sweeps j1_kgm2, K = (J2 - J1)/J3 = (900 - J1)/1000;",
              "J1 >= 100 by the triangle inequality."])
    c.add(orbit(e=0.1))
    c.add(body(1000.0, [500.0, 900.0, 1000.0]))
    c.add(run(orbits=1, step_deg=1.0))
    c.write()


def write_beyond_control():
    """Beyond the thesis (issue 16): the thesis files of Figures 6-21(a) and 6-30(a,b) with a
    [control] table (docs/model.md section 3.7), everything else as in the thesis file."""
    cases = [
        ("ch6/sfu/fig6-21a.toml", "beyond/fig6-21a-computed-torque.toml",
         "Figure 6-21(a) with attitude control, beyond the thesis: SFU Orientation A, deployment 1 -> 10 m "
         "and slew -30 -> +30 deg in 15 min, computed-torque control",
         {"law": "computed-torque", "natural_frequency_cycles_per_orbit": 10.0, "damping_ratio": 0.7}),
        ("ch6/shuttle/fig6-30a.toml", "beyond/fig6-30a-pd.toml",
         "Figure 6-30(a) with attitude control, beyond the thesis: Shuttle beam slews 90 deg in the local "
         "vertical plane in 45 min, PD control",
         {"law": "pd", "natural_frequency_cycles_per_orbit": 5.0, "damping_ratio": 0.7}),
    ]
    for src, dst, title, control in cases:
        text = open(os.path.join(ROOT, src)).read()
        after_title = text.split("\ntitle = ", 1)[1].split("\n", 1)[1]
        c = Case(dst, title, ["Beyond the thesis (not a thesis figure): data/%s with a [control] table;" % src,
                              "the torque acts on the central body (docs/model.md section 3.7)."])
        c.lines = after_title.rstrip("\n").split("\n") + table("control", control)
        c.write()


if __name__ == "__main__":
    write_ch3()
    write_ch4()
    write_ch5()
    write_ch6()
    write_beyond_floquet()
    write_beyond_control()
