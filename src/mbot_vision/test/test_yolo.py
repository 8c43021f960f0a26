"""The learned detector's pre- and post-processing (mbot_vision.yolo): letterbox, both YOLO
output layouts, thresholds and NMS, and a whole run through OpenCV's dnn on a small ONNX graph
built here with known outputs (no weights are downloaded)."""
import numpy as np
import pytest

from mbot_vision import yolo

onnx = pytest.importorskip("onnx")  # python3-onnx, installed by tools/debian-packages.txt


def test_letterbox_scales_centres_and_pads():
    img = np.zeros((480, 640, 3), np.uint8)
    img[:, :, 2] = 255  # red in BGR
    blob, scale, px, py = yolo.letterbox(img, 320)
    assert blob.shape == (1, 3, 320, 320) and blob.dtype == np.float32
    assert scale == pytest.approx(0.5) and (px, py) == (0, 40)
    assert blob[0, :, 0, 0] == pytest.approx([114 / 255.0] * 3)  # the padding
    assert blob[0, :, 160, 160] == pytest.approx([1.0, 0.0, 0.0])  # RGB order


def v5_rows(boxes, num_classes):
    """YOLOv5 rows [cx, cy, w, h, obj, scores...] for (cx, cy, w, h, obj, class, score)."""
    out = np.zeros((len(boxes), 5 + num_classes), np.float32)
    for i, (cx, cy, w, h, obj, c, s) in enumerate(boxes):
        out[i, :5] = (cx, cy, w, h, obj)
        out[i, 5 + c] = s
    return out[None]


def test_decode_v5_thresholds_nms_and_undoes_the_letterbox():
    rows = v5_rows([(100, 140, 20, 40, 0.9, 2, 0.9),   # kept: 0.81
                    (102, 141, 20, 40, 0.9, 2, 0.8),   # same object, lower: suppressed
                    (200, 200, 30, 30, 0.9, 4, 0.2),   # 0.18 < 0.25: dropped
                    (250, 150, 10, 30, 0.8, 0, 0.9)],  # another class: kept
                   6)
    boxes = yolo.decode(rows, 6, 0.5, 0, 40, 640, 480, 0.25, 0.45, list("ROYGBV"))
    assert [(b.label, round(b.confidence, 2)) for b in boxes] == [("Y", 0.81), ("R", 0.72)]
    y = boxes[0]
    # Input box x 90..110, y 120..160 -> image (x / 0.5, (y - 40) / 0.5).
    assert (y.x, y.y, y.w, y.h) == pytest.approx((180, 160, 40, 80))


def test_decode_v8_layout_and_clipping():
    out = np.zeros((1, 4 + 3, 2), np.float32)
    out[0, :4, 0] = (5, 50, 20, 20)  # reaches past the left edge
    out[0, 4 + 1, 0] = 0.7
    out[0, :4, 1] = (60, 60, 10, 10)
    out[0, 4 + 2, 1] = 0.1
    (b,) = yolo.decode(out, 3, 1.0, 0, 0, 100, 100, 0.25, 0.45)
    assert b.class_id == 1 and b.label == "1"
    assert (b.x, b.y, b.w, b.h) == pytest.approx((0, 40, 15, 20))


def test_decode_rejects_a_wrong_shape():
    with pytest.raises(yolo.YoloError, match="fits neither"):
        yolo.decode(np.zeros((1, 7, 9), np.float32), 6, 1, 0, 0, 10, 10)


def build_model(path, rows, size):
    """An ONNX graph [1, 3, size, size] -> [1, N, 5 + C] whose output is `rows` plus
    0.5 x the mean of the first input channel (so the test sees that the image went through)."""
    from onnx import TensorProto, helper, numpy_helper

    n, k = rows.shape[1:]
    weight = np.zeros((3, n * k), np.float32)
    weight[0, :] = 0.5
    nodes = [helper.make_node("GlobalAveragePool", ["images"], ["pooled"]),
             helper.make_node("Flatten", ["pooled"], ["flat"], axis=1),
             helper.make_node("MatMul", ["flat", "W"], ["product"]),
             helper.make_node("Add", ["product", "B"], ["dense"]),
             helper.make_node("Reshape", ["dense", "shape"], ["output"])]
    inits = [numpy_helper.from_array(weight, "W"), numpy_helper.from_array(rows.reshape(1, -1).astype(np.float32), "B"),
             numpy_helper.from_array(np.array([1, n, k], np.int64), "shape")]
    graph = helper.make_graph(nodes, "cones", [helper.make_tensor_value_info("images", TensorProto.FLOAT, [1, 3, size, size])],
                              [helper.make_tensor_value_info("output", TensorProto.FLOAT, [1, n, k])], inits)
    model = helper.make_model(graph, opset_imports=[helper.make_opsetid("", 11)])
    onnx.checker.check_model(model)
    onnx.save(model, path)


def test_a_model_runs_through_opencv_dnn(tmp_path):
    # On a black image the first channel's mean is 0 (the padding is 114/255 on a 2:1 image).
    rows = v5_rows([(64, 64, 16, 32, 0.5, 3, 0.9), (20, 20, 8, 8, 0.05, 1, 0.9)], 6)
    path = str(tmp_path / "cones.onnx")
    build_model(path, rows, 128)
    det = yolo.YoloDetector(path, ["red", "orange", "yellow", "green", "blue", "violet"], input_size=128)
    img = np.zeros((128, 128, 3), np.uint8)
    (b,) = det.detect(img)
    # obj and score each grow by 0.5 * mean(R channel) = 0 on black: 0.45 confidence.
    assert b.label == "green" and b.confidence == pytest.approx(0.45, abs=1e-4)
    assert (b.x, b.y, b.w, b.h) == pytest.approx((56, 48, 16, 32), abs=1e-3)
    # A white image adds 0.5 to every output: both boxes pass now, shifted by 0.5 px.
    white = np.full((128, 128, 3), 255, np.uint8)
    boxes = det.detect(white)
    assert len(boxes) == 2 and boxes[0].confidence > 0.9


def test_a_missing_model_is_a_clear_error(tmp_path):
    with pytest.raises(yolo.YoloError, match="cannot load"):
        yolo.YoloDetector(str(tmp_path / "none.onnx"), ["red"])
