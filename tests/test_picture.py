"""kauthpy.picture and the --picture options: PNGs of the collision geometry along a path."""

from __future__ import annotations

import json
import subprocess
import sys

import numpy as np
import pytest

from kauthpy.collision.pybullet_world import PybulletWorld
from kauthpy.model.problem import load_problem
from kauthpy.picture import path_picture

from corpus import ROOT

EXAMPLE = ROOT / "problems" / "bar_doorway.xml"
PNG = b"\x89PNG\r\n\x1a\n"


def _size(png: bytes) -> tuple[int, int]:
    """(width, height) from a PNG's IHDR chunk."""
    return int.from_bytes(png[16:20], "big"), int.from_bytes(png[20:24], "big")


@pytest.fixture(scope="module")
def world():
    problem = load_problem(EXAMPLE)
    with PybulletWorld(problem) as w:
        yield problem, w


def test_a_picture_shows_where_the_robot_is(world):
    problem, w = world
    start, goal = problem.conf(problem.init), problem.conf(problem.goal)
    one = path_picture(w, [start])
    assert one.startswith(PNG) and _size(one) == (1200, 550)
    assert path_picture(w, [start]) == one                       # the same scene, the same bytes
    assert path_picture(w, [goal]) != one                        # the bar drawn elsewhere
    path = np.linspace(start, goal, 7)
    assert path_picture(w, path) not in (one, path_picture(w, [goal]))
    with pytest.raises(ValueError):
        path_picture(w, [])


def _run(*args) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "kauthpy.cli.main", *map(str, args)], capture_output=True,
                          text=True, timeout=300, cwd=ROOT)


def test_plan_and_conf_write_pictures(tmp_path):
    pic = tmp_path / "path.png"
    r = _run("plan", EXAMPLE, "--seed", 3, "--picture", pic, "--json")
    assert r.returncode == 0, r.stderr
    assert json.loads(r.stdout)["picture"] == str(pic) and pic.read_bytes().startswith(PNG)
    again = _run("plan", EXAMPLE, "--seed", 3, "--picture", pic)
    assert again.returncode == 2 and "--force" in again.stderr
    r = _run("plan", EXAMPLE, "--seed", 3, "--picture", tmp_path / "no" / "p.png")
    assert r.returncode == 2 and "does not exist" in r.stderr and "planner:" not in r.stdout
    failed = tmp_path / "failed.png"                          # no path: the init and the goal are drawn
    r = _run("plan", EXAMPLE, "--time", "0.00001", "--picture", failed, "-o", tmp_path / "t.xml")
    assert r.returncode == 1 and "no task file written" in r.stderr and not (tmp_path / "t.xml").exists()
    assert failed.read_bytes().startswith(PNG)
    conf = tmp_path / "conf.png"
    r = _run("conf", EXAMPLE, "--controls", "0.5 0.5 0.25", "--picture", conf)
    assert r.returncode == 0, r.stderr
    assert conf.read_bytes().startswith(PNG) and conf.read_bytes() != pic.read_bytes()
