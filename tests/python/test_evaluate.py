"""passage.evaluate gives what passage-cli evaluate --json writes."""

import json

import pytest

import passage
from conftest import cli_json, run_cli, without_timings


@pytest.fixture(scope="module")
def exported(tmp_path_factory):
    """The paper case's fixed-speed and fixed-rpm routes as GeoJSON files, and their plan."""
    folder = tmp_path_factory.mktemp("exported")
    status, _, err = run_cli("plan", "--strategy", "fixed-speed", "--strategy", "fixed-rpm", "--export-dir", folder,
                             "--format", "geojson", "--json", folder / "plan.json", "--quiet")
    assert status == 0, err
    return folder, json.loads((folder / "plan.json").read_text())


def test_evaluate_a_route_file_equals_the_cli(tmp_path, exported):
    folder, _ = exported
    route = folder / "fixed-rpm.geojson"
    cli, status = cli_json(tmp_path, "evaluate", route)
    assert status == 0
    assert without_timings(passage.evaluate(route)) == without_timings(cli)


def test_evaluate_at_a_fixed_speed_equals_the_cli_and_the_plan(tmp_path, exported):
    folder, planned = exported
    speed = planned["results"][0]["speed_kn"]
    route = str(folder / "fixed-speed.geojson")
    cli, _ = cli_json(tmp_path, "evaluate", route, "--strategy", "fixed-speed", "--speed-kn", f"{speed:.1f}")
    evaluated = passage.evaluate(route, strategy="fixed-speed", speed_kn=float(f"{speed:.1f}"))
    assert without_timings(evaluated) == without_timings(cli)
    # Sailed as planned, the route costs what the plan said (as tests/app/test_cli.cpp checks for the CLI).
    assert evaluated["results"][0]["fuel_t"] == pytest.approx(planned["results"][0]["fuel_t"], rel=1e-6)


def test_evaluate_waypoints_sails_the_route_file_s_track(exported):
    folder, _ = exported
    route = folder / "fixed-rpm.geojson"
    line = json.loads(route.read_text())
    points = [f for f in line["features"] if f["geometry"]["type"] == "Point"]
    assert len(points) == 41
    waypoints = [{"lat": p["geometry"]["coordinates"][1], "lon": p["geometry"]["coordinates"][0],
                  "name": p["properties"].get("name", "")} for p in points]
    from_file = passage.evaluate(route)
    from_list = passage.evaluate(waypoints)
    assert without_timings(from_list["results"]) == without_timings(from_file["results"])
    pairs = passage.evaluate([(w["lat"], w["lon"]) for w in waypoints])["results"][0]
    assert pairs["fuel_t"] == from_file["results"][0]["fuel_t"]


def test_evaluate_refuses_as_the_cli_does(exported):
    folder, _ = exported
    route = folder / "fixed-rpm.geojson"
    status, _, err = run_cli("evaluate", route, "--strategy", "fixed-rpm")
    assert status == 2
    with pytest.raises(passage.InputError) as raised:
        passage.evaluate(route, strategy="fixed-rpm")
    assert str(raised.value) == err.removeprefix("passage-cli: error: ").strip()
    with pytest.raises(passage.InputError, match=r"^route\[1\]: expected \(lat, lon\)"):
        passage.evaluate([(35.0, 140.0), "north"])
