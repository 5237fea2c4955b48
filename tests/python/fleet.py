"""The jobs of a fleet batch for the Dask tests and tests/bench/bench_dask.py:
the paper voyage over the shipped GFS 10 m wind (tests/data/forecast), at
several departures and time limits."""

import copy
import datetime

GFS_NAME = "gfs.t12z.pgrbf120.2p5deg.10m_wind.grib2"
FIRST_DEPARTURE = datetime.datetime(2011, 1, 15, 12, tzinfo=datetime.timezone.utc)


def paper_over_gfs(gfs_path):
    """The paper voyage (passage-cli preset paper) over the GFS file, held
    outside its one valid time."""
    import passage
    voyage = passage.preset("paper")
    voyage["environment"] = {"source": "files", "files": [str(gfs_path)], "outside_forecast": "hold"}
    return voyage


def departure(i, step_h=6):
    return (FIRST_DEPARTURE + datetime.timedelta(hours=step_h * i)).strftime("%Y-%m-%dT%H:%M:%SZ")


# Jobs of a tenth of a second for the tests: two strategies on a coarse grid.
QUICK = {"strategies": ["fixed-rpm", "fixed-speed"],
         "grid": {"stages": 20, "lateral_nodes": 5, "lateral_spacing_nm": 30.0, "max_lateral_step": 2}}


def fleet_jobs(gfs_path, departures, time_limits_h, changes=None):
    """One job per departure and time limit, ids "paper/d<i>/t<limit>";
    `changes` replaces top-level keys of the voyage."""
    base = paper_over_gfs(gfs_path)
    base.update(copy.deepcopy(changes or {}))
    jobs = []
    for i in range(departures):
        for limit in time_limits_h:
            voyage = copy.deepcopy(base)
            voyage["departure_time"] = departure(i)
            voyage["time_limit_h"] = float(limit)
            jobs.append({"id": f"paper/d{i}/t{limit:g}", "voyage": voyage})
    return jobs
