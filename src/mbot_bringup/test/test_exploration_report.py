"""mbot_bringup.exploration_report without ROS: path sampling, edge counting, distances, the
SLAM RMS in the start frame, home error, report assembly (every key, no NaN), the PGM + YAML
round trip, the coverage tool's output parsing, the summary table and the PNG."""
import json
import math
import os

import pytest

from mbot_bringup import exploration_report as er


def test_path_recorder_samples_at_the_period_and_skips_non_finite():
    rec = er.PathRecorder(0.1)
    added = [rec.offer(i * 0.02, (i, 0.0, 0.0), (i, 0.0, 0.0)) for i in range(51)]
    assert sum(added) == 11  # t = 0, 0.1, ..., 1.0
    assert [r[0] for r in rec.rows] == pytest.approx([0.1 * k for k in range(11)])
    assert not rec.offer(2.0, (math.nan, 0.0, 0.0), (0.0, 0.0, 0.0))
    assert not rec.offer(2.0, (0.0, 0.0, 0.0), (0.0, math.inf, 0.0))
    assert rec.offer(2.0, (0.0, 0.0, 0.0), (0.0, 0.0, 0.0))
    with pytest.raises(ValueError):
        er.PathRecorder(0.0)


def test_edge_counter_counts_rising_edges_only():
    c = er.EdgeCounter()
    for v in [False, True, True, False, False, True, False, True, True]:
        c.update(v)
    assert c.count == 3


def test_path_length_and_non_finite_points():
    assert er.path_length([(0, 0), (3, 4), (3, 4), (3, 5)]) == pytest.approx(6.0)
    assert er.path_length([(0, 0), (math.nan, 1), (0, 1)]) == pytest.approx(1.0)
    assert er.path_length([]) == 0.0


def test_slam_rms_in_the_start_frame():
    # the start pose (1, 2, 90 deg): world (1, 3) is map (1, 0)
    start = (1.0, 2.0, math.pi / 2)
    rows = [(0.0, 0.0, 0.0, 0.0, 1.0, 2.0, math.pi / 2), (1.0, 1.0, 0.0, 0.0, 1.0, 3.0, math.pi / 2)]
    assert er.slam_rms(rows, start) == pytest.approx(0.0, abs=1e-12)
    rows = [(0.0, 0.03, 0.04, 0.0, 1.0, 2.0, 0.0), (1.0, 1.0, 0.0, 0.0, 1.0, 3.0, 0.0)]
    assert er.slam_rms(rows, start) == pytest.approx(math.sqrt(0.05 ** 2 / 2))
    assert er.slam_rms([], start) is None


def test_home_error():
    assert er.home_error((0.0, 0.0, 0.0), (0.03, -0.04, 2.0)) == pytest.approx(0.05)
    assert er.home_error(None, (0.0, 0.0, 0.0)) is None


def test_report_has_every_key_in_order_and_no_nan():
    r = er.assemble_report("COMPLETE", "", 100.123456, 30.0, 12.3, 0.02, 0.015, math.inf, 0, 3, 1, None,
                           warnings=["x"])
    assert list(r)[:len(er.REPORT_KEYS)] == list(er.REPORT_KEYS)
    assert r["sim_time_s"] == 100.1235 and r["min_wall_clearance_m"] is None and r["coverage"] is None
    assert r["warnings"] == ["x"]
    json.dumps(r, allow_nan=False)
    with pytest.raises(ValueError):
        er.assemble_report("DONE", "", 0, 0, 0, 0, 0, 0, 0, 0, 0, None)


def test_report_and_path_files_round_trip(tmp_path):
    rows = [(0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0), (0.1, 0.01, 0.02, 0.5, 0.0105, 0.021, 0.51)]
    er.write_path_csv(str(tmp_path / "path.csv"), rows)
    assert open(tmp_path / "path.csv").readline().strip() == "t,x,y,theta,gt_x,gt_y,gt_theta"
    assert er.read_path_csv(str(tmp_path / "path.csv")) == [pytest.approx(r, abs=1e-3) for r in rows]
    rep = er.assemble_report("FAILED", "timeout", 1, 2, 3, 4, 5, 6, 7, 8, 9, 0.5)
    er.write_report(str(tmp_path / "report.json"), rep)
    assert json.load(open(tmp_path / "report.json")) == rep


def test_pgm_yaml_round_trip(tmp_path):
    w, h = 5, 3
    data = [-1] * (w * h)
    data[0] = 0      # bottom-left free
    data[w - 1] = 100  # bottom-right occupied
    data[(h - 1) * w] = 49  # top-left: free (below the threshold)
    data[(h - 1) * w + 1] = 50  # occupied
    yaml_path = str(tmp_path / "m.yaml")
    pgm = er.write_map_pgm_yaml(yaml_path, w, h, 0.05, (-1.0, -2.0, 0.0), data)
    assert os.path.basename(pgm) == "m.pgm"
    img, res, origin = er.read_map_pgm_yaml(yaml_path)
    assert res == 0.05 and origin == [-1.0, -2.0, 0.0]
    assert img.shape == (h, w)
    assert img[h - 1, 0] == 254 and img[h - 1, w - 1] == 0  # bottom row is the last image row
    assert img[0, 0] == 254 and img[0, 1] == 0 and img[1, 2] == 205
    with pytest.raises(ValueError):
        er.write_map_pgm_yaml(yaml_path, w, h, 0.05, (0, 0, 0), data[:-1])
    with pytest.raises(ValueError):
        er.write_map_pgm_yaml(yaml_path, w, h, 0.0, (0, 0, 0), data)


def test_coverage_output_parsing_and_command():
    c, obj = er.parse_coverage_output('loading\n{"coverage": 0.987, "reachable_area_m2": 5.0, "covered_area_m2": 4.9}\n')
    assert c == pytest.approx(0.987) and obj["reachable_area_m2"] == 5.0
    for bad in ("", "no json", '{"coverage": null}', '{"x": 1}'):
        with pytest.raises(ValueError):
            er.parse_coverage_output(bad)
    cmd = er.coverage_command("w.yaml", "m.yaml", (0.0, 0.5), 0.1)
    assert cmd[:3] == ["rosrun", "mbot_explore", "explore_eval"]
    assert cmd[cmd.index("--start") + 1:cmd.index("--start") + 3] == ["0.000000", "0.500000"]
    assert cmd[cmd.index("--robot-radius") + 1] == "0.1"


def test_summary_table_names_every_quantity():
    rep = er.assemble_report("COMPLETE", "", 100.0, 30.0, 12.3, 0.02, 0.015, 0.12, 0, 3, 1, 0.991)
    t = er.summary_table(rep)
    for word in ("COMPLETE", "100.0 s", "12.30 m", "99.1 %", "0.020 m", "0.015 m"):
        assert word in t, t
    assert "n/a" in er.summary_table(er.assemble_report("FAILED", "timeout", 1, 1, 1, None, None, None, 0, 0, 0, None))


def test_plot_writes_a_png(tmp_path):
    pytest.importorskip("matplotlib")
    w, h = 40, 30
    data = [0] * (w * h)
    for x in range(w):
        data[x] = data[(h - 1) * w + x] = 100
    yaml_path = str(tmp_path / "map.yaml")
    er.write_map_pgm_yaml(yaml_path, w, h, 0.05, (-1.0, -0.75, 0.0), data)
    rows = [(0.1 * i, 0.02 * i, 0.0, 0.0, 0.02 * i, 0.001, 0.0) for i in range(20)]
    png = str(tmp_path / "p.png")
    er.plot_map_and_paths(yaml_path, rows, (0.0, 0.0, 0.0), png, "t")
    assert open(png, "rb").read(8) == b"\x89PNG\r\n\x1a\n" and os.path.getsize(png) > 5000
