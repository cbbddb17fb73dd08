#!/usr/bin/env python3
"""AprilTag 3 (pupil-apriltags, one thread) and OpenCV 5.1's ArucoDetector against VisNav's
fiducial detector on markers seen at steep angles (issue 13).

Needs `pip install pupil-apriltags opencv-contrib-python-headless`.

Sweep renders with exact truth (written by
`VISNAV_STEEP_DUMP=DIR cargo test -p visnav-detect --release --test fiducial_steep dump`):
    python3 tools/peer/peer_steep.py --sweep DIR [--out FILE.json]
  recall per tilt bin (0..80 deg, both axes and every size together; also per axis and size)
  and false positives (detections that are not the rendered marker, and any detection on the
  clutter frames) for VisNav (its detections from sweep.json), AprilTag 3 (tag36h11 only:
  quad_decimate 1, and its default 2) and OpenCV (no corner refinement).

AprilTag 3's test photos, as they are and upsampled 1.5x, 2x and 3x (bicubic: the same tags
seen closer, where the thin ones seen edge-on are tens of pixels across):
    python3 tools/peer/peer_steep.py --photos [--out FILE.json]
  per image and detector: detections, those matching a reference tag (centres within 3 px times
  the scale), those matching no reference tag, and the tags one detector finds that VisNav does
  not (by centre), with AprilTag 3's decision margin. VisNav runs through the peer_fiducial
  example (release build).

AprilTag 3 on one tag36h11 image (as the corners in fiducial_realdata.rs's STEEP_AT_2X):
    python3 tools/peer/peer_steep.py --image FILE
  per detection: id, corners in OpenCV's order and convention, hamming, decision margin.

All print one JSON object per line and write all of them to --out (default: stdout only);
`--sweep DIR --markdown` prints the sweep's table of BENCHMARKS.md instead.
"""
import argparse
import json
import os
import subprocess
import tempfile

import cv2
import numpy as np

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
REAL = os.path.join(ROOT, "..", "shared", "realdata", "apriltag3_test_data")
STEMS = ["33369213973_9d9bb4cc96_c", "34085369442_304b6bafd9_c", "34139872896_defdb2f8d9_c"]
SCALES = [1.0, 1.5, 2.0, 3.0]
# A detection is the rendered marker when its id matches and every corner is within this of
# the truth (as crates/visnav-detect/tests/fiducial_steep.rs counts).
CORNER_TOL_PX = 3.0


def apriltag_detector(decimate):
    import pupil_apriltags
    return pupil_apriltags.Detector(families="tag36h11", nthreads=1, quad_decimate=decimate)


def apriltag_dets(det, img):
    """(id, corners in OpenCV's order and pixel convention, decision margin) per detection.
    AprilTag's corners wrap counter-clockwise from the tag's bottom-left, with the top-left
    pixel's centre at (0.5, 0.5) (see fiducial_realdata.rs, APRILTAG_OFFSET_PX); OpenCV's order
    is its p[3], p[2], p[1], p[0]."""
    out = []
    for r in det.detect(img):
        c = np.asarray(r.corners, float)[::-1] - 0.5
        out.append((int(r.tag_id), c, float(r.decision_margin)))
    return out


def opencv_dets(dname, img):
    d = cv2.aruco.getPredefinedDictionary(getattr(cv2.aruco, dname))
    det = cv2.aruco.ArucoDetector(d, cv2.aruco.DetectorParameters())
    corners, ids, _ = det.detectMarkers(img)
    if ids is None:
        return []
    return [(int(i), c.reshape(4, 2).astype(float), None) for i, c in zip(ids.ravel(), corners)]


def corner_err(c, truth):
    """Worst corner distance, corners matched in order up to a cyclic shift and the winding (the
    id check already fixes the rotation; this keeps a convention slip from reading as a miss)."""
    best = np.inf
    for q in (c, c[::-1]):
        for s in range(4):
            best = min(best, float(np.linalg.norm(np.roll(q, s, axis=0) - truth, axis=1).max()))
    return best


def score(dets, want_id, truth):
    """(found, false positives) of one image's detections."""
    hit = False
    fp = 0
    for mid, c, _ in dets:
        if truth is not None and not hit and mid == want_id and corner_err(c, truth) <= CORNER_TOL_PX:
            hit = True
        else:
            fp += 1
    return hit, fp


def sweep(a, emit):
    doc = json.load(open(os.path.join(a.sweep, "sweep.json")))
    images = doc["images"]
    at = {1.0: apriltag_detector(1.0), 2.0: apriltag_detector(2.0)}
    rows = {}  # detector -> list of (image record, found, fp)
    for im in images:
        img = cv2.imread(os.path.join(a.sweep, im["file"]), cv2.IMREAD_GRAYSCALE)
        truth = None if im["truth_corners"] is None else np.array(im["truth_corners"], float)
        if im["id"] is not None and truth is None:
            continue  # the marker's corner fell off the image
        dets = {"visnav": [(d["id"], np.array(d["corners"], float), None) for d in im["visnav"]],
                "opencv": opencv_dets(im["dict"], img)}
        if im["dict"] == "DICT_APRILTAG_36h11":
            for dec, det in at.items():
                dets[f"apriltag3_decimate{dec:g}"] = apriltag_dets(det, img)
        for name, ds in dets.items():
            hit, fp = score(ds, im["id"], truth)
            rows.setdefault(name, []).append((im, hit, fp))
    for name, rs in rows.items():
        for dname in ["DICT_6X6_250", "DICT_APRILTAG_36h11"]:
            mine = [r for r in rs if r[0]["dict"] == dname]
            if not mine:
                continue
            marked = [r for r in mine if r[0]["id"] is not None]
            clutter = [r for r in mine if r[0]["id"] is None]
            per_bin = {}
            for im, hit, _ in marked:
                b = per_bin.setdefault(str(im["tilt_deg"]), [0, 0])
                b[0] += 1
                b[1] += int(hit)
            per_axis_size = {}
            for im, hit, _ in marked:
                k = f"{im['axis']}_{im['side_px']:g}px_{im['tilt_deg']}deg"
                b = per_axis_size.setdefault(k, [0, 0])
                b[0] += 1
                b[1] += int(hit)
            emit({"sweep": a.sweep, "detector": name, "dict": dname,
                  "recall_per_tilt_deg": {k: f"{v[1]}/{v[0]}" for k, v in per_bin.items()},
                  "recall_per_axis_size_tilt": {k: f"{v[1]}/{v[0]}" for k, v in per_axis_size.items()},
                  "false_positives_marker_frames": sum(r[2] for r in marked),
                  "false_positives_clutter_frames": sum(r[2] for r in clutter),
                  "clutter_frames": len(clutter)})


def visnav_exe():
    subprocess.run(["cargo", "build", "--release", "-q", "-p", "visnav-detect", "--example",
                    "peer_fiducial"], cwd=ROOT, check=True)
    target = os.environ.get("CARGO_TARGET_DIR", os.path.join(ROOT, "target"))
    return os.path.join(target, "release", "examples", "peer_fiducial")


def visnav_dets(exe, path):
    out = subprocess.run([exe, path, "DICT_APRILTAG_36h11"], check=True, capture_output=True,
                         text=True)
    j = json.loads(out.stdout.strip().splitlines()[-1])
    return [(i, np.array(c, float), None) for i, c in zip(j["ids"], j["corners"])], j["ns_median"] / 1e6


def reference(stem):
    out = []
    for line in open(os.path.join(REAL, stem + ".txt")):
        if line.strip():
            v = [float(t) for t in line.replace("(", " ").replace(")", " ").replace(",", " ").split()[1:]]
            out.append(np.array(v).reshape(4, 2).mean(axis=0) - 0.5)  # OpenCV's convention
    return out


def photos(a, emit):
    exe = visnav_exe()
    tmp = tempfile.mkdtemp(prefix="peer_steep_")
    at1 = apriltag_detector(1.0)
    for scale in SCALES:
        for stem in STEMS:
            img = cv2.imread(os.path.join(REAL, stem + ".jpg"), cv2.IMREAD_GRAYSCALE)
            if scale != 1.0:
                img = cv2.resize(img, None, fx=scale, fy=scale, interpolation=cv2.INTER_CUBIC)
            path = os.path.join(tmp, f"{stem}_x{scale:g}.png")
            cv2.imwrite(path, img)
            ref = [c * scale + 0.5 * (scale - 1.0) for c in reference(stem)]
            ours, ms = visnav_dets(exe, path)
            dets = {"visnav": ours, "apriltag3_decimate1": apriltag_dets(at1, img),
                    "opencv": opencv_dets("DICT_APRILTAG_36h11", img)}
            tol = 3.0 * scale

            def near(c, lst):
                return any(np.hypot(*(c - q)) < tol for q in lst)

            centres = {k: [c.mean(axis=0) for _, c, _ in v] for k, v in dets.items()}
            for name, ds in dets.items():
                cs = centres[name]
                row = {"photo": stem, "scale": scale, "detector": name, "detections": len(ds),
                       "reference_found": sum(near(r, cs) for r in ref), "reference": len(ref),
                       "not_in_reference": sum(not near(c, ref) for c in cs),
                       "ids_not_0": sum(mid != 0 for mid, _, _ in ds)}
                if name != "visnav":
                    row["found_here_missed_by_visnav"] = [
                        {"centre_px": np.round(c.mean(axis=0), 1).tolist(),
                         "extent_px": np.round(np.ptp(c, axis=0), 1).tolist(),
                         "decision_margin": None if m is None else round(m, 1)}
                        for _, c, m in ds if not near(c.mean(axis=0), centres["visnav"])]
                else:
                    row["ms_median"] = round(ms, 3)
                emit(row)


STEEP_TILTS = ["60", "70", "80"]
STEEP_LABELS = [("visnav", "VisNav"), ("apriltag3_decimate1", "AprilTag 3 (quad_decimate 1)"),
                ("apriltag3_decimate2", "AprilTag 3 (quad_decimate 2, its default)"),
                ("opencv", f"OpenCV {cv2.__version__}")]


def sweep_markdown(results):
    """The sweep's table of BENCHMARKS.md: markers found at 60 / 70 / 80 degrees per dictionary,
    and false positives (on the marker frames and the clutter frames, both dictionaries)."""
    by = {(r["detector"], r["dict"]): r for r in results if "sweep" in r}
    print("Markers found at " + " / ".join(STEEP_TILTS) + " degrees (every size, blur and axis "
          "together); false positives on the marker and the clutter frames of both dictionaries.\n")
    print("| detector | tag36h11 | DICT_6X6_250 | false positives |")
    print("|---|---|---|---|")
    for key, label in STEEP_LABELS:
        cells, fp, seen = [], 0, False
        for dname in ["DICT_APRILTAG_36h11", "DICT_6X6_250"]:
            r = by.get((key, dname))
            if r is None:
                cells.append("-")
                continue
            seen = True
            cells.append(", ".join(r["recall_per_tilt_deg"].get(t, "-") for t in STEEP_TILTS))
            fp += r["false_positives_marker_frames"] + r["false_positives_clutter_frames"]
        if seen:
            print(f"| {label} | {cells[0]} | {cells[1]} | {fp} |")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--sweep", help="directory written by the fiducial_steep dump test")
    ap.add_argument("--photos", action="store_true", help="AprilTag 3's photos, upsampled too")
    ap.add_argument("--image", help="AprilTag 3's detections on one image")
    ap.add_argument("--out", help="also write every result to this JSON file")
    ap.add_argument("--markdown", action="store_true",
                    help="with --sweep: print the sweep's markdown table instead of JSON "
                    "(tools/bench.sh)")
    a = ap.parse_args()
    cv2.setNumThreads(1)
    results = []

    def emit(row):
        results.append(row)
        if not a.markdown:
            print(json.dumps(row))

    if a.image:
        img = cv2.imread(a.image, cv2.IMREAD_GRAYSCALE)
        import pupil_apriltags
        det = pupil_apriltags.Detector(families="tag36h11", nthreads=1, quad_decimate=1.0)
        for r in det.detect(img):
            emit({"image": a.image, "id": int(r.tag_id),
                  "corners": np.round(np.asarray(r.corners)[::-1] - 0.5, 3).tolist(),
                  "hamming": int(r.hamming), "decision_margin": round(float(r.decision_margin), 1)})
    if a.sweep:
        sweep(a, emit)
    if a.photos:
        photos(a, emit)
    if a.markdown:
        sweep_markdown(results)
    if a.out:
        with open(a.out, "w") as f:
            json.dump({"results": results}, f, indent=1)


if __name__ == "__main__":
    main()
