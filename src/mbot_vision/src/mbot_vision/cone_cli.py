"""`rosrun mbot_vision detect_cones --image IMG [--fx F --fy F --cx C --cy C]`: cone detection
on one image, without ROS, printed as JSON.

With intrinsics each detection has its range, bearing and position in base_link (the camera
mounted as on the MBot, or as --camera-height / --camera-pitch say); without them only the
colour and shape checks run (no range check, no position: the output says
`"geometry": false`)."""
import argparse
import os

import numpy as np
import yaml

from mbot_common.params import read_params
from mbot_vision import cones
from mbot_vision.cli import CliError, add_intrinsics_args, camera_from_args, read_image, run
from mbot_vision.params import CONE_DETECTOR_PARAMS

SHIPPED_COLOURS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "config", "cone_colours.yaml")


def shipped_colours_file():
    """The package's config/cone_colours.yaml (source or devel space: beside the module; install
    space: through the package path)."""
    if os.path.isfile(SHIPPED_COLOURS):
        return os.path.normpath(SHIPPED_COLOURS)
    try:
        import rospkg

        return os.path.join(rospkg.RosPack().get_path("mbot_vision"), "config", "cone_colours.yaml")
    except Exception:  # noqa: BLE001 (no ROS package path: say which file is missing)
        return os.path.normpath(SHIPPED_COLOURS)


def load_colours(path):
    """The colour table of a YAML file; cones.ConeConfigError naming the file on any problem."""
    path = path or shipped_colours_file()
    try:
        with open(path) as f:
            return cones.parse_colour_table(yaml.safe_load(f))
    except (OSError, yaml.YAMLError) as e:
        raise cones.ConeConfigError("cannot read the colour table %s: %s" % (path, e))
    except cones.ConeConfigError as e:
        raise cones.ConeConfigError("%s: %s" % (path, e))


def mount_for(camera, height, pitch):
    """The MBot's camera mount at `height` above the floor, pitched down by `pitch` [rad]."""
    c, s = np.cos(pitch), np.sin(pitch)
    tip = np.array([[c, 0, s], [0, 1, 0], [-s, 0, c]])
    t = list(cones.DEFAULT_MOUNT_TRANSLATION)
    t[2] = height
    return cones.CameraMount(camera, tip @ np.array(cones.DEFAULT_MOUNT_ROTATION), t)


def detection_json(d, geometry):
    out = {"colour": d.colour, "bbox": [int(v) for v in d.bbox], "confidence": round(d.confidence, 4),
           "base_px": [round(v, 2) for v in d.base_px], "apex_px": [round(v, 2) for v in d.apex_px]}
    if geometry:
        out.update({"range": round(d.range, 4), "bearing": round(d.bearing, 5),
                    "position": [round(d.position[0], 4), round(d.position[1], 4)],
                    "range_height": round(d.range_height, 4), "range_floor": round(d.range_floor, 4)})
    return out


def main(argv=None):
    p = argparse.ArgumentParser(prog="detect_cones", description=__doc__.split("\n\n")[0])
    p.add_argument("--image", required=True, help="the image file (any format OpenCV reads)")
    add_intrinsics_args(p)
    p.add_argument("--colours", default="", help="HSV colour table (default: the shipped config/cone_colours.yaml)")
    defaults = read_params(CONE_DETECTOR_PARAMS, lambda name, default: default)
    p.add_argument("--cone-height", type=float, default=defaults["cone_height"], help="[m]")
    p.add_argument("--cone-radius", type=float, default=defaults["cone_radius"], help="[m]")
    p.add_argument("--camera-height", type=float, default=cones.DEFAULT_MOUNT_TRANSLATION[2],
                   help="optical centre above the floor [m]")
    p.add_argument("--camera-pitch", type=float, default=0.0, help="downward tilt of the camera [rad]")
    args = p.parse_args(argv)
    img = read_image(args.image)
    camera = camera_from_args(args, img.shape)
    try:
        params = dict(defaults, cone_height=args.cone_height, cone_radius=args.cone_radius)
        det = cones.ConeDetector(cones.options_from_params(params, load_colours(args.colours)))
    except cones.ConeConfigError as e:
        raise CliError(str(e))
    if camera is None:
        found = [cones.ConeDetection(name, bbox, (bbox[0] + 0.5 * bbox[2], float(bbox[1] + bbox[3])),
                                     (bbox[0] + 0.5 * bbox[2], float(bbox[1])), area, score, None, None, None, None, None)
                 for name, bbox, area, _, score in det.candidates(img)]
    else:
        found = det.detect(img, mount_for(camera, args.camera_height, args.camera_pitch))
    found.sort(key=lambda d: -d.confidence)
    return {"image": args.image, "geometry": camera is not None,
            "detections": [detection_json(d, camera is not None) for d in found]}


def cli(argv=None):
    return run("detect_cones", main, argv)
