"""`rosrun mbot_vision detect_tags --image IMG [--fx F --fy F --cx C --cy C --tag-size S]
[--family tag36h11]`: AprilTag detection (and pose, with intrinsics) on one image, without ROS,
printed as JSON:

    {"detections": [{"id": 3, "family": "tag36h11", "corners": [[x, y] x4], "center": [x, y],
                     "margin": 87.1, "hamming": 0, "size": 0.065,
                     "pose": {"position": [x, y, z], "orientation": [x, y, z, w],
                              "covariance": [36 numbers], "reprojection_error": 0.12,
                              "ambiguity": 0.05}}]}

Corners in the library's order (left-bottom, right-bottom, right-top, left-top of the tag as
printed), pixel coordinates of the image as given (centre of the top-left pixel = (0, 0)).
"pose" is null without intrinsics; position and orientation are the tag in camera_optical
(tag frame: README "Frames"). The detector options default to the node's defaults
(mbot_vision.params.TAG_DETECTOR_PARAMS). Exit code 2 with a message on stderr when the image
is missing or unreadable or an option is invalid.
"""
import argparse

import cv2

from mbot_common.params import read_params
from mbot_vision.cli import CliError, add_intrinsics_args, camera_from_args, read_image, run
from mbot_vision.params import TAG_DETECTOR_PARAMS
from mbot_vision.tag_pipeline import TagPipeline, TagSizes, TagSizesError, estimate_dict
from mbot_vision.tags import FAMILIES, TagDetectorOptions, TagOptionsError

DEFAULTS = read_params(TAG_DETECTOR_PARAMS, lambda name, default: default)


def options_from_params(p):
    """TagDetectorOptions from a dict of TAG_DETECTOR_PARAMS values (node, CLI, benchmark)."""
    return TagDetectorOptions(families=p["families"], decimate=p["decimate"], threads=p["threads"], blur=p["blur"],
                              refine_edges=p["refine_edges"], max_hamming=p["max_hamming"],
                              min_margin=p["min_margin"], min_side_px=p["min_side_px"],
                              min_edge_ratio=p["min_edge_ratio"])


def parser():
    ap = argparse.ArgumentParser(prog="detect_tags", description=__doc__.split("\n\n")[0],
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--image", required=True, help="image file (any format OpenCV reads)")
    add_intrinsics_args(ap)
    ap.add_argument("--tag-size", type=float, default=DEFAULTS["tag_size"],
                    help="edge of the black square [m] (default %(default)s)")
    ap.add_argument("--tag-sizes-file", default="", help="YAML: default and per-id sizes (config/tag_sizes.yaml)")
    ap.add_argument("--family", action="append", choices=FAMILIES,
                    help="tag family; repeat for several (default %s)" % ", ".join(DEFAULTS["families"]))
    ap.add_argument("--decimate", type=float, default=DEFAULTS["decimate"])
    ap.add_argument("--blur", type=float, default=DEFAULTS["blur"])
    ap.add_argument("--threads", type=int, default=DEFAULTS["threads"])
    ap.add_argument("--no-refine-edges", action="store_true", help="turn the library's edge refinement off")
    ap.add_argument("--max-hamming", type=int, default=DEFAULTS["max_hamming"])
    ap.add_argument("--min-margin", type=float, default=DEFAULTS["min_margin"])
    ap.add_argument("--min-side-px", type=float, default=DEFAULTS["min_side_px"])
    ap.add_argument("--min-edge-ratio", type=float, default=DEFAULTS["min_edge_ratio"])
    ap.add_argument("--corner-sigma", type=float, default=DEFAULTS["corner_sigma"],
                    help="corner noise [px] behind the covariance (default %(default)s)")
    return ap


def main(argv=None):
    args = parser().parse_args(argv)
    p = dict(DEFAULTS)
    p.update(families=args.family or DEFAULTS["families"], decimate=args.decimate, blur=args.blur,
             threads=args.threads, refine_edges=not args.no_refine_edges, max_hamming=args.max_hamming,
             min_margin=args.min_margin, min_side_px=args.min_side_px, min_edge_ratio=args.min_edge_ratio)
    if not args.corner_sigma > 0:
        raise CliError("--corner-sigma must be > 0, got %g" % args.corner_sigma)
    try:
        sizes = (TagSizes.from_yaml(args.tag_sizes_file, args.tag_size) if args.tag_sizes_file
                 else TagSizes(args.tag_size))
    except TagSizesError as e:
        raise CliError(str(e))
    image = read_image(args.image, cv2.IMREAD_GRAYSCALE)
    camera = camera_from_args(args, image.shape)
    try:
        pipeline = TagPipeline(options_from_params(p), sizes, args.corner_sigma, DEFAULTS["refine_pose"])
    except TagOptionsError as e:
        raise CliError(str(e))
    return {"detections": [estimate_dict(e) for e in pipeline.process(image, camera)]}


def cli(argv=None):
    return run("detect_tags", main, argv)
