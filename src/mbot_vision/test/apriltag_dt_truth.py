"""Annotation of the real images of ../shared/datasets/apriltag_dt (never copied here): the
tag ids read off each image, and where to find the images.

EXPECTED[file]: every tag fully visible in the image (each one checked by eye on the image,
its id the one both the AprilTag library and OpenCV's aruco decoder read where the tag is).
ALLOWED[file]: ids of tags that are in the scene but hidden or too small to be required
(behind a stand, 8 px tall, cut by the rectified image's border): finding them is no false
detection, missing them is no miss. Any other id is a false detection.
"""
import math
import os

HERE = os.path.dirname(os.path.abspath(__file__))
SCENE = {22, 24, 58, 85, 144, 198}  # the six tags of the test_image_multiple_* scene

EXPECTED = {
    "test_image.png": {60, 82, 318, 328, 387},
    "test_image_multiple_01.png": {22, 24, 58, 85, 144, 198},
    "test_image_multiple_02.png": {22, 24, 85, 144, 198},
    "test_image_multiple_03.png": {22, 24, 58, 85, 144, 198},
    "test_image_multiple_04.png": {22, 24, 58, 85, 144, 198},
    "test_image_multiple_05.png": {22, 24, 85, 198},
    "test_image_multiple_06.png": {22, 24, 58, 85, 144, 198},
    "test_image_multiple_07.png": {22, 24, 58, 85, 144, 198},
    "test_image_multiple_08.png": {85, 144, 198},      # three more behind the stands at the back
    "test_image_multiple_09.png": {22, 24, 58, 85, 144},  # 198 behind a stand
    "test_image_multiple_10.png": {24, 58, 85, 198},   # one more far away, 8 px
}
ROTATIONS = list(range(-70, 71, 10))
for _a in ROTATIONS:
    EXPECTED["test_image_rotation_%d.png" % _a] = {76}

# test_image.png: a sixth tag in the top-right corner, dark and cut by the border (id unreadable)
ALLOWED = {f: (SCENE if "multiple" in f else set()) for f in EXPECTED}

# The rotation series (test_info.yaml): one tag turned about its vertical axis in 10 degree
# steps; the nominal position (0.30, 0.00, 0.05) m is in a forward-left-up frame: in
# camera_optical it is (0, -0.05, 0.30).
NOMINAL_DIRECTION = (0.0, -0.05 / math.hypot(0.05, 0.30), 0.30 / math.hypot(0.05, 0.30))


def dataset_dir():
    """The apriltag_dt folder: $MBOT_DATASETS/apriltag_dt, else ../shared/datasets/apriltag_dt
    next to the workspace (from src/mbot_vision/test: five levels up is /work); None if absent."""
    candidates = []
    if os.environ.get("MBOT_DATASETS"):
        candidates.append(os.path.join(os.environ["MBOT_DATASETS"], "apriltag_dt"))
    ws = os.path.normpath(os.path.join(HERE, "..", "..", ".."))
    candidates.append(os.path.join(ws, "..", "shared", "datasets", "apriltag_dt"))
    for c in candidates:
        if os.path.isfile(os.path.join(c, "test_info.yaml")):
            return os.path.normpath(c)
    return None


def image_groups(data):
    """{image file: its group of test_info.yaml (K, tag_size, ...)} of the dataset at `data`."""
    import yaml

    with open(os.path.join(data, "test_info.yaml")) as f:
        info = yaml.safe_load(f)
    groups = {"test_image.png": info["sample_test"]}
    for key in ("rotation_test", "multiple_tags_test"):
        for name in info[key]["files"]:
            groups[name] = info[key]
    return groups
