#!/usr/bin/python3
"""The real-photograph sweep (issue 10): two photographs put through 26 degradations a cell's
camera gives (noise, defocus, motion blur, JPEG, exposure, lighting ramps, vignetting, low
contrast, scale, rotation, a tilted camera), located with the command line as a user would, and
scored against the truth files of tests/core/vision/photos/.

    resources/photo-sweep.py BUILD_DIR [light_table|smarties ...]

For each photograph: a similarity calibration without an image size or region of interest, the
class trained with `visguide train --at` on the photograph as it is, then one `visguide locate
--images ... --json` over every degraded copy (no region of interest: the table is found by
itself where there is one). A report within 15 px (light table) or 6 px (sweets) of a part of the
truth, mapped through the degradation's geometry, finds it; any other report is false. Needs
numpy, scipy and Pillow (Debian: python3-skimage brings them).
"""
import json
import os
import subprocess
import sys
import tempfile

import numpy as np
from PIL import Image
from scipy import ndimage

REPO = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
PHOTOS = {
    # name: (truth file, trained at, match radius px)
    "light_table": ("light_table.json", (430, 240), 15.0),
    "smarties": ("smarties.json", (268, 117), 6.0),
}


def warp(img, H, shape):
    """img seen through the homography H (source pixel -> destination pixel), bilinear."""
    Hinv = np.linalg.inv(H)
    yy, xx = np.mgrid[0:shape[0], 0:shape[1]].astype(np.float64)
    q = Hinv @ np.stack([xx.ravel(), yy.ravel(), np.ones(xx.size)])
    src = np.stack([q[1] / q[2], q[0] / q[2]])
    return ndimage.map_coordinates(img, src, order=1, mode="nearest").reshape(shape)


def keystone(w, h, d):
    """The homography that narrows the top edge by d * w on each side (a tilted camera)."""
    src = np.array([[0, 0], [w, 0], [w, h], [0, h]], float)
    dst = np.array([[w * d, 0], [w * (1 - d), 0], [w, h], [0, h]], float)
    A = []
    for (x, y), (u, v) in zip(src, dst):
        A.append([x, y, 1, 0, 0, 0, -u * x, -u * y, -u])
        A.append([0, 0, 0, x, y, 1, -v * x, -v * y, -v])
    H = np.linalg.svd(np.array(A))[2][-1].reshape(3, 3)
    return H / H[2, 2]


def degradations(im):
    """(name, image, H, jpeg quality or None) for each degradation of the float image im."""
    h, w = im.shape
    rng = np.random.default_rng(1)
    yy, xx = np.mgrid[0:h, 0:w].astype(np.float64)
    eye = np.eye(3)
    out = [
        ("orig", im, eye, None),
        ("noise4", im + rng.normal(0, 4, im.shape), eye, None),
        ("noise8", im + rng.normal(0, 8, im.shape), eye, None),
        ("blur1.5", ndimage.gaussian_filter(im, 1.5), eye, None),
        ("blur3", ndimage.gaussian_filter(im, 3), eye, None),
        ("motion11_rows", ndimage.uniform_filter1d(im, 11, axis=1), eye, None),
        ("motion11_cols", ndimage.uniform_filter1d(im, 11, axis=0), eye, None),
        ("jpeg30", im, eye, 30),
        ("jpeg15", im, eye, 15),
        ("gain0.7", im * 0.7, eye, None),
        ("gain1.3", im * 1.3, eye, None),
        ("gain1.6", im * 1.6, eye, None),
        ("offset-40", im - 40, eye, None),
        ("ramp_x", im * (0.65 + 0.45 * xx / w), eye, None),
        ("ramp_y", im * (1.1 - 0.45 * yy / h), eye, None),
        ("vignette", im * (1 - 0.5 * ((xx - w / 2) ** 2 + (yy - h / 2) ** 2) /
                           ((w / 2) ** 2 + (h / 2) ** 2)), eye, None),
        ("low_contrast", 128 + (im - 128) * 0.4, eye, None),
    ]
    for s in (0.8, 0.92, 1.08, 1.25):
        H = np.diag([s, s, 1.0])
        out.append(("scale%g" % s, warp(im, H, (int(h * s), int(w * s))), H, None))
    for deg in (15, 90):
        a = np.deg2rad(deg)
        C = np.array([[1, 0, w / 2], [0, 1, h / 2], [0, 0, 1]])
        R = np.array([[np.cos(a), np.sin(a), 0], [-np.sin(a), np.cos(a), 0], [0, 0, 1]])
        H = C @ R @ np.linalg.inv(C)
        out.append(("rotate%d" % deg, warp(im, H, (h, w)), H, None))
    for d in (0.05, 0.10):
        H = keystone(w, h, d)
        out.append(("keystone%g" % d, warp(im, H, (h, w)), H, None))
    combo = ndimage.gaussian_filter(im * (0.75 + 0.35 * xx / w), 1.2) + rng.normal(0, 5, im.shape)
    out.append(("ramp_blur_noise_jpeg60", combo, eye, 60))
    return out


def run(cmd):
    p = subprocess.run(cmd, capture_output=True, text=True)
    return p.returncode, p.stdout, p.stderr


def sweep(vg, name, work):
    truth_file, at, radius = PHOTOS[name]
    truth = json.load(open(os.path.join(REPO, "tests/core/vision/photos", truth_file)))
    im = np.asarray(Image.open(truth["image"]).convert("L")).astype(np.float64)
    cal, db = os.path.join(work, name + ".yml"), os.path.join(work, name + ".db")
    pairs = os.path.join(work, name + "_pairs.csv")
    with open(pairs, "w") as f:
        f.write("u,v,x,y\n")
        for u, v in ((0, 0), (1000, 0), (0, 1000), (1000, 1000)):
            f.write("%d,%d,%g,%g\n" % (u, v, 0.2 * u, -0.2 * v))
    rc, _, err = run([vg, "calibrate", "--pairs", pairs, "--out", cal])
    if rc != 0:
        sys.exit("calibrate: " + err.strip())
    rc, _, err = run([vg, "train", "--db", db, "--name", "PART", "--image", truth["image"],
                      "--calib", cal, "--at", "%d,%d" % at])
    if rc != 0:
        sys.exit("train: " + err.strip())
    files, cases = [], {}
    for dname, img, H, quality in degradations(im):
        path = os.path.join(work, "%s_%s.%s" % (name, dname, "jpg" if quality else "png"))
        a = Image.fromarray(np.clip(np.round(img), 0, 255).astype(np.uint8))
        a.save(path, quality=quality) if quality else a.save(path)
        files.append(path)
        cases[path] = (dname, H)
    _, out, _ = run([vg, "locate", "--db", db, "--calib", cal, "--images", ",".join(files),
                     "--json"])
    total_found = total_whole = total_false = 0
    print("%s (trained at %d,%d on the photograph as it is)" % (name, at[0], at[1]))
    for line in out.splitlines():
        doc = json.loads(line)
        dname, H = cases[doc["image"]]
        if "error" in doc:
            print("  %-24s error: %s" % (dname, doc["error"]))
            continue
        found = [(i["u"], i["v"]) for i in doc["instances"]]
        used, whole, whole_found, worst = set(), 0, 0, 0.0
        for p in truth["parts"]:
            q = H @ np.array([p["u"], p["v"], 1.0])
            u, v = q[0] / q[2], q[1] / q[2]
            d = [np.hypot(a - u, b - v) for a, b in found]
            k = int(np.argmin(d)) if d else -1
            hit = k >= 0 and d[k] < radius
            if hit:
                used.add(k)
            if p.get("cut_by_border", False):
                continue
            whole += 1
            if hit:
                whole_found += 1
                worst = max(worst, d[k])
        false = len(found) - len(used)
        total_found, total_whole, total_false = (total_found + whole_found, total_whole + whole,
                                                 total_false + false)
        print("  %-24s %2d / %2d found, %d false, worst %.2f px" % (dname, whole_found, whole,
                                                                   false, worst))
    print("  all: %d / %d whole parts found, %d false\n" % (total_found, total_whole, total_false))


def main():
    if len(sys.argv) < 2:
        sys.exit(__doc__)
    vg = os.path.join(sys.argv[1], "app", "visguide")
    names = sys.argv[2:] or list(PHOTOS)
    with tempfile.TemporaryDirectory() as work:
        for name in names:
            sweep(vg, name, work)


if __name__ == "__main__":
    main()
