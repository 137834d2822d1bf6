# read_track and tracks: a track as the commands read it, as arrays.
import os

import numpy as np

import codrive


def test_default_track_is_a_closed_loop_of_finite_arrays():
    t = codrive.read_track()
    assert t.name == "default_circuit"
    assert t.length > 100.0
    names = ["s_m", "x_m", "y_m", "heading_rad", "kappa_1pm", "width_left_m", "width_right_m"]
    arrays = {n: getattr(t, n) for n in names}
    for name, a in arrays.items():
        assert a.shape == arrays["s_m"].shape, name
        assert np.all(np.isfinite(a)), name
    s = arrays["s_m"]
    assert s[0] == 0.0 and s[-1] == t.length
    assert np.all(np.diff(s) > 0.0)
    # the last sample closes the loop
    assert abs(t.x_m[-1] - t.x_m[0]) < 1e-6 and abs(t.y_m[-1] - t.y_m[0]) < 1e-6
    assert np.all(t.width_left_m > 0.0) and np.all(t.width_right_m > 0.0)
    # a closed loop turns once: the curvature integrates to +-2 pi
    turning = np.sum(0.5 * (t.kappa_1pm[1:] + t.kappa_1pm[:-1]) * np.diff(s))
    assert abs(abs(turning) - 2.0 * np.pi) < 0.05
    assert t.map is None and t.cones is None
    assert os.fspath(t) == t.file and t.file.endswith("data/tracks/default_circuit.csv")


def test_margin_narrows_both_sides():
    full = codrive.read_track("default_circuit")
    narrow = codrive.read_track("default_circuit", track_margin=0.5)
    assert narrow.track_margin == 0.5
    assert np.allclose(narrow.width_left_m, full.width_left_m - 0.5, atol=1e-6)
    assert np.allclose(narrow.width_right_m, full.width_right_m - 0.5, atol=1e-6)


def test_cone_map_has_cones_and_its_map_report():
    t = codrive.read_track("fsg2019_cones")
    assert t.cones is not None and t.map is not None
    for side in ("blue", "yellow"):
        assert t.cones[side].ndim == 2 and t.cones[side].shape[1] == 2 and len(t.cones[side]) > 10
    assert t.map["cones_read"] >= t.map["cones_used"] > 0


def test_bundled_tracks_are_listed_by_name():
    tracks = {t["name"]: t for t in codrive.tracks()}
    assert tracks["default_circuit"]["kind"] == "centre line"
    assert tracks["fsg2019_cones"]["kind"] == "cones"
    assert os.path.isfile(tracks["default_circuit"]["path"])
