# study: the Monte Carlo study, study.json as a dict.
import codrive


def test_two_runs_of_one_lap():
    result = codrive.study(runs=2, laps=1, stack="full", jobs=2)
    assert result["settings"]["runs"] == 2 and result["settings"]["laps"] == 1
    assert [r["id"] for r in result["runs"]] == [0, 1]
    assert all(r["stack"] == "full" for r in result["runs"])
    assert result["stacks"]["full"]["runs"] == 2


def test_a_list_of_stacks_is_the_command_lines_comma_list():
    result = codrive.study(runs=1, laps=1, stack=["full", "baseline"], noise=False, jobs=2)
    assert result["settings"]["stacks"] == ["full", "baseline"]
    assert sorted(r["stack"] for r in result["runs"]) == ["baseline", "full"]
