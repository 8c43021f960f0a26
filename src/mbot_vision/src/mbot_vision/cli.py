"""What the offline detectors (`detect_tags`, `detect_cones`) share: reading the image (exit 2
with a clear message when it cannot be read), the intrinsics flags and the JSON output."""
import json
import sys

import cv2
import numpy as np

from mbot_vision.camera import CameraModelError, PinholeCamera

EXIT_BAD_INPUT = 2


class CliError(Exception):
    """Bad input of an offline tool: printed as `<tool>: error: <message>`, exit code 2."""


def add_intrinsics_args(parser):
    g = parser.add_argument_group("intrinsics (all four, or none)")
    g.add_argument("--fx", type=float, help="focal length x [px]")
    g.add_argument("--fy", type=float, help="focal length y [px]")
    g.add_argument("--cx", type=float, help="principal point x [px]")
    g.add_argument("--cy", type=float, help="principal point y [px]")


def camera_from_args(args, image_shape):
    """A PinholeCamera from --fx --fy --cx --cy, or None when none is given; CliError when only
    some are or they are invalid."""
    given = [v is not None for v in (args.fx, args.fy, args.cx, args.cy)]
    if not any(given):
        return None
    if not all(given):
        raise CliError("give all of --fx --fy --cx --cy, or none")
    try:
        return PinholeCamera.from_intrinsics(args.fx, args.fy, args.cx, args.cy, image_shape[1], image_shape[0])
    except CameraModelError as e:
        raise CliError("bad intrinsics: %s" % e)


def read_image(path, flags=cv2.IMREAD_COLOR):
    """The image at `path` (OpenCV flags); CliError naming the file when it is missing, not an
    image or corrupt."""
    data = None
    try:
        with open(path, "rb") as f:
            data = np.frombuffer(f.read(), np.uint8)
    except OSError as e:
        raise CliError("cannot read image %s: %s" % (path, e.strerror or e))
    img = cv2.imdecode(data, flags) if data.size else None
    if img is None:
        raise CliError("cannot read image %s: not an image file, or a corrupt one" % path)
    return img


def run(tool, main, argv=None):
    """Runs main(argv) -> JSON-able dict, prints it as JSON; a CliError becomes exit code 2."""
    try:
        result = main(argv)
    except CliError as e:
        sys.stderr.write("%s: error: %s\n" % (tool, e))
        return EXIT_BAD_INPUT
    sys.stdout.write(json.dumps(result, indent=2) + "\n")
    return 0
