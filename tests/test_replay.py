"""`kauthpy validate` / kauthpy.tamp.replay: what solve writes passes, corrupted task files do not.

Also Kautham's own Tiago warehouse task file (read from /work/shared when it is there): its verdict
at kauthpy's resolution and at Kautham's is asserted as found, so a change shows up.
"""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from kauthpy.cli.main import main
from kauthpy.formats.taskfile_xml import Segment, TaskFile, read_taskfile, write_taskfile
from kauthpy.tamp.replay import replay_file

from corpus import ROOT, WAREHOUSE

BLOCK = ROOT / "tests" / "data" / "tamp_block"
CFG = BLOCK / "tampconfig_block.xml"


@pytest.fixture(scope="module")
def written(tmp_path_factory) -> Path:
    out = tmp_path_factory.mktemp("solve") / "taskfile_block.xml"
    assert main(["solve", str(CFG), "-o", str(out), "--seed", "7", "--planner", "kauthpy-astar", "-q"]) == 0
    return out


def blocks(path: Path) -> list[Segment]:
    return list(read_taskfile(path).segments)


def rewrite(src: Path, dst: Path, segments) -> Path:
    task = read_taskfile(src)
    write_taskfile(dst, TaskFile(task.name, task.initial_state, tuple(segments)))
    return dst


def test_validate_accepts_what_solve_writes(written, capsys):
    assert main(["validate", str(written), "--tampconfig", str(CFG)]) == 0
    out = capsys.readouterr().out
    assert "valid: 8 blocks" in out and "Transfer block2" in out
    assert main(["validate", str(written), "--problem", str(BLOCK / "block.xml")]) == 0


def test_a_conf_moved_into_an_obstacle_is_rejected(written, tmp_path, capsys):
    segs = blocks(written)
    first = segs[0]
    rows = [list(r) for r in first.confs]
    k = len(rows) // 2
    rows[k][0], rows[k][1] = 0.5, 0.6                   # the base inside the table
    segs[0] = Segment("Transit", tuple(map(tuple, rows)))
    bad = rewrite(written, tmp_path / "bad.xml", segs)
    assert main(["validate", str(bad), "--tampconfig", str(CFG)]) == 1
    out, err = capsys.readouterr()
    assert "block 1, edge" in out and "collision: picker/base touches table/cabinet (robot-obstacle)" in out
    assert err.count("\n") == 1 and "the path is not valid" in err and "listed above" in err    # one line
    report = replay_file(bad, tampconfig=CFG)
    assert not report.ok and report.blocks[0].errors > 0 and all(b.errors == 0 for b in report.blocks[1:])
    assert all(e.block == 0 and k - 1 <= e.index <= k for e in report.errors if e.index is not None)


def test_a_transfer_whose_held_object_hits_the_table_is_rejected(written, tmp_path, capsys):
    segs = blocks(written)
    # block 7 brings block2 over the table (approach_section T1), block 8 opens the hand (place)
    assert (segs[6].kind, segs[6].objects, segs[7].kind) == ("Transfer", ("block2",), "Transfer")
    lift = 7                                             # lift joint: the first joint after the 7 base numbers

    def lowered(seg, start):
        rows = [list(r) for r in seg.confs]
        for r in rows[start:]:
            r[lift] -= 0.01                              # 1 cm lower: the block (3 mm above) sinks, the arm not
        return Segment(seg.kind, tuple(map(tuple, rows)), seg.objects, seg.robot, seg.link)

    segs[6] = lowered(segs[6], len(segs[6].confs) - 1)
    segs[7] = lowered(segs[7], 0)
    bad = rewrite(written, tmp_path / "sunk.xml", segs)
    assert main(["validate", str(bad), "--tampconfig", str(CFG)]) == 1
    assert "block2/block touches table/cabinet (attached)" in capsys.readouterr().out
    report = replay_file(bad, tampconfig=CFG)
    assert [b.errors > 0 for b in report.blocks] == [False] * 6 + [True, True]
    # the same motions as Transits (nothing held) are fine: it is the held object that collides
    loose = [Segment("Transit", s.confs) for s in segs]
    assert replay_file(rewrite(written, tmp_path / "loose.xml", loose), tampconfig=CFG).ok


def test_a_transfer_attaches_where_the_object_stands_and_not_in_contact(written, tmp_path):
    segs = blocks(written)
    # carrying block1 (on SHELF_A) from HOME: attached where it stands, it rides along, far from the hand
    far = Segment("Transfer", segs[0].confs, ("block1",), 0, 2)
    report = replay_file(rewrite(written, tmp_path / "far.xml", [far]), tampconfig=CFG)
    assert report.ok
    moved = np.asarray(report.final_poses["block1"][:3]) - (3.7, 0.6, 0.633)
    assert np.allclose(moved, (1.8, -1.4, 0.0), atol=1e-9)            # by the base's displacement
    # the arm at S2 pushed 2.5 cm further: its tip is 5 mm inside block2, which then cannot be attached
    reach = 8
    row = list(segs[2].confs[-1])
    row[reach] += 0.025
    touching = Segment("Transfer", (tuple(row),), ("block2",), 0, 2)
    report = replay_file(rewrite(written, tmp_path / "touch.xml", [touching]), tampconfig=CFG)
    assert [e.kind for e in report.errors][:1] == ["attach"]
    assert "touches robot 'picker'" in report.errors[0].message


def test_shape_errors_and_jumps(written, tmp_path):
    segs = blocks(written)
    short = Segment("Transit", tuple(r[:-1] for r in segs[0].confs))
    report = replay_file(rewrite(written, tmp_path / "short.xml", [short]), tampconfig=CFG)
    assert not report.ok and report.errors[0].kind == "shape" and "9 numbers" in report.errors[0].message
    jumpy = [segs[0], segs[2]]                          # HOME -> SHELF_A, then the arm at SHELF_B
    report = replay_file(rewrite(written, tmp_path / "jump.xml", jumpy), tampconfig=CFG)
    assert [w.kind for w in report.warnings] == ["jump"] and "jumps by 2.2" in report.warnings[0].message


def test_bad_input_to_validate(tmp_path, capsys):
    assert main(["validate", str(tmp_path / "none.xml"), "--problem", str(BLOCK / "block.xml")]) == 2
    assert "task file not found" in capsys.readouterr().err
    (tmp_path / "t.xml").write_text("<Task><Transit><Conf>1 2 x</Conf></Transit></Task>")
    assert main(["validate", str(tmp_path / "t.xml"), "--problem", str(BLOCK / "block.xml")]) == 2
    assert "expected a number, found 'x'" in capsys.readouterr().err
    (tmp_path / "t.xml").write_text("<Task><Transit><Conf>1 2 1e308</Conf></Transit></Task>")
    assert main(["validate", str(tmp_path / "t.xml"), "--problem", str(BLOCK / "block.xml")]) == 2
    assert "number '1e308' is out of range (at most 1e+06 in size)" in capsys.readouterr().err


@pytest.mark.parametrize("name, message", [
    ("object", "<Transfer> carries 'nosuch', which the problem has no obstacle for"),
    ("link", "robot picker has no link 40 (its links are numbered 0 to "),
    ("robot", "robot index 2 is out of range (the problem's robots are numbered 0 to 0)"),
    ("width", "its Confs have 23 numbers; a Conf of this problem has "),
    ("quaternion", "block 1, Conf 2: a base quaternion has norm 0, not 1"),
])
def test_a_task_file_that_does_not_fit_its_problem_is_bad_input(written, tmp_path, capsys, name, message):
    """Exit 2 (bad input), not 1 (an invalid path): the file names what the problem lacks."""
    confs = blocks(written)[0].confs[:3]
    seg = {"object": [Segment("Transfer", confs, ("nosuch",), 0, 2)],
           "link": [Segment("Transfer", confs, ("block1",), 0, 40)],
           "robot": [Segment("Transfer", confs, ("block1",), 2, 2)],
           "width": [Segment("Transit", confs), Segment("Transit", ((0.1,) * 23,))],
           "quaternion": [Segment("Transit", (confs[0], confs[1][:3] + (0.0,) * 4 + confs[1][7:], confs[2]))]}[name]
    bad = rewrite(written, tmp_path / f"{name}.xml", seg)
    assert main(["validate", str(bad), "--tampconfig", str(CFG)]) == 2
    out, err = capsys.readouterr()
    assert message in err and err.count("\n") == 1 and not out               # one line, no replay
    assert f"{bad}:" in err and "block" in err
    assert all(e.mismatch for e in replay_file(bad, tampconfig=CFG).mismatched)


def test_a_task_file_without_a_conf_is_valid_with_a_warning(written, tmp_path, capsys):
    for name, segs, says in (("empty", [Segment("Transit", ())], "no block holds a Conf"),
                             ("nothing", [], "the task file has no <Transit>, <Transfer> or <MultiTransfer>")):
        assert main(["validate", str(rewrite(written, tmp_path / f"{name}.xml", segs)), "--tampconfig", str(CFG)]) == 0
        assert f"warning: task file: {says}: nothing was replayed" in capsys.readouterr().out


# --------------------------------------------------------------------------- Kautham's own task file

@pytest.mark.skipif(not (WAREHOUSE / "taskfile_tampconfig_warehouse_can.xml").is_file(),
                    reason="Kautham's Tiago warehouse demo is not in /work/shared")
def test_kautham_warehouse_task_file_replays():
    task, cfg = WAREHOUSE / "taskfile_tampconfig_warehouse_can.xml", WAREHOUSE / "tampconfig_warehouse_can.xml"
    report = replay_file(task, tampconfig=cfg)
    print(report.summary())
    for i in report.issues:
        print(f"{i.level}: {i}")
    assert [(b.kind, b.confs, b.width) for b in report.blocks] == [("Transit", 55, 24), ("Transit", 40, 24),
                                                                     ("Transit", 50, 24)]
    # float32 rows: the base z sits 7e-10 under its limit and quaternions are 3e-7 off unit length
    assert any(w.kind == "bounds" for w in report.warnings)
    # ktmpb does not join its blocks: the arm jumps 1.35 rad into the pick, 2.46 out of it
    assert [round(float(w.message.split("jumps by ")[1].split()[0]), 2) for w in report.warnings
            if w.kind == "jump"] == [1.35, 2.46]
    # verdict at kauthpy's resolution: one grazing self-contact inside the arm block (base_link vs
    # gripper_link, 0.2 mm) and the straight jump out of the pick passes through the robot's own base
    kinds = sorted((e.block, e.kind) for e in report.errors)
    assert kinds == [(1, "collision"), (2, "junction")], [str(e) for e in report.errors]
    coarse = replay_file(task, tampconfig=cfg, resolution="kautham")
    assert [(e.block, e.kind) for e in coarse.errors] == [(2, "junction")]     # Kautham's own edges pass


def test_validate_checks_at_the_resolution_of_the_planner_it_is_told(tmp_path, capsys):
    """`plan --planner omplPRM` re-validates at PRM's resolution (no Range: kauthpy's caps), coarser
    than the file's RRTConnect (Range 0.1 -> 0.02): `validate --planner omplPRM` checks as it did."""
    from kauthpy.model.problem import load_problem
    from kauthpy.tamp.replay import block_resolution, flags_of

    example = ROOT / "problems" / "bar_doorway.xml"
    problem = load_problem(example)
    flags = flags_of(problem.robot_controls)
    own, _ = block_resolution(problem, flags)
    prm, _ = block_resolution(problem, flags, planner="omplPRM")
    rrt, _ = block_resolution(problem, flags, planner="omplRRT")        # inherits the file's Range 0.1
    assert own.length == pytest.approx(0.02) and rrt.length == own.length and prm.length > 2 * own.length
    out = tmp_path / "prm.xml"
    assert main(["plan", str(example), "--planner", "omplPRM", "--seed", "3", "-o", str(out)]) == 0
    assert main(["validate", str(out), "--problem", str(example), "--planner", "omplPRM"]) == 0
    assert main(["validate", str(out), "--problem", str(example), "--planner", "omplFoo"]) == 2
    assert "'omplFoo' is unknown" in capsys.readouterr().err
