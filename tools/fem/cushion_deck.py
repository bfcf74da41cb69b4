#!/usr/bin/env python3
"""Write an OpenRadioss deck (starter DECK_0000.rad + engine DECK_0001.rad) for a
Cushion scene: the fabric box with its bulkheads and frame tube as membrane
shells, the chambers as communicating uniform-pressure volumes
(/MONVOL/COMMU1) with the scene's vents, bulkhead openings and leakage, the
frame as an adiabatic gas volume, the impactor as a rigid sphere or plate with
its mass and impact velocity, the ground as a rigid wall with friction, and
time-history output of what the comparison needs.

    tools/fem/cushion_deck.py SCENE.yaml OUTDIR [--mesh 0.05] [--name DECK]
                              [--end 0.4] [--th-dt 1e-4]

Python 3 standard library plus PyYAML (Debian python3-yaml).  Units in the
deck: kg, m, s, Pa.  The fabric properties and every modelling choice are
stated in tools/fem/README.md ("The FEM model"); the deck repeats them in its
comments.  Nothing here runs OpenRadioss.
"""
import argparse
import json
import math
import os
import re
import sys

try:
    import yaml
except ImportError:  # pragma: no cover
    sys.exit("cushion_deck.py needs PyYAML (apt-get install python3-yaml)")

# ---------------------------------------------------------------------------
# fabric (paper Sec. 3.2.1, Table 1: lightweight MP-131, the one the paper's
# FEM mimicked).  Force-strain coefficients are the slope of force vs strain
# of a 30 mm wide strip over 0-1 % strain: N per unit strain for 30 mm width.
FABRIC = {
    "warp_coefficient_N": 20.2e3,   # Table 1, lightweight, warp
    "weft_coefficient_N": 1.93e3,   # Table 1, lightweight, weft
    "strip_width_m": 0.030,         # Sec. 3.2.1: 30 mm breaking width
    "nu12": 0.3,                    # ASSUMED (not measured in the paper)
    "g12_fraction_of_weft": 0.1,    # ASSUMED: in-plane shear modulus = 0.1 x E_weft
    # R_E of LAW19, the factor on the compressive stiffness.  A fabric carries
    # ~no compression (0.01 would say so), but on these meshes every run with a
    # reduced value went unstable (trials 2026-12-18, demonstrator m10.7-v5.5-open,
    # 0.05 m): R_E = 0.01 -- energy error -99.9 % and the time step down from 2e-5
    # to 1e-7 s within 6 ms, before the impact (the tube at 0.3 bar against the
    # slack sheets); 0.01 on the box with 1 on the tube -- the same; 0.1 on the box --
    # -19.5 % at 0.1 s and -99.9 % at 0.14 s.  R_E = 1 ran stable (-4 % at the
    # peak; the error then grows with the energy the vents carry out).  The
    # membrane has no bending stiffness, so a wall under compression still buckles;
    # what R_E = 1 adds is in-plane compressive stiffness before it buckles, which
    # makes the FEM cushion stiffer than fabric: docs/fem-comparison.md.
    "compression_reduction": 1.0,
}

# impactor shell: made rigid by /RBODY; its own mass is negligible
IMPACTOR_SHELL = {"rho": 1.0, "E": 2.0e9, "nu": 0.3, "t": 0.005}


def die(msg):
    sys.exit("cushion_deck.py: " + msg)


# ---------------------------------------------------------------------------
# units of the project's YAML (docs/input.md): "1.75 m", "0.02 m^2", "0.3 bar"
_UNITS = {
    "length": {"m": 1.0, "cm": 0.01, "mm": 0.001, "km": 1000.0},
    "area": {"m^2": 1.0, "m2": 1.0, "cm^2": 1e-4, "mm^2": 1e-6},
    "volume": {"m^3": 1.0, "l": 1e-3, "L": 1e-3, "dm^3": 1e-3},
    "mass": {"kg": 1.0, "g": 1e-3, "t": 1000.0},
    "velocity": {"m/s": 1.0, "km/h": 1 / 3.6},
    "pressure": {"Pa": 1.0, "kPa": 1e3, "MPa": 1e6, "bar": 1e5, "mbar": 100.0, "hPa": 100.0},
    "acceleration": {"m/s^2": 1.0, "m/s2": 1.0},
    "time": {"s": 1.0, "ms": 1e-3},
}


def qty(v, kind, where):
    """A physical value: a number (SI) or 'number unit'."""
    if isinstance(v, (int, float)) and not isinstance(v, bool):
        return float(v)
    if not isinstance(v, str):
        die("%s: expected a %s, got %r" % (where, kind, v))
    s = v.strip()
    if kind == "temperature":
        m = re.fullmatch(r"([-+0-9.eE]+)\s*(degC|K|°C)", s)
        if not m:
            die("%s: bad temperature %r" % (where, v))
        x = float(m.group(1))
        return x + 273.15 if m.group(2) != "K" else x
    m = re.fullmatch(r"([-+0-9.eE]+)\s*(\S*)", s)
    if not m:
        die("%s: bad %s %r" % (where, kind, v))
    x, u = float(m.group(1)), m.group(2)
    if u == "":
        return x
    if u not in _UNITS[kind]:
        die("%s: unit %r is not a %s unit this tool knows" % (where, u, kind))
    return x * _UNITS[kind][u]


def fraction(v, where):
    if isinstance(v, str) and v.strip().endswith("%"):
        return float(v.strip()[:-1]) / 100.0
    return qty(v, "length", where) if isinstance(v, str) else float(v)


def load_yaml(path):
    with open(path) as f:
        return yaml.safe_load(f)


# ---------------------------------------------------------------------------
def read_scene(scene_path):
    """Everything the deck needs from a scene + its cushion file (docs/input.md)."""
    doc = load_yaml(scene_path)
    if not isinstance(doc, dict) or "scene" not in doc:
        die("%s: not a scene file (no top-level 'scene:')" % scene_path)
    sc = doc["scene"]
    cref = sc.get("cushion")
    if isinstance(cref, str):
        cpath = os.path.join(os.path.dirname(scene_path), cref)
        cdoc = load_yaml(cpath)
    elif isinstance(cref, dict):
        cpath, cdoc = scene_path, {"cushion": cref}
    else:
        die("%s: scene.cushion missing" % scene_path)
    cu = cdoc["cushion"]
    amb = dict(cdoc.get("ambient") or {})
    amb.update(sc.get("ambient") or {})
    W = qty(cu["size"]["width"], "length", "cushion.size.width")
    L = qty(cu["size"]["length"], "length", "cushion.size.length")
    H = qty(cu["size"]["height"], "length", "cushion.size.height")
    chambers = [(c.get("name", "c%d" % i), qty(c["height"], "length", "chambers[%d].height" % i))
                for i, c in enumerate(cu["chambers"])]
    if abs(sum(h for _, h in chambers) - H) > 1e-6 * H:
        die("chamber heights do not add up to the height")
    vents = cu["vents"]
    vmin = qty(vents["area"]["min"], "area", "vents.area.min")
    vmax = qty(vents["area"]["max"], "area", "vents.area.max")
    sv = sc.get("vents") or {}
    if "area" in sv:
        va = qty(sv["area"], "area", "scene.vents.area")
    elif "opening" in sv:
        f = sv["opening"]
        f = float(f.strip()[:-1]) / 100 if isinstance(f, str) and f.strip().endswith("%") else float(f)
        va = vmin + f * (vmax - vmin)
    else:
        va = vmin if vmin == vmax else die("scene.vents: give opening or area")
    names = [n for n, _ in chambers]
    if vents["chamber"] not in names:
        die("vents.chamber %r is no chamber" % vents["chamber"])
    imp = sc["impactor"]
    impactor = {"shape": imp["shape"], "mass": qty(imp["mass"], "mass", "impactor.mass")}
    if imp["shape"] == "sphere":
        impactor["radius"] = qty(imp["radius"], "length", "impactor.radius")
    elif imp["shape"] == "plate":
        impactor["width"] = qty(imp["width"], "length", "impactor.width")
        impactor["length"] = qty(imp["length"], "length", "impactor.length")
    else:
        die("impactor.shape must be sphere or plate")
    g = qty(amb.get("gravity", 9.81), "acceleration", "ambient.gravity")
    drop = sc["drop"]
    if "impact_velocity" in drop:
        v0 = qty(drop["impact_velocity"], "velocity", "drop.impact_velocity")
    elif "height_above_top" in drop:
        v0 = math.sqrt(2 * g * qty(drop["height_above_top"], "length", "drop.height_above_top"))
    elif "height" in drop:
        v0 = math.sqrt(2 * g * (qty(drop["height"], "length", "drop.height") - H))
    else:
        die("drop: give impact_velocity, height_above_top or height")
    # position relative to the centre (docs/input.md "position:")
    pos = sc.get("position", "centre")
    xp = yp = 0.0
    dirs = {"right": (1, 0), "left": (-1, 0), "back": (0, 1), "front": (0, -1)}
    if isinstance(pos, dict):
        if "offset" in pos:
            d = qty(pos["offset"], "length", "position.offset")
            ex, ey = dirs[pos.get("direction", "right")]
            xp, yp = ex * d, ey * d
        elif "from_wall" in pos:
            d = qty(pos["from_wall"], "length", "position.from_wall")
            ex, ey = dirs[pos.get("wall", "right")]
            xp, yp = ex * (W / 2 - d), ey * (L / 2 - d)
        else:
            xp = qty(pos.get("x", 0), "length", "position.x")
            yp = qty(pos.get("y", 0), "length", "position.y")
    elif pos not in ("centre", "center"):
        die("position: %r" % pos)
    ground = sc.get("ground") or {}
    slope = ground.get("slope", 0)
    if float(str(slope).replace("deg", "").strip() or 0) != 0:
        die("ground.slope != 0 is not supported by the deck generator")
    leak = cu.get("leakage") or {}
    bulk = cu.get("bulkhead") or {}
    return {
        "scene_file": scene_path, "cushion_file": cpath,
        "name": sc.get("name", os.path.splitext(os.path.basename(scene_path))[0]),
        "W": W, "L": L, "H": H, "chambers": chambers,
        "cushion_mass": qty(cu.get("mass", 0), "mass", "cushion.mass"),
        "vent_chamber": names.index(vents["chamber"]),
        "vent_area": va, "vent_cd": float(vents["discharge_coefficient"]),
        "bulkhead_area": qty(bulk.get("opening_area", 0), "area", "bulkhead.opening_area"),
        "bulkhead_cd": float(bulk.get("discharge_coefficient", 1.0)),
        "leak_area": qty(leak.get("effective_area", 0), "area", "leakage.effective_area"),
        "inlet": cu.get("inlet_valves"),
        "frame_d": qty(cu["frame"]["tube_diameter"], "length", "frame.tube_diameter"),
        "frame_p": qty(cu["frame"]["pressure"], "pressure", "frame.pressure"),
        "p_over": qty(cu.get("initial_overpressure", 0), "pressure", "initial_overpressure"),
        "t_fabric": qty(cu.get("fabric_thickness", "1 mm"), "length", "fabric_thickness"),
        "p_amb": qty(amb.get("pressure", 101325), "pressure", "ambient.pressure"),
        "T_amb": qty(amb.get("temperature", "20 degC"), "temperature", "ambient.temperature"),
        "g": g, "impactor": impactor, "v0": v0, "xp": xp, "yp": yp,
        "friction": float(ground.get("friction", 0.3)),
    }


# ---------------------------------------------------------------------------
def grid(a, b, h, fixed=()):
    """Sorted coordinates from a to b, with every value of `fixed` and spacing <= h."""
    pts = sorted(set([a, b] + [f for f in fixed if a < f < b]))
    out = [pts[0]]
    for p, q in zip(pts, pts[1:]):
        n = max(1, int(math.ceil((q - p) / h - 1e-9)))
        out += [p + (q - p) * k / n for k in range(1, n + 1)]
    return out


class Mesh:
    def __init__(self):
        self.nodes = []            # (x, y, z)
        self.key = {}
        self.parts = {}            # name -> dict(id, elems=[(n1..n4)], prop, mat, vdir)

    def node(self, x, y, z):
        k = (round(x * 1e6), round(y * 1e6), round(z * 1e6))
        if k not in self.key:
            self.nodes.append((x, y, z))
            self.key[k] = len(self.nodes)
        return self.key[k]

    def part(self, name, kind, vdir=(1.0, 0.0, 0.0)):
        if name not in self.parts:
            self.parts[name] = {"id": len(self.parts) + 1, "elems": [], "kind": kind, "vdir": vdir}
        return self.parts[name]

    def quad(self, part, ids):
        if len(set(ids)) == 4:
            part["elems"].append(tuple(ids))
        elif len(set(ids)) == 3:        # degenerate quad at a mitre: a triangle
            seen = []
            for i in ids:
                if i not in seen:
                    seen.append(i)
            part["elems"].append(tuple(seen))


def build_mesh(s, h, t_pre):
    W, L, H = s["W"], s["L"], s["H"]
    r = s["frame_d"] / 2
    m = Mesh()
    zb = []                                   # bulkhead heights, top to bottom
    z = H
    for _, hc in s["chambers"][:-1]:
        z -= hc
        zb.append(z)
    delta = 3 * s["t_fabric"]                 # frame tube clearance from the walls
    e = r + delta
    zs_walls = grid(0.0, H, h, fixed=zb)
    xs = grid(0.0, W, h, fixed=[e, W - e])
    ys = grid(0.0, L, h, fixed=[e, L - e])
    nch = len(s["chambers"])
    ztop = [H] + zb                            # top of chamber i
    zbot = zb + [0.0]

    def sheet(name, zc, vdir=(1.0, 0.0, 0.0)):
        p = m.part(name, "fabric", vdir)
        for i in range(len(xs) - 1):
            for j in range(len(ys) - 1):
                m.quad(p, [m.node(xs[i], ys[j], zc), m.node(xs[i + 1], ys[j], zc),
                           m.node(xs[i + 1], ys[j + 1], zc), m.node(xs[i], ys[j + 1], zc)])
        return p

    sheet("top", H)
    sheet("bottom", 0.0)
    for k, zc in enumerate(zb):
        sheet("bulkhead%d" % (k + 1), zc)
    # side walls, split by chamber
    for c in range(nch):
        zz = [v for v in zs_walls if zbot[c] - 1e-9 <= v <= ztop[c] + 1e-9]
        px = m.part("wall_c%d_y" % (c + 1), "fabric", (1.0, 0.0, 0.0))   # walls y = 0, L (warp along x)
        py = m.part("wall_c%d_x" % (c + 1), "fabric", (0.0, 1.0, 0.0))   # walls x = 0, W (warp along y)
        for i in range(len(xs) - 1):
            for k in range(len(zz) - 1):
                for yc in (0.0, L):
                    m.quad(px, [m.node(xs[i], yc, zz[k]), m.node(xs[i + 1], yc, zz[k]),
                                m.node(xs[i + 1], yc, zz[k + 1]), m.node(xs[i], yc, zz[k + 1])])
        for j in range(len(ys) - 1):
            for k in range(len(zz) - 1):
                for xc in (0.0, W):
                    m.quad(py, [m.node(xc, ys[j], zz[k]), m.node(xc, ys[j + 1], zz[k]),
                                m.node(xc, ys[j + 1], zz[k + 1]), m.node(xc, ys[j], zz[k + 1])])
    # frame tube: along the inside of the top edges, axis at e = r + delta from
    # the walls and r below the top, so it is tangent to the top sheet (sewn to it
    # along the grid lines x = e, W - e, y = e, L - e) and clears the walls by
    # delta (no initial penetration in the fabric self-contact); mitred at the
    # corners.  For the generator at angle phi (0: towards the wall, pi/2: the
    # top) the mitre lies at e - r cos(phi) from both walls; the stations of a
    # side are spread linearly between the two mitres, so at phi = pi/2 they are
    # exactly the top sheet's grid nodes.
    e = r + delta
    nphi = 8 if h >= 0.04 else 12
    phis = [2 * math.pi * q / nphi for q in range(nphi)]
    fx = [(x - e) / (W - 2 * e) for x in xs if e - 1e-12 <= x <= W - e + 1e-12]
    fy = [(y - e) / (L - 2 * e) for y in ys if e - 1e-12 <= y <= L - e + 1e-12]

    def gen(side, f, phi):
        c = e - r * math.cos(phi)              # mitre distance from both walls
        zq = H - r + r * math.sin(phi)
        if side == 0:                          # y = e side, x rising
            return (c + f * (W - 2 * c), c, zq)
        if side == 1:                          # x = W - e side, y rising
            return (W - c, c + f * (L - 2 * c), zq)
        if side == 2:                          # y = L - e side, x falling
            return (W - c - f * (W - 2 * c), L - c, zq)
        return (c, L - c - f * (L - 2 * c), zq)  # x = e side, y falling
    rings, warp = [], []
    for side, fs in enumerate((fx, fy, fx, fy)):
        for f in fs[:-1]:                      # the last station is the next side's first
            rings.append([m.node(*gen(side, f, phi)) for phi in phis])
            warp.append(side % 2)
    tx = m.part("frame_x", "frame", (1.0, 0.0, 0.0))
    ty = m.part("frame_y", "frame", (0.0, 1.0, 0.0))
    for a_ in range(len(rings)):
        b_ = (a_ + 1) % len(rings)
        p = ty if warp[a_] else tx
        for q in range(nphi):
            q2 = (q + 1) % nphi
            m.quad(p, [rings[a_][q], rings[b_][q], rings[b_][q2], rings[a_][q2]])
    nfabric = len(m.nodes)
    # impactor (rigid): sphere as a projected cube, plate as a flat square
    imp = s["impactor"]
    xc, yc = W / 2 + s["xp"], L / 2 + s["yp"]
    # start t_pre before first contact: free fall under gravity to the impact
    # speed, so the record has pre-trigger data (the cushion at rest, loaded by
    # its own weight) and the contact speed is the scene's
    gap0 = s["v0"] * t_pre - 0.5 * s["g"] * t_pre * t_pre
    if gap0 < 0.002:
        gap0 = 0.002
    pi_ = m.part("impactor", "impactor")
    if imp["shape"] == "sphere":
        R = imp["radius"]
        zc = H + R + gap0
        n = max(4, int(math.ceil(math.pi * R / 2 / (h / 2))))   # finer than the fabric
        u = [-1 + 2 * i / n for i in range(n + 1)]

        def sp(a, b, c):
            d = math.sqrt(a * a + b * b + c * c)
            return m.node(xc + R * a / d, yc + R * b / d, zc + R * c / d)
        faces = [lambda a, b: (a, b, -1), lambda a, b: (b, a, 1), lambda a, b: (-1, b, a),
                 lambda a, b: (1, a, b), lambda a, b: (a, -1, b), lambda a, b: (b, 1, a)]
        for f in faces:
            for i in range(n):
                for j in range(n):
                    m.quad(pi_, [sp(*f(u[i], u[j])), sp(*f(u[i + 1], u[j])),
                                 sp(*f(u[i + 1], u[j + 1])), sp(*f(u[i], u[j + 1]))])
        centre = (xc, yc, zc)
        J = 0.4 * imp["mass"] * R * R
        inertia = (J, J, J)
    else:
        w, l = imp["width"], imp["length"]
        zc = H + gap0
        gx = grid(xc - w / 2, xc + w / 2, h / 2)
        gy = grid(yc - l / 2, yc + l / 2, h / 2)
        for i in range(len(gx) - 1):
            for j in range(len(gy) - 1):
                m.quad(pi_, [m.node(gx[i], gy[j], zc), m.node(gx[i + 1], gy[j], zc),
                             m.node(gx[i + 1], gy[j + 1], zc), m.node(gx[i], gy[j + 1], zc)])
        centre = (xc, yc, zc)
        M = imp["mass"]
        inertia = (M * l * l / 12, M * w * w / 12, M * (w * w + l * l) / 12)
    master = len(m.nodes) + 1
    m.nodes.append(centre)                         # rigid-body main node (not merged)
    v_start = math.sqrt(max(0.0, s["v0"] ** 2 - 2 * s["g"] * gap0))
    return m, {"v_start": v_start, "t_contact": (s["v0"] - v_start) / s["g"], "nfabric": nfabric, "master": master, "inertia": inertia, "zb": zb,
               "xs": xs, "ys": ys, "zs": zs_walls, "nphi": nphi, "gap0": gap0,
               "frame_axis_offset": e}


# ---------------------------------------------------------------------------
def f20(x):
    s = "%.10g" % x
    if len(s) > 20:
        s = "%.12e" % x
    return s.rjust(20)


def i10(i):
    return ("%d" % i).rjust(10)


def idlist(ids, per=10):
    ids = list(ids)
    return ["".join(i10(v) for v in ids[k:k + per]) for k in range(0, len(ids), per)]


def write_deck(s, m, info, outdir, name, t_end, th_dt, meta):
    os.makedirs(outdir, exist_ok=True)
    W, L, H = s["W"], s["L"], s["H"]
    t = s["t_fabric"]
    w = FABRIC["strip_width_m"]
    E11 = FABRIC["warp_coefficient_N"] / w / t      # Pa: coefficient / width / thickness
    E22 = FABRIC["weft_coefficient_N"] / w / t
    G12 = FABRIC["g12_fraction_of_weft"] * E22
    nch = len(s["chambers"])
    # fabric mass (--fabric-mass, default: the cushion file's whole mass) spread
    # uniformly over the fabric area; valves and actuators are not modelled as
    # separate bodies
    area = 0.0
    for p in m.parts.values():
        if p["kind"] in ("fabric", "frame"):
            for e in p["elems"]:
                area += elem_area(m, e)
    fabric_mass = s["fabric_mass"]
    if fabric_mass <= 0:
        die("no fabric mass: the cushion file has no mass and --fabric-mass is not given")
    rho = fabric_mass / (area * t)
    L_ = []
    a = L_.append
    a("#RADIOSS STARTER")
    a("# Generated by Cushion tools/fem/cushion_deck.py -- do not edit, regenerate.")
    for k, v in meta.items():
        a("# %s: %s" % (k, v))
    a("# fabric: lightweight MP-131, paper Sec. 3.2.1 Table 1: warp 20.2 kN, weft 1.93 kN per unit")
    a("#   strain for a 30 mm strip -> E11 = %.4g Pa, E22 = %.4g Pa at t = %g m; nu12, G12 ASSUMED" % (E11, E22, t))
    a("#   density %.4g kg/m^3 = fabric mass %.4g kg over %.4g m^2 of fabric" % (rho, fabric_mass, area))
    a("/BEGIN")
    a(name)
    a(i10(2026))
    a("%20s%20s%20s" % ("kg", "m", "s"))
    a("%20s%20s%20s" % ("kg", "m", "s"))
    a("/TITLE")
    a(s["name"][:100])
    # --- materials
    a("/MAT/FABRI/1")
    a("fabric MP-131 lightweight (paper Sec. 3.2.1)")
    a("#              RHO_I")
    a(f20(rho))
    a("#                E11                 E22                NU12")
    a(f20(E11) + f20(E22) + f20(FABRIC["nu12"]))
    a("#                G12                 G23                 G31")
    a(f20(G12) + f20(G12) + f20(G12))
    a("#                R_E                              ZEROSTRESS          FSCALE_POR   SENS_ID")
    a(f20(FABRIC["compression_reduction"]) + f20(0) + f20(0) + f20(0) + i10(0))
    a("/MAT/ELAST/2")
    a("impactor shell (rigid body)")
    a(f20(IMPACTOR_SHELL["rho"]))
    a(f20(IMPACTOR_SHELL["E"]) + f20(IMPACTOR_SHELL["nu"]))
    a("/MAT/GAS/PREDEF/3")
    a("air")
    a("AIR")
    # --- properties: one orthotropic membrane property per warp direction
    props = {}
    for p in m.parts.values():
        if p["kind"] in ("fabric", "frame"):
            key = p["vdir"]
            if key not in props:
                props[key] = 10 + len(props)
                a("/PROP/SH_ORTH/%d" % props[key])
                a("fabric membrane, warp along (%g, %g, %g)" % key)
                a("#   Ishell    Ismstr     Ish3n    Idrill                            P_Thick_Fail")
                a(i10(24) + i10(0) + i10(0) + i10(0) + " " * 20 + f20(0))
                a(f20(0) * 5)
                a("#        N   ISTRAIN               Thick              Ashear     Iskew    ITHICK     IPLAS")
                a(i10(1) + i10(0) + f20(t) + f20(0) + i10(0) + i10(0) + i10(0))
                a("#                 Vx                  Vy                  Vz                 Phi      Ipos        Ip")
                a(f20(key[0]) + f20(key[1]) + f20(key[2]) + f20(0) + i10(0) + i10(0))
            p["prop"] = props[key]
            p["mat"] = 1
        else:
            p["prop"] = 2
            p["mat"] = 2
    a("/PROP/SHELL/2")
    a("impactor shell")
    a(i10(24) + i10(0) + i10(0) + i10(0) + i10(0) + " " * 10 + f20(0))
    a(f20(0) * 5)
    a(i10(1) + " " * 10 + f20(IMPACTOR_SHELL["t"]) + f20(0) + " " * 10 + i10(0) + i10(0) + i10(0))
    # --- parts and elements
    for pname, p in m.parts.items():
        a("/PART/%d" % p["id"])
        a(pname)
        a(i10(p["prop"]) + i10(p["mat"]) + i10(0))
    a("/NODE")
    for k, (x, y, z) in enumerate(m.nodes, 1):
        a(i10(k) + f20(x) + f20(y) + f20(z))
    eid = 0
    for pname, p in m.parts.items():
        q4 = [e for e in p["elems"] if len(e) == 4]
        q3 = [e for e in p["elems"] if len(e) == 3]
        if q4:
            a("/SHELL/%d" % p["id"])
            for e in q4:
                eid += 1
                a(i10(eid) + "".join(i10(n) for n in e))
        if q3:
            a("/SH3N/%d" % p["id"])
            for e in q3:
                eid += 1
                a(i10(eid) + "".join(i10(n) for n in e))
    pid = {k: v["id"] for k, v in m.parts.items()}
    # --- groups and surfaces
    fabric_parts = [v["id"] for v in m.parts.values() if v["kind"] in ("fabric", "frame")]
    box_parts = [v["id"] for v in m.parts.values() if v["kind"] == "fabric"]
    a("/GRNOD/PART/1")
    a("cushion nodes")
    L_ += idlist(fabric_parts)
    a("/GRNOD/NODE/2")
    a("impactor nodes")
    L_ += idlist(range(info["nfabric"] + 1, len(m.nodes)))
    a("/GRNOD/NODE/3")
    a("impactor nodes and rigid-body main node")
    L_ += idlist(range(info["nfabric"] + 1, len(m.nodes) + 1))
    a("/GRNOD/NODE/4")
    a("all nodes")
    L_ += idlist(range(1, len(m.nodes) + 1))
    a("/SURF/PART/1")
    a("impactor")
    L_ += idlist([pid["impactor"]])
    a("/SURF/PART/2")
    a("all fabric (self contact)")
    L_ += idlist(fabric_parts)
    # chamber surfaces: chamber c is enclosed by its top (top sheet or bulkhead c-1),
    # its walls and its bottom (bulkhead c or bottom sheet)
    for c in range(nch):
        parts = [pid["top"] if c == 0 else pid["bulkhead%d" % c],
                 pid["wall_c%d_x" % (c + 1)], pid["wall_c%d_y" % (c + 1)],
                 pid["bottom"] if c == nch - 1 else pid["bulkhead%d" % (c + 1)]]
        a("/SURF/PART/%d" % (10 + c))
        a("chamber %s" % s["chambers"][c][0])
        L_ += idlist(parts)
    a("/SURF/PART/20")
    a("frame tube")
    L_ += idlist([pid["frame_x"], pid["frame_y"]])
    # --- rigid impactor
    a("/RBODY/1")
    a("impactor")
    a("#  node_ID   sens_ID   Skew_ID    Ispher                Mass   grnd_ID     Ikrem      ICoG   surf_ID")
    a(i10(info["master"]) + i10(0) + i10(0) + i10(0) + f20(s["impactor"]["mass"]) + i10(2) + i10(1) + i10(0) + i10(0))
    J = info["inertia"]
    a(f20(J[0]) + f20(J[1]) + f20(J[2]))
    a(f20(0) * 3)
    a(i10(0) + i10(0) + i10(0))
    # --- chambers: communicating uniform-pressure volumes, isentropic vents
    p0 = s["p_amb"] + s["p_over"]
    for c in range(nch):
        hc = s["chambers"][c][1]
        vents = []
        if c == s["vent_chamber"] and s["vent_area"] > 0:
            vents.append(("vents", s["vent_cd"] * s["vent_area"]))
        if s["leak_area"] > 0:
            vents.append(("leakage", s["leak_area"] * hc / H))
        comm = []
        if c > 0:
            comm.append(c)          # the chamber above (monvol id = c)
        if c < nch - 1:
            comm.append(c + 2)      # the one below
        a("/MONVOL/COMMU1/%d" % (c + 1))
        a("chamber %s" % s["chambers"][c][0])
        a("#surf_IDex                         Hconv")
        a(i10(10 + c) + " " * 10 + f20(0))
        a(f20(0) * 5)
        a("#   mat_ID                            Mu                Pext                  T0     Iequi      Ittf")
        a(i10(3) + " " * 10 + f20(0.01) + f20(s["p_amb"]) + f20(s["T_amb"]) + i10(0) + i10(0))
        a(i10(0))                                   # no injector
        a(i10(len(vents)) + i10(0))
        for vname, aeff in vents:
            a("# surf_IDv     Iform               Avent               Bvent                              vent_title")
            # Iform 4: isentropic flow both ways (in when the chamber is below
            # ambient), like the lumped model's vents and leakage
            a(i10(0) + i10(4) + f20(aeff) + f20(0) + " " * 20 + vname.ljust(20))
            a("#             Tstart               Tstop               dPdef              dtPdef             IdtPdef")
            a(f20(0) + f20(0) + f20(0) + f20(0) + " " * 10 + i10(0))
            a(i10(0) * 3 + " " * 10 + f20(0) * 3)
            a(i10(0) * 3 + " " * 10 + f20(0) * 3)
        a("#     Nbag")
        a(i10(len(comm)))
        for other in comm:
            a("#   bag_ID  surf_IDc          DeltaPCdef                Acom                Tcom         DeltatPCdef")
            a(i10(other) + i10(0) + f20(0) + f20(s["bulkhead_cd"] * s["bulkhead_area"]) + f20(0) + f20(0))
            a(i10(0) + i10(0) + f20(0) + f20(0))
        if p0 != s["p_amb"]:
            die("initial_overpressure > 0 is not supported yet (the chambers start at ambient)")
    # frame: adiabatic gas at the frame pressure
    a("/MONVOL/GAS/%d" % (nch + 1))
    a("frame tube")
    a(i10(20) + i10(0))
    a(f20(0) * 5)
    a("#              Gamma                  Mu              Trelax                Tini                Rhoi")
    a(f20(1.4) + f20(0.01) + f20(0) + f20(s["T_amb"]) + f20(0))
    a("#               Pext                Pini                Pmax                Vinc                Mini")
    a(f20(s["p_amb"]) + f20(s["p_amb"] + s["frame_p"]) + f20(0) + f20(0) + f20(0))
    a(i10(0))
    # --- ground, gravity, initial velocity, contacts
    a("/RWALL/PLANE/1")
    a("ground")
    a("#  node_ID     Slide  grnd_ID1  grnd_ID2     Iform")
    a(i10(0) + i10(2) + i10(1) + i10(0) + i10(0))
    a("#                  d                fric            Diameter                           ifq")
    a(f20(0) + f20(s["friction"]) + f20(0) + " " * 20 + i10(0))
    a(f20(0) + f20(0) + f20(0))
    a(f20(0) + f20(0) + f20(1))
    a("/FUNCT/1")
    a("constant 1")
    a(f20(0) + f20(1))
    a(f20(100) + f20(1))
    a("/GRAV/1")
    a("gravity")
    a("#funct_IDT       DIR   skew_ID sensor_ID  grnod_ID                      Ascale_x            Fscale_Y")
    a(i10(1) + "Z".rjust(10) + i10(0) + i10(0) + i10(4) + " " * 10 + f20(0) + f20(-s["g"]))
    a("/INIVEL/TRA/1")
    a("impact velocity")
    a(f20(0) + f20(0) + f20(-info["v_start"]) + i10(3) + i10(0))
    a(f20(0) + i10(0))
    # contacts, both ways between impactor and fabric (a node-to-surface contact
    # alone lets the other side's nodes pass between its nodes).  Stiffness: the
    # smaller of both sides' (Istf 4), or the main side's (Istf 1000) where the
    # secondary nodes are the rigid impactor's (its elements are deactivated).
    for iid, (sec, main, title, fric, istf) in enumerate(
            [(1, 1, "fabric nodes on impactor", 0.3, 4),
             (2, 2, "impactor nodes on fabric", 0.3, 1000),
             (1, 2, "fabric self contact", 0.3, 4)], 1):
        a("/INTER/TYPE7/%d" % iid)
        a(title)
        a("# grnod_id   surf_id      Istf      Ithe      Igap                Ibag      Idel     Icurv      Iadm")
        a(i10(sec) + i10(main) + i10(istf) + i10(0) + i10(0) + " " * 10 + i10(0) + i10(0) + i10(0) + i10(0))
        a(f20(0) + f20(0) + f20(0) + " " * 20 + i10(0) + i10(0))
        a(f20(0) + f20(0) + f20(0) + f20(0) + i10(0) + i10(0))
        a("#              Stfac                Fric              GAPmin              Tstart               Tstop")
        a(f20(1.0) + f20(fric) + f20(t) + f20(0) + f20(0))
        a("       000" + " " * 20 + i10(0) + f20(0) + f20(0) + f20(0))
        a(i10(0) + i10(0) + f20(0) + i10(0) + i10(0) + i10(0) + f20(0) + i10(0))
    # --- time histories: one group per variable, so that every column of the
    # T01 file is named by its group title (th_to_csv labels columns by group
    # title and object, not by variable)
    xs, ys = info["xs"], info["ys"]
    corner_nodes = []
    for zc in (0.0, H):
        for (x, y) in ((0, 0), (W, 0), (W, L), (0, L)):
            corner_nodes.append(m.key[(round(x * 1e6), round(y * 1e6), round(zc * 1e6))])
    gid = [100]

    def th(kind, var, objs, nodes=False):
        gid[0] += 1
        a("/TH/%s/%d" % (kind, gid[0]))
        a("TH_%s_%s" % (kind, var))
        a(var.ljust(10))
        if nodes:
            a("#  node_ID   skew_ID")
            for n in objs:
                a(i10(n) + i10(0))
        else:
            L_.extend(idlist(objs))
    for v in ("FNX", "FNY", "FNZ", "FTX", "FTY", "FTZ"):
        th("RWALL", v, [1])                      # ground: impulses (force = d/dt)
    for v in ("FNZ", "FTZ"):
        th("INTER", v, [1, 2, 3])                # impactor contact (both ways), self contact
    for v in ("P", "VOL", "T", "MASS"):
        th("MONV", v, list(range(1, nch + 2)))   # chambers, frame
    for v in ("DX", "DY", "DZ", "VZ", "AZ"):
        th("NODE", v, [info["master"]] + corner_nodes, nodes=True)
    a("/END")
    with open(os.path.join(outdir, name + "_0000.rad"), "w") as f:
        f.write("\n".join(L_) + "\n")
    eng = ["/RUN/%s/1" % name, f20(t_end).strip(), "/TFILE/4", f20(th_dt).strip(),
           "/PRINT/-200", "/ANIM/DT", f20(0).strip() + " " + f20(0.05).strip(),
           "/ANIM/VECT/DISP", "/MON/ON", "/END"]
    with open(os.path.join(outdir, name + "_0001.rad"), "w") as f:
        f.write("\n".join(eng) + "\n")
    return {"E11_Pa": E11, "E22_Pa": E22, "G12_Pa": G12, "rho_kg_m3": rho,
            "fabric_area_m2": area, "corner_nodes": corner_nodes}


def elem_area(m, e):
    P = [m.nodes[i - 1] for i in e]

    def tri(a, b, c):
        u = [b[k] - a[k] for k in range(3)]
        v = [c[k] - a[k] for k in range(3)]
        cx = (u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0])
        return 0.5 * math.sqrt(sum(q * q for q in cx))
    if len(P) == 3:
        return tri(*P)
    return tri(P[0], P[1], P[2]) + tri(P[0], P[2], P[3])


def main(argv=None):
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("scene")
    ap.add_argument("outdir")
    ap.add_argument("--mesh", type=float, default=0.05, help="fabric element size, m (default 0.05)")
    ap.add_argument("--name", default="CUSHION", help="deck name (default CUSHION)")
    ap.add_argument("--end", type=float, default=0.43, help="simulated time, s (default 0.43)")
    ap.add_argument("--fabric-mass", type=float, default=None,
                    help="mass of the fabric, kg (default: the cushion's mass; the paper's "
                         "demonstrator: 10.4 kg of fabric, 8.8 kg valves)")
    ap.add_argument("--pre-contact", type=float, default=0.03,
                    help="free fall before first contact, s (default 0.03: pre-trigger data)")
    ap.add_argument("--th-dt", type=float, default=1e-4, help="time-history interval, s (default 1e-4)")
    a = ap.parse_args(argv)
    s = read_scene(a.scene)
    s["fabric_mass"] = a.fabric_mass if a.fabric_mass is not None else s["cushion_mass"]
    m, info = build_mesh(s, a.mesh, a.pre_contact)
    meta = {"scene": os.path.relpath(a.scene), "cushion": os.path.relpath(s["cushion_file"]),
            "mesh_size_m": a.mesh, "impact_velocity_m_s": "%.6g" % s["v0"],
            "vent_area_m2": "%.6g" % s["vent_area"], "fabric_mass_kg": s["fabric_mass"]}
    if s["inlet"]:
        meta["not_modelled"] = "inlet valves of the cushion file (one-way valves; no such vent in the deck)"
    props = write_deck(s, m, info, a.outdir, a.name, a.end, a.th_dt, meta)
    nel = sum(len(p["elems"]) for p in m.parts.values())
    summary = dict(meta)
    summary.update({"nodes": len(m.nodes), "elements": nel, "rigid_body_main_node": info["master"],
                    "impactor_initial_gap_m": info["gap0"], "impactor_initial_speed_m_s": info["v_start"],
                    "first_contact_time_s": info["t_contact"],
                    "impactor_lowest_point_z0_m": s["H"] + info["gap0"],
                    "width_m": s["W"], "length_m": s["L"], "height_m": s["H"], "p_amb_Pa": s["p_amb"],
                    "impactor": s["impactor"], "position_m": [s["xp"], s["yp"]], "corner_nodes": props["corner_nodes"],
                    "fabric": {k: props[k] for k in ("E11_Pa", "E22_Pa", "G12_Pa", "rho_kg_m3", "fabric_area_m2")},
                    "impactor_mass_kg": s["impactor"]["mass"], "g": s["g"],
                    "chambers": [n for n, _ in s["chambers"]], "end_time_s": a.end})
    with open(os.path.join(a.outdir, a.name + ".json"), "w") as f:
        json.dump(summary, f, indent=1)
    print("%s: %d nodes, %d elements -> %s" % (a.name, len(m.nodes), nel, a.outdir))
    return 0


if __name__ == "__main__":
    sys.exit(main())
