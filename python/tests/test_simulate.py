# simulate and compare: closed-loop runs, summary.json as a dict and log.csv as arrays.
import json

import codrive


def test_one_lap_returns_its_summary_and_log(tmp_path):
    result = codrive.simulate(laps=1, out=tmp_path)
    summary, log = result["summary"], result["log"]
    assert summary["completed"] and not summary["left_track"]
    assert len(summary["laps"]) == 1 and 20.0 < summary["laps"][0]["time_s"] < 40.0
    assert summary["settings"]["run"]["laps"] == 1 and summary["settings"]["run"]["stack"] == "full"
    # the dict is the file the same run writes; the arrays are the log's columns
    assert json.loads((tmp_path / "summary.json").read_text()) == summary
    header = (tmp_path / "log.csv").read_text().split("\n", 1)[0].split(",")
    assert list(log) == header
    lengths = {len(column) for column in log.values()}
    assert len(lengths) == 1 and lengths.pop() > 1000
    assert log["t_s"][-1] > summary["laps"][0]["time_s"] - 1.0
    assert (tmp_path / "report.html").is_file()


def test_compare_runs_the_three_stacks():
    result = codrive.compare(laps=1, noise=False)
    table = result["compare"]
    assert table["track"] == "default_circuit"
    assert table["tro_lap_time_s"] == result["tro"]["lap_time_s"]
    for stack in ("full", "paper", "baseline"):
        assert table[stack]["completed"]
        assert result[stack]["summary"]["stack"] == stack
        assert result[stack]["summary"]["settings"]["run"]["noise"] is False
        assert len(result[stack]["log"]["t_s"]) == len(result[stack]["log"]["true_x_m"]) > 1000
    assert len(result["raceline"]["s_m"]) == result["tro"]["stages"]
