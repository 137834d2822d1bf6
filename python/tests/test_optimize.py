# optimize: the TRO as `codrive optimize` solves it, its tro.json and raceline.csv in memory; and
# report on its outputs.
import json
import subprocess

import numpy as np

import codrive


def test_optimize_matches_the_command_line(tmp_path, codrive_binary):
    result = codrive.optimize(out=tmp_path / "py")
    tro, line = result["tro"], result["raceline"]
    assert tro["status"] == "optimal"
    assert 20.0 < tro["lap_time_s"] < 27.0
    # the dict is the file the same call writes, and the command's own run solves the same lap
    assert json.loads((tmp_path / "py" / "tro.json").read_text()) == tro
    subprocess.run([codrive_binary, "optimize", "--out", str(tmp_path / "cli")], check=True, capture_output=True)
    cli = json.loads((tmp_path / "cli" / "tro.json").read_text())
    assert abs(cli["lap_time_s"] - tro["lap_time_s"]) < 1e-6
    assert cli["settings"] == tro["settings"]

    header = (tmp_path / "py" / "raceline.csv").read_text().splitlines()[0].split(",")
    assert list(line) == header
    assert all(a.shape == (tro["stages"],) for a in line.values())
    assert np.all(np.diff(line["s_m"]) > 0.0) and np.all(line["vx_mps"] > 0.0)
    assert line["t_s"][0] == 0.0 and np.all(np.diff(line["t_s"]) > 0.0) and line["t_s"][-1] < tro["lap_time_s"]


def test_optimize_takes_a_track_and_options():
    track = codrive.read_track("circle_r15")
    result = codrive.optimize(track, ds=1.0, vmax=12.0)
    assert result["tro"]["settings"]["track"]["file"] == track.file
    assert result["tro"]["settings"]["tro"]["ds_m"] == 1.0
    assert result["tro"]["max_speed_mps"] <= 12.0 + 1e-6


def test_report_draws_an_output_directory(tmp_path):
    codrive.optimize(out=tmp_path)
    page = codrive.report(tmp_path)
    assert page.endswith("report.html") and (tmp_path / "report.html").stat().st_size > 0
