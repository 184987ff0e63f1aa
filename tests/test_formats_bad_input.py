"""Bad input: every kind gives one clear KauthpyError naming file and line/element, never another type.

A tiny valid scene (problem + URDF + .cntr, written into tmp_path) is mutated one defect at a time.
"""

from __future__ import annotations

import os
import random
from pathlib import Path

import numpy as np
import pytest

from kauthpy.errors import (ControlError, FormatError, KauthpyError, MissingFileError,
                            ModelError)
from kauthpy.formats.problem_xml import parse_problem
from kauthpy.model.problem import load_problem

from corpus import MODELS


BOX = '<visual><geometry><box size="0.1 0.1 0.1"/></geometry></visual>'
URDF = f"""<?xml version="1.0"?>
<robot name="arm">
  <link name="base">{BOX}</link>
  <link name="l1">{BOX}</link>
  <link name="l2">{BOX}</link>
  <joint name="j1" type="revolute">
    <parent link="base"/><child link="l1"/>
    <axis xyz="0 0 1"/><limit lower="-1" upper="1"/>
  </joint>
  <joint name="j2" type="prismatic">
    <parent link="l1"/><child link="l2"/>
    <axis xyz="1 0 0"/><limit lower="0" upper="0.5"/>
  </joint>
</robot>
"""
CNTR = """<?xml version="1.0"?>
<ControlSet>
  <Offset>
    <DOF name="arm/X" value="0.5"/>
  </Offset>
  <Control name="q1">
    <DOF name="arm/l1" value="1"/>
  </Control>
  <Control name="q2">
    <DOF name="arm/l2" value="1.0"/>
  </Control>
</ControlSet>
"""
QUERY = "<Query><Init>0.5 0.5</Init><Goal>0.6 0.6</Goal></Query>"
PLANNER = f"""  <Planner>
    <Parameters>
      <Name>omplRRTConnect</Name>
      <Parameter name="Range">0.05</Parameter>
    </Parameters>
    <Queries>{QUERY}</Queries>
  </Planner>
"""
PROBLEM = f"""<?xml version="1.0"?>
<Problem name="p">
  <Robot robot="arm.urdf">
    <Limits name="X" min="0" max="1"/>
    <Home X="0" Y="0" Z="0" WX="0" WY="0" WZ="1" TH="0"/>
  </Robot>
  <Controls robot="arm.cntr"/>
{PLANNER}</Problem>
"""
FILES = {"problem": ("problem.xml", PROBLEM), "urdf": ("arm.urdf", URDF), "cntr": ("arm.cntr", CNTR)}


def scene(tmp_path: Path, which: str | None = None, old: str = "", new: str = "") -> dict[str, Path]:
    """Write the valid scene, with `old` replaced by `new` (exactly once) in file `which`."""
    out = {}
    for key, (name, text) in FILES.items():
        if key == which:
            assert text.count(old) == 1, f"{old!r} must occur once in {name}"
            text = text.replace(old, new)
        out[key] = tmp_path / name
        out[key].write_text(text, encoding="utf-8")
    return out


def line_of(path: Path, marker: str) -> int:
    text = path.read_text(encoding="utf-8")
    assert text.count(marker) == 1, f"{marker!r} must occur once in {path.name}"
    return text[:text.index(marker)].count("\n") + 1


def expect(fn, cls, file: Path, *, line: int | None = None, element: str | None = None,
           words: str = "") -> KauthpyError:
    """Call fn; it must raise exactly one KauthpyError of class `cls` naming file and line/element."""
    with pytest.raises(KauthpyError) as info:
        fn()
    e = info.value
    assert isinstance(e, cls), f"{type(e).__name__} is not a {cls.__name__}: {e}"
    assert e.file == str(file), f"names {e.file}, expected {file}"
    assert e.line or e.element, f"no line and no element: {e}"
    if line is not None:
        assert e.line == line, f"line {e.line}, expected {line}: {e}"
    if element is not None:
        assert e.element == element, f"element {e.element}, expected {element}: {e}"
    assert words in e.message, f"{words!r} not in {e.message!r}"
    assert str(e).startswith(e.location() + ": ")
    return e


def test_the_unmodified_scene_loads(tmp_path):
    files = scene(tmp_path)
    p = load_problem(files["problem"])
    assert p.robot_controls.names == ["q1", "q2"] and p.conf_size == 7 + 2
    np.testing.assert_allclose(p.conf(p.init), [0.5, 0, 0, 0, -2 ** -0.5, 2 ** -0.5, 0, 0, 0.25],
                               atol=1e-7)


def test_what_kautham_reads_once_but_the_file_gives_twice_is_warned(tmp_path):
    """A second <Query> (only the first is planned), a repeated <Limits> axis or <Parameter> (the last
    counts): the problem loads, and each gets a warning naming its line."""
    text = (PROBLEM.replace('<Limits name="X" min="0" max="1"/>',
                            '<Limits name="X" min="0" max="1"/>\n    <Limits name="X" min="0" max="2"/>'
                            '\n    <Limits name="Q" min="0" max="2"/>')
            .replace('<Parameter name="Range">0.05</Parameter>',
                     '<Parameter name="Range">0.05</Parameter>\n      <Parameter name="Range">0.2</Parameter>')
            .replace(QUERY, QUERY + "\n" + QUERY))
    files = scene(tmp_path)
    files["problem"].write_text(text)
    p = load_problem(files["problem"])
    f = files["problem"]
    assert p.warnings == [
        f"{f}:5: <Limits name='X'> is given again in this <Robot>; the last one counts",
        f"{f}:6: <Limits name='Q'> is ignored, as Kautham ignores it (X, Y and Z limit the base's position; "
        "joint limits come from the URDF)",
        f"{f}:14: <Parameter name='Range'> is given again (first at line 13); the last one counts",
        f"{f}:17: only the first <Query> is planned, as in Kautham; 1 more ignored"]
    assert p.robots[0].limits[0].tolist() == [0.0, 2.0] and dict((k, v) for k, v, _ in p.planner.params)["Range"] == "0.2"


@pytest.mark.parametrize("spaced", ["<Init> 0.5 0.5</Init>", "<Init>0.5\t0.5</Init>", "<Init>0.5\n0.5</Init>"])
def test_query_text_kautham_cannot_split_is_read_with_a_warning(tmp_path, spaced):
    assert "<Init>0.5 0.5</Init>" in PROBLEM
    files = scene(tmp_path, "problem", "<Init>0.5 0.5</Init>", spaced)
    p = load_problem(files["problem"])
    assert p.init.tolist() == [0.5, 0.5]
    assert any("<Init> has blanks around its numbers or tabs or line breaks" in w for w in p.warnings)


def test_a_second_controls_or_planner_name_is_warned_and_ignored(tmp_path):
    files = scene(tmp_path)
    text = (PROBLEM.replace('  <Controls robot="arm.cntr"/>\n', '  <Controls robot="arm.cntr"/>\n  <Controls robot="x.cntr"/>\n')
            .replace("<Name>omplRRTConnect</Name>", "<Name>omplRRTConnect</Name><Name>omplPRM</Name>"))
    files["problem"].write_text(text)
    p = load_problem(files["problem"])
    assert p.planner.name == "omplRRTConnect" and p.robot_controls.names == ["q1", "q2"]
    assert any("a second <Controls> is ignored, as Kautham ignores it (the first is at line 7)" in w for w in p.warnings)
    assert any("a second planner <Name> is ignored" in w for w in p.warnings)


def test_control_file_numbers_beyond_1e6_are_refused(tmp_path):
    files = scene(tmp_path, "cntr", '<Control name="q1">', '<Control name="q1" eigValue="1e300">')
    expect(lambda: load_problem(files["problem"]), FormatError, files["cntr"], element="Control",
           words="expected a number of at most 1e+06 in size")


def test_an_obstacle_attached_twice_names_both_lines(tmp_path):
    files = scene(tmp_path)
    (tmp_path / "box.urdf").write_text(f'<?xml version="1.0"?>\n<robot name="box"><link name="b">{BOX}</link></robot>\n')
    attach = ('  <Obstacle obstacle="box.urdf"><Home X="0" Y="0" Z="0" WX="0" WY="0" WZ="1" TH="0"/></Obstacle>\n'
              '  <InitialAttachedObstacle robot="arm" link="l2" obstacle="box"/>\n'
              '  <InitialAttachedObstacle robot="arm" link="l1" obstacle="box"/>\n')
    files["problem"].write_text(PROBLEM.replace('  <Controls robot=', attach + '  <Controls robot='))
    e = expect(lambda: load_problem(files["problem"]), FormatError, files["problem"],
               line=line_of(files["problem"], 'link="l1" obstacle'), element="InitialAttachedObstacle")
    first = line_of(files["problem"], 'link="l2" obstacle')
    assert e.message == ("<InitialAttachedObstacle>: obstacle 'box' is already attached at line "
                         f"{first}; an obstacle is held by one link")


# --------------------------------------------------------------- problem file defects


PROBLEM_CASES = [
    # id, old, new, error class, marker of the expected line, element, words
    ("home-text", 'X="0" Y="0"', 'X="abc" Y="0"', FormatError, "<Home", "Home", "'abc'"),
    ("home-nan", 'X="0" Y="0"', 'X="nan" Y="0"', FormatError, "<Home", "Home", "finite"),
    ("home-inf", 'TH="0"', 'TH="-inf"', FormatError, "<Home", "Home", "finite"),
    ("limits-text", 'max="1"', 'max="one"', FormatError, "<Limits", "Limits", "'one'"),
    ("limits-inf", 'min="0"', 'min="-Infinity"', FormatError, "<Limits", "Limits", "finite"),
    ("limits-missing", 'min="0" ', "", FormatError, "<Limits", "Limits", "'min'"),
    ("scale-text", 'robot="arm.urdf"', 'robot="arm.urdf" scale="big"', FormatError, "<Robot",
     "Robot", "'big'"),
    pytest.param("parameter-text", ">0.05<", ">abc<", FormatError, "<Parameter name", "Parameter",
                 "abc"),
    pytest.param("parameter-nan", ">0.05<", ">nan<", FormatError, "<Parameter name", "Parameter",
                 "nan"),
    ("init-length", "<Init>0.5 0.5</Init>", "<Init>0.5</Init>", ControlError, "<Init>", "Init",
     "expected 2"),
    ("goal-outside", "<Goal>0.6 0.6</Goal>", "<Goal>0.6 1.5</Goal>", ControlError, "<Goal>", "Goal",
     "outside [0, 1]"),
    ("goal-negative", "<Goal>0.6 0.6</Goal>", "<Goal>-0.1 0.6</Goal>", ControlError, "<Goal>",
     "Goal", "outside [0, 1]"),
    ("init-nan", "<Init>0.5 0.5</Init>", "<Init>0.5 nan</Init>", FormatError, "<Init>", "Init",
     "finite"),
    ("init-text", "<Init>0.5 0.5</Init>", "<Init>0.5 half</Init>", FormatError, "<Init>", "Init",
     "'half'"),
    ("init-missing", "<Init>0.5 0.5</Init>", "", FormatError, "<Query>", "Query", "<Init>"),
    ("obstacle-cntr", '<Controls robot="arm.cntr"/>', '<Controls robot="arm.cntr" obstacle="o.xml"/>',
     FormatError, "<Controls", "Controls", ".cntr"),
    ("no-planner", PLANNER, "", FormatError, "<Problem name", "Problem", "<Planner>"),
    ("no-name", "<Name>omplRRTConnect</Name>", "", FormatError, "<Planner>", "Planner", "<Name>"),
    ("empty-name", "<Name>omplRRTConnect</Name>", "<Name> </Name>", FormatError, "<Planner>",
     "Planner", "<Name>"),
    ("no-query", f"<Queries>{QUERY}</Queries>", "<Queries/>", FormatError, "<Planner>", "Planner",
     "<Query>"),
    ("no-queries", f"<Queries>{QUERY}</Queries>", "", FormatError, "<Planner>", "Planner", "<Query>"),
    ("new-query-missing-control", QUERY,
     '<Query><RobotControl name="q1" init="0.5" goal="0.6"/></Query>', ControlError, "<Query>",
     "Query", "q2"),
    ("new-query-unknown-control", QUERY,
     '<Query><RobotControl name="q1" init="0.5" goal="0.6"/>'
     '<RobotControl name="q9" init="0.5" goal="0.6"/></Query>', ControlError, 'name="q9"',
     "RobotControl", "q9"),
    ("new-query-text", QUERY,
     '<Query><RobotControl name="q1" init="x" goal="0.6"/>'
     '<RobotControl name="q2" init="0.5" goal="0.6"/></Query>', FormatError, 'name="q1"',
     "RobotControl", "'x'"),
    ("no-robot", '<Robot robot="arm.urdf">', '<Robt robot="arm.urdf">', FormatError, None, None, ""),
    ("missing-robot-file", 'robot="arm.urdf"', 'robot="nope.urdf"', MissingFileError, "<Robot",
     "Robot", "nope.urdf"),
    ("missing-controls-file", 'robot="arm.cntr"', 'robot="nope.cntr"', MissingFileError,
     "<Controls", "Controls", "nope.cntr"),
    ("missing-obstacle-file", '  <Controls', '  <Obstacle obstacle="gone.urdf"/>\n  <Controls',
     MissingFileError, "<Obstacle", "Obstacle", "gone.urdf"),
    ("weight-negative", '<Home X="0"', '<WeightSE3 rho_t="-1" rho_r="1"/>\n    <Home X="0"', FormatError,
     "<WeightSE3", "WeightSE3", "(0, 1000]"),
    ("weight-huge", '<Home X="0"', '<WeightSE3 rho_t="1" rho_r="1e308"/>\n    <Home X="0"', FormatError,
     "<WeightSE3", "WeightSE3", "rho_r"),
    ("limits-inverted", 'min="0" max="1"', 'min="1" max="0"', FormatError, "<Limits", "Limits", "above max"),
    ("scale-denormal", 'robot="arm.urdf"', 'robot="arm.urdf" scale="1e-300"', FormatError, "<Robot", "Robot",
     "less than 1e-09"),
    ("scale-huge", 'robot="arm.urdf"', 'robot="arm.urdf" scale="1e300"', FormatError, "<Robot", "Robot",
     "at most"),
    ("home-huge", 'X="0" Y="0"', 'X="1e308" Y="0"', FormatError, "<Home", "Home", "at most"),
    ("malformed", "    <Home", "    <Home <", FormatError, "    <Home", None, "malformed XML"),
    ("unclosed", "  </Robot>\n", "", FormatError, "</Problem>", None, "mismatch"),
]


@pytest.mark.parametrize("cid, old, new, cls, marker, element, words", PROBLEM_CASES,
                         ids=[getattr(c, "values", c)[0] for c in PROBLEM_CASES])
def test_problem_defect(tmp_path, cid, old, new, cls, marker, element, words):
    files = scene(tmp_path, "problem", old, new)
    line = line_of(files["problem"], marker) if marker else None
    expect(lambda: load_problem(files["problem"]), cls, files["problem"], line=line,
           element=element, words=words)


def test_missing_problem_file(tmp_path):
    p = tmp_path / "absent.xml"
    with pytest.raises(MissingFileError) as info:
        load_problem(p)
    assert info.value.file == str(p) and "not found" in info.value.message
    with pytest.raises(MissingFileError):
        load_problem(tmp_path)                                   # a directory is not a file


@pytest.mark.parametrize("text", ["", "\x00\x01garbage", "just text", "<Problem>"])
def test_not_xml_at_all(tmp_path, text):
    p = tmp_path / "problem.xml"
    p.write_text(text, encoding="latin-1")
    expect(lambda: load_problem(p), FormatError, p, line=1, words="malformed XML")


def test_wrong_root(tmp_path):
    p = tmp_path / "problem.xml"
    p.write_text('<?xml version="1.0"?>\n<ControlSet/>\n')
    expect(lambda: load_problem(p), FormatError, p, line=2, words="<Problem>")


# --------------------------------------------------------------- entities: refused, never expanded

BOMB = """<?xml version="1.0"?>
<!DOCTYPE Problem [
  <!ENTITY a "aaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaaa">
  <!ENTITY b "&a;&a;&a;&a;&a;&a;&a;&a;&a;&a;&a;&a;&a;&a;&a;&a;&a;&a;&a;&a;&a;&a;&a;&a;&a;&a;">
  <!ENTITY c "&b;&b;&b;&b;&b;&b;&b;&b;&b;&b;&b;&b;&b;&b;&b;&b;&b;&b;&b;&b;&b;&b;&b;&b;&b;&b;">
  <!ENTITY d "&c;&c;&c;&c;&c;&c;&c;&c;&c;&c;&c;&c;&c;&c;&c;&c;&c;&c;&c;&c;&c;&c;&c;&c;&c;&c;">
  <!ENTITY e "&d;&d;&d;&d;&d;&d;&d;&d;&d;&d;&d;&d;&d;&d;&d;&d;&d;&d;&d;&d;&d;&d;&d;&d;&d;&d;">
  <!ENTITY f "&e;&e;&e;&e;&e;&e;&e;&e;&e;&e;&e;&e;&e;&e;&e;&e;&e;&e;&e;&e;&e;&e;&e;&e;&e;&e;">
]>
"""


def _with_doctype(tmp_path: Path, doctype: str, old: str, new: str) -> Path:
    files = scene(tmp_path, "problem", old, new)
    text = files["problem"].read_text().replace('<?xml version="1.0"?>\n', doctype, 1)
    files["problem"].write_text(text)
    return files["problem"]


@pytest.mark.parametrize("decl", ['<!ATTLIST Robot scale CDATA "1000">',
                                  '<!ELEMENT Robot ANY> <!ATTLIST Robot scale CDATA #FIXED "1000">'])
def test_attribute_defaults_of_an_internal_dtd_are_refused_not_applied(tmp_path, decl):
    """libxml2 would hand a declared default (scale 1000) to a <Robot> that writes none."""
    p = _with_doctype(tmp_path, f'<?xml version="1.0"?>\n<!DOCTYPE Problem [ {decl} ]>\n', "<Problem", "<Problem")
    expect(lambda: load_problem(p), FormatError, p, line=2, words="<!ATTLIST>")     # the DOCTYPE's line


def test_entity_bomb_is_refused(tmp_path):
    p = _with_doctype(tmp_path, BOMB, "<Name>omplRRTConnect</Name>", "<Name>&f;</Name>")
    expect(lambda: load_problem(p), FormatError, p, line=3, words="entity")        # the first <!ENTITY
    expect(lambda: parse_problem(p), FormatError, p, line=3, words="entity")


@pytest.mark.parametrize("decl", [
    '<!ENTITY ext SYSTEM "{secret}">',
    '<!ENTITY ext PUBLIC "-//x//y" "{secret}">',
    '<!ENTITY ext SYSTEM "http://127.0.0.1:9/never">',
    '<!ENTITY % pe SYSTEM "{secret}"> %pe;',
])
def test_external_entity_is_refused(tmp_path, decl):
    secret = tmp_path / "secret.txt"
    secret.write_text("omplRRTConnect TOP-SECRET")
    doctype = f'<?xml version="1.0"?>\n<!DOCTYPE Problem [{decl.format(secret=secret.as_uri())}]>\n'
    ref = "&ext;" if "% pe" not in decl else "omplRRTConnect"
    p = _with_doctype(tmp_path, doctype, "<Name>omplRRTConnect</Name>", f"<Name>{ref}</Name>")
    e = expect(lambda: load_problem(p), FormatError, p, line=2, words="entity")
    assert "TOP-SECRET" not in str(e)


def test_entity_reference_to_an_external_dtd_is_refused(tmp_path):
    dtd = tmp_path / "evil.dtd"
    dtd.write_text('<!ENTITY e "9">')
    doctype = f'<?xml version="1.0"?>\n<!DOCTYPE Problem SYSTEM "{dtd.as_uri()}">\n'
    p = _with_doctype(tmp_path, doctype, ">0.05<", ">0.05&e;<")
    expect(lambda: load_problem(p), FormatError, p, words="entit")


# --------------------------------------------------------------- control file defects

CNTR_CASES = [
    ("unknown-owner", '"arm/l1"', '"robot7/l1"', ControlError, "robot7", "DOF", "robot7"),
    ("unknown-dof", '"arm/l2"', '"arm/j2"', ControlError, "arm/j2", "DOF", "'j2'"),
    ("unknown-offset-dof", '"arm/X"', '"arm/W"', ControlError, "arm/W", "DOF", "'W'"),
    ("no-slash", '"arm/l1"', '"l1"', FormatError, '"l1"', "DOF", "owner/dof"),
    ("value-text", 'value="1"/>', 'value="high"/>', FormatError, '"high"', "DOF", "'high'"),
    ("value-nan", 'value="1"/>', 'value="NaN"/>', FormatError, '"NaN"', "DOF", "finite"),
    ("value-missing", ' value="1.0"', "", FormatError, '"arm/l2"', "DOF", "'value'"),
    ("eig-text", '<Control name="q1">', '<Control name="q1" eigValue="x">', FormatError,
     'eigValue="x"', "Control", "'x'"),
    ("wrong-root", "<ControlSet>\n", "<Controls>\n", FormatError, None, None, ""),
]


@pytest.mark.parametrize("cid, old, new, cls, marker, element, words", CNTR_CASES,
                         ids=[c[0] for c in CNTR_CASES])
def test_control_file_defect(tmp_path, cid, old, new, cls, marker, element, words):
    files = scene(tmp_path, "cntr", old, new)
    line = line_of(files["cntr"], marker) if marker else None
    expect(lambda: load_problem(files["problem"]), cls, files["cntr"], line=line, element=element,
           words=words)


def test_names_written_twice_in_a_control_file_are_warned(tmp_path):
    """A repeated control name or a DOF named twice in one block loads (the last value counts), with a
    warning naming the line; the configuration is the one the last values give."""
    twice = CNTR.replace('    <DOF name="arm/l2" value="1.0"/>\n',
                         '    <DOF name="arm/l2" value="1.0"/>\n    <DOF name="arm/l2" value="0.5"/>\n')
    twice = twice.replace('<Control name="q2">', '<Control name="q1">')
    files = scene(tmp_path, "cntr", CNTR, twice)
    p = load_problem(files["problem"])
    cntr = files["cntr"]
    assert [w for w in p.warnings if str(cntr) in w] == [
        f"{cntr}:9: <Control name='q1'> repeats the name of the control at line 6 (controls count by "
        "position; the name only labels them)",
        f"{cntr}:11: <Control name='q1'> names arm/l2 again (first at line 10); this value replaces the first"]
    assert p.conf([0.5, 1.0])[-1] == pytest.approx(0.375)      # offset 0.5 + 0.5 x (1 - 0.5), over [0, 0.5]


def test_no_control_at_all(tmp_path):
    files = scene(tmp_path, "cntr", CNTR[CNTR.index("  <Control"):CNTR.index("</ControlSet>")], "")
    with pytest.raises(ControlError) as info:
        load_problem(files["problem"])
    assert info.value.file == str(files["cntr"])


@pytest.mark.parametrize("bad, words", [
    ([0.5], "expected 2"), ([0.5, 0.5, 0.5], "expected 2"), ([0.5, np.nan], "finite"),
    ([0.5, np.inf], "finite"), ([0.5, 1.0000001], "outside"), ([-1e-9, 0.5], "outside"),
    (["a", "b"], "a vector of 2 real numbers"), ([[0.5], [0.5, 0.2]], "a vector of 2 real numbers"), (None, ""),
])
def test_control_vector_through_the_api(tmp_path, bad, words):
    files = scene(tmp_path)
    p = load_problem(files["problem"])
    with pytest.raises(ControlError) as info:
        p.conf(bad)
    assert words in info.value.message
    assert info.value.file == str(files["cntr"])


def test_unknown_dof_with_a_corpus_urdf(tmp_path):
    urdf = MODELS / "robots" / "freeflying" / "bigcube.urdf"
    if not urdf.is_file():
        pytest.skip("corpus absent")
    text = PROBLEM.replace('robot="arm.urdf"', f'robot="{urdf}"')
    (tmp_path / "problem.xml").write_text(text)
    (tmp_path / "arm.cntr").write_text(CNTR.replace("arm/", "bigcube/"))
    expect(lambda: load_problem(tmp_path / "problem.xml"), ControlError, tmp_path / "arm.cntr",
           line=line_of(tmp_path / "arm.cntr", "bigcube/l1"), element="DOF", words="'l1'")


# --------------------------------------------------------------- URDF defects

URDF_CASES = [
    ("joint-undeclared-link", '<child link="l2"/>', '<child link="l9"/>', ModelError,
     '<joint name="j2"', "joint", "'l9'"),
    ("two-parents", "</robot>",
     '  <joint name="j3" type="fixed"><parent link="base"/><child link="l2"/></joint>\n</robot>',
     ModelError, '<joint name="j3"', "joint", "two joints"),
    ("parent-after-child", f'  <link name="l1">{BOX}</link>\n  <link name="l2">{BOX}</link>',
     f'  <link name="l2">{BOX}</link>\n  <link name="l1">{BOX}</link>', ModelError,
     '<joint name="j2"', "joint", "before its parent"),
    ("zero-axis", '<axis xyz="0 0 1"/>', '<axis xyz="0 0 0"/>', ModelError, '<joint name="j1"',
     "axis", "zero axis"),
    ("axis-text", '<axis xyz="0 0 1"/>', '<axis xyz="0 zero 1"/>', ModelError, '"0 zero 1"', "axis",
     "'zero'"),
    ("origin-count", '<axis xyz="0 0 1"/>', '<origin xyz="1 2"/><axis xyz="0 0 1"/>', ModelError,
     '"1 2"', "origin", "3 numbers"),
    ("limit-text", 'lower="-1"', 'lower="minus one"', FormatError, '"minus one"', "limit",
     "'minus one'"),
    ("limit-inf", 'upper="0.5"', 'upper="inf"', FormatError, 'upper="inf"', "limit", "finite"),
    ("base-is-child", '<child link="l1"/>', '<child link="base"/>', ModelError, '<joint name="j1"',
     "joint", "base"),
    ("unlinked-link", "  </joint>\n</robot>", f'  </joint>\n  <link name="l3">{BOX}</link>\n</robot>',
     ModelError, '<link name="l3"', "link", "not the child"),
    ("no-geometry", f'<link name="l2">{BOX}</link>', '<link name="l2"><visual/></link>', ModelError,
     "<visual/>", "visual", "<geometry>"),
    ("no-visual", f'<link name="l2">{BOX}</link>', '<link name="l2"/>', ModelError, '<link name="l2"',
     "link", "<visual>"),
    ("missing-visual-mesh", f'<link name="l2">{BOX}</link>',
     '<link name="l2"><visual><geometry><mesh filename="gone.stl"/></geometry></visual></link>',
     ModelError, '<link name="l2"', "link", "no geometry"),
    ("missing-collision-mesh", f'<link name="l2">{BOX}</link>',
     f'<link name="l2">{BOX}<collision><geometry><mesh filename="gone.stl"/></geometry></collision>'
     '</link>', ModelError, "gone.stl", "mesh", "gone.stl"),
    ("unknown-shape", '<link name="l2"><visual><geometry><box', '<link name="l2"><visual><geometry><cone',
     ModelError, "<cone", "cone", "cone"),
    ("no-joint-type", '<joint name="j2" type="prismatic">', '<joint name="j2">', ModelError,
     '<joint name="j2"', "joint", "no type"),
    ("origin-nan", '<axis xyz="0 0 1"/>', '<origin xyz="nan 0 0"/><axis xyz="0 0 1"/>', ModelError,
     '"nan 0 0"', "origin", "finite"),
    ("origin-huge", '<axis xyz="0 0 1"/>', '<origin rpy="0 1e308 0"/><axis xyz="0 0 1"/>', ModelError,
     '"0 1e308 0"', "origin", "at most"),
    ("box-zero", f'<link name="l2">{BOX}</link>',
     '<link name="l2"><visual><geometry><box size="0 0.1 0.1"/></geometry></visual></link>', ModelError,
     'size="0 0.1', "box", "positive"),
    ("box-nan", f'<link name="l2">{BOX}</link>',
     '<link name="l2"><visual><geometry><box size="nan 0.1 0.1"/></geometry></visual></link>', ModelError,
     'size="nan', "box", "finite"),
    ("cylinder-negative", f'<link name="l2">{BOX}</link>',
     '<link name="l2"><visual><geometry><cylinder radius="-0.1" length="0.2"/></geometry></visual></link>',
     ModelError, "<cylinder", "cylinder", "positive"),
    ("joint-type-unknown", '<joint name="j2" type="prismatic">', '<joint name="j2" type="wobbly">', ModelError,
     '<joint name="j2"', "joint", "'wobbly'"),
    ("joint-floating", '<joint name="j2" type="prismatic">', '<joint name="j2" type="floating">', ModelError,
     '<joint name="j2"', "joint", "'floating'"),
    ("limits-inverted", 'lower="-1" upper="1"', 'lower="1" upper="-1"', ModelError, 'lower="1"', "limit",
     "above the upper"),
    ("mesh-scale-denormal", f'<link name="l2">{BOX}</link>',
     f'<link name="l2">{BOX}<collision><geometry><mesh filename="m.stl" scale="1e-320 1 1"/></geometry>'
     '</collision></link>', ModelError, '<mesh filename="m.stl"', "mesh", "less than 1e-09"),
    ("joint-weight-zero", '<axis xyz="0 0 1"/>', '<axis xyz="0 0 1"/><weight value="0"/>', ModelError,
     '<weight value="0"', "weight", "positive"),
    ("joint-weight-negative", '<axis xyz="0 0 1"/>', '<axis xyz="0 0 1"/><weight value="-1"/>', ModelError,
     '<weight value="-1"', "weight", "positive"),
    ("wrong-root", '<robot name="arm">', '<robot_ name="arm">', FormatError, None, None, ""),
]


@pytest.mark.parametrize("cid, old, new, cls, marker, element, words", URDF_CASES,
                         ids=[c[0] for c in URDF_CASES])
def test_urdf_defect(tmp_path, cid, old, new, cls, marker, element, words):
    files = scene(tmp_path, "urdf", old, new)
    line = line_of(files["urdf"], marker) if marker else None
    expect(lambda: load_problem(files["problem"]), cls, files["urdf"], line=line, element=element,
           words=words)


def test_urdf_without_links(tmp_path):
    files = scene(tmp_path)
    files["urdf"].write_text('<?xml version="1.0"?>\n<robot name="arm">\n</robot>\n')
    expect(lambda: load_problem(files["problem"]), ModelError, files["urdf"], line=2,
           element="robot", words="no <link>")


@pytest.mark.parametrize("name, words", [
    pytest.param("arm.dh", ".dh"),
    pytest.param("arm.iv", "URDF"),
    pytest.param("arm.wrl", "URDF"),
])
def test_non_urdf_robot_file(tmp_path, name, words):
    files = scene(tmp_path, "problem", 'robot="arm.urdf"', f'robot="{name}"')
    (tmp_path / name).write_text("#Inventor V2.1 ascii\n")
    with pytest.raises(ModelError) as info:
        load_problem(files["problem"])
    e = info.value
    assert words in e.message
    assert e.file in (str(files["problem"]), str(tmp_path / name))
    assert e.line == line_of(files["problem"], "<Robot") and e.element == "Robot"


@pytest.mark.parametrize("name, words", [("arm.dh", ".dh"), ("arm.iv", "URDF")])
def test_non_urdf_robot_file_is_a_model_error(tmp_path, name, words):
    files = scene(tmp_path, "problem", 'robot="arm.urdf"', f'robot="{name}"')
    (tmp_path / name).write_text("#Inventor V2.1 ascii\n")
    with pytest.raises(ModelError) as info:
        load_problem(files["problem"])
    assert words in info.value.message and name in str(info.value)


# --------------------------------------------------------------- never another exception type

@pytest.mark.parametrize("which", ["problem", "urdf", "cntr"])
def test_truncated_and_corrupted_files_only_raise_kauthpy_errors(tmp_path, which):
    name, text = FILES[which]
    rng = random.Random(which)
    variants = [text[:n] for n in range(0, len(text), 5)]
    for _ in range(150):
        chars = list(text)
        for _ in range(rng.randint(1, 3)):
            chars[rng.randrange(len(chars))] = rng.choice('<>/"=& x0.-9\n')
        variants.append("".join(chars))
    for k, variant in enumerate(variants):
        files = scene(tmp_path)
        files[which].write_text(variant, encoding="utf-8")
        try:
            p = load_problem(files["problem"])
            p.conf(p.init)
        except KauthpyError as e:
            assert e.file, f"variant {k}: {e!r} names no file"
        # anything else propagates and fails the test, showing the variant


def test_controls_that_put_x1_outside_its_range_are_named_not_nan(tmp_path):
    """Kuffner's quaternion needs X1 in [0, 1]: beyond, Kautham's conf is NaN; kauthpy says why."""
    files = scene(tmp_path, "cntr", '<DOF name="arm/l2" value="1.0"/>',
                  '<DOF name="arm/l2" value="1.0"/><DOF name="arm/X1" value="4"/>')
    p = load_problem(files["problem"])                    # it loads, as in Kautham
    with pytest.raises(ControlError) as info:
        p.conf([0.5, 0.9])
    assert info.value.file == str(files["cntr"])
    assert "X1 parameter at 2.1, outside [0, 1], so its base quaternion is not a number" in info.value.message
    assert np.all(np.isfinite(p.conf([0.5, 0.6])))


def test_a_declared_utf16_on_8bit_bytes_says_so(tmp_path):
    files = scene(tmp_path, "problem", '<?xml version="1.0"?>', '<?xml version="1.0" encoding="UTF-16"?>')
    expect(lambda: load_problem(files["problem"]), FormatError, files["problem"], line=1,
           words="declares encoding 'UTF-16' but its bytes are 8-bit text")


@pytest.mark.parametrize("what, make, words", [
    ("robot", lambda d: (d / "arm.urdf").mkdir(), "robot file 'arm.urdf' expected, found a directory"),
    ("robot", lambda d: (d / "arm.urdf").symlink_to("/dev/null"), "found a device"),
    ("robot", lambda d: os.mkfifo(d / "arm.urdf"), "found a pipe"),
    ("controls", lambda d: (d / "arm.cntr").mkdir(), "control file 'arm.cntr' expected, found a directory"),
])
def test_a_named_file_that_is_no_file_says_what_it_is(tmp_path, what, make, words):
    files = scene(tmp_path)
    victim = files["urdf"] if what == "robot" else files["cntr"]
    victim.unlink()
    make(tmp_path)
    element = "Robot" if what == "robot" else "Controls"
    marker = "<Robot" if what == "robot" else "<Controls"
    expect(lambda: load_problem(files["problem"]), MissingFileError, files["problem"],
           line=line_of(files["problem"], marker), element=element, words=words)


@pytest.mark.parametrize("visual", [True, False])
def test_a_mesh_name_too_long_is_named_with_its_reason(tmp_path, visual):
    long = "m" * 300 + ".stl"
    shape = f'<geometry><mesh filename="{long}"/></geometry>'
    new = (f'<link name="l2"><visual>{shape}</visual></link>' if visual else
           f'<link name="l2">{BOX}<collision>{shape}</collision></link>')
    files = scene(tmp_path, "urdf", f'<link name="l2">{BOX}</link>', new)
    e = expect(lambda: load_problem(files["problem"]), ModelError, files["urdf"], words="a name too long")
    assert long in e.message


def test_a_fixed_joints_zero_axis_is_not_read_as_urdfdom_reads_none(tmp_path):
    from kauthpy.model.robot import load_robot

    path = tmp_path / "fixed.urdf"
    path.write_text('<?xml version="1.0"?><robot name="r"><link name="a"><visual><geometry><box size="1 1 1"/>'
                    '</geometry></visual></link><link name="b"><visual><geometry><box size="1 1 1"/></geometry>'
                    '</visual></link><joint name="j" type="fixed"><parent link="a"/><child link="b"/>'
                    '<origin xyz="2 0 0"/><axis xyz="0 0 0"/></joint></robot>')
    assert [link.joint_type for link in load_robot(path).links] == ["fixed", "fixed"]


def test_a_bomb_libxml2_stops_itself_is_named_in_kauthpys_words(tmp_path):
    """Eight levels of ten: libxml2's amplification guard fires while parsing; the message is kauthpy's."""
    levels = ['<!ENTITY a "aaaaaaaaaa">'] + [f'<!ENTITY {b} "{("&" + a + ";") * 10}">'
                                             for a, b in zip("abcdefg", "bcdefgh")]
    doctype = f'<?xml version="1.0"?>\n<!DOCTYPE Problem [{"".join(levels)}]>\n'
    p = _with_doctype(tmp_path, doctype, "<Name>omplRRTConnect</Name>", "<Name>&h;</Name>")
    e = expect(lambda: load_problem(p), FormatError, p, line=2, words="entity declarations are not allowed")
    assert "amplification" not in str(e)


def test_a_joint_from_a_link_to_itself_says_so(tmp_path):
    from kauthpy.model.robot import load_robot

    path = tmp_path / "self.urdf"
    path.write_text('<?xml version="1.0"?><robot name="r"><link name="a"><visual><geometry><box size="1 1 1"/>'
                    '</geometry></visual></link><link name="b"><visual><geometry><box size="1 1 1"/></geometry>'
                    '</visual></link><joint name="j" type="fixed"><parent link="b"/><child link="b"/></joint></robot>')
    with pytest.raises(ModelError, match="joint 'j' connects link 'b' to itself"):
        load_robot(path)
