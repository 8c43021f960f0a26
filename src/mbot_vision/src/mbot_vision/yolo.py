"""The optional learned cone detector: a YOLO-format ONNX model through OpenCV's dnn module.

No weights ship with the workspace; a user who trained a model (as the BotLab report did) sets
the cone node's `~onnx_model`. Pre- and post-processing follow the YOLO export conventions:

- **Letterbox**: the image is scaled by one factor to fit the model's square input, centred,
  padded with grey (114), turned into RGB floats in [0, 1], NCHW.
- **Outputs**: either YOLOv5 style `[1, N, 5 + C]` rows (cx, cy, w, h, objectness, C class
  scores; confidence = objectness x class score) or YOLOv8 style `[1, 4 + C, N]` (cx, cy, w, h,
  C class scores; no objectness). Boxes are in input pixels; they are mapped back through the
  letterbox, clipped to the image, thresholded by confidence and reduced by per-class
  non-maximum suppression.
"""
from collections import namedtuple

import cv2
import numpy as np

Box = namedtuple("Box", "class_id label confidence x y w h")  # x, y: top-left [px of the original image]


class YoloError(ValueError):
    """A model that cannot be used (missing file, wrong output shape); the message says why."""


def letterbox(image, size):
    """(blob NCHW float32, scale, pad_x, pad_y) for a BGR uint8 image and a square input `size`."""
    h, w = image.shape[:2]
    scale = min(size / float(w), size / float(h))
    nw, nh = int(round(w * scale)), int(round(h * scale))
    resized = cv2.resize(image, (nw, nh), interpolation=cv2.INTER_LINEAR)
    canvas = np.full((size, size, 3), 114, np.uint8)
    px, py = (size - nw) // 2, (size - nh) // 2
    canvas[py:py + nh, px:px + nw] = resized
    blob = canvas[:, :, ::-1].astype(np.float32).transpose(2, 0, 1)[None] / 255.0
    return np.ascontiguousarray(blob), scale, px, py


def decode(output, num_classes, scale, pad_x, pad_y, image_w, image_h, conf_threshold=0.25, nms_threshold=0.45,
           labels=None):
    """[Box] from one raw model output (see the module docstring for the two layouts)."""
    out = np.asarray(output, dtype=np.float32)
    if out.ndim == 3 and out.shape[0] == 1:
        out = out[0]
    if out.ndim != 2:
        raise YoloError("expected a [1, N, 5+C] or [1, 4+C, N] output, got shape %s" % (np.asarray(output).shape,))
    if out.shape[1] == 5 + num_classes:
        boxes, obj, cls = out[:, :4], out[:, 4], out[:, 5:]
        scores = obj[:, None] * cls
    elif out.shape[0] == 4 + num_classes:
        out = out.T
        boxes, scores = out[:, :4], out[:, 4:]
    elif out.shape[1] == 4 + num_classes:
        boxes, scores = out[:, :4], out[:, 4:]
    else:
        raise YoloError("output shape %s fits neither [N, 5+%d] nor [4+%d, N]" % (out.shape, num_classes, num_classes))
    class_ids = np.argmax(scores, axis=1)
    conf = scores[np.arange(len(scores)), class_ids]
    keep = np.flatnonzero(conf >= conf_threshold)
    result = []
    for c in np.unique(class_ids[keep]):
        idx = keep[class_ids[keep] == c]
        rects = []
        for i in idx:
            cx, cy, bw, bh = boxes[i]
            x0 = (cx - 0.5 * bw - pad_x) / scale
            y0 = (cy - 0.5 * bh - pad_y) / scale
            x1 = (cx + 0.5 * bw - pad_x) / scale
            y1 = (cy + 0.5 * bh - pad_y) / scale
            x0, x1 = np.clip([x0, x1], 0, image_w)
            y0, y1 = np.clip([y0, y1], 0, image_h)
            rects.append([float(x0), float(y0), float(x1 - x0), float(y1 - y0)])
        picked = cv2.dnn.NMSBoxes(rects, [float(conf[i]) for i in idx], conf_threshold, nms_threshold)
        for j in np.asarray(picked).reshape(-1):
            i = idx[j]
            label = labels[c] if labels is not None and c < len(labels) else str(int(c))
            result.append(Box(int(c), label, float(conf[i]), *rects[j]))
    result.sort(key=lambda b: -b.confidence)
    return result


class YoloDetector:
    """Runs a YOLO ONNX model on BGR images. `labels`: class names in the model's order (for
    cones, colour names; classes whose label is not a cone colour are ignored by the node)."""

    def __init__(self, model_path, labels, input_size=640, conf_threshold=0.25, nms_threshold=0.45):
        try:
            self.net = cv2.dnn.readNetFromONNX(model_path)
        except cv2.error as e:
            raise YoloError("cannot load ONNX model %s: %s" % (model_path, getattr(e, "err", "") or str(e).strip()))
        if self.net.empty():
            raise YoloError("cannot load ONNX model %s" % model_path)
        if not labels:
            raise YoloError("the model needs its class labels")
        self.labels, self.size = list(labels), int(input_size)
        self.conf_threshold, self.nms_threshold = conf_threshold, nms_threshold

    def detect(self, bgr):
        blob, scale, px, py = letterbox(bgr, self.size)
        self.net.setInput(blob)
        out = self.net.forward()
        return decode(out, len(self.labels), scale, px, py, bgr.shape[1], bgr.shape[0], self.conf_threshold,
                      self.nms_threshold, self.labels)
