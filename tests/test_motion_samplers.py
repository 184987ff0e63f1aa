"""Kautham's control-space samplers: sequences, frozen controls, retries, OMPL adapters."""

from __future__ import annotations

import numpy as np
import pytest

from kauthpy.motion.problem import MotionProblem
from kauthpy.motion.samplers import (ControlMap, HaltonSequence, OmplValidStateSampler, SDKSequence,
                                     StateSampler, ValidSampler, install_samplers, sdk_t_matrix,
                                     state_sampler_hook_available)
from kauthpy.motion.space import CheckCounter, Layout, MotionChecker, OmplSpace, StateCodec
from test_motion_toys import WALL, Z_CUBE, on_cube_image, point2d, two_cubes


def parts(problem, seed=0, kind=0, **kw):
    lay = Layout(problem.robots)
    counter = CheckCounter()
    chk = MotionChecker(lay, problem, np.full(len(lay.leaves), 0.01), counter)
    rng = np.random.default_rng(seed)
    cmap = ControlMap(problem, lay)
    return lay, chk, StateSampler(cmap, rng), ValidSampler(cmap, chk, rng, kind, **kw), counter


def test_halton_is_burkardts_sequence():
    h = HaltonSequence(3)
    np.testing.assert_allclose(h.next(), [0, 0, 0])  # Kautham starts at step 0
    np.testing.assert_allclose(h.next(), [0.5, 1 / 3, 0.2])
    np.testing.assert_allclose(h.next(), [0.25, 2 / 3, 0.4])
    np.testing.assert_allclose(HaltonSequence(2, start=5).next(), [0.625, 7 / 9])


def _rank_gf2(m: np.ndarray) -> int:
    m = m.copy() % 2
    rank = 0
    for c in range(m.shape[1]):
        rows = [r for r in range(rank, m.shape[0]) if m[r, c]]
        if not rows:
            continue
        m[[rank, rows[0]]] = m[[rows[0], rank]]
        for r in range(m.shape[0]):
            if r != rank and m[r, c]:
                m[r] ^= m[rank]
        rank += 1
    return rank


def test_sdk_t_matrices():
    np.testing.assert_array_equal(sdk_t_matrix(2), [[1, 0], [1, 1]])
    np.testing.assert_array_equal(sdk_t_matrix(3), [[1, 0, 0], [0, 1, 0], [1, 1, 1]])
    np.testing.assert_array_equal(sdk_t_matrix(6), np.kron(sdk_t_matrix(2), sdk_t_matrix(3)))
    np.testing.assert_array_equal(sdk_t_matrix(5), np.kron(sdk_t_matrix(2), sdk_t_matrix(3))[:5, :5])
    for d in range(1, 13):
        t = sdk_t_matrix(d)
        assert t.shape == (d, d) and _rank_gf2(t) == d, d  # invertible: every digit maps to a distinct one


@pytest.mark.parametrize("dim", [1, 2, 3])
def test_sdk_visits_every_cell_once_per_cycle(dim):
    s = SDKSequence(dim, level=3)
    cells = [tuple(s.cell(k)) for k in range(s.cells)]
    assert len(set(cells)) == s.cells == 8 ** dim
    assert cells[0] == (0,) * dim
    # the least significant digit decides the coarsest split: the first 2^dim samples hit every half
    firsts = {tuple(c // 4 for c in cells[k]) for k in range(2 ** dim)}
    assert len(firsts) == 2 ** dim
    assert tuple(s.cell(s.cells + 5)) == cells[5]  # the order repeats


def test_sdk_samples_lie_in_their_cells():
    s = SDKSequence(2, level=3)
    rng = np.random.default_rng(0)
    for k in range(64):
        cell = s.cell(k)
        x = s.next(rng)
        assert np.all(np.floor(x * 8) == cell)


@pytest.mark.parametrize("kind", [0, 1, 2, 3, 7])
def test_valid_samplers_stay_on_the_control_image(kind):
    p = point2d(WALL)
    _, _, _, vs, _ = parts(p, kind=kind)
    got = 0
    for _ in range(200):
        q, ok = vs.sample()
        assert on_cube_image(q)
        if ok:
            got += 1
            assert p.is_valid(q)
    assert got > 0
    assert vs.name == {0: "random", 1: "halton", 2: "sdk", 3: "gaussian", 7: "random"}[kind]


def test_gaussian_sampler_finds_boundary_states_and_gives_up_in_free_space():
    p = point2d(WALL)
    _, _, _, vs, _ = parts(p, kind=3)
    for _ in range(20):
        q, ok = vs.sample()
        assert ok and p.is_valid(q)
        # a valid state within sigma (in control space) of the wall
        assert 0.45 - 0.1 <= q[0] <= 0.55 + 0.1 and q[1] <= 0.8 + 0.1
    free = point2d(boxes=[])
    _, _, _, vs2, counter = parts(free, kind=3, attempts=10)
    q, ok = vs2.sample()
    assert not ok and counter.calls == 20  # Kautham would loop forever here


def test_frozen_controls_stay_at_half():
    p = two_cubes(frozen=True)
    lay, chk, ss, vs, _ = parts(p)
    for _ in range(50):
        q = ss.sample_uniform()
        assert q[0] == 0.5 and q[7] == 0.5
        q, _ = vs.sample()
        assert q[0] == 0.5 and q[7] == 0.5
    free = two_cubes(frozen=False)
    _, _, ss2, _, _ = parts(free)
    xs = [ss2.sample_uniform()[0] for _ in range(20)]
    assert np.std(xs) > 0.1


def test_within_bounds_retries_up_to_100_draws():
    base = point2d()
    calls = []

    def within(c):
        calls.append(1)
        return c[0] < 0.2

    p = MotionProblem(base.robots, 2, base.controls_to_conf, base.is_valid, base.init, base.goal,
                      controls_within_bounds=within)
    _, _, ss, _, _ = parts(p)
    xs = [ss.sample_uniform()[0] for _ in range(50)]
    assert all(x < 0.2 for x in xs) and len(calls) > 50
    never = MotionProblem(base.robots, 2, base.controls_to_conf, base.is_valid, base.init, base.goal,
                          controls_within_bounds=lambda c: False)
    calls.clear()
    _, _, ss2, _, _ = parts(never)
    assert on_cube_image(ss2.sample_uniform())  # the last draw, after 100 tries, as Kautham


def test_near_and_center_sampling():
    p = point2d(WALL)
    lay, _, ss, vs, _ = parts(p)
    center = p.controls_to_conf(np.array([0.2, 0.2]))
    for _ in range(30):
        assert lay.distance(ss.sample_center(center, 0.1), center) <= 0.1 + 1e-12
        q = ss.sample_uniform_near(center, 0.3)
        assert lay.distance(q, center) <= 0.3
        q, ok = vs.sample_near(center, 0.3)
        if ok:
            assert lay.distance(q, center) <= 0.3 and p.is_valid(q)
    q = ss.sample_uniform_near(center, 1e-9)  # Kautham's rejection would fail; steering still works
    assert lay.distance(q, center) <= 1e-9 and on_cube_image(q)


def test_same_seed_same_samples():
    p = point2d()
    for kind in (0, 1, 2, 3):
        a = [parts(p, seed=4, kind=kind)[3].sample()[0] for _ in range(1)]
        b = [parts(p, seed=4, kind=kind)[3].sample()[0] for _ in range(1)]
        np.testing.assert_array_equal(a, b)
    s1, s2 = parts(p, seed=1)[2], parts(p, seed=2)[2]
    assert not np.array_equal(s1.sample_uniform(), s2.sample_uniform())


def test_ompl_adapters():
    p = point2d(WALL)
    lay, chk, ss, vs, _ = parts(p)
    osp = OmplSpace(lay)
    installed = install_samplers(osp.space, osp.si, ss, vs, lay.dim)
    assert installed["valid_state_sampler"]
    assert installed["state_sampler"] == state_sampler_hook_available(osp.space)
    osp.si.setStateValidityChecker(lambda s: True)
    osp.si.setup()
    sampler = osp.si.allocValidStateSampler()
    assert "kauthpy" in sampler.getName()
    st = osp.si.allocState()
    for _ in range(10):
        ok = sampler.sample(st)
        q = osp.conf(st)
        assert on_cube_image(q) and ok == p.is_valid(q)
    direct = OmplValidStateSampler(osp.si, vs, StateCodec(osp.space, lay.dim))
    assert direct.sampleNear(st, osp.state(p.init), 0.5) in (True, False)
    assert abs(osp.conf(st)[2] - Z_CUBE) < 1e-12
    osp.si.clearValidStateSamplerAllocator()
