"""passage.plan and passage.Passage give what passage-cli plan --json writes."""

import pytest

import passage
from conftest import GFS, cli_json, gfs_voyage, run_cli, without_timings


def test_paper_case_from_python_equals_the_cli_json(tmp_path):
    cli, status = cli_json(tmp_path, "plan")
    assert status == 0
    planned = passage.plan()
    # Every number the same double: the parsed CLI file and the Python objects compare equal.
    assert without_timings(planned) == without_timings(cli)
    fuel = [round(r["fuel_t"], 1) for r in planned["results"]]
    assert fuel == [1010.9, 1014.8, 1002.9, 1165.3, 1171.9]


def test_a_voyage_dict_with_settings_and_strategies_equals_the_cli(tmp_path, voyage_file):
    voyage = gfs_voyage()
    path = voyage_file(voyage)
    cli, status = cli_json(tmp_path, "plan", path, "--strategy", "fixed-rpm", "--strategy", "variable-rpm",
                           "--set", "grid.stages=30", "--set", "time_limit_h=250")
    assert status == 0
    planned = passage.plan(voyage, strategies=["fixed-rpm", "variable-rpm"],
                           settings={"grid.stages": 30, "time_limit_h": 250})
    assert without_timings(planned) == without_timings(cli)
    assert [r["strategy"] for r in planned["results"]] == ["fixed-rpm", "variable-rpm"]


def test_a_prepared_passage_solves_as_the_cli_plans(tmp_path):
    prepared = passage.Passage()
    assert without_timings(prepared.solve()) == without_timings(passage.plan())
    cli, _ = cli_json(tmp_path, "plan", "--strategy", "fixed-rpm", "--set", "time_limit_h=250")
    assert without_timings(prepared.solve(strategies=["fixed-rpm"], time_limit_h=250)) == without_timings(cli)
    assert prepared.voyage["time_limit_h"] == 240.0


def test_a_passage_at_another_departure_equals_the_cli_planned_from_it(tmp_path, voyage_file):
    later = "2011-01-16T00:00:00Z"
    cli, _ = cli_json(tmp_path, "plan", voyage_file(gfs_voyage(later)), "--strategy", "fixed-speed")
    moved = passage.Passage(gfs_voyage(), strategies=["fixed-speed"]).with_departure(later)
    planned = moved.solve()
    assert planned["voyage"]["departure_time"] == later
    assert without_timings(planned) == without_timings(cli)


def test_infeasible_strategies_are_results_as_in_the_cli(tmp_path, voyage_file):
    path = voyage_file(gfs_voyage())
    cli, status = cli_json(tmp_path, "plan", path)
    assert status == 3
    planned = passage.plan(path)
    assert without_timings(planned) == without_timings(cli)
    # What the CLI prints before exit 3, one "  name: reason" line a strategy.
    _, _, err = run_cli("plan", path, "--quiet")
    listed = [line.strip() for line in err.splitlines() if line.startswith("  ")]
    assert passage.infeasible(planned) == listed
    assert len(listed) == 2 and listed[0].startswith("great-circle-fixed-speed: no route can be sailed at 25.0 kn")


def cli_error(*args):
    status, _, err = run_cli(*args)
    assert status == 2
    prefix = "passage-cli: error: "
    assert err.startswith(prefix), err
    return err[len(prefix):].strip()


def test_a_bad_voyage_key_raises_the_cli_message(voyage_file):
    voyage = passage.preset("paper")
    voyage["bogus_key"] = 1
    path = voyage_file(voyage, "bad.json")
    message = cli_error("plan", path)
    assert message == f"voyage file '{path}': bogus_key: unknown key"
    with pytest.raises(passage.InputError) as raised:
        passage.plan(path)
    assert str(raised.value) == message
    assert isinstance(raised.value, ValueError)
    # A dict is named by `where` where the CLI names the file; the rest is the same.
    with pytest.raises(passage.InputError, match="^voyage: bogus_key: unknown key$"):
        passage.plan(voyage)
    with pytest.raises(passage.InputError, match="^job 7: bogus_key: unknown key$"):
        passage.Passage(voyage, where="job 7")


def test_a_bad_setting_raises_the_cli_message():
    message = cli_error("plan", "--set", "grid.stages=-3")
    with pytest.raises(passage.InputError) as raised:
        passage.plan(settings=["grid.stages=-3"])
    assert str(raised.value) == message


def test_what_is_not_json_is_refused_naming_its_key():
    voyage = passage.preset("paper")
    voyage["grid"]["stages"] = {1, 2}
    with pytest.raises(passage.InputError, match=r"^voyage: grid\.stages: a set is not JSON"):
        passage.plan(voyage)
    with pytest.raises(passage.InputError, match=r"^Passage\.solve strategies\[0\]: 'fast' is not a strategy"):
        passage.Passage().solve(strategies=["fast"])
