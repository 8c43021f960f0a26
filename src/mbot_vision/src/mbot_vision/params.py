"""The private parameters of the mbot_vision nodes: one table per node.

Each row is mbot_common.params.Param(name, default, type, unit, meaning): the parameter's name
is the key the node reads (`~name`), its default lives only here, and config/<node>.yaml states
the same defaults (test/test_params.py checks that, and that every name is a row of the
README's parameter tables). A default of None means "unset" (optional). The nodes read their
parameters with mbot_common.params.read_private_params(table, node_name).
"""
from mbot_common.params import Param  # noqa: F401

from mbot_vision.cones import COLOURS

# -- tag_detector_node (AprilTags) ------------------------------------------------------------
TAG_DETECTOR_PARAMS = (
    # the AprilTag library (README "Tuning": measured on the real and rendered images)
    Param("families", ["tag36h11"], "string list", "",
          "tag families to detect, one detector each (tag36h11, tag25h9, tag16h5, tagCircle21h7, tagCircle49h12, tagStandard41h12, tagStandard52h13, tagCustom48h12)"),
    Param("decimate", 1.0, "double", "",
          "quad search on an image shrunk by this factor, >= 1 (1.5 loses 7, 2 loses 22 of the 71 real tags)"),
    Param("threads", 1, "int", "", "library threads, >= 1"),
    Param("blur", 0.0, "double", "px", "Gaussian sigma applied before the quad search, >= 0 (0.8 loses 6 of the 71 real tags; below 0.5 the library does not blur)"),
    Param("refine_edges", True, "bool", "", "snap the quad edges to the image gradient (sub-pixel corners)"),
    # filters against false detections
    Param("max_hamming", 0, "int", "bits", "corrected bits accepted, 0..2 (every real tag decodes with 0)"),
    Param("min_margin", 30.0, "double", "", "smallest decision margin, >= 0 (real tags: 52 and more; rendered tags above 20 px: 45 and more)"),
    Param("min_side_px", 10.0, "double", "px", "shortest quad edge, >= 0 (a 36h11 bit is then 1.25 px)"),
    Param("min_edge_ratio", 0.15, "double", "", "shortest / longest quad edge, 0..1 (a sliver is an edge, not a tag)"),
    # pose
    Param("tag_size", 0.065, "double", "m", "edge of the black square of tags not in `tag_sizes_file`, > 0"),
    Param("tag_sizes_file", "", "string", "",
          "YAML with `default` (replaces `tag_size`) and `sizes` (id: size [m]); empty: every tag is `tag_size`"),
    Param("corner_sigma", 0.5, "double", "px",
          "corner noise behind the pose covariance, > 0 (the residuals replace it when they contradict it)"),
    Param("refine_pose", True, "bool", "", "Levenberg-Marquardt refinement of the IPPE pose"),
    # output
    Param("publish_tf", True, "bool", "", "publish tf camera frame -> `tag_frame_prefix`<id> per detected tag"),
    Param("camera_frame", "camera_optical", "string", "", "parent frame when the image header has no frame_id"),
    Param("tag_frame_prefix", "tag_", "string", "",
          "child frame of a tag of the first family: prefix + id; other families: prefix + family + `_` + id"),
)

# -- cone_detector_node (coloured cones) ------------------------------------------------------
CONE_DETECTOR_PARAMS = (
    # where the colours come from
    Param("colours_file", "", "string", "",
          "HSV ranges per colour (config/cone_colours.yaml format); empty: the shipped config/cone_colours.yaml"),
    # cone geometry
    Param("cone_height", 0.15, "double", "m", "apex above the floor, > 0"),
    Param("cone_radius", 0.05, "double", "m", "base radius, > 0"),
    # segmentation and shape checks
    Param("morph_kernel", 3, "int", "px", "side of the opening/closing structuring element, 0: none"),
    Param("min_area", 40, "int", "px", "smallest blob area"),
    Param("min_height_px", 10, "int", "px", "smallest blob height"),
    Param("border_margin", 2, "int", "px", "blobs this close to the image border are truncated and dropped"),
    Param("aspect_min", 0.6, "double", "", "blob height / width, lower limit"),
    Param("aspect_max", 4.0, "double", "", "blob height / width, upper limit"),
    Param("taper_max", 0.75, "double", "", "width at 25 % from the top / width at 80 %, upper limit (a cone narrows)"),
    Param("symmetry_min", 0.75, "double", "",
          "smaller / larger slope of the left and right edges, lower limit (an edge cut by an occluder is straight)"),
    Param("fill_min", 0.3, "double", "", "blob area / bounding-box area, lower limit (a cone fills about 0.55)"),
    Param("fill_max", 0.82, "double", "", "blob area / bounding-box area, upper limit (a rectangle fills 1)"),
    Param("range_agreement", 0.25, "double", "",
          "largest relative difference between the range from the apparent height and from the floor contact"),
    Param("max_range", 3.0, "double", "m", "detections further away are dropped"),
    # the lidar cross-check
    Param("use_scan", True, "bool", "", "cross-check each detection with the scan nearest in time"),
    Param("scan_max_age", 0.15, "double", "s", "a scan further than this from the image stamp is not used"),
    Param("occlusion_margin", 0.15, "double", "m",
          "a detection whose bearing has a lidar return this much closer than the cone is dropped (it would be hidden)"),
    Param("fuse_tolerance", 0.15, "double", "m",
          "a lidar return this close to the cone's surface (cones taller than the laser) replaces the camera range"),
    # the registry
    Param("merge_radius", 0.3, "double", "m", "a sighting this close to a cluster of its colour joins it"),
    Param("outlier_gate", 0.12, "double", "m", "sightings further from the cluster's weighted median are left out"),
    Param("min_sightings", 2, "int", "", "sightings before a cone is reported, >= 1"),
    Param("sigma_base", 0.02, "double", "m", "position noise of a sighting at zero range, > 0"),
    Param("sigma_per_m", 0.04, "double", "m/m", "growth of the position noise with the range, >= 0"),
    Param("cones_file", "cones.yaml", "string", "", "where `save_cones` writes the cones (relative: to the node's cwd)"),
    # frames and output
    Param("map_frame", "map", "string", "", "frame of the cone positions"),
    Param("base_frame", "base_link", "string", "", "the robot frame (floor at z = 0)"),
    Param("tf_timeout", 0.1, "double", "s", "wait this long for the transforms at the image stamp"),
    Param("publish_rate", 2.0, "double", "Hz", "rate of `cones` and `cone_markers`, > 0"),
    # the optional learned detector
    Param("onnx_model", None, "string", "", "a YOLO-format ONNX model; unset: colour segmentation"),
    Param("onnx_labels", list(COLOURS), "string list", "", "the model's class names in order (cone colours)"),
    Param("onnx_input_size", 640, "int", "px", "the model's square input size"),
    Param("onnx_confidence", 0.25, "double", "", "confidence threshold of the model's boxes"),
    Param("onnx_nms", 0.45, "double", "", "IoU threshold of the non-maximum suppression"),
)

# -- camera_node (the V4L2 / OpenCV camera driver) -------------------------------------------
CAMERA_NODE_PARAMS = (
    Param("device", "0", "string", "",
          "a V4L2 device index (`0`) or `/dev/videoN` path, or a video file / image sequence (`frame_%04d.png`) to replay"),
    Param("calibration_file", "", "string", "",
          "camera_calibration YAML (camera_info_manager's format); empty: uncalibrated, camera_info all zeros but the size"),
    Param("width", 640, "int", "px", "frame width requested from a device, >= 0 (0: the device's default)"),
    Param("height", 480, "int", "px", "frame height requested from a device, >= 0 (0: the device's default)"),
    Param("fps", 30.0, "double", "Hz",
          "frame rate requested from a device, and the replay rate of a file, >= 0 (0: the device's / file's own)"),
    Param("fourcc", "", "string", "", "pixel format requested from a device (`MJPG`, `YUYV`, ...); empty: the device's default"),
    Param("frame_id", "camera_optical", "string", "", "frame_id of image_raw and camera_info (the URDF's optical frame)"),
    Param("reopen_period", 2.0, "double", "s",
          "a source that cannot be opened or stops delivering frames is reopened this often, > 0 (a file: replayed again)"),
    Param("scale_calibration", False, "bool", "",
          "frames of another size than the calibration's: scale K and P when the aspect ratio agrees (else: frames dropped)"),
)

# node executable -> its table
TABLES = {
    "tag_detector_node": TAG_DETECTOR_PARAMS,
    "cone_detector_node": CONE_DETECTOR_PARAMS,
    "camera_node": CAMERA_NODE_PARAMS,
}
