#!/usr/bin/env python3
"""AprilTag benchmark (not a test): prints a table of

1. speed at 640x480 on one core (run_bench.sh pins it with taskset): the bare library call
   vs our TagDetector + pose vs the node's whole per-frame path without transport (message
   bytes -> grey, detect, pose, AprilTagDetectionArray built and serialized), on the same
   images, side by side per image (the minimum of --passes runs each); overhead = ours / library - 1;
2. pose accuracy on rendered tags (0.1 m) at 1 m: position and angle error, median / max;
3. detection rate of rendered tags larger than 30 px (sqrt of the quad area) in random
   cluttered, blurred, noisy scenes; false tags there and on negatives (clutter, random non-code
   patterns, codes one bit off);
4. the real images of apriltag_dt (when present): expected tags found, false tags, corner
   agreement with the edge fit.

Usage: bench_tags.py [--scenes N] [--passes N]
"""
import argparse
import io
import os
import sys
import time

import numpy as np

HERE = os.path.dirname(os.path.abspath(__file__))
for d in (os.path.join(HERE, "..", "src"), os.path.join(HERE, "..", "..", "mbot_common", "src"),
          os.path.join(HERE, "..", "test")):
    sys.path.insert(0, os.path.normpath(d))

from mbot_vision.camera import PinholeCamera  # noqa: E402
from mbot_vision.tag_cli import DEFAULTS, options_from_params  # noqa: E402
from mbot_vision.tag_pipeline import TagPipeline, TagSizes  # noqa: E402
from mbot_vision.tag_pose import quaternion_from_rotation, rotation_angle  # noqa: E402
from mbot_vision.tag_render import (look_at, quad_area, random_pattern, random_scene, render_scene,  # noqa: E402
                                    rotation_xyz, tag_code)
from mbot_vision.tags import edge_fit_corners, gray_from_buffer  # noqa: E402

CAM = PinholeCamera.from_intrinsics(500.0, 500.0, 319.5, 239.5, 640, 480)


def node_path(pipeline, raw, camera, msgs):
    """What tag_node.process does per frame, minus the ROS transport."""
    AprilTagDetection, AprilTagDetectionArray = msgs
    gray = gray_from_buffer("mono8", 640, 480, 640, raw)
    out = AprilTagDetectionArray()
    for e in pipeline.process(gray, camera):
        d = AprilTagDetection()
        d.id, d.family, d.size = e.detection.id, e.detection.family, e.size
        d.corners = [float(v) for v in e.detection.corners.ravel()]
        d.decision_margin = e.detection.margin
        p = d.pose.pose.pose
        p.position.x, p.position.y, p.position.z = (float(v) for v in e.pose.t)
        p.orientation.x, p.orientation.y, p.orientation.z, p.orientation.w = (
            float(v) for v in quaternion_from_rotation(e.pose.R))
        d.pose.pose.covariance = [float(v) for v in e.pose.covariance.ravel()]
        out.detections.append(d)
    buf = io.BytesIO()
    out.serialize(buf)
    return len(out.detections)


def speed(images, passes):
    pipeline = TagPipeline(options_from_params(DEFAULTS), TagSizes(0.1), DEFAULTS["corner_sigma"])
    lib = pipeline.detector._detectors[0][1]
    try:
        from mbot_msgs.msg import AprilTagDetection, AprilTagDetectionArray
        msgs = (AprilTagDetection, AprilTagDetectionArray)
    except ImportError:
        msgs = None
    raws = [img.tobytes() for img in images]
    calls = [lambda i: lib.detect(images[i]), lambda i: pipeline.process(images[i], CAM)]
    if msgs:
        calls.append(lambda i: node_path(pipeline, raws[i], CAM, msgs))
    # Side by side on each image, the order rotating; the minimum of `passes` runs per image and
    # call: other processes on the shared cores only ever add time, so the minimum is the cost.
    best = np.full((len(images), len(calls)), np.inf)
    for rep in range(passes):
        for i in range(len(images)):
            for k in range(len(calls)):
                c = (k + rep) % len(calls)
                t0 = time.perf_counter()
                calls[c](i)
                best[i, c] = min(best[i, c], time.perf_counter() - t0)
    per_call = best.sum(axis=0) / len(images)
    return per_call[0], per_call[1], (per_call[2] if msgs else float("nan"))


def pose_accuracy(n, rng):
    pipeline = TagPipeline(options_from_params(DEFAULTS), TagSizes(0.1), DEFAULTS["corner_sigma"])
    pos, ang, missed = [], [], 0
    for k in range(n):
        t = np.array([rng.uniform(-0.35, 0.35), rng.uniform(-0.25, 0.25), 1.0])
        R = look_at(t, roll=rng.uniform(-np.pi, np.pi)) @ rotation_xyz(*rng.uniform(-0.9, 0.9, 2), 0.0)
        img, _ = render_scene(CAM, [(k % 587, 0.1, R, t)], background=float(rng.uniform(90, 180)),
                              blur_sigma=float(rng.uniform(0, 1.0)), noise_sigma=float(rng.uniform(0, 4)),
                              seed=k, supersample=3)
        est = [e for e in pipeline.process(img, CAM) if e.detection.id == k % 587]
        if not est:
            missed += 1
            continue
        pos.append(np.linalg.norm(est[0].pose.t - t))
        ang.append(np.degrees(rotation_angle(est[0].pose.R, R)))
    return np.array(pos), np.array(ang), missed


def detection(n, rng):
    pipeline = TagPipeline(options_from_params(DEFAULTS), TagSizes(0.1), DEFAULTS["corner_sigma"])
    big = found_big = total = found = false = 0
    for _ in range(n):
        img, tags = random_scene(CAM, rng, negatives=2)
        ids = {e.detection.id for e in pipeline.process(img, CAM)}
        for t in tags:
            total += 1
            found += t.id in ids
            if np.sqrt(quad_area(t.corners)) > 30:
                big += 1
                found_big += t.id in ids
        false += len(ids - {t.id for t in tags})
    return big, found_big, total, found, false


def negatives(n, rng):
    pipeline = TagPipeline(options_from_params(DEFAULTS), TagSizes(0.1), DEFAULTS["corner_sigma"])
    false = quads = 0
    for k in range(n):
        img, _ = random_scene(CAM, rng, n_tags=(0, 0), negatives=6)
        false += len(pipeline.process(img, CAM))
        pats = []
        for j in range(6):
            tex = np.pad(tag_code(int(rng.integers(0, 587))), 1, constant_values=255)
            for cell in rng.choice(36, size=1 + j % 2, replace=False):  # distinct data cells
                a, b = 2 + cell // 6, 2 + cell % 6
                tex[a, b] = 255 - tex[a, b]
            t = np.array([-0.5 + 0.2 * j, rng.uniform(-0.2, 0.2), 1.2])
            pats.append((tex, 0.1, look_at(t, roll=rng.uniform(-3, 3)), t))
        img, _ = render_scene(CAM, patterns=pats, background=float(rng.uniform(80, 200)), seed=k, supersample=2)
        false += len(pipeline.process(img, CAM))
        quads += 12
    return false, 2 * n, quads


def real_images():
    import cv2

    try:
        import apriltag_dt_truth as truth
    except ImportError:
        return None
    data = truth.dataset_dir()
    if data is None:
        return None
    groups = truth.image_groups(data)
    pipeline = TagPipeline(options_from_params(DEFAULTS), TagSizes(0.065), DEFAULTS["corner_sigma"])
    expected = found = false = 0
    diffs = []
    for f in sorted(truth.EXPECTED):
        g = groups[f]
        cam = PinholeCamera(g["K"], (), g["width"], g["height"])
        gray = cv2.imread(os.path.join(data, f), cv2.IMREAD_GRAYSCALE)
        est = pipeline.process(gray, cam)
        ids = {e.detection.id for e in est}
        expected += len(truth.EXPECTED[f])
        found += len(ids & truth.EXPECTED[f])
        false += len(ids - truth.EXPECTED[f] - truth.ALLOWED[f])
        for e in est:
            ref = edge_fit_corners(gray, e.detection.corners)
            if ref is not None:
                diffs.append(np.hypot(*(ref - e.detection.corners).T))
    d = np.concatenate(diffs)
    return expected, found, false, np.median(d), np.percentile(d, 90), len(truth.EXPECTED)


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--scenes", type=int, default=200)
    ap.add_argument("--passes", type=int, default=5)
    args = ap.parse_args()
    rng = np.random.default_rng(2024)
    t0 = time.time()
    images = [random_scene(CAM, rng)[0] for _ in range(30)]
    data = None
    try:
        import apriltag_dt_truth as truth
        import cv2
        data = truth.dataset_dir()
        if data:
            images += [cv2.imread(os.path.join(data, f), cv2.IMREAD_GRAYSCALE) for f in sorted(truth.EXPECTED)
                       if "multiple" in f or f == "test_image.png"]
    except ImportError:
        pass
    lib_s, ours_s, node_s = speed(images, args.passes)
    print("mbot_vision AprilTags (defaults of config/tag_detector_node.yaml; %d images 640x480, %d passes, "
          "cpu affinity %s)" % (len(images), args.passes, sorted(os.sched_getaffinity(0))))
    print("| measure | value |")
    print("|---|---|")
    print("| library detect, 640x480 | %.1f ms (%.0f fps) |" % (1e3 * lib_s, 1 / lib_s))
    print("| TagDetector + pose | %.1f ms (%.0f fps), overhead %+.1f %% |" % (1e3 * ours_s, 1 / ours_s, 100 * (ours_s / lib_s - 1)))
    if np.isfinite(node_s):
        print("| node path (bytes -> grey, detect, pose, message serialized) | %.1f ms (%.0f fps), overhead %+.1f %% |"
              % (1e3 * node_s, 1 / node_s, 100 * (node_s / lib_s - 1)))
    pos, ang, missed = pose_accuracy(args.scenes // 2, rng)
    print("| pose at 1 m (0.1 m tag, tilt <= 52 deg, blur <= 1 px, noise <= 4): position error median / max | "
          "%.1f / %.1f mm (%d tags, %d missed) |" % (1e3 * np.median(pos), 1e3 * pos.max(), len(pos), missed))
    print("| same: angle error median / max | %.2f / %.2f deg |" % (np.median(ang), ang.max()))
    big, found_big, total, found, false = detection(args.scenes, rng)
    print("| random cluttered scenes: tags > 30 px found | %d / %d (%.1f %%) |" % (found_big, big, 100.0 * found_big / big))
    print("| same: all tags found (down to ~10 px) | %d / %d (%.1f %%) |" % (found, total, 100.0 * found / total))
    print("| same: false tags | %d in %d scenes |" % (false, args.scenes))
    nf, nimg, nquads = negatives(args.scenes // 4, rng)
    print("| negatives (clutter + non-code patterns; codes 1-2 bits off): false tags | %d in %d images (%d tag-like quads) |"
          % (nf, nimg, nquads + 6 * (nimg // 2)))
    r = real_images()
    if r is None:
        print("| real images (apriltag_dt) | dataset not found |")
    else:
        expected, found, false, med, p90, n = r
        print("| real images (%d, apriltag_dt): expected tags found | %d / %d |" % (n, found, expected))
        print("| same: false tags | %d |" % false)
        print("| same: corners vs an independent edge fit, median / 90 %% | %.2f / %.2f px |" % (med, p90))
    print("(%.0f s)" % (time.time() - t0))


if __name__ == "__main__":
    main()
