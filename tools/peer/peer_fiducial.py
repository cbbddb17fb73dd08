#!/usr/bin/env python3
"""OpenCV 5.1's ArucoDetector (one thread) on the inputs VisNav's fiducial detector is measured
on.

Photos (the ones crates/visnav-detect/benches/fiducial.rs times):
    python3 tools/peer/peer_fiducial.py [--refine none|subpix|apriltag]
  prints one JSON object per photo: {"file", "dict", "ms_median", "found"}.

Simulator scenes with exact truth (written by
`VISNAV_FIDUCIAL_DUMP=DIR cargo test -p visnav-detect --release --test fiducial_sim dump`):
    python3 tools/peer/peer_fiducial.py --sim DIR
  prints, for VisNav's corners (from scenes.json) and for OpenCV with each corner refinement:
  recall, false positives, corner RMS, and the rotation error (median, 95th percentile) of
  cv2.solvePnP(SOLVEPNP_IPPE_SQUARE) on those corners; and OpenCV's median time (one JSON
  object per line, or with --markdown the table of BENCHMARKS.md).

VisNav against OpenCV in the same run (builds and runs the peer_fiducial example; adds the
simulated 640x480 follow frame and an empty flat frame that the example renders):
    python3 tools/peer/peer_fiducial.py --visnav [--apriltag] [--markdown]
  prints one JSON object per image: {"file", "visnav_ms", "opencv_ms", "ratio", "visnav_found",
  "opencv_found"} (medians, one core each); with --markdown, the tables of BENCHMARKS.md
  instead (AprilTag 3's time beside the others on its photos when --apriltag is given).
"""
import argparse
import json
import os
import statistics
import subprocess
import tempfile
import time

import cv2
import numpy as np

import peer_common

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
REAL = os.path.join(ROOT, "..", "shared", "realdata")
PHOTOS = [
    ("opencv_contrib_aruco_tutorial/images/singlemarkersoriginal.jpg", "DICT_6X6_250"),
    ("opencv_contrib_aruco_tutorial/images/choriginal.jpg", "DICT_6X6_250"),
    ("apriltag3_test_data/33369213973_9d9bb4cc96_c.jpg", "DICT_APRILTAG_36h11"),
    ("apriltag3_test_data/34085369442_304b6bafd9_c.jpg", "DICT_APRILTAG_36h11"),
    ("apriltag3_test_data/34139872896_defdb2f8d9_c.jpg", "DICT_APRILTAG_36h11"),
]
REFINE = {"none": 0, "subpix": 1, "contour": 2, "apriltag": 3}


def rot_err_deg(r_est, r_true):
    c = (np.trace(r_est.T @ r_true) - 1.0) / 2.0
    return float(np.degrees(np.arccos(np.clip(c, -1.0, 1.0))))


def summarise(name, doc, per_scene):
    """per_scene: list of (scene, [(id, corners 4x2)])."""
    cam = doc["camera"]
    k = np.array([[cam["fx"], 0, cam["cx"]], [0, cam["fy"], cam["cy"]], [0, 0, 1.0]])
    L = doc["marker_length_m"]
    obj = np.array([[-L / 2, L / 2, 0], [L / 2, L / 2, 0], [L / 2, -L / 2, 0], [-L / 2, -L / 2, 0]])
    found = fp = 0
    sq = []
    rot = []
    for sc, dets in per_scene:
        truth = np.array(sc["truth_corners"])
        ok = False
        for mid, c in dets:
            c = np.asarray(c, dtype=float).reshape(4, 2)
            if mid != sc["id"] or np.linalg.norm(c - truth) > 10:
                fp += 1
                continue
            if ok:
                fp += 1
                continue
            ok = True
            found += 1
            sq.extend(((c - truth) ** 2).sum(axis=1).tolist())
            _, rvec, _ = cv2.solvePnP(obj, c, k, None, flags=cv2.SOLVEPNP_IPPE_SQUARE)
            r, _ = cv2.Rodrigues(rvec)
            rot.append(rot_err_deg(r, np.array(sc["camera_from_marker_R"])))
    rot = np.array(rot) if rot else np.array([np.nan])
    return {"detector": name, "scenes": len(per_scene), "found": found,
            "false_positives": fp, "corner_rms_px": float(np.sqrt(np.mean(sq))) if sq else None,
            "ippe_rotation_err_deg_median": float(np.median(rot)),
            "ippe_rotation_err_deg_p95": float(np.percentile(rot, 95))}


SIM_LABELS = {"visnav": "VisNav", "opencv_none": "OpenCV, no refinement",
              "opencv_subpix": "OpenCV, CORNER_REFINE_SUBPIX",
              "opencv_apriltag": "OpenCV, CORNER_REFINE_APRILTAG"}


def sim(a):
    """Prints JSON lines, or with a.markdown the accuracy table."""
    doc = json.load(open(os.path.join(a.sim, "scenes.json")))
    scenes = doc["scenes"]
    rows = [summarise("visnav", doc, [(sc, [(d["id"], d["corners"]) for d in sc["visnav"]])
                                      for sc in scenes])]
    times = {"visnav": statistics.median([sc["visnav_ms"] for sc in scenes])}
    d = cv2.aruco.getPredefinedDictionary(getattr(cv2.aruco, doc["dictionary"]))
    for ref in ["none", "subpix", "apriltag"]:
        p = cv2.aruco.DetectorParameters()
        p.cornerRefinementMethod = REFINE[ref]
        det = cv2.aruco.ArucoDetector(d, p)
        per, times_ms = [], []
        for sc in scenes:
            img = cv2.imread(os.path.join(a.sim, sc["file"]), cv2.IMREAD_GRAYSCALE)
            t = time.perf_counter()
            corners, ids, _ = det.detectMarkers(img)
            times_ms.append((time.perf_counter() - t) * 1e3)
            dets = [] if ids is None else [(int(i), c.reshape(4, 2)) for i, c in zip(ids.ravel(), corners)]
            per.append((sc, dets))
        rows.append(summarise(f"opencv_{ref}", doc, per))
        times[f"opencv_{ref}"] = statistics.median(times_ms)
    if not a.markdown:
        for r in rows:
            print(json.dumps(r))
            key = "ms_median_in_dump_run" if r["detector"] == "visnav" else "ms_median"
            print(json.dumps({"detector": r["detector"], key: times[r["detector"]]}))
        return
    print(f"{len(scenes)} seeded simulator scenes ({doc['dictionary']}); pose for every "
          f"detector's corners by OpenCV's SOLVEPNP_IPPE_SQUARE; OpenCV {cv2.__version__}, one "
          "thread; VisNav's time is the median from the dump test's own run.\n")
    print("| detector | found | false positives | corner RMS | rotation error median / 95th | time |")
    print("|---|---|---|---|---|---|")
    for r in rows:
        rms = "-" if r["corner_rms_px"] is None else f"{r['corner_rms_px']:.3f} px"
        print(f"| {SIM_LABELS.get(r['detector'], r['detector'])} | {r['found']}/{r['scenes']} | "
              f"{r['false_positives']} | {rms} | {r['ippe_rotation_err_deg_median']:.3f} / "
              f"{r['ippe_rotation_err_deg_p95']:.2f} deg | {times[r['detector']]:.2f} ms |")


def export_pose_golden(sim_dir):
    """Writes crates/visnav-pose/tests/marker_detected_corners.json from a dump: truth poses,
    truth corners and VisNav's detected corners, for the end-to-end pose accuracy test."""
    d = json.load(open(os.path.join(sim_dir, "scenes.json")))
    out = {"provenance": "visnav-detect's corners on 300 seeded simulator scenes (640x480, fx 612, "
           "7 cm DICT_6X6_250, 0.15-1.6 m, yaw <= 55 deg, blur <= 1 px, noise <= 4 grey levels): "
           "VISNAV_FIDUCIAL_DUMP=DIR cargo test -p visnav-detect --release --test fiducial_sim dump, "
           "then tools/peer/peer_fiducial.py --sim DIR --export-pose-golden",
           "camera": d["camera"], "marker_length_m": d["marker_length_m"], "scenes": []}
    for sc in d["scenes"]:
        det = [v for v in sc["visnav"] if v["id"] == sc["id"]]
        out["scenes"].append({
            "R": [[round(x, 12) for x in r] for r in sc["camera_from_marker_R"]],
            "t_m": [round(x, 12) for x in sc["camera_from_marker_t_m"]],
            "truth_px": [[round(x, 5) for x in c] for c in sc["truth_corners"]],
            "detected_px": [[round(x, 5) for x in c] for c in det[0]["corners"]] if det else None})
    path = os.path.join(ROOT, "crates", "visnav-pose", "tests", "marker_detected_corners.json")
    with open(path, "w") as f:
        json.dump(out, f, separators=(",", ":"))


def apriltag_peer(runs, emit=True):
    """AprilTag 3 (pip install pupil-apriltags), one thread, on its own test photos: time and
    recall against the reference detections (centres within 3 px). Prints one JSON object per
    photo and setting when `emit`; returns them."""
    import pupil_apriltags
    rows = []
    for path, _ in PHOTOS:
        if not path.startswith("apriltag3"):
            continue
        full = os.path.join(REAL, path)
        img = cv2.imread(full, cv2.IMREAD_GRAYSCALE)
        ref = []
        for line in open(full[:-4] + ".txt"):
            if line.strip():
                v = [float(t) for t in line.replace("(", " ").replace(")", " ").replace(",", " ").split()[1:]]
                ref.append(np.array(v).reshape(4, 2).mean(axis=0))
        # Its defaults (edge refinement on) at full and half resolution, and the reference's own
        # settings (quad_decimate 1, no edge refinement).
        for decimate, refine_edges in [(1.0, 1), (2.0, 1), (1.0, 0)]:
            det = pupil_apriltags.Detector(families="tag36h11", nthreads=1, quad_decimate=decimate,
                                           refine_edges=refine_edges)
            det.detect(img)
            times = []
            for _ in range(runs):
                t = time.perf_counter()
                res = det.detect(img)
                times.append((time.perf_counter() - t) * 1e3)
            centres = [r.center for r in res]
            found = sum(1 for c in ref if centres and min(np.hypot(*(q - c)) for q in centres) < 3)
            row = {"file": path.rsplit("/", 1)[-1], "detector": f"apriltag3_decimate{decimate:g}"
                   + ("" if refine_edges else "_no_refine_edges"),
                   "ms_median": statistics.median(times), "detections": len(res),
                   "reference_found": found, "reference": len(ref)}
            rows.append(row)
            if emit:
                print(json.dumps(row))
    return rows


def opencv_ms(img, dname, refine, runs):
    d = cv2.aruco.getPredefinedDictionary(getattr(cv2.aruco, dname))
    p = cv2.aruco.DetectorParameters()
    p.cornerRefinementMethod = REFINE[refine]
    det = cv2.aruco.ArucoDetector(d, p)
    for _ in range(5):
        det.detectMarkers(img)
    times = []
    ids = None
    for _ in range(runs):
        t = time.perf_counter()
        _, ids, _ = det.detectMarkers(img)
        times.append((time.perf_counter() - t) * 1e3)
    return statistics.median(times), 0 if ids is None else len(ids)


def visnav_vs_opencv(a, emit=True):
    """VisNav (the peer_fiducial example, release build) and OpenCV on the same images, one
    after the other in this run. Prints one JSON object per image when `emit`; returns them."""
    rows = []
    subprocess.run(["cargo", "build", "--release", "-q", "-p", "visnav-detect", "--example",
                    "peer_fiducial"], cwd=ROOT, check=True)
    exe = os.path.join(peer_common.target_dir(ROOT), "release", "examples", "peer_fiducial")
    tmp = tempfile.mkdtemp(prefix="peer_fiducial_")
    subprocess.run([exe, "--write-sim", tmp], check=True)
    items = [(os.path.join(tmp, "sim_follow.png"), "DICT_6X6_250"),
             (os.path.join(tmp, "sim_empty.png"), "DICT_6X6_250")]
    items += [(os.path.join(REAL, p), d) for p, d in PHOTOS]
    def run(binary):
        out = subprocess.run([binary, path, dname], check=True, capture_output=True, text=True)
        return json.loads(out.stdout.strip().splitlines()[-1])

    for path, dname in items:
        # Interleave: VisNav, OpenCV (and the baseline), VisNav again; report the faster run of
        # each build so that a burst of load from other processes on this shared machine
        # penalises no side more than the others.
        vis, base = [], []
        for _ in range(2):
            vis.append(run(exe))
            if not vis[1:]:
                img = cv2.imread(path, cv2.IMREAD_GRAYSCALE)
                cv_ms, cv_found = opencv_ms(img, dname, a.refine, a.runs)
            if a.baseline:
                base.append(run(a.baseline))
        v = min(vis, key=lambda r: r["ns_median"])
        vms = v["ns_median"] / 1e6
        row = {"file": os.path.basename(path), "size": f"{img.shape[1]}x{img.shape[0]}",
               "visnav_ms": round(vms, 3), "opencv_ms": round(cv_ms, 3),
               "ratio": round(vms / cv_ms, 3), "visnav_found": v["found"],
               "opencv_found": cv_found, "opencv_refine": a.refine}
        if base:
            b = min(base, key=lambda r: r["ns_median"])
            row.update({"baseline_ms": round(b["ns_median"] / 1e6, 3),
                        "baseline_ratio": round(b["ns_median"] / 1e6 / cv_ms, 3),
                        "baseline_found": b["found"]})
        rows.append(row)
        if emit:
            print(json.dumps(row))
    return rows


AT3_SETTINGS = [("apriltag3_decimate1", "quad_decimate 1, refine_edges 1"),
                ("apriltag3_decimate2", "quad_decimate 2, refine_edges 1 (its defaults)"),
                ("apriltag3_decimate1_no_refine_edges", "quad_decimate 1, refine_edges 0 (the reference's)")]


def markdown(rows, at3):
    """The speed table of `--visnav` (with AprilTag 3's column from `--apriltag` where it ran on
    the same photo), then AprilTag 3's settings against its reference detections."""
    at3_by = {(r["file"], r["detector"]): r for r in at3}
    side = "apriltag3_decimate1"
    print(f"OpenCV {cv2.__version__} ArucoDetector (corner refinement: {rows[0]['opencv_refine'] if rows else '-'}), "
          "one thread, median of its runs; VisNav `peer_fiducial` (release), the faster of two runs "
          "interleaved with OpenCV's; AprilTag 3 (pupil-apriltags, one thread) at "
          "quad_decimate 1 on its own photos.\n")
    print("| image | VisNav | OpenCV | ratio (VisNav/OpenCV) | AprilTag 3 | ratio (VisNav/AprilTag 3) "
          "| found VisNav / OpenCV / AprilTag 3 |")
    print("|---|---:|---:|---:|---:|---:|---|")
    for r in rows:
        t = at3_by.get((r["file"], side))
        at_ms = f"{t['ms_median']:.3f} ms" if t else "-"
        at_ratio = f"{r['visnav_ms'] / t['ms_median']:.2f}" if t else "-"
        at_found = f" / {t['detections']}" if t else ""
        print(f"| {r['file']} ({r['size']}) | {r['visnav_ms']:.3f} ms | {r['opencv_ms']:.3f} ms | "
              f"{r['ratio']:.2f} | {at_ms} | {at_ratio} | {r['visnav_found']} / {r['opencv_found']}{at_found} |")
    if not at3:
        return
    files = sorted({r["file"] for r in at3})
    print("\nAprilTag 3 on its photos, reference tags found (centres within 3 px):\n")
    print("| setting | " + " | ".join(files) + " |")
    print("|---|" + "---|" * len(files))
    for key, label in AT3_SETTINGS:
        cells = []
        for f in files:
            t = at3_by.get((f, key))
            cells.append(f"{t['ms_median']:.1f} ms, {t['reference_found']}/{t['reference']}" if t else "-")
        print(f"| {label} | " + " | ".join(cells) + " |")


def apriltag_reference(stem):
    out = []
    for line in open(os.path.join(REAL, "apriltag3_test_data", stem + ".txt")):
        if line.strip():
            v = [float(t) for t in line.replace("(", " ").replace(")", " ").replace(",", " ").split()[1:]]
            out.append(np.array(v).reshape(4, 2))
    return out


def visnav_corners(exe, path, dname):
    out = subprocess.run([exe, path, dname], check=True, capture_output=True, text=True)
    return [np.array(c) for c in json.loads(out.stdout.strip().splitlines()[-1])["corners"]]


def apriltag_convention():
    import pupil_apriltags
    subprocess.run(["cargo", "build", "--release", "-q", "-p", "visnav-detect", "--example",
                    "peer_fiducial"], cwd=ROOT, check=True)
    exe = os.path.join(peer_common.target_dir(ROOT), "release", "examples", "peer_fiducial")
    tmp = tempfile.mkdtemp(prefix="peer_fiducial_")
    d = cv2.aruco.getPredefinedDictionary(cv2.aruco.DICT_APRILTAG_36h11)
    page = np.full((120, 120), 255, np.uint8)
    page[20:100, 20:100] = cv2.aruco.generateImageMarker(d, 0, 80, borderBits=1)
    s = 8
    big = cv2.resize(page, (120 * s, 120 * s), interpolation=cv2.INTER_NEAREST)
    # Black square's corners in page pixels (OpenCV's convention: pixel centres at integers).
    square = np.array([[19.5, 19.5], [99.5, 19.5], [99.5, 99.5], [19.5, 99.5]])
    big_to_page = np.array([[1 / s, 0, 0.5 / s - 0.5], [0, 1 / s, 0.5 / s - 0.5], [0, 0, 1]])
    img_to_super = np.array([[s, 0, 0.5 * s - 0.5], [0, s, 0.5 * s - 0.5], [0, 0, 1]])
    for k, (deg, tx, ty) in enumerate([(0, 0.3, 0.7), (20, 0.25, 0.1), (-35, 0.6, 0.4), (10, 0.1, 0.9)]):
        th = np.radians(deg)
        rot = 2.0 * np.array([[np.cos(th), -np.sin(th)], [np.sin(th), np.cos(th)]])
        t = np.array([200 + tx, 150 + ty]) - rot @ np.array([59.5, 59.5])
        img_from_page = np.eye(3)
        img_from_page[:2, :2], img_from_page[:2, 2] = rot, t
        truth = square @ rot.T + t
        sup = cv2.warpPerspective(big, img_to_super @ img_from_page @ big_to_page, (400 * s, 300 * s),
                                  flags=cv2.INTER_LINEAR, borderValue=255)
        img = cv2.GaussianBlur(cv2.resize(sup, (400, 300), interpolation=cv2.INTER_AREA), (0, 0), 0.7)
        path = os.path.join(tmp, f"tag{k}.png")
        cv2.imwrite(path, img)
        res = {"visnav": visnav_corners(exe, path, "DICT_APRILTAG_36h11")}
        c, ids, _ = cv2.aruco.ArucoDetector(d, cv2.aruco.DetectorParameters()).detectMarkers(img)
        res["opencv_none"] = [x.reshape(4, 2) for x in c]
        for rf in [0, 1]:
            det = pupil_apriltags.Detector(families="tag36h11", nthreads=1, refine_edges=rf)
            res[f"apriltag3_refine_edges{rf}"] = [x.corners for x in det.detect(img)]
        for name, qs in res.items():
            if not qs:
                print(json.dumps({"render": k, "rotation_deg": deg, "detector": name, "found": 0}))
                continue
            q = qs[0]
            dif = np.array([q[np.argmin(np.linalg.norm(q - a, axis=1))] - a for a in truth])
            print(json.dumps({"render": k, "rotation_deg": deg, "detector": name,
                              "mean_detected_minus_truth_px": np.round(dif.mean(0), 3).tolist(),
                              "max_abs_px": round(float(np.abs(dif).max()), 3)}))
    stems = [p.rsplit("/", 1)[-1][:-4] for p, _ in PHOTOS if p.startswith("apriltag3")]
    dets = {}
    for stem in stems:
        path = os.path.join(REAL, "apriltag3_test_data", stem + ".jpg")
        img = cv2.imread(path, cv2.IMREAD_GRAYSCALE)
        dets.setdefault("visnav", {})[stem] = visnav_corners(exe, path, "DICT_APRILTAG_36h11")
        p = cv2.aruco.DetectorParameters()
        p.cornerRefinementMethod = REFINE["subpix"]
        c, _, _ = cv2.aruco.ArucoDetector(d, p).detectMarkers(img)
        dets.setdefault("opencv_subpix", {})[stem] = [x.reshape(4, 2) for x in c]
        for rf in [0, 1]:
            det = pupil_apriltags.Detector(families="tag36h11", nthreads=1, refine_edges=rf, quad_decimate=1.0)
            dets.setdefault(f"apriltag3_refine_edges{rf}", {})[stem] = [x.corners for x in det.detect(img)]
    for name, shift in [("visnav", 0.0), ("visnav", 0.5), ("opencv_subpix", 0.0), ("opencv_subpix", 0.5),
                        ("apriltag3_refine_edges0", 0.0), ("apriltag3_refine_edges1", 0.0)]:
        difs, worst, total = [], [], 0
        for stem in stems:
            for r in apriltag_reference(stem):
                total += 1
                qs = [q + shift for q in dets[name][stem] if np.linalg.norm(q.mean(0) + shift - r.mean(0)) < 3]
                if not qs:
                    continue
                q = qs[0]
                e = [q[np.argmin(np.linalg.norm(q - a, axis=1))] - a for a in r]
                difs.extend(e)
                worst.append(max(np.linalg.norm(x) for x in e))
        difs, worst = np.array(difs), np.array(worst)
        print(json.dumps({"photos": "apriltag3_test_data", "detector": name, "added_px": shift,
                          "found": len(worst), "reference": total,
                          "mean_detected_minus_reference_px": np.round(difs.mean(0), 3).tolist(),
                          "corner_rms_px": round(float(np.sqrt((difs ** 2).sum(1).mean())), 3),
                          "tag_worst_median_px": round(float(np.median(worst)), 3),
                          "tag_worst_p90_px": round(float(np.percentile(worst, 90)), 3),
                          "tag_worst_max_px": round(float(worst.max()), 3),
                          "tags_within_0_5_px": int((worst <= 0.5).sum())}))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--apriltag", action="store_true", help="also time AprilTag 3 (pupil-apriltags)")
    ap.add_argument("--apriltag-convention", action="store_true",
                    help="AprilTag's pixel convention and corner errors against its reference")
    ap.add_argument("--export-pose-golden", action="store_true")
    ap.add_argument("--refine", default="none", choices=sorted(REFINE))
    ap.add_argument("--runs", type=int, default=50)
    ap.add_argument("--sim", help="directory written by the fiducial_sim dump test")
    ap.add_argument("--visnav", action="store_true", help="time VisNav and OpenCV side by side")
    ap.add_argument("--baseline", help="with --visnav: another build of the peer_fiducial example")
    ap.add_argument("--markdown", action="store_true",
                    help="with --visnav or --sim: print markdown tables instead of JSON (tools/bench.sh)")
    a = ap.parse_args()
    cv2.setNumThreads(1)
    emit = not (a.markdown and a.visnav)
    at3 = apriltag_peer(max(5, a.runs // 5), emit) if a.apriltag else []
    if a.apriltag_convention:
        apriltag_convention()
        return
    if a.visnav:
        rows = visnav_vs_opencv(a, emit)
        if a.markdown:
            markdown(rows, at3)
        return
    if a.sim:
        if a.export_pose_golden:
            export_pose_golden(a.sim)
        sim(a)
        return
    for path, dname in PHOTOS:
        img = cv2.imread(os.path.join(REAL, path), cv2.IMREAD_GRAYSCALE)
        d = cv2.aruco.getPredefinedDictionary(getattr(cv2.aruco, dname))
        p = cv2.aruco.DetectorParameters()
        p.cornerRefinementMethod = REFINE[a.refine]
        det = cv2.aruco.ArucoDetector(d, p)
        det.detectMarkers(img)
        times = []
        for _ in range(a.runs):
            t = time.perf_counter()
            corners, ids, _ = det.detectMarkers(img)
            times.append((time.perf_counter() - t) * 1e3)
        print(json.dumps({"file": path.rsplit("/", 1)[-1], "dict": dname, "refine": a.refine,
                          "ms_median": statistics.median(times),
                          "found": 0 if ids is None else len(ids)}))


if __name__ == "__main__":
    main()
