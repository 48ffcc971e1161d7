#!/usr/bin/env python3
"""Writes the demo scenes of assets/ (glTF 2.0, buffers as data: URIs).

Run from the repository root: python3 tools/make_assets.py
The output is deterministic; the files are committed, so building linework
never needs Python.
"""
import base64, json, math, struct


class Gltf:
    def __init__(self):
        self.doc = {"asset": {"version": "2.0", "generator": "linework tools/make_assets.py"},
                    "scene": 0, "scenes": [{"nodes": []}], "nodes": [], "meshes": [],
                    "accessors": [], "bufferViews": [], "buffers": []}
        self.blob = bytearray()

    def _view(self, data, target):
        while len(self.blob) % 4:
            self.blob.append(0)
        self.doc["bufferViews"].append({"buffer": 0, "byteOffset": len(self.blob),
                                        "byteLength": len(data), "target": target})
        self.blob += data
        return len(self.doc["bufferViews"]) - 1

    def mesh(self, positions, triangles=None, lines=None, name=None):
        """positions: [(x,y,z)], triangles: [(a,b,c)], lines: [(a,b)] -> mesh index."""
        pos = b"".join(struct.pack("<3f", *p) for p in positions)
        lo = [min(p[i] for p in positions) for i in range(3)]
        hi = [max(p[i] for p in positions) for i in range(3)]
        # Round bounds through float32 as the validator expects.
        lo = [struct.unpack("<f", struct.pack("<f", v))[0] for v in lo]
        hi = [struct.unpack("<f", struct.pack("<f", v))[0] for v in hi]
        self.doc["accessors"].append({"bufferView": self._view(pos, 34962), "componentType": 5126,
                                      "count": len(positions), "type": "VEC3", "min": lo, "max": hi})
        pa = len(self.doc["accessors"]) - 1
        prims = []
        for mode, items in ((4, triangles), (1, lines)):
            if not items:
                continue
            flat = [i for it in items for i in it]
            idx = b"".join(struct.pack("<I", i) for i in flat)
            self.doc["accessors"].append({"bufferView": self._view(idx, 34963), "componentType": 5125,
                                          "count": len(flat), "type": "SCALAR"})
            prims.append({"attributes": {"POSITION": pa}, "indices": len(self.doc["accessors"]) - 1, "mode": mode})
        self.doc["meshes"].append({"primitives": prims, **({"name": name} if name else {})})
        return len(self.doc["meshes"]) - 1

    def node(self, root=True, **kw):
        self.doc["nodes"].append(kw)
        n = len(self.doc["nodes"]) - 1
        if root:
            self.doc["scenes"][0]["nodes"].append(n)
        return n

    def camera(self, cam):
        self.doc.setdefault("cameras", []).append(cam)
        return len(self.doc["cameras"]) - 1

    def write(self, path):
        uri = "data:application/octet-stream;base64," + base64.b64encode(bytes(self.blob)).decode()
        self.doc["buffers"] = [{"byteLength": len(self.blob), "uri": uri}]
        with open(path, "w") as f:
            json.dump(self.doc, f, indent=1)
            f.write("\n")


def box(lo=(-0.5, -0.5, -0.5), hi=(0.5, 0.5, 0.5)):
    P = [(hi[0] if i & 1 else lo[0], hi[1] if i & 2 else lo[1], hi[2] if i & 4 else lo[2]) for i in range(8)]
    quads = [(0, 2, 3, 1), (4, 5, 7, 6), (0, 1, 5, 4), (2, 6, 7, 3), (0, 4, 6, 2), (1, 3, 7, 5)]
    T = [t for q in quads for t in ((q[0], q[1], q[2]), (q[0], q[2], q[3]))]
    return P, T


def uv_sphere(r, nu, nv):
    P = [(0, r, 0)]
    for j in range(1, nv):
        th = math.pi * j / nv
        for i in range(nu):
            ph = 2 * math.pi * i / nu
            P.append((r * math.sin(th) * math.cos(ph), r * math.cos(th), r * math.sin(th) * math.sin(ph)))
    P.append((0, -r, 0))
    T, last = [], len(P) - 1
    ring = lambda j, i: 1 + (j - 1) * nu + i % nu
    for i in range(nu):
        T.append((0, ring(1, i + 1), ring(1, i)))
        T.append((last, ring(nv - 1, i), ring(nv - 1, i + 1)))
    for j in range(1, nv - 1):
        for i in range(nu):
            a, b, c, d = ring(j, i), ring(j, i + 1), ring(j + 1, i), ring(j + 1, i + 1)
            T += [(a, b, d), (a, d, c)]
    return P, T


def torus(R, r, nu, nv):
    P = [((R + r * math.cos(2 * math.pi * j / nv)) * math.cos(2 * math.pi * i / nu),
          r * math.sin(2 * math.pi * j / nv),
          (R + r * math.cos(2 * math.pi * j / nv)) * math.sin(2 * math.pi * i / nu))
         for i in range(nu) for j in range(nv)]
    idx = lambda i, j: (i % nu) * nv + j % nv
    T = [t for i in range(nu) for j in range(nv)
         for t in ((idx(i, j), idx(i + 1, j), idx(i + 1, j + 1)), (idx(i, j), idx(i + 1, j + 1), idx(i, j + 1)))]
    return P, T


def look_at_rotation(eye, target, up=(0, 1, 0)):
    """Quaternion (x,y,z,w) turning -Z towards target with +Y up."""
    f = [t - e for t, e in zip(target, eye)]
    n = math.sqrt(sum(v * v for v in f)); f = [v / n for v in f]
    z = [-v for v in f]
    x = [up[1] * z[2] - up[2] * z[1], up[2] * z[0] - up[0] * z[2], up[0] * z[1] - up[1] * z[0]]
    n = math.sqrt(sum(v * v for v in x)); x = [v / n for v in x]
    y = [z[1] * x[2] - z[2] * x[1], z[2] * x[0] - z[0] * x[2], z[0] * x[1] - z[1] * x[0]]
    m = [[x[0], y[0], z[0]], [x[1], y[1], z[1]], [x[2], y[2], z[2]]]
    tr = m[0][0] + m[1][1] + m[2][2]
    if tr > 0:
        s = math.sqrt(tr + 1.0) * 2
        return [(m[2][1] - m[1][2]) / s, (m[0][2] - m[2][0]) / s, (m[1][0] - m[0][1]) / s, 0.25 * s]
    i = max(range(3), key=lambda k: m[k][k]); j, k = (i + 1) % 3, (i + 2) % 3
    s = math.sqrt(1.0 + m[i][i] - m[j][j] - m[k][k]) * 2
    q = [0, 0, 0, 0]
    q[i] = 0.25 * s; q[j] = (m[j][i] + m[i][j]) / s; q[k] = (m[k][i] + m[i][k]) / s; q[3] = (m[k][j] - m[j][k]) / s
    return q


def main():
    # cube: the unit cube, no camera (linework picks a three-quarter view).
    g = Gltf(); g.node(mesh=g.mesh(*box((0, 0, 0), (1, 1, 1)), name="cube")); g.write("assets/cube.gltf")

    # boxes: a box half behind another on a floor, one mesh used by two nodes, a camera.
    g = Gltf()
    m = g.mesh(*box(), name="box")
    g.node(mesh=m, translation=[0, 0.5, 0])
    g.node(mesh=m, translation=[0.8, 0.75, -1.6], scale=[1.2, 1.5, 1.0])
    g.node(mesh=g.mesh([(-3, 0, -3), (3, 0, -3), (3, 0, 3), (-3, 0, 3)], [(0, 2, 1), (0, 3, 2)], name="floor"))
    eye = (2.5, 2.2, 4.0)
    c = g.camera({"type": "perspective", "perspective": {"yfov": 0.7, "aspectRatio": 1.5, "znear": 0.05}})
    g.node(camera=c, translation=list(eye), rotation=look_at_rotation(eye, (0.3, 0.6, -0.6)))
    g.write("assets/boxes.gltf")

    # room: a camera inside a room with a table; near-plane clipping at work.
    g = Gltf()
    P, T = box((-3, 0, -4), (3, 2.6, 4))
    g.node(mesh=g.mesh(P, [(a, c, b) for a, b, c in T], name="room"))
    leg = g.mesh(*box((-0.04, 0, -0.04), (0.04, 0.72, 0.04)), name="leg")
    table = g.node(root=True, translation=[0.5, 0, -1.5], children=[])
    for x, z in ((-0.6, -0.35), (0.6, -0.35), (-0.6, 0.35), (0.6, 0.35)):
        g.doc["nodes"][table]["children"].append(g.node(root=False, mesh=leg, translation=[x, 0, z]))
    g.doc["nodes"][table]["children"].append(
        g.node(root=False, mesh=g.mesh(*box((-0.7, 0.72, -0.45), (0.7, 0.77, 0.45)), name="top")))
    eye = (-2.2, 1.6, 3.2)
    c = g.camera({"type": "perspective", "perspective": {"yfov": 1.2, "aspectRatio": 1.3333, "znear": 0.02}})
    g.node(camera=c, translation=list(eye), rotation=look_at_rotation(eye, (0.8, 0.6, -2.5)))
    g.write("assets/room.gltf")

    # crossing: two boxes pushed through each other and a sphere through both.
    g = Gltf()
    g.node(mesh=g.mesh(*box((-1, 0, -0.5), (1, 1, 0.5)), name="slab"))
    g.node(mesh=g.mesh(*box((-0.25, -0.5, -1.2), (0.25, 1.5, 1.2)), name="bar"),
           rotation=[0, math.sin(math.pi / 12), 0, math.cos(math.pi / 12)])
    g.node(mesh=g.mesh(*uv_sphere(0.45, 24, 12), name="ball"), translation=[0.9, 0.9, 0.3])
    g.write("assets/crossing.gltf")

    # torus: a torus and a sphere behind a box, in a hierarchy of odd
    # transforms (matrix, TRS, non-uniform scale), with an orthographic camera.
    g = Gltf()
    rig = g.node(rotation=[0, 0, math.sin(0.15), math.cos(0.15)], scale=[1.1, 0.9, 1.0], children=[])
    kids = [g.node(root=False, mesh=g.mesh(*torus(1.0, 0.3, 48, 16), name="torus"), translation=[0, 0.3, -1.5],
                   rotation=[math.sin(0.6), 0, 0, math.cos(0.6)]),
            g.node(root=False, mesh=g.mesh(*uv_sphere(0.5, 24, 12), name="sphere"),
                   matrix=[1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, -1.6, 0.4, -2.2, 1])]
    g.doc["nodes"][rig]["children"] = kids
    g.node(mesh=g.mesh(*box((-0.6, -0.6, -0.3), (0.6, 0.6, 0.3)), name="block"), translation=[0.2, -0.1, 0.6])
    c = g.camera({"type": "orthographic", "orthographic": {"xmag": 2.6, "ymag": 2.0, "znear": 0.1, "zfar": 50}})
    eye = (3.5, 2.5, 6.0)
    g.node(camera=c, translation=list(eye), rotation=look_at_rotation(eye, (-0.3, 0.2, -0.8)))
    g.write("assets/torus.gltf")

    # fins: three panels sharing one edge (a nonmanifold edge) beside a box.
    g = Gltf()
    P = [(0, 0, 0), (0, 1.2, 0), (1, 0, 0), (1, 1.2, 0), (-0.5, 0, 0.866), (-0.5, 1.2, 0.866),
         (-0.5, 0, -0.866), (-0.5, 1.2, -0.866)]
    T = [(0, 2, 3), (0, 3, 1), (0, 1, 5), (0, 5, 4), (0, 6, 7), (0, 7, 1)]
    g.node(mesh=g.mesh(P, T, name="fins"))
    g.node(mesh=g.mesh(*box((-0.3, 0, -0.3), (0.3, 0.5, 0.3)), name="block"), translation=[1.4, 0, 0.6])
    g.write("assets/fins.gltf")

    # lines: drawn line primitives (axes) around a cube; lines never hide anything.
    g = Gltf()
    P, T = box()
    g.node(mesh=g.mesh(P, T, name="cube"))
    axes = [(0, 0, 0), (1.5, 0, 0), (0, 1.5, 0), (0, 0, 1.5)]
    g.node(mesh=g.mesh(axes, lines=[(0, 1), (0, 2), (0, 3)], name="axes"))
    g.write("assets/lines.gltf")


if __name__ == "__main__":
    main()
