"""Synthetic camera images of cones and distractors for the cone tests, drawn from the exact
projection of their 3D shapes (a cone is convex, so its silhouette is the convex hull of its
projected surface points). Positions in base_link; the camera is a cones.CameraMount."""
import math

import cv2
import numpy as np

# BGR colours of the cones (the simulator's sRGB colours, reversed).
BGR = {"red": (30, 30, 200), "orange": (20, 120, 240), "yellow": (30, 210, 230), "green": (60, 160, 40),
       "blue": (200, 70, 30), "violet": (170, 50, 130)}


def blank(width=640, height=480):
    """A grey floor below the horizon and a lighter background above, with mild texture."""
    img = np.full((height, width, 3), 150, np.uint8)
    img[: height // 2] = 190
    rng = np.random.default_rng(7)
    return np.clip(img.astype(np.int16) + rng.integers(-4, 5, img.shape), 0, 255).astype(np.uint8)


def _fill_hull(img, mount, points, bgr):
    px = [mount.project(p) for p in points]
    px = np.array([p for p in px if p is not None], np.float32)
    if len(px) < 3:
        return
    hull = cv2.convexHull(px)
    # 4 bits of sub-pixel precision and no anti-aliasing: the pixels whose centre is inside.
    cv2.fillConvexPoly(img, np.round(hull * 16).astype(np.int32), bgr, lineType=cv2.LINE_8, shift=4)


def draw_cone(img, mount, x, y, colour, height=0.15, radius=0.05, shade=True):
    pts = [(x, y, height)]
    for k in range(72):
        a = 2 * math.pi * k / 72
        pts.append((x + radius * math.cos(a), y + radius * math.sin(a), 0.0))
    bgr = BGR[colour]
    _fill_hull(img, mount, pts, bgr)
    if shade:
        # A darker left half (light from the right), as the simulator shades a cone.
        side = [(x, y, height)] + [(x + radius * math.cos(a), y + radius * math.sin(a), 0.0)
                                   for a in np.linspace(0, math.pi, 36)]
        _fill_hull(img, mount, side, tuple(int(c * 0.8) for c in bgr))
    return img


def draw_wall_patch(img, mount, x, y, z, yaw, width, height, bgr):
    """A vertical rectangle (centre x, y, z; its plane along direction yaw + pi/2)."""
    ux, uy = -math.sin(yaw), math.cos(yaw)
    pts = [(x + s * 0.5 * width * ux, y + s * 0.5 * width * uy, z + t * 0.5 * height) for s in (-1, 1) for t in (-1, 1)]
    _fill_hull(img, mount, pts, bgr)
    return img


def draw_floor_mark(img, mount, x, y, size, bgr):
    pts = [(x + sx * 0.5 * size, y + sy * 0.5 * size, 0.0) for sx in (-1, 1) for sy in (-1, 1)]
    _fill_hull(img, mount, pts, bgr)
    return img


def draw_wall_triangle(img, mount, x, y, z_bottom, width, height, bgr):
    """A cone-like triangle painted on a wall facing the camera (plane x = const), its base
    `z_bottom` above the floor: a cone's silhouette in the wrong place."""
    pts = [(x, y - 0.5 * width, z_bottom), (x, y + 0.5 * width, z_bottom), (x, y, z_bottom + height)]
    _fill_hull(img, mount, pts, bgr)
    return img
