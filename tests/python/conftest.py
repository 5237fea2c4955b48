"""Shared pieces of the tests of the Python module: passage-cli, run as a
user would, to compare with; the test data. CTest sets PASSAGE_CLI_PATH and
PASSAGE_TEST_DATA_DIR; run by hand, they are found beside the module built
in <build>/app/python."""

import json
import os
import pathlib
import subprocess

import pytest

import passage

HERE = pathlib.Path(__file__).resolve().parent


def cli_path():
    built = pathlib.Path(passage.__file__).resolve().parents[2] / "passage-cli"
    return os.environ.get("PASSAGE_CLI_PATH", str(built))


def data_dir():
    return pathlib.Path(os.environ.get("PASSAGE_TEST_DATA_DIR", HERE.parent / "data"))


GFS = str(data_dir() / "forecast" / "gfs.t12z.pgrbf120.2p5deg.10m_wind.grib2")


def run_cli(*args):
    """passage-cli's exit status, stdout and stderr."""
    done = subprocess.run([cli_path(), *map(str, args)], capture_output=True, text=True, timeout=300)
    return done.returncode, done.stdout, done.stderr


def cli_json(tmp_path, *args):
    """What passage-cli writes with --json for `args`, parsed; and its exit status."""
    out = tmp_path / f"cli-{len(list(tmp_path.iterdir()))}.json"
    status, _, err = run_cli(*args, "--quiet", "--json", out)
    assert out.exists(), f"passage-cli {args} wrote no JSON (exit {status}): {err}"
    return json.loads(out.read_text()), status


def without_timings(document):
    """The document without what differs from run to run: the solve times."""
    if isinstance(document, dict):
        return {k: without_timings(v) for k, v in document.items() if k != "solve_ms"}
    if isinstance(document, list):
        return [without_timings(v) for v in document]
    return document


def gfs_voyage(departure="2011-01-15T12:00:00Z"):
    """The paper voyage over the shipped GFS 10 m wind (one valid time, held)."""
    voyage = passage.preset("paper")
    voyage["environment"] = {"source": "files", "files": [GFS], "outside_forecast": "hold"}
    voyage["departure_time"] = departure
    return voyage


@pytest.fixture
def voyage_file(tmp_path):
    """Writes a voyage document to a file of tmp_path; returns its path."""
    def write(document, name="voyage.json"):
        path = tmp_path / name
        path.write_text(json.dumps(document))
        return path
    return write
