"""docs/numerics.md is enough to re-implement the renderer (issue 17, defect
6): this is an independent re-implementation of its sections 2, 3 and 8 in
plain Python, written from the doc alone, for p <= 25 (where rounding a
binary64 result to p bits is innocuous) and p = 53, with the default
exponent range and s = 1 or 2 (no pow). Random small scenes (extents that
do not start at 0, negative and single-point axes, parallel and
perspective cameras) are rendered by it and by vtkPrecisionVolumeMapper;
every pixel must have the same bits, and the CLI's camera must be the one
section 8 describes. A change to the renderer that the doc does not
follow fails here. Arguments: seed, scenes (default 20260 and 24)."""
import math
import random
import sys
from vtkmodules.vtkCommonDataModel import vtkImageData, vtkPiecewiseFunction
from vtkmodules.vtkCommonCore import vtkDoubleArray
from vtkmodules.vtkRenderingCore import vtkCamera, vtkVolume, vtkVolumeProperty
from precisiondvr_vtk.PrecisionDVRRendering import vtkPrecisionVolumeMapper
from precisiondvr import render as RR
from harness import check, finish

def RNp(p):
    if p == 53:
        return lambda x: x
    def r(x):
        if x == 0 or not math.isfinite(x):
            return x
        m, e = math.frexp(x)
        return math.ldexp(round(m * (1 << p)), e - p)
    return r

def normalize(v):
    n = math.sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2])
    return [v[0] / n, v[1] / n, v[2] / n], n

def cross(a, b):
    return [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]

def camera_from_doc(b, d, parallel):
    c = [(b[0] + b[1]) / 2, (b[2] + b[3]) / 2, (b[4] + b[5]) / 2]
    r = 0.5 * math.sqrt((b[1] - b[0]) ** 2 + (b[3] - b[2]) ** 2 + (b[5] - b[4]) ** 2) or 1.0
    n = math.sqrt(d[0] * d[0] + d[1] * d[1] + d[2] * d[2])
    dist = r / math.sin(30.0 * float.fromhex("0x1.1df46a2529d39p-6") / 2)
    pos = [c[k] + dist * d[k] / n for k in range(3)]
    up = [0.0, 0.0, 1.0] if abs(d[1]) > 0.99 * n else [0.0, 1.0, 0.0]
    vpn, _ = normalize([pos[k] - c[k] for k in range(3)])
    side, _ = normalize(cross(up, vpn))
    up2 = cross(vpn, side)
    scale = 0.5 * math.sqrt((b[1] - b[0]) ** 2 + (b[3] - b[2]) ** 2 + (b[5] - b[4]) ** 2)
    return pos, c, up2, scale

def render(vox, dims, M, h, cam, W, H, opac, grey, p, s, parallel):
    R = RNp(p)
    P, Q, V, S = cam
    F, n = normalize([Q[k] - P[k] for k in range(3)])
    Rt, _ = normalize(cross(F, V))
    U = cross(Rt, F)
    tanh = math.tan(30.0 * float.fromhex("0x1.1df46a2529d39p-7"))
    Lo = [-0.5 if dims[k] == 1 else 0.0 for k in range(3)]
    Hi = [0.5 if dims[k] == 1 else float(dims[k] - 1) for k in range(3)]
    def rf(f):
        X = [R(x) for x, _ in f]; Y = [R(y) for _, y in f]
        return X, Y, [R(X[j + 1] - X[j]) for j in range(len(X) - 1)], [R(Y[j + 1] - Y[j]) for j in range(len(X) - 1)]
    fo, fg = rf(opac), rf(grey)
    def classify(f, v):
        X, Y, DX, DY = f
        if not (v > X[0]):  # v <= x0 or NaN
            return Y[0]
        if v >= X[-1]:
            return Y[-1]
        j = max(i for i in range(len(X)) if X[i] <= v)
        if DX[j] == 0:
            return Y[j + 1]
        return R(Y[j] + R(R(R(v - X[j]) / DX[j]) * DY[j]))
    e = R(1.0 / s)
    rv = [R(x) for x in vox]
    out = []
    for j in range(H):
        for i in range(W):
            ndx = (2.0 * i + 1.0) / W - 1.0
            ndy = (2.0 * j + 1.0) / H - 1.0
            asp = W / H
            if parallel:
                sx = ndx * asp * S; sy = ndy * S
                o = [P[k] + sx * Rt[k] + sy * U[k] for k in range(3)]; dr = F[:]
            else:
                sx = ndx * asp * tanh; sy = ndy * tanh
                o = P[:]; dr, _ = normalize([F[k] + sx * Rt[k] + sy * U[k] for k in range(3)])
            oi = [M[r][0] * o[0] + M[r][1] * o[1] + M[r][2] * o[2] + M[r][3] for r in range(3)]
            di = [M[r][0] * dr[0] + M[r][1] * dr[1] + M[r][2] * dr[2] for r in range(3)]
            tn, tf, miss = 0.0, math.inf, False
            for k in range(3):
                if di[k] == 0.0:
                    if oi[k] < Lo[k] or oi[k] > Hi[k]:
                        miss = True
                    continue
                t1 = (Lo[k] - oi[k]) / di[k]; t2 = (Hi[k] - oi[k]) / di[k]
                tn = max(tn, min(t1, t2)); tf = min(tf, max(t1, t2))
            if miss or not (tf >= tn):
                out += [0.0] * 4; continue
            N = int(math.floor((tf - tn) / h) + 1.0)
            a = [oi[k] + tn * di[k] for k in range(3)]; b = [h * di[k] for k in range(3)]
            Pk = [R(x) for x in a]; B = [R(x) for x in b]
            C = 0.0; A = 0.0
            for k in range(N):
                if k > 0:
                    Pk = [R(Pk[m] + B[m]) for m in range(3)]
                x = Pk
                i0, i1, fr = [], [], []
                for m in range(3):
                    c = math.floor(x[m]); lo = min(max(c, 0), max(dims[m] - 2, 0))
                    i0.append(lo); i1.append(min(lo + 1, dims[m] - 1))
                    if c == lo:
                        f = x[m] - lo
                    else:
                        f = R(x[m] - lo); f = 0.0 if f < 0 else (1.0 if f > 1 else f)
                    fr.append(f)
                def V_(ix, iy, iz):
                    return rv[ix + dims[0] * (iy + dims[1] * iz)]
                idx = lambda bit, m: i1[m] if bit else i0[m]
                cr = [V_(idx(q & 1, 0), idx(q & 2, 1), idx(q & 4, 2)) for q in range(8)]
                L = lambda a_, b_, f: R(a_ + R(f * R(b_ - a_)))
                cr[0] = L(cr[0], cr[1], fr[0]); cr[2] = L(cr[2], cr[3], fr[0])
                cr[4] = L(cr[4], cr[5], fr[0]); cr[6] = L(cr[6], cr[7], fr[0])
                cr[0] = L(cr[0], cr[2], fr[1]); cr[4] = L(cr[4], cr[6], fr[1])
                v = L(cr[0], cr[4], fr[2])
                al = classify(fo, v)
                w = R(1.0 - al)
                z = R(math.sqrt(w)) if e == 0.5 and w > 0 else (w if e == 1.0 else R(w ** e))
                ad = R(1.0 - z)
                g = classify(fg, v)
                T = R(1.0 - A)
                C = R(C + R(T * R(g * ad)))
                A = R(A + R(T * ad))
                if A == 1.0:
                    break
            out += [C, C, C, A]
    return out

def main():
    random.seed(int(sys.argv[1]) if len(sys.argv) > 1 else 20260)
    hits = 0
    for trial in range(int(sys.argv[2]) if len(sys.argv) > 2 else 24):
        dims = [random.randint(1, 6) for _ in range(3)]
        if random.random() < 0.7:
            dims = [random.randint(2, 6) for _ in range(3)]
        ext0 = [random.randint(-3, 3) for _ in range(3)]
        sp = [random.choice([1.0, 0.7, 1.3, -0.9, 0.25]) for _ in range(3)]
        org = [random.uniform(-1, 1) for _ in range(3)]
        img = vtkImageData()
        img.SetExtent(ext0[0], ext0[0] + dims[0] - 1, ext0[1], ext0[1] + dims[1] - 1, ext0[2], ext0[2] + dims[2] - 1)
        img.SetSpacing(*sp); img.SetOrigin(*org)
        n = dims[0] * dims[1] * dims[2]
        vox = [random.uniform(0, 10) for _ in range(n)]
        arr = vtkDoubleArray(); arr.SetName("v"); arr.SetNumberOfTuples(n)
        for q in range(n):
            arr.SetValue(q, vox[q])
        img.GetPointData().SetScalars(arr)
        lo, hi = min(vox), max(vox)
        pts = [0.0, 0.15, 0.5, 0.85, 1.0]
        opac = [(lo + t * (hi - lo), a) for t, a in zip(pts, [0.0, 0.0, random.uniform(0.02, 0.9), 0.0, random.uniform(0, 0.3)])]
        greyn = [(lo + t * (hi - lo), g) for t, g in zip([0.0, 0.4, 1.0], [random.random() for _ in range(3)])]
        op = vtkPiecewiseFunction(); gr = vtkPiecewiseFunction()
        for x, a in opac: op.AddPoint(x, a)
        for x, g in greyn: gr.AddPoint(x, g)
        d = [random.uniform(-2, 2) for _ in range(3)]
        parallel = random.random() < 0.4
        p = random.choice([4, 8, 11, 16, 24, 53])
        s = random.choice([1.0, 2.0])
        W, H = random.randint(1, 9), random.randint(1, 9)
        b = img.GetBounds()
        cam_doc = camera_from_doc(b, d, parallel)
        cam = RR.default_camera(img, d)  # the CLI's camera
        if parallel:
            cam.ParallelProjectionOn(); cam.SetParallelScale(cam_doc[3])
        same_cam = (list(cam.GetPosition()) == cam_doc[0] and list(cam.GetFocalPoint()) == cam_doc[1]
                    and list(cam.GetViewUp()) == cam_doc[2])
        prop = vtkVolumeProperty(); prop.SetScalarOpacity(op); prop.SetColor(gr); prop.SetInterpolationTypeToLinear()
        mapper = vtkPrecisionVolumeMapper(); mapper.SetInputData(img)
        mapper.GetRenderSettings().SetPrecision(p); mapper.GetRenderSettings().SetSamplesPerVoxel(s)
        vol = vtkVolume(); vol.SetMapper(mapper); vol.SetProperty(prop)
        ok = mapper.ComputeImage(vol, cam, W, H)
        got = [mapper.GetOutputImage().GetPointData().GetScalars().GetValue(q) for q in range(4 * W * H)]
        m4 = img.GetPhysicalToIndexMatrix()
        M = [[m4.GetElement(r, c) for c in range(4)] for r in range(3)]
        for r in range(3):
            M[r][3] -= ext0[r]
        voxel = abs(sp[0])
        for k in range(3):
            if dims[k] > 1:
                voxel = min(voxel, abs(sp[k]))
        h = voxel / s
        mine = render(vox, dims, M, h, cam_doc, W, H, opac, greyn, p, s, parallel)
        eq = all((x == y) or (x != x and y != y) for x, y in zip(got, mine)) and [math.copysign(1, x) for x in got] == [math.copysign(1, y) for y in mine]
        hit = sum(1 for q in range(W * H) if got[4 * q + 3] != 0)
        hits += hit
        what = "scene %d: %s voxels, p=%d s=%g %s %dx%d, %d pixels hit" % (
            trial, "x".join(map(str, dims)), p, s, "parallel" if parallel else "perspective", W, H, hit)
        check(ok, what + ": the mapper rendered (%s)" % mapper.GetLastError())
        check(same_cam, what + ": the CLI's camera is section 8's")
        check(eq, what + ": every pixel has the doc's bits")
    check(hits > 50, "the scenes hit %d pixels in all (the comparison saw the volume)" % hits)


main()
finish("test_numerics_from_docs")
