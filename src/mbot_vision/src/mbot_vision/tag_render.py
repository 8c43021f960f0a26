"""Rendered AprilTag scenes at known poses, for the tests and benchmarks; no ROS.

The bit patterns are the real tag36h11 codes from OpenCV's `cv2.aruco.DICT_APRILTAG_36h11`
(the test suite checks that every rendered tag decodes to its id with the corners where they
were drawn). OpenCV draws these codes rotated by 180 degrees against the AprilTag library's
canonical orientation; `tag_texture` turns them back, so that the library's corner order
lb, rb, rt, lt is the bottom-left ... top-left corner of the texture as drawn.

A tag texture is 10 x 10 cells: a white border cell, the 8-cell black-bordered code (the
"tag size" is the edge of this black square), a white border cell. `render_scene` warps each
tag with a perspective homography into an image of the given camera (pinhole, no distortion)
at `supersample` times the resolution, looking each sample up in the cell grid (nearest
cell: exact at the cell boundaries), and averages supersample x supersample blocks down
(INTER_AREA): an anti-aliased image whose edges are where the pose says to 1 / supersample px.
Backgrounds, blur and noise make it harder (clutter with quads, random non-code patterns as
negatives, Gaussian or motion blur, sensor noise).
"""
import collections

import numpy as np

from mbot_vision.tag_pose import tag_object_points

RenderedTag = collections.namedtuple("RenderedTag", "id size R t corners")
RenderedTag.__doc__ = """A tag in a rendered scene: id, size [m], pose (R tag -> camera, t [m]) and the
true corners (4x2, library order, pixels)."""

_DICTS = {}


def tag_code(tag_id, family="tag36h11"):
    """The 8x8 black-bordered code of `tag_id` (uint8 0/255), in the library's orientation."""
    import cv2

    if family != "tag36h11":
        raise ValueError("only tag36h11 is rendered, got %r" % family)
    if family not in _DICTS:
        _DICTS[family] = cv2.aruco.getPredefinedDictionary(cv2.aruco.DICT_APRILTAG_36h11)
    d = _DICTS[family]
    if not 0 <= tag_id < d.bytesList.shape[0]:
        raise ValueError("tag36h11 has ids 0..%d, got %d" % (d.bytesList.shape[0] - 1, tag_id))
    code = cv2.aruco.drawMarker(d, int(tag_id), 8, borderBits=1)
    return np.ascontiguousarray(np.rot90(code, 2))


def tag_texture(tag_id, family="tag36h11"):
    """10x10 cells: the code with its white border (uint8)."""
    tex = np.full((10, 10), 255, np.uint8)
    tex[1:9, 1:9] = tag_code(tag_id, family)
    return tex


def random_pattern(rng):
    """A 10x10 texture that looks like a tag but is no code: random 6x6 bits in the black
    square (a negative for false-detection tests)."""
    tex = np.full((10, 10), 255, np.uint8)
    tex[1:9, 1:9] = 0
    tex[2:8, 2:8] = np.where(rng.random((6, 6)) < 0.5, 0, 255).astype(np.uint8)
    return tex


def look_at(position, target=(0.0, 0.0, 0.0), roll=0.0):
    """Rotation tag -> camera for a tag at `position` (camera frame) whose z axis points at
    `target` (the camera centre by default): a tag facing the camera; y is as close to the
    camera's -y (up) as possible, then turned by `roll` about the tag's z."""
    p = np.asarray(position, dtype=np.float64)
    z = np.asarray(target, dtype=np.float64) - p
    z /= np.linalg.norm(z)
    up = np.array([0.0, -1.0, 0.0])
    x = np.cross(up, z)
    if np.linalg.norm(x) < 1e-9:
        x = np.array([1.0, 0.0, 0.0])
    x /= np.linalg.norm(x)
    y = np.cross(z, x)
    R = np.column_stack((x, y, z))
    c, s = np.cos(roll), np.sin(roll)
    return R @ np.array([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]])


def rotation_xyz(rx, ry, rz):
    """Rotation matrix Rz @ Ry @ Rx (angles in rad)."""
    cx, sx, cy, sy, cz, sz = np.cos(rx), np.sin(rx), np.cos(ry), np.sin(ry), np.cos(rz), np.sin(rz)
    Rx = np.array([[1, 0, 0], [0, cx, -sx], [0, sx, cx]])
    Ry = np.array([[cy, 0, sy], [0, 1, 0], [-sy, 0, cy]])
    Rz = np.array([[cz, -sz, 0], [sz, cz, 0], [0, 0, 1]])
    return Rz @ Ry @ Rx


def true_corners(camera, size, R, t):
    """4x2 pixels of the library's corners of a tag at (R, t)."""
    X = tag_object_points(size) @ np.asarray(R).T + np.asarray(t).reshape(3)
    return np.column_stack((camera.fx * X[:, 0] / X[:, 2] + camera.cx, camera.fy * X[:, 1] / X[:, 2] + camera.cy))


def clutter_background(width, height, rng, shapes=60, base=None):
    """A grey background with rectangles (some dark squares with light borders, the shapes that
    look most like tags), circles, lines, a checkerboard patch and a smooth gradient."""
    import cv2

    yy, xx = np.mgrid[0:height, 0:width]
    if base is None:
        base = 90 + 80 * rng.random()
    img = (base + 40 * np.sin(xx / (40 + 80 * rng.random())) * np.cos(yy / (50 + 60 * rng.random()))).astype(np.float32)
    for _ in range(shapes):
        kind = rng.integers(0, 5)
        c = float(rng.integers(0, 256))
        x, y = int(rng.integers(0, width)), int(rng.integers(0, height))
        s = int(rng.integers(8, 90))
        if kind == 0:
            box = cv2.boxPoints(((x, y), (s, s * (0.5 + rng.random())), float(rng.integers(0, 90))))
            cv2.fillConvexPoly(img, box.astype(np.int32), c, lineType=cv2.LINE_AA)
        elif kind == 1:
            box = cv2.boxPoints(((x, y), (s + 8, s + 8), float(rng.integers(0, 90))))
            cv2.fillConvexPoly(img, box.astype(np.int32), 235.0, lineType=cv2.LINE_AA)
            box = cv2.boxPoints(((x, y), (s, s), float(rng.integers(0, 90))))
            cv2.fillConvexPoly(img, box.astype(np.int32), 20.0, lineType=cv2.LINE_AA)
        elif kind == 2:
            cv2.circle(img, (x, y), s // 2, c, -1, lineType=cv2.LINE_AA)
        elif kind == 3:
            cv2.line(img, (x, y), (int(rng.integers(0, width)), int(rng.integers(0, height))), c,
                     int(rng.integers(1, 6)), lineType=cv2.LINE_AA)
        else:
            n = int(rng.integers(3, 7))
            cell = max(3, s // n)
            for i in range(n):
                for j in range(n):
                    if (i + j) % 2 == 0 and 0 <= y + i * cell < height and 0 <= x + j * cell < width:
                        img[y + i * cell:y + (i + 1) * cell, x + j * cell:x + (j + 1) * cell] = 20.0
    return np.clip(img, 0, 255)


def motion_blur(img, length_px, angle_rad):
    """Linear motion blur of `length_px` pixels along `angle_rad`."""
    import cv2

    n = max(1, int(round(length_px)))
    if n <= 1:
        return img
    k = np.zeros((n + 2, n + 2), np.float32)
    c = (n + 1) / 2.0
    dx, dy = np.cos(angle_rad), np.sin(angle_rad)
    for s in np.linspace(-n / 2.0, n / 2.0, 4 * n):
        k[int(round(c + s * dy)), int(round(c + s * dx))] += 1.0
    return cv2.filter2D(img, -1, k / k.sum(), borderType=cv2.BORDER_REFLECT)


def render_scene(camera, tags=(), background=None, supersample=4, blur_sigma=0.0, noise_sigma=0.0,
                 motion_px=0.0, motion_angle=0.0, patterns=(), seed=0, contrast=(20.0, 235.0)):
    """A grey uint8 image of `camera` (pinhole, width x height) and the RenderedTags in it.

    tags: (id, size, R, t) tuples; patterns: (texture 10x10, size, R, t) tuples drawn like
    tags (e.g. random_pattern, for negatives); background: HxW array (grey levels) or a
    number, default mid grey; contrast: the grey levels of black and white cells."""
    import cv2

    w, h = camera.width, camera.height
    if w <= 0 or h <= 0:
        raise ValueError("the camera needs a width and height")
    rng = np.random.default_rng(seed)
    ss = int(supersample)
    cam_ss = camera.scaled(ss)
    if background is None:
        background = 128.0
    bg = np.broadcast_to(np.asarray(background, dtype=np.float32), (h, w))
    big = cv2.resize(bg, (w * ss, h * ss), interpolation=cv2.INTER_NEAREST)
    black, white = contrast
    rendered = []
    items = [(tag_texture(i), s, R, t, i) for i, s, R, t in tags] + [(tex, s, R, t, None) for tex, s, R, t in patterns]
    for tex, size, R, t, tag_id in items:
        R, t = np.asarray(R, dtype=np.float64), np.asarray(t, dtype=np.float64).reshape(3)
        cell = size / 8.0
        # texture pixel (a, b) (cell centres at integers) -> tag plane (x right, y up)
        A = np.array([[cell, 0.0, -4.5 * cell], [0.0, -cell, 4.5 * cell], [0.0, 0.0, 1.0]])
        H = cam_ss.K @ np.column_stack((R[:, 0], R[:, 1], t)) @ A
        lut = black + (white - black) * (tex.astype(np.float32) / 255.0)
        warped = cv2.warpPerspective(lut, H, (w * ss, h * ss), flags=cv2.INTER_NEAREST,
                                     borderMode=cv2.BORDER_CONSTANT, borderValue=-1.0)
        mask = warped >= 0
        big[mask] = warped[mask]
        if tag_id is not None:
            rendered.append(RenderedTag(int(tag_id), float(size), R, t, true_corners(camera, size, R, t)))
    img = cv2.resize(big, (w, h), interpolation=cv2.INTER_AREA)
    if blur_sigma > 0:
        img = cv2.GaussianBlur(img, (0, 0), blur_sigma)
    if motion_px > 1:
        img = motion_blur(img, motion_px, motion_angle)
    if noise_sigma > 0:
        img = img + rng.normal(0.0, noise_sigma, img.shape).astype(np.float32)
    return np.clip(np.round(img), 0, 255).astype(np.uint8), rendered


def quad_area(corners):
    c = np.asarray(corners, dtype=np.float64).reshape(-1, 2)
    x, y = c[:, 0], c[:, 1]
    return 0.5 * abs(np.dot(x, np.roll(y, -1)) - np.dot(y, np.roll(x, -1)))


def random_scene(camera, rng, n_tags=(1, 4), size=0.1, distance=(0.4, 3.0), max_tilt=np.radians(60),
                 clutter=True, blur=(0.0, 1.2), motion=(0.0, 4.0), noise=(0.0, 6.0), negatives=0,
                 ids=range(0, 587), supersample=3):
    """A random scene for benchmarks and tests: tags of `size` [m] at random distances, tilts
    (up to `max_tilt` off facing the camera) and rolls, fully inside the image and apart from
    each other; a clutter background; random Gaussian blur, motion blur, noise and contrast
    (uniform in the given ranges); `negatives` tag-like random patterns that are no code.
    Returns (image, [RenderedTag])."""
    w, h = camera.width, camera.height
    placed, boxes = [], []
    want = int(rng.integers(n_tags[0], n_tags[1] + 1))

    def place(sz):
        for _ in range(50):
            z = rng.uniform(*distance)
            u, v = rng.uniform(0.1 * w, 0.9 * w), rng.uniform(0.1 * h, 0.9 * h)
            t = np.array([(u - camera.cx) / camera.fx * z, (v - camera.cy) / camera.fy * z, z])
            tilt, axis = rng.uniform(0, max_tilt), rng.uniform(0, 2 * np.pi)
            R = look_at(t, roll=rng.uniform(-np.pi, np.pi))
            R = R @ rotation_xyz(tilt * np.cos(axis), tilt * np.sin(axis), 0.0)
            outer = true_corners(camera, sz * 10.0 / 8.0, R, t)
            lo, hi = outer.min(axis=0) - 2, outer.max(axis=0) + 2
            if lo[0] < 0 or lo[1] < 0 or hi[0] > w - 1 or hi[1] > h - 1:
                continue
            if any(not (hi[0] < b[0][0] or lo[0] > b[1][0] or hi[1] < b[0][1] or lo[1] > b[1][1]) for b in boxes):
                continue
            boxes.append((lo, hi))
            return R, t
        return None

    ids = list(ids)
    chosen = rng.choice(len(ids), size=want, replace=False)
    tags = []
    for k in chosen:
        pose = place(size)
        if pose is not None:
            tags.append((int(ids[k]), size, pose[0], pose[1]))
    patterns = []
    for _ in range(negatives):
        pose = place(size)
        if pose is not None:
            patterns.append((random_pattern(rng), size, pose[0], pose[1]))
    bg = clutter_background(w, h, rng) if clutter else float(rng.uniform(60, 200))
    black = rng.uniform(5, 60)
    white = rng.uniform(max(black + 80, 150), 250)
    img, rendered = render_scene(camera, tags, bg, supersample=supersample, blur_sigma=rng.uniform(*blur),
                                 noise_sigma=rng.uniform(*noise), motion_px=rng.uniform(*motion),
                                 motion_angle=rng.uniform(0, np.pi), patterns=patterns,
                                 seed=int(rng.integers(0, 2 ** 31)), contrast=(black, white))
    placed.extend(rendered)
    return img, placed
