"""The Python API (kauthpy.shell.Kautham, kauthamshell's methods) on the shipped bar-through-a-doorway
example: the README's snippet as written, queries, collision checks, planning, obstacles, errors."""

from __future__ import annotations

import os
import re

import numpy as np
import pytest

from kauthpy.errors import KauthpyError
from kauthpy.shell import Kautham

from corpus import ROOT

EXAMPLE = ROOT / "problems" / "bar_doorway.xml"
ACROSS_THE_WALL = [0.5, 0.5, 0.25]          # the bar through the doorway wall


@pytest.fixture()
def k():
    with Kautham() as shell:
        shell.open_problem(EXAMPLE)
        yield shell


def test_the_readme_snippet_runs_as_written(monkeypatch):
    text = (ROOT / "README.md").read_text()
    code = re.search(r"## From Python\n\n```python\n(.*?)```", text, re.S).group(1)
    monkeypatch.chdir(ROOT)
    scope: dict = {}
    exec(compile(code, "README.md", "exec"), scope)
    assert scope["path"].shape[1] == 7 and len(scope["path"]) >= 2


def test_queries_collisions_and_a_planned_path(k):
    free, report = k.check_collision(ACROSS_THE_WALL)
    assert not free and any(c.other == "two_rooms" for c in report.contacts)
    assert k.check_collision([0.2, 0.5, 0.25])[0]
    assert not k.set_query([0.2, 0.5, 0.25], ACROSS_THE_WALL)          # a goal in collision: unchanged
    assert k.set_query([0.2, 0.5, 0.25], [0.8, 0.5, 0.25])
    assert not k.connect([0.2, 0.5, 0.25], [0.8, 0.5, 0.25])         # straight through the wall
    assert k.connect([0.2, 0.5, 0.25], [0.25, 0.5, 0.25])
    k.set_planner("omplRRTConnect")
    k.set_planner_parameter("Range", 0.1)
    assert k.solve(seed=3)
    path = k.get_path()
    assert np.allclose(path[0][:2], [0.8, 1.0]) and np.allclose(path[-1][:2], [3.2, 1.0])
    assert k.get_last_plan_computation_time() > 0
    assert k.control_names() == ["x", "y", "yaw"]


def test_obstacles_attach_by_numpy_indices(k):
    k.set_robots_config([0.2, 0.5, 0.25])                       # free: the walls do not touch the bar
    k.attach_obstacle(np.int64(0), np.int64(0), "two_rooms")
    with pytest.raises(KauthpyError, match="attached"):
        k.set_obstacle_pos("two_rooms", [10, 10, 0, 0, 0, 1, 0])
    k.detach_obstacle("two_rooms")
    k.set_obstacle_pos("two_rooms", k.get_obstacle_pos("two_rooms"))


def test_obstacles_move_and_come_back(k):
    home = k.get_obstacle_pos("two_rooms")
    k.set_obstacle_pos("two_rooms", [10, 10, 0, 0, 0, 1, 0])             # the walls out of the way
    assert k.check_collision(ACROSS_THE_WALL)[0]
    assert np.allclose(k.get_obstacle_pos("two_rooms")[:3], [10, 10, 0])
    k.set_obstacle_pos("two_rooms", home)
    assert not k.check_collision(ACROSS_THE_WALL)[0]


@pytest.mark.parametrize("call, words", [
    (lambda k: k.set_obstacle_pos("two_rooms", [1, 2, 3]), "7 finite numbers"),
    (lambda k: k.set_obstacle_pos("two_rooms", "abc"), "7 numbers"),
    (lambda k: k.set_obstacle_pos("two_rooms", [np.nan] * 7), "7 finite numbers"),
    (lambda k: k.check_collision([0.5, 0.5]), "expected 3 values"),
    (lambda k: k.check_collision([0.5, 0.5, 1.5]), "outside [0, 1]"),
    (lambda k: k.set_planner(["omplRRT"]), "a planner name expected"),
    (lambda k: k.set_planner("omplNoSuch"), "omplNoSuch"),
    (lambda k: k.set_planner_parameter(None, 1), "a parameter name expected"),
    (lambda k: k.set_planner_parameter("Range", "1_0"), "'1_0' is not valid"),
    (lambda k: k.solve(seed="a"), "seed must be a non-negative integer"),
    (lambda k: k.solve(time_limit="x"), "time_limit must be seconds"),
    (lambda k: k.solve(restarts="no"), "restarts must be True or False"),
    (lambda k: k.set_robot_controls(None), "a control file path expected"),
    (lambda k: k.get_path(), "no solved path"),
    (lambda k: k.set_obstacle_pos("two_rooms", "0000000"), "7 numbers"),     # 7 characters are no pose
    (lambda k: k.get_obstacle_pos(["two_rooms"]), "named by a string"),
    (lambda k: k.attach_obstacle(False, 0, "two_rooms"), "index or its name"),
    (lambda k: k.attach_obstacle(0, 1.0, "two_rooms"), "index or its name"),
    (lambda k: k.set_robot_controls("/"), "expected, found a directory"),
    (lambda k: k.set_robot_controls("x" * 300 + ".cntr"), "a name too long"),
])
def test_bad_calls_are_kauthpy_errors(k, call, words):
    with pytest.raises(KauthpyError) as info:
        call(k)
    assert words in info.value.message


def test_calls_before_open_and_bad_paths(tmp_path):
    k = Kautham()
    for call in (lambda: k.check_collision([0.5] * 3), lambda: k.set_obstacle_pos("x", [0] * 7),
                 lambda: k.get_obstacle_pos("x"), lambda: k.detach_obstacle("x")):
        with pytest.raises(KauthpyError, match="no problem is open"):
            call()
    for path, models, words in ((None, (), "a problem file path expected"), (EXAMPLE, 5, "models must be folder"),
                                (EXAMPLE, [None], "models must be folder"),
                                (tmp_path / "none.xml", (), "not found"),
                                (tmp_path / ("x" * 300 + ".xml"), (), "a name too long"),
                                (str(tmp_path) + "/a\0.xml", (), "a NUL character")):
        with pytest.raises(KauthpyError, match=words):
            k.open_problem(path, models=models)
    here = os.getcwd()
    for models in (("/m\0",), ("/" + "m" * 300,), (str(tmp_path / "none"),)):   # no such folder: said, as --models
        with pytest.raises(KauthpyError, match="models folder not"):
            k.open_problem(EXAMPLE, models=models)
    k.open_problem(EXAMPLE, models=str(EXAMPLE.parent / "models"))     # one folder given as a string
    assert k.problem_opened and os.getcwd() == here
    k.close_problem()


def test_a_planner_parameter_set_for_the_files_own_planner_is_used(k):
    """The README's sequence: set_planner to the file's planner, then a parameter; the run uses it."""
    k.set_query([0.2, 0.5, 0.25], [0.8, 0.5, 0.25])
    k.set_planner("omplRRTConnect")
    k.set_planner_parameter("Range", 5.0)
    assert k.solve(seed=3)
    coarse = k.get_path()
    assert k.outcome.result.params["Range"] == 5.0
    k.set_planner_parameter("Range", 0.01)
    assert k.solve(seed=3) and k.outcome.result.params["Range"] == 0.01
    assert not np.array_equal(coarse, k.get_path())


def two_controls(tmp_path):
    """A control file of the bar with x and y only, its yaw fixed as ACROSS_THE_WALL's."""
    text = (ROOT / "controls" / "bar_planar.cntr").read_text()
    path = tmp_path / "bar_xy.cntr"
    path.write_text(text.replace('  <Control name="yaw" eigValue="1.0"><DOF name="bar/X3" value="1.0"/></Control>\n', "")
                    .replace('<DOF name="bar/X3" value="0.5"/>', '<DOF name="bar/X3" value="0.25"/>'))
    return path


def test_a_control_file_swap_that_fails_changes_nothing(k, tmp_path):
    k.set_query([0.2, 0.5, 0.25], [0.8, 0.5, 0.25])
    xy = two_controls(tmp_path)
    with pytest.raises(KauthpyError, match="expected 2 values"):
        k.set_robot_controls(xy, init=[0.2, 0.5, 0.25], goal=[0.8, 0.5, 0.25])    # 3 values for 2 controls
    assert not k.set_robot_controls(xy, init=[0.2, 0.5], goal=[0.5, 0.5])        # a goal in the wall
    assert k.control_names() == ["x", "y", "yaw"] and list(k.problem.goal) == [0.8, 0.5, 0.25]
    with pytest.raises(KauthpyError, match="both init and goal, or neither"):
        k.set_robot_controls(xy, init=[0.2, 0.5])
    assert k.solve(seed=3)
    assert k.set_robot_controls(xy, init=[0.2, 0.5], goal=[0.8, 0.5])
    assert k.control_names() == ["x", "y"]
    with pytest.raises(KauthpyError, match="no solved path for the current query"):
        k.get_path()                                               # the old solution answers another query


def test_the_last_solution_is_dropped_when_the_query_scene_or_planner_changes(k):
    k.set_query([0.2, 0.5, 0.25], [0.8, 0.5, 0.25])
    for change in (lambda: k.set_goal([0.8, 0.5, 0.3]), lambda: k.set_init([0.2, 0.5, 0.3]),
                   lambda: k.set_planner_parameter("Range", 0.2), lambda: k.set_planner("omplRRTConnect"),
                   lambda: k.set_obstacle_pos("two_rooms", k.get_obstacle_pos("two_rooms"))):
        assert k.solve(seed=3)
        path = k.get_path()
        path[:] = 0                                                # a copy: the shell's answer is intact
        assert not np.all(k.get_path() == 0)
        change()
        with pytest.raises(KauthpyError, match="no solved path"):
            k.get_path()
    k.set_planner_parameter("Range", 1e-12)
    with pytest.raises(KauthpyError):
        k.solve(seed=3)
    with pytest.raises(KauthpyError, match="nothing was planned"):
        k.get_last_plan_computation_time()


def test_a_parameter_spelled_two_ways_keeps_the_last_value(k):
    k.set_query([0.2, 0.5, 0.25], [0.8, 0.5, 0.25])
    k.set_planner_parameter("_Range", 0.2)
    k.set_planner_parameter(" Range", 0.05)
    assert k.params == {" Range": "0.05"}
    assert k.solve(seed=1) and k.outcome.result.params["Range"] == 0.05


def test_connect_and_queries_say_false_for_colliding_ends_and_refuse_odd_vectors(k):
    assert not k.connect(ACROSS_THE_WALL, [0.2, 0.5, 0.25])       # an end in the wall: False, no error
    assert not k.set_init(ACROSS_THE_WALL)
    for bad, words in ((None, "real numbers"), ([True] * 3, "real numbers"), (["0.5"] * 3, "real numbers"),
                       (np.full((3, 1), 0.5), "shape (3, 1)"), ([10 ** 400, 0.5, 0.5], "real numbers"),
                       ([1 + 1j] * 3, "real numbers")):
        for call in (k.check_collision, k.set_init, lambda c: k.connect(c, [0.2, 0.5, 0.25])):
            with pytest.raises(KauthpyError, match=re.escape(words)):
                call(bad)
    with pytest.raises(KauthpyError, match="7 numbers"):
        k.set_obstacle_pos("two_rooms", [10 ** 400] + [0] * 6)
    assert k.solve(time_limit=np.float32(2.0), seed=1)            # any real number of seconds


def test_a_closed_world_and_a_failed_open_are_errors_that_keep_what_was_open(k, tmp_path):
    with pytest.raises(KauthpyError, match="not found"):
        k.open_problem(tmp_path / "none.xml")
    assert k.check_collision([0.2, 0.5, 0.25])[0]                  # the open problem is still there
    k.world.close()
    with pytest.raises(KauthpyError, match="collision world was closed"):
        k.check_collision([0.2, 0.5, 0.25])
    with pytest.raises(KauthpyError, match="no planner yet"):
        Kautham().set_planner_parameter("Range", 0.1)


def test_attach_and_pose_errors_name_what_there_is(k):
    with pytest.raises(KauthpyError, match=r"unknown robot 'nobody' \(robots: 0 bar\)"):
        k.attach_obstacle("nobody", 0, "two_rooms")
    with pytest.raises(KauthpyError, match=r"has no link 99 \(links: 0 "):
        k.attach_obstacle(0, 99, "two_rooms")
    with pytest.raises(KauthpyError, match="give no rotation"):
        k.set_obstacle_pos("two_rooms", [0, 0, 0, 1e300, 1e300, 1e300, 1])


def test_the_robots_stand_at_the_init_after_queries_and_checks(k):
    init = [0.2, 0.5, 0.25]
    k.set_query(init, [0.8, 0.5, 0.25])
    at_init = k.problem.conf(init)
    for call in (lambda: k.set_goal([0.8, 0.5, 0.3]), lambda: k.set_init(ACROSS_THE_WALL),
                 lambda: k.connect([0.3, 0.5, 0.25], [0.8, 0.5, 0.25])):
        call()
        assert np.allclose(k.world._row_now(), at_init)
    from fractions import Fraction
    assert k.check_collision([Fraction(1, 5), Fraction(1, 2), 0.25])[0]     # any real numbers


def test_rrt_restarts_can_be_turned_off(k):
    k.set_planner("omplRRT")
    assert k.solve(seed=3, restarts=False) and "trees" not in k.outcome.result.stats
    assert k.solve(seed=3) and k.outcome.result.stats["restarts"] is True
