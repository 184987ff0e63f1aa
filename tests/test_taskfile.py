"""Kautham task files: reading Kautham's own files, strict errors, round trip, atomic writing."""

from __future__ import annotations

import math
import os
import struct
from pathlib import Path

import numpy as np
import pytest

from kauthpy.errors import FormatError, KauthpyError, MissingFileError
from kauthpy.fileio import OverwriteError, WriteError, atomic_write_bytes, atomic_write_text
from kauthpy.formats import taskfile_xml as tx
from kauthpy.formats.taskfile_xml import (ObjectPose, Segment, TaskFile, read_taskfile,
                                          taskfile_to_string, write_taskfile)
from kauthpy.formats.xmlio import parse_xml_bytes

from corpus import DEMOS

DATA = Path(__file__).resolve().parent / "data"
CHESS_TASK = DEMOS / "chess" / "taskfile_kthconfig.xml"
CAN_TASK = DEMOS / "Tiago_warehouse" / "taskfile_tampconfig_warehouse_can.xml"
ABC_TASK = DEMOS / "Tiago_warehouse" / "taskfile_tampconfig_tiago_warehouse_counterABC.xml"


def corpus(path: Path) -> Path:
    if not path.is_file():
        pytest.skip(f"corpus file absent: {path}")
    return path


def bits(x: float) -> bytes:
    return struct.pack("<d", x)


def write(tmp_path: Path, text: str, name: str = "task.xml") -> Path:
    p = tmp_path / name
    p.write_text(text, encoding="utf-8")
    return p


def task(body: str) -> str:
    return f'<?xml version="1.0"?>\n<Task name="t">\n{body}\n</Task>\n'


# ----------------------------------------------------------------- files Kautham wrote

def test_chess_taskfile():
    t = read_taskfile(corpus(CHESS_TASK))
    assert t.name == "OMPL_RRTconnect_chess_ur3_gripper_2.xml"
    assert t.initial_state == ()
    assert [s.kind for s in t.segments] == ["Transit"]
    seg = t.segments[0]
    assert seg.array().shape == (29, 40) and seg.width == 40
    assert seg.objects == () and seg.robot is None and seg.link is None
    assert seg.confs[0][10] == 0.44069600105285645
    assert t.confs().shape == (29, 40)


def test_warehouse_taskfile():
    t = read_taskfile(corpus(CAN_TASK))
    assert t.name == "tiago_warehouse_counterABC.xml"
    assert t.initial_state == (ObjectPose("can", (3.7875, 5.1225, 0.78, 1.0, 0.0, 0.0, 0.0)),)
    assert t.initial_state[0].line == 4
    assert [s.kind for s in t.segments] == ["Transit"] * 3
    assert [s.array().shape for s in t.segments] == [(55, 24), (40, 24), (50, 24)]
    assert [s.line for s in t.segments] == [6, 63, 105]
    assert t.segments[0].confs[0][:3] == (4.187600135803223, 6.438000202178955, 0.09854999929666519)


@pytest.mark.parametrize("path", [CHESS_TASK, CAN_TASK], ids=["chess", "warehouse_can"])
def test_rewriting_kautham_files_is_byte_identical(path, tmp_path):
    original = corpus(path).read_text(encoding="utf-8")
    t = read_taskfile(path)
    assert taskfile_to_string(t) == original
    out = write_taskfile(tmp_path / path.name, t)
    assert out.read_text(encoding="utf-8") == original


def test_truncated_counterabc_taskfile_is_a_clean_format_error():
    path = corpus(ABC_TASK)
    with pytest.raises(FormatError) as info:
        read_taskfile(path)
    e = info.value
    assert e.file == str(path) and e.line == 8
    assert str(e).startswith(f"{path}:8:")
    assert "malformed XML" in e.message


# ----------------------------------------------------------------- reading, tolerant parts

def test_hand_written_fixture_with_every_block_kind():
    t = read_taskfile(DATA / "taskfile_mixed.xml")
    assert t.name == 'mixed & "odd" name'
    assert t.initial_state == (ObjectPose("can", (1, 2, 3, 0, 0, 1, math.pi / 2)),
                               ObjectPose("tray", (-0.5, 0.25, 0.78, 1, 0, 0, 0)))
    kinds = [s.kind for s in t.segments]
    assert kinds == ["Transit", "Transfer", "MultiTransfer", "Transit"]
    transit, transfer, multi, empty = t.segments
    assert transit.confs == ((0.1, 0.2, 0.3), (0.4, 0.5, -6.0))       # tabs, newlines, +.5, 6.E0
    assert (transfer.objects, transfer.robot, transfer.link) == (("can",), 0, 14)
    assert (multi.objects, multi.robot, multi.link) == (("can", "tray"), 1, 3)
    assert multi.array().tolist() == [[7, 8, 9], [10, 11, 12]]
    assert empty.confs == () and empty.array().shape == (0, 0)
    assert [s.line for s in t.segments] == [8, 15, 18, 22]


# ----------------------------------------------------------------- reading, errors

def test_conf_with_a_non_number_names_its_line(tmp_path):
    p = write(tmp_path, task("\t<Transit>\n\t\t<Conf>1 2 3</Conf>\n\t\t<Conf>1 2\n 3x</Conf>\n\t</Transit>"))
    with pytest.raises(FormatError) as info:
        read_taskfile(p)
    assert (info.value.file, info.value.line, info.value.element) == (str(p), 6, "Conf")
    assert "'3x'" in info.value.message


@pytest.mark.parametrize("body, line, words", [
    ("<Transit><Conf>1 nan 2</Conf></Transit>", 3, "'nan'"),
    ("<Transit><Conf>1 inf</Conf></Transit>", 3, "'inf'"),
    ("<Transit><Conf>1 1e999</Conf></Transit>", 3, "out of range"),
    ("<Transit><Conf>1_000</Conf></Transit>", 3, "'1_000'"),
    ("<Transit><Conf>0x10</Conf></Transit>", 3, "'0x10'"),
    ("<Transit><Conf>  </Conf></Transit>", 3, "empty"),
    ("<Transit>\n<Conf>1 2</Conf>\n<Conf>1 2 3</Conf></Transit>", 5, "the other <Conf> of this <Transit> has 2"),
    ("<Transit>\n<Conf>1 2</Conf>\n<Conf>1 2 3</Conf>\n<Conf>1 2 3</Conf></Transit>", 4,
     "<Conf> has 2 numbers, 2 other <Conf> rows of this <Transit> have 3"),          # the odd row is blamed
    ("<Transit><Pose>1</Pose></Transit>", 3, "<Pose>"),
    ("<Transit><Conf>1 <b>2</b></Conf></Transit>", 3, "<b>"),
    ("<Tranist><Conf>1</Conf></Tranist>", 3, "<Tranist>"),
    ("<Initialstate><Object object='a'>1 2 3 0 0 1</Object></Initialstate>", 3, "7 numbers"),
    ("<Initialstate><Object object='a'>1 2 3 0 0 1 0 9</Object></Initialstate>", 3, "7 numbers"),
    ("<Initialstate><Object>1 2 3 0 0 1 0</Object></Initialstate>", 3, "'object'"),
    ("<Initialstate><Robot/></Initialstate>", 3, "<Robot>"),
    ("<Transfer robot='0' link='1'><Conf>1</Conf></Transfer>", 3, "'object'"),
    ("<Transfer object='' robot='0' link='1'/>", 3, "'object'"),
    ("<Transfer object='can' robot='a' link='1'/>", 3, "'robot'"),
    ("<Transfer object='can' robot='-1' link='1'/>", 3, "'robot'"),
    ("<Transfer object='can' robot='0' link='1.5'/>", 3, "'link'"),
    ("<Transfer object='can' robot='0'/>", 3, "'link'"),
    ("<MultiTransfer numobjects='2' object1='a' robot='0' link='1'/>", 3, "'object2'"),
    ("<MultiTransfer numobjects='0' robot='0' link='1'/>", 3, "'numobjects'"),
    ("<MultiTransfer object1='a' robot='0' link='1'/>", 3, "'numobjects'"),
    ("<MultiTransfer numobjects='1' object1='a' object2='b' robot='0' link='1'/>", 3,
     "attribute 'object2' beyond numobjects=\"1\""),
    ("<MultiTransfer numobjects='2' object1='a' object2='a' robot='0' link='1'/>", 3, "'a' is carried twice"),
    ("<Transfer object='a' robot='0' link='\uff12'/>", 3, "'link'"),
    ("<Initialstate><Object object='a'>1 2 3 0 0 1 0</Object></Initialstate>\n"
     "<Initialstate><Object object='a'>1 2 3 0 0 1 0</Object></Initialstate>", 4, "placed twice (first at line 3)"),
])
def test_bad_task_content(tmp_path, body, line, words):
    p = write(tmp_path, task(body))
    with pytest.raises(FormatError) as info:
        read_taskfile(p)
    assert info.value.file == str(p) and info.value.line == line and info.value.element
    assert words in info.value.message


@pytest.mark.parametrize("text, line", [
    ('<?xml version="1.0"?>\n<Problem/>\n', 2),
    ('<?xml version="1.0"?>\n<Task>\n<Transit>\n', 4),
    ("", None),
    ('<!DOCTYPE t [<!ENTITY e "1 2 3">]>\n<Task><Transit><Conf>&e;</Conf></Transit></Task>', 1),
])
def test_not_a_task_file(tmp_path, text, line):
    p = write(tmp_path, text)
    with pytest.raises(FormatError) as info:
        read_taskfile(p)
    assert info.value.file == str(p)
    if line is not None:
        assert info.value.line == line


def test_missing_task_file(tmp_path):
    with pytest.raises(MissingFileError) as info:
        read_taskfile(tmp_path / "nope.xml")
    assert info.value.file == str(tmp_path / "nope.xml")


# ----------------------------------------------------------------- round trip

AWKWARD = (0.1, -0.0, 5e-324, 2.2250738585072014e-308, 999999.9999999999, -1e6, math.pi,
           1 / 3, 0.44069600105285645, 123456.78901234567, 1e-7, 2.0 ** 19 + 2.0 ** -33)


def sample_task() -> TaskFile:
    rng = np.random.default_rng(7)
    return TaskFile(
        name='odd <name> & "quotes"\tand tab',
        initial_state=(ObjectPose("can", (3.7875, 5.1225, 0.78, 1, 0, 0, 0)),
                       ObjectPose("pawn&<1>", AWKWARD[:7])),
        segments=(
            Segment("Transit", rng.normal(size=(4, 5)) * 10),
            Segment("Transfer", [AWKWARD[:5], AWKWARD[5:10]], objects=("can",), robot=0, link=14),
            Segment("MultiTransfer", (AWKWARD[-5:],), objects=("can", 'tray "2"'), robot=1,
                    link=np.int64(3)),
            Segment("Transit", ()),
            Segment("Transit", rng.normal(size=(2, 5)).astype(np.float32)),
        ))


def test_round_trip_every_element(tmp_path):
    t = sample_task()
    # each _write_* / _parse_* pair on its own element ...
    parse = parse_xml_bytes
    obj = t.initial_state[1]
    assert tx._parse_object(parse(tx._write_object(obj).encode(), "f"), "f") == obj
    assert tx._parse_initialstate(parse(tx._write_initialstate(t.initial_state).encode(), "f"),
                                  "f") == list(t.initial_state)
    row = t.segments[1].confs[0]
    assert tx._parse_conf(parse(tx._write_conf(row).encode(), "f"), "f") == row
    for seg in t.segments:
        assert tx._parse_segment(parse(tx._write_segment(seg).encode(), "f"), "f") == seg
    # ... and the whole file, through the atomic writer
    out = write_taskfile(tmp_path / "t.xml", t)
    text = out.read_text(encoding="utf-8")
    assert text == taskfile_to_string(t)
    back = read_taskfile(out)
    assert back == t
    assert back.name == t.name
    for a, b in zip(back.segments, t.segments):
        assert a.array().shape == b.array().shape
        assert [bits(x) for r in a.confs for x in r] == [bits(x) for r in b.confs for x in r]
    for a, b in zip(back.initial_state, t.initial_state):
        assert [bits(x) for x in a.pose] == [bits(x) for x in b.pose]
    assert taskfile_to_string(back) == text
    # Kautham's layout: tabs, ktmpb's Task line, Conf rows with repr numbers
    lines = text.split("\n")
    assert lines[0] == '<?xml version="1.0"?>'
    assert lines[1] == '<Task name= "odd &lt;name&gt; &amp; &quot;quotes&quot;&#9;and tab" >'
    assert lines[2] == "\t<Initialstate>"
    assert lines[3] == '\t\t<Object object="can"> 3.7875 5.1225 0.78 1.0 0.0 0.0 0.0  </Object>'
    assert '\t<Transfer object="can" robot="0" link="14">' in lines
    assert ('\t<MultiTransfer numobjects="2" object1="can" object2="tray &quot;2&quot;" '
            'robot="1" link="3">') in lines
    assert "\t\t<Conf> 0.1 -0.0 5e-324 2.2250738585072014e-308 999999.9999999999  </Conf>" in lines
    assert text.endswith("\t</Transit>\n</Task>")


def test_model_validation():
    with pytest.raises(FormatError):
        Segment("Transfer", ((1.0,),), objects=(), robot=0, link=0)
    with pytest.raises(FormatError):
        Segment("Transfer", ((1.0,),), objects=("a",), robot=None, link=0)
    with pytest.raises(FormatError):
        Segment("Transfer", ((1.0,),), objects=("a",), robot=True, link=0)
    with pytest.raises(FormatError):
        Segment("Transit", ((1.0,),), robot=0)
    with pytest.raises(FormatError):
        Segment("Hold", ((1.0,),))
    with pytest.raises(FormatError):
        Segment("Transit", ((1.0, 2.0), (1.0,)))
    with pytest.raises(FormatError):
        Segment("Transit", ((1.0, math.nan),))
    with pytest.raises(FormatError):
        Segment("Transit", ((1.0, "x"),))
    with pytest.raises(FormatError):
        Segment("Transit", ("123",))
    with pytest.raises(FormatError):
        ObjectPose("a", "1234567")
    with pytest.raises(FormatError):
        ObjectPose("a", (1, 2, 3))
    with pytest.raises(FormatError):
        ObjectPose("", (1, 2, 3, 0, 0, 1, 0))
    with pytest.raises(FormatError):
        TaskFile("bad\x00name")
    seg = Segment("Transfer", np.ones((2, 3)), objects="can", robot=np.int32(0), link=2)
    assert seg.objects == ("can",) and type(seg.robot) is int
    assert seg == Segment("Transfer", ((1, 1, 1),) * 2, ("can",), 0, 2, line=99)   # line not compared
    with pytest.raises(FormatError):
        TaskFile("t", segments=(Segment("Transit", ((1.0,),)), Segment("Transit", ((1.0, 2.0),)))).confs()


# ----------------------------------------------------------------- atomic writing

def leftovers(directory: Path) -> list[str]:
    return sorted(p.name for p in directory.iterdir() if p.name.endswith(".tmp"))


def test_overwrite_refusal_and_force(tmp_path):
    target = tmp_path / "out.xml"
    t1 = TaskFile("one", segments=(Segment("Transit", ((1.0, 2.0),)),))
    t2 = TaskFile("two", segments=(Segment("Transit", ((3.0, 4.0),)),))
    write_taskfile(target, t1)
    before = target.read_bytes()
    with pytest.raises(OverwriteError) as info:
        write_taskfile(target, t2)
    assert isinstance(info.value, KauthpyError)
    assert info.value.file == str(target)
    assert "--force" in str(info.value) and str(target) in str(info.value)
    assert target.read_bytes() == before
    assert sorted(os.listdir(tmp_path)) == ["out.xml"]
    write_taskfile(target, t2, force=True)
    assert read_taskfile(target) == t2
    assert sorted(os.listdir(tmp_path)) == ["out.xml"]


def test_new_file_mode_follows_umask(tmp_path):
    old = os.umask(0o027)
    try:
        p = atomic_write_text(tmp_path / "a.txt", "x")
    finally:
        os.umask(old)
    assert p.stat().st_mode & 0o777 == 0o640
    p.chmod(0o600)
    atomic_write_text(p, "y", force=True)
    assert p.stat().st_mode & 0o777 == 0o600 and p.read_text() == "y"


def test_no_temp_file_after_a_failed_write(tmp_path, monkeypatch):
    target = tmp_path / "out.xml"
    target.write_text("old")

    def boom(fd):
        raise OSError(28, "No space left on device")

    monkeypatch.setattr(os, "fsync", boom)
    with pytest.raises(WriteError) as info:
        write_taskfile(target, sample_task(), force=True)
    assert info.value.file == str(target) and "No space left" in info.value.message
    assert target.read_text() == "old"
    assert sorted(os.listdir(tmp_path)) == ["out.xml"]
    with pytest.raises(WriteError):
        atomic_write_bytes(tmp_path / "new.bin", b"data")
    assert sorted(os.listdir(tmp_path)) == ["out.xml"]


def test_no_temp_file_after_an_interrupt(tmp_path, monkeypatch):
    target = tmp_path / "out.xml"

    def interrupted(src, dst):
        raise KeyboardInterrupt

    monkeypatch.setattr(os, "replace", interrupted)
    with pytest.raises(KeyboardInterrupt):
        atomic_write_text(target, "text", force=True)
    assert os.listdir(tmp_path) == []


def test_a_file_appearing_during_the_write_is_not_replaced(tmp_path, monkeypatch):
    target = tmp_path / "out.xml"
    real_fdopen = os.fdopen

    def racing_fdopen(fd, *args, **kwargs):
        target.write_text("someone else")          # appears after the existence check
        return real_fdopen(fd, *args, **kwargs)

    monkeypatch.setattr(os, "fdopen", racing_fdopen)
    with pytest.raises(OverwriteError):
        atomic_write_text(target, "mine")
    assert target.read_text() == "someone else"
    assert leftovers(tmp_path) == []


def test_write_errors_name_the_file(tmp_path):
    with pytest.raises(WriteError) as info:
        atomic_write_text(tmp_path / "no" / "such" / "dir.xml", "x")
    assert "does not exist" in info.value.message
    with pytest.raises(WriteError):
        atomic_write_text(tmp_path, "x", force=True)
    with pytest.raises(WriteError):
        atomic_write_text(tmp_path / "latin.txt", "\u20ac", encoding="latin-1")
    assert os.listdir(tmp_path) == []
    p = atomic_write_text(tmp_path / "crlf.txt", "a\r\nb\n")
    assert p.read_bytes() == b"a\r\nb\n"


def test_damaged_task_files_only_raise_format_errors(tmp_path):
    text = (DATA / "taskfile_mixed.xml").read_text(encoding="utf-8")
    p = tmp_path / "t.xml"
    for n in range(0, len(text), 3):
        p.write_text(text[:n] + text[n + 1:] if n % 2 else text[:n], encoding="utf-8")
        try:
            read_taskfile(p)
        except FormatError as e:
            assert e.file == str(p) and e.line


def test_a_killed_writers_temporary_file_is_removed_by_the_next_write(tmp_path):
    """SIGKILL mid-write leaves `.NAME.<pid>.XXXXXXXX.tmp`: the next write there removes it once its
    process is gone and it is older than a minute; a live process's, a fresh one and another file's stay."""
    import os
    import time

    from kauthpy.fileio import ORPHAN_AGE

    dead = 2 ** 22 + 12345                       # above the default pid_max: no such process
    old = time.time() - 2 * ORPHAN_AGE
    files = {"orphan": f".task.xml.{dead}.abcd1234.tmp", "fresh": f".task.xml.{dead}.abcd1235.tmp",
             "live": f".task.xml.{os.getppid()}.abcd1236.tmp", "other": f".task.xml.5.xml.{dead}.abcd1237.tmp"}
    for key, name in files.items():
        (tmp_path / name).write_text("half")
        if key != "fresh":
            os.utime(tmp_path / name, (old, old))
    atomic_write_text(tmp_path / "task.xml", "whole")
    left = {p.name for p in tmp_path.iterdir()}
    assert files["orphan"] not in left and {files[k] for k in ("fresh", "live", "other")} | {"task.xml"} == left
