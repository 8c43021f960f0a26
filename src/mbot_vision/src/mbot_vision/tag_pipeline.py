"""Detection + pose of every tag in an image, and the per-id tag sizes; no ROS.

`TagSizes` is the size of each tag's black square [m]: a default and an id -> size map, from a
YAML file (config/tag_sizes.yaml):

    default: 0.065        # optional: replaces the node's ~tag_size
    sizes:                # optional: id -> edge of the black square [m]
      3: 0.10

`TagPipeline(options, sizes, corner_sigma, refine_pose).process(gray, camera)` runs the
TagDetector and, when a camera is given, the pose of each detection (tag_pose), returning
`TagEstimate`s; a detection whose pose fails (PoseError) keeps pose None and its reason.
"""
import collections

from mbot_vision.tag_pose import PoseError, pose_dict, tag_pose
from mbot_vision.tags import TagDetector


class TagSizesError(ValueError):
    """A tag-size file that cannot be used; the message names the problem."""


class TagSizes:
    """Edge of the black square per id [m] (see the module doc)."""

    def __init__(self, default, sizes=None):
        if not (isinstance(default, (int, float)) and not isinstance(default, bool) and default > 0):
            raise TagSizesError("default tag size must be a number > 0, got %r" % (default,))
        self.default = float(default)
        self.sizes = {}
        for k, v in (sizes or {}).items():
            try:
                tag_id = int(k)
            except (TypeError, ValueError):
                raise TagSizesError("tag id %r is not an integer" % (k,))
            if not (isinstance(v, (int, float)) and not isinstance(v, bool) and v > 0):
                raise TagSizesError("size of tag %s must be a number > 0, got %r" % (k, v))
            self.sizes[tag_id] = float(v)

    def __call__(self, tag_id):
        return self.sizes.get(int(tag_id), self.default)

    @classmethod
    def from_dict(cls, data, default):
        if data is None:
            data = {}
        if not isinstance(data, dict):
            raise TagSizesError("expected a mapping with `default` and `sizes`, got %s" % type(data).__name__)
        unknown = sorted(set(data) - {"default", "sizes"})
        if unknown:
            raise TagSizesError("unknown keys %s (allowed: default, sizes)" % ", ".join(map(str, unknown)))
        sizes = data.get("sizes") or {}
        if not isinstance(sizes, dict):
            raise TagSizesError("`sizes` must map tag ids to sizes")
        return cls(data.get("default", default), sizes)

    @classmethod
    def from_yaml(cls, path, default):
        import yaml

        try:
            with open(path) as f:
                data = yaml.safe_load(f)
        except OSError as e:
            raise TagSizesError("cannot read %s: %s" % (path, e.strerror or e))
        except yaml.YAMLError as e:
            raise TagSizesError("%s is not YAML: %s" % (path, e))
        try:
            return cls.from_dict(data, default)
        except TagSizesError as e:
            raise TagSizesError("%s: %s" % (path, e))


TagEstimate = collections.namedtuple("TagEstimate", "detection size pose pose_problem")
TagEstimate.__doc__ = """detection (tags.TagDetection), size [m], pose (tag_pose.TagPose or None),
pose_problem (why there is no pose, or None)."""


class TagPipeline:
    """TagDetector + tag_pose for each detection."""

    def __init__(self, options=None, sizes=None, corner_sigma=0.5, refine_pose=True):
        self.detector = TagDetector(options)
        self.sizes = sizes or TagSizes(0.065)
        self.corner_sigma = float(corner_sigma)
        self.refine_pose = bool(refine_pose)

    def process(self, gray, camera=None):
        out = []
        for d in self.detector.detect(gray):
            size = self.sizes(d.id)
            pose, problem = None, None
            if camera is None:
                problem = "no camera intrinsics"
            else:
                try:
                    pose = tag_pose(d.corners, size, camera, self.corner_sigma, self.refine_pose)
                except PoseError as e:
                    problem = str(e)
            out.append(TagEstimate(d, size, pose, problem))
        return out


def estimate_dict(e):
    """A TagEstimate as the JSON object detect_tags prints."""
    d = e.detection
    return {
        "id": d.id,
        "family": d.family,
        "corners": [[float(x), float(y)] for x, y in d.corners],
        "center": [float(v) for v in d.center],
        "margin": float(d.margin),
        "hamming": int(d.hamming),
        "size": float(e.size),
        "pose": pose_dict(e.pose) if e.pose is not None else None,
    }
