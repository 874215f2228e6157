"""Copies of the yacht configuration (resources/yacht.xml and its hull mesh)
with a change: one value set or scaled (the reference results' check that a
change of a dimension moves a result), or the whole yacht scaled
geometrically at equal Froude number (the check that the /L metrics and the
Froude numbers follow the hull). The FMU takes the copy by its `config`
parameter (an absolute path); the mesh is taken from the copy's folder.

Every value in the configuration carries its unit, so Froude scaling by a
length ratio s is a rule per unit: lengths s, areas s^2, masses and forces
s^3, inertias s^5, speeds and times sqrt(s), rates 1/sqrt(s), gains per metre
1/s; angles, ratios, coefficients and densities unchanged. The data of the
Delft 372 model the hull derivatives and the resistance table come from
(hullForces: modelLength, modelDraft, resistance) are the model's, not the
yacht's: they stay."""

import math
import pathlib
import shutil
import struct
import xml.etree.ElementTree as ET

from .paths import ROOT

DEFAULT = ROOT / "resources" / "yacht.xml"

# unit: the power of the length ratio s it scales with (Froude similarity)
FROUDE_POWER = {
    "m": 1.0, "m2": 2.0, "kg": 3.0, "N": 3.0, "kg.m2": 5.0, "m/s": 0.5, "s": 0.5,
    "deg/s": -0.5, "rad/s": -0.5, "rad/m": -1.0, "deg.s/m": -0.5,
    "1": 0.0, "deg": 0.0, "rad": 0.0, "rad/rad": 0.0, "1/deg": 0.0, "1/rad": 0.0,
    "kg/m3": 0.0, "m/s2": 0.0,
    # the water's kinematic viscosity too, so that the yacht's Reynolds number
    # U L / nu, and with it the full-scale friction correction, is kept: a
    # similar yacht in a similar fluid, every force scaled as s^3
    "m2/s": 1.5,
    # the quadratic damping coefficients (zero in the default yacht)
    "N.s2/m2": 1.0, "N.m.s2/rad2": 5.0,
}
# the Delft 372 tank model's data, which describe the tank test and stay as they are
MODEL_DATA = ("hullForces/modelLength", "hullForces/modelDraft",
              "hullForces/resistance/modelWettedSurface", "hullForces/resistance/modelWaterDensity",
              "hullForces/resistance/modelViscosity", "hullForces/resistance/point")


def _paths(root):
    """(element path, element) of every leaf with a unit."""
    out = []

    def walk(el, prefix):
        for child in el:
            path = f"{prefix}/{child.tag}" if prefix else child.tag
            if len(child):
                walk(child, path)
            elif child.get("unit") is not None:
                out.append((path, child))
    walk(root, "")
    return out


def _mesh(root):
    el = root.find("mesh/file")
    return el.text.strip() if el is not None and el.text else "hull.stl"


def read_value(path, config=DEFAULT):
    """(value, unit) of the element at `path` (e.g. "rudder/chord")."""
    el = ET.parse(config).getroot().find(path)
    if el is None:
        raise KeyError(f"{config}: no element {path}")
    return float(el.text), el.get("unit", "")


def write_copy(out_dir, changes=(), config=DEFAULT, mesh_scale=1.0):
    """Writes out_dir/yacht.xml with `changes` [(element path, new value: a
    number, or text as it is, e.g. "true")] and the configuration's mesh
    (scaled by mesh_scale, exactly for a power of two) beside it; returns
    the copy's absolute path."""
    out_dir = pathlib.Path(out_dir)
    out_dir.mkdir(parents=True, exist_ok=True)
    tree = ET.parse(config)
    root = tree.getroot()
    for path, value in changes:
        el = root.find(path)
        if el is None:
            raise KeyError(f"{config}: no element {path}")
        el.text = value if isinstance(value, str) else repr(float(value))
    tree.write(out_dir / "yacht.xml", encoding="UTF-8", xml_declaration=True)
    mesh = _mesh(root)
    src = pathlib.Path(config).parent / mesh
    dst = out_dir / mesh
    if mesh_scale == 1.0:
        shutil.copyfile(src, dst)
    else:
        scale_stl(src, dst, mesh_scale)
    return str((out_dir / "yacht.xml").resolve())


def mutated(out_dir, path, factor=None, value=None, config=DEFAULT):
    """A copy with one value scaled by `factor` or set to `value`."""
    v, _ = read_value(path, config)
    return write_copy(out_dir, [(path, value if value is not None else v * factor)], config)


def froude_scaled(out_dir, s, config=DEFAULT):
    """A copy of the whole yacht scaled by the length ratio s at equal Froude
    number (FROUDE_POWER per unit; the mesh scaled by s)."""
    root = ET.parse(config).getroot()
    changes = []
    for path, el in _paths(root):
        if any(path == m or path.startswith(m + "/") for m in MODEL_DATA):
            continue
        unit = el.get("unit")
        if unit not in FROUDE_POWER:
            raise KeyError(f"{config}: {path} has unit {unit!r}, which froude_scaled does not know")
        if FROUDE_POWER[unit]:
            changes.append((path, float(el.text) * s ** FROUDE_POWER[unit]))
    return write_copy(out_dir, changes, config, mesh_scale=s)


def scale_stl(src, dst, s):
    """Every vertex of an STL (binary or ASCII) times s."""
    data = pathlib.Path(src).read_bytes()
    n = struct.unpack_from("<I", data, 80)[0] if len(data) >= 84 else -1
    if len(data) == 84 + 50 * n:  # binary
        out = bytearray(data)
        for k in range(n):
            base = 84 + 50 * k + 12
            xyz = struct.unpack_from("<9f", data, base)
            struct.pack_into("<9f", out, base, *(c * s for c in xyz))
        pathlib.Path(dst).write_bytes(bytes(out))
        return
    lines = []
    for line in data.decode("ascii").splitlines():
        parts = line.split()
        if parts and parts[0] == "vertex":
            line = "vertex " + " ".join(repr(float(c) * s) for c in parts[1:4])
        lines.append(line)
    pathlib.Path(dst).write_text("\n".join(lines) + "\n")
