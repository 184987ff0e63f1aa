"""validate.py re-checks paths on its own (numpy interpolation, is_valid, bounds)."""

from __future__ import annotations

import numpy as np
import pytest

from kauthpy.errors import PlannerError
from kauthpy.motion.planner import solve
from kauthpy.motion.space import Layout, edge_resolution
from kauthpy.motion.validate import PathFailure, validate_path
from test_motion_toys import WALL, planar_arm, point2d

THIN = [(0.495, 0.0, 0.505, 1.0)]  # a 1 cm wall across the whole square


def conf(p, x, y):
    return p.controls_to_conf(np.array([x, y]))


def test_edge_through_a_wall_is_caught_between_valid_ends():
    p = point2d(THIN)
    path = np.array([conf(p, 0.1, 0.5), conf(p, 0.9, 0.5)])
    fails = validate_path(p, path, 0.005)
    assert fails and all(f.index == 0 and 0 < f.t < 1 and f.reason == "collision" for f in fails)
    assert all(0.495 <= 0.1 + 0.8 * f.t <= 0.505 for f in fails)


def test_step_is_honoured():
    p = point2d(THIN)
    path = np.array([conf(p, 0.1, 0.5), conf(p, 0.9, 0.5)])
    assert validate_path(p, path, 0.3) == []  # coarse: samples at x = 0.37 and 0.63 only
    assert validate_path(p, path, 0.3, refine=40) != []


def test_resolution_object_dict_and_default():
    p = point2d(THIN)
    lay = Layout(p.robots)
    path = np.array([conf(p, 0.1, 0.5), conf(p, 0.9, 0.5)])
    res = edge_resolution(lay, mode="default", range_value=0.05)
    assert validate_path(p, path, res) == validate_path(p, path, res.to_dict()) != []
    thick = point2d([(0.49, 0.0, 0.51, 1.0)])
    assert validate_path(thick, path) != []  # kauthpy's default resolution: 1.4 cm steps here
    with pytest.raises(PlannerError):
        validate_path(p, path, {"length": 0.1, "leaf_lengths": {"nope": 0.1}})
    with pytest.raises(PlannerError):
        validate_path(p, path, -1.0)


def test_confs_bounds_and_nonfinite_numbers():
    p = point2d(WALL)
    good = conf(p, 0.1, 0.1)
    out = good.copy()
    out[0] = 1.2
    nan = good.copy()
    nan[1] = np.nan
    inside = conf(p, 0.5, 0.5)
    fails = validate_path(p, np.array([good, out, nan, inside]), 0.01)
    at_confs = {(f.index, f.reason) for f in fails if f.t == 0.0}
    assert (1, "bounds") in at_confs and (2, "nonfinite") in at_confs and (3, "collision") in at_confs
    assert fails == sorted(fails, key=lambda f: (f.index, f.t))
    assert validate_path(p, np.zeros((3, 5))) == [PathFailure(-1, 0.0, "shape")]


def test_off_bounds_quaternion_is_a_bounds_failure():
    p = point2d(WALL)
    q = conf(p, 0.1, 0.1)
    q[3:7] *= 1.01
    assert [f.reason for f in validate_path(p, np.array([q]))] == ["bounds"]


def test_batch_and_single_checks_agree():
    single, batch = point2d(THIN), point2d(THIN, batch=True)
    path = np.array([conf(single, 0.1, 0.5), conf(single, 0.9, 0.5), conf(single, 0.9, 0.9)])
    assert validate_path(single, path, 0.01) == validate_path(batch, path, 0.01)


def test_planner_paths_validate_at_their_own_resolution():
    for p, name, params in ((point2d(WALL), "omplRRTConnect", {}), (planar_arm(), "omplPRM", {})):
        r = solve(p, name, params, seed=9)
        assert r.solved
        assert validate_path(p, r.path, r.edge_resolution) == []
        assert validate_path(p, r.raw_path, r.edge_resolution) == []
