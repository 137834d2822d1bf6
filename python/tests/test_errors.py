# Bad input raises codrive.InputError (a ValueError) naming the file and line; a solver that finds
# no solution raises codrive.SolverError; unknown keyword arguments raise TypeError.
import pytest

import codrive


def test_a_malformed_centre_line_names_its_line(tmp_path):
    bad = tmp_path / "bad.csv"
    bad.write_text("# x_m,y_m,w_tr_right_m,w_tr_left_m\n0,0,2,2\n1,abc,2,2\n2,0,2,2\n")
    with pytest.raises(codrive.InputError) as caught:
        codrive.read_track(bad)
    assert isinstance(caught.value, ValueError)
    assert caught.value.file == str(bad) and caught.value.line == 3
    assert "abc" in caught.value.message and str(caught.value).startswith(f"{bad}:3: ")


def test_a_malformed_vehicle_file_names_its_line(tmp_path, repo):
    lines = (repo / "config" / "vehicle.yaml").read_text().splitlines()
    at = next(i for i, line in enumerate(lines) if line.strip().startswith("mass_kg:"))
    lines[at] = "  mass_kg: heavy"
    bad = tmp_path / "vehicle.yaml"
    bad.write_text("\n".join(lines) + "\n")
    with pytest.raises(codrive.InputError) as caught:
        codrive.optimize(vehicle=bad)
    assert caught.value.file == str(bad) and caught.value.line == at + 1


def test_an_option_out_of_range_is_bad_input():
    with pytest.raises(codrive.InputError) as caught:
        codrive.simulate(laps=0)
    assert caught.value.file is None and caught.value.line is None and "--laps" in str(caught.value)
    with pytest.raises(codrive.InputError):
        codrive.simulate(plant="bicycle")
    with pytest.raises(codrive.InputError):
        codrive.read_track("no_such_track")


def test_an_unknown_keyword_is_a_type_error():
    with pytest.raises(TypeError, match="laps"):
        codrive.optimize(laps=3)


def test_a_solve_that_does_not_converge_is_a_solver_error(tmp_path, repo):
    tuning = (repo / "config" / "tro.yaml").read_text()
    tuning = tuning.replace("max_iterations_1: 1000", "max_iterations_1: 3", 1)
    tuning = tuning.replace("ipopt_fallback: true", "ipopt_fallback: false")
    tro = tmp_path / "tro.yaml"
    tro.write_text(tuning)
    with pytest.raises(codrive.SolverError) as caught:
        codrive.optimize(tro_config=tro, out=tmp_path / "out")
    assert caught.value.solver == "codrive" and caught.value.status == "max_iterations"
    assert isinstance(caught.value, RuntimeError)
    assert (tmp_path / "out" / "tro.json").is_file()  # written first, as the command does
