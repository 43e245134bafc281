#!/usr/bin/python3
"""Truth for pca_test1.jpg (opencv-doc), measured independently of VisGuide.

Backlit dark blades on a light table with the table's dark frame and the room in view. Inside
the table (the region of interest x 112-657, y 6-551, chosen by eye from the grey level rows and
columns), a blade is a connected region darker than half the local table level (the table's
grey, smoothed over 61 px with the blades filled by a max filter). Its centre is the region's
centroid and its angle the major principal axis (degrees, from +u towards +v, in [0, 180)), the
classic blob analysis of OpenCV's PCA tutorial, which uses this photograph.
Run with Debian's python3-skimage: python3 measure_light_table.py > light_table.json
"""
import json
import numpy as np
from scipy import ndimage
from skimage import io, measure

PATH = "/usr/share/doc/opencv-doc/examples/data/pca_test1.jpg"
X0, Y0, X1, Y1 = 112, 6, 658, 552
grey = io.imread(PATH, as_gray=True)[Y0:Y1, X0:X1] * 255.0
table = ndimage.uniform_filter(ndimage.maximum_filter(grey, size=41), size=61)
dark = grey < 0.5 * table
parts = []
for r in measure.regionprops(measure.label(dark)):
    minr, minc, maxr, maxc = r.bbox
    touches = minr == 0 or minc == 0 or maxr == grey.shape[0] or maxc == grey.shape[1]
    if r.area < 2000 or touches:
        continue
    cy, cx = r.centroid
    ys, xs = np.nonzero(r.image)
    pts = np.column_stack([xs + minc - cx, ys + minr - cy])
    w, v = np.linalg.eigh(np.cov(pts.T))
    major = v[:, np.argmax(w)]
    angle = np.degrees(np.arctan2(major[1], major[0])) % 180.0
    parts.append({"u": round(cx + X0, 2), "v": round(cy + Y0, 2), "angle_deg": round(angle, 2),
                  "area_px": int(r.area), "length_px": round(4 * np.sqrt(w.max()), 1)})
print(json.dumps({"image": PATH, "roi": [X0, Y0, X1 - X0, Y1 - Y0],
                  "method": __doc__.strip().splitlines()[0], "parts": parts}, indent=1))
