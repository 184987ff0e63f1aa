"""Tampconfig files: Kautham's ktmpb dialect (corpus), the bartender seed's (our fixture), entry matching, errors."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

from kauthpy.errors import FormatError, KauthpyError, MissingFileError
from kauthpy.formats.tampconfig_xml import (ActionEntry, EntryMatchError, TampConfigSpec, assign_keys,
                                            check_tampconfig, parse_tampconfig, resolve_directory)

from corpus import WAREHOUSE

CAN = WAREHOUSE / "tampconfig_warehouse_can.xml"
ABC = WAREHOUSE / "tampconfig_tiago_warehouse_counterABC.xml"
DATA = Path(__file__).resolve().parent / "data"
BAR = DATA / "tamp_bar" / "tampconfig_bar.xml"


def corpus(path: Path) -> Path:
    if not path.is_file():
        pytest.skip(f"corpus file absent: {path}")
    return path


def domain_params(pddl: Path) -> dict[str, tuple[str, ...]]:
    """Action name -> parameter names, read from a PDDL domain (enough for these small domains)."""
    text = re.sub(r";[^\n]*", "", pddl.read_text())
    out = {}
    for m in re.finditer(r"\(:action\s+(\S+)\s*:parameters\s*\(([^)]*)\)", text, re.I):
        out[m.group(1).lower()] = tuple(re.findall(r"\?([^\s)]+)", m.group(2)))
    return out


def plan_steps(ff: Path) -> list[tuple[str, ...]]:
    return [tuple(line.strip().strip("()").split()) for line in ff.read_text().splitlines()
            if line.strip().startswith("(")]


def errors(issues):
    return [i for i in issues if i.level == "error"]


def write(tmp_path: Path, text: str, name: str = "tampconfig.xml") -> Path:
    p = tmp_path / name
    p.write_text(text, encoding="utf-8")
    return p


def minimal(actions: str = "", problemfiles: str | None = None, states: str = "") -> str:
    pf = problemfiles if problemfiles is not None else (
        '<pddldomain name="d.pddl"/><pddlproblem name="p.pddl"/><kautham name="k.xml"/>'
        '<directory name=""/>')
    return (f'<?xml version="1.0"?>\n<Config>\n<Problemfiles>{pf}</Problemfiles>\n'
            f"<States><Initial>{states}</Initial></States>\n<Actions>\n{actions}\n</Actions>\n</Config>\n")


def cntr(path: Path, n: int) -> Path:
    path.parent.mkdir(parents=True, exist_ok=True)
    body = "".join(f'<Control name="c{i}" eigValue="1"><DOF name="r/d{i}" value="1"/></Control>'
                   for i in range(n))
    path.write_text(f'<?xml version="1.0"?><ControlSet><Offset/>{body}</ControlSet>')
    return path


# --------------------------------------------------------------------------- Kautham's warehouse_can

def test_warehouse_can_parses_every_entry():
    spec = parse_tampconfig(corpus(CAN))
    assert [e.tag for e in spec.entries] == ["Pick", "Place", "Move", "Move"]
    assert spec.files.directory == WAREHOUSE
    assert spec.files.directory_text == "/demos/OMPL_geo_demos/Tiago_warehouse/"
    assert spec.files.kautham.path == WAREHOUSE / "tiago_warehouse_counterABC.xml"
    assert spec.files.pddl_domain.path == WAREHOUSE / "ff-domains" / "manipulationdomain.pddl"
    assert spec.files.graspit is None
    (can,) = spec.objects
    assert (can.name, can.kthname, can.pose) == ("REDCAN", "can", (3.7875, 5.1225, 0.78, 1, 0, 0, 0))
    (tiago,) = spec.robots
    assert (tiago.name, tiago.control_file, tiago.controls) == (
        "TIAGO", "controls/tiago_simple_only_mobile.cntr", (0.56, 0.46, 1.0))
    assert spec.warnings == ()
    assert check_tampconfig(spec) == []


def test_warehouse_can_move_and_pick():
    spec = parse_tampconfig(corpus(CAN))
    move = spec.find_entry(("MOVE", "TIAGO", "COUNTERA", "COUNTERB"))
    assert move.init_controls == (0.722, 0.555, 0.75)
    assert move.goal_controls == (0.467, 0.449, 0.0)
    assert (move.rob, move.cont, move.reversed) == (0, "controls/tiago_simple_only_mobile.cntr", False)
    pick = spec.find_entry(("PICK", "TIAGO", "REDCAN", "COUNTERB"))
    assert pick.region_controls == (0.474, 0.05, 0.08, 0.657, 0.891, 0.131, 0.5, 0.5, 0.5)
    assert (pick.rob, pick.obj, pick.link) == (0, "can", 14)
    assert pick.pose == (3.7875, 5.1225, 0.78, 1.0, 0.0, 0.0, 0.0)
    assert list(pick.grasp_transf) == ["lateralgrasp1", "lateralgrasp2", "lateralgrasp3"]
    lateral = pick.grasp_transf["lateralgrasp2"]          # the quaternion normalized (its norm is 1.0002)
    assert lateral == pytest.approx((-0.1434, -0.0330, 0.1090, 0.7162, 0.0613, 0.1010, 0.6879), abs=2e-4)
    assert sum(v * v for v in lateral[3:]) == pytest.approx(1.0, abs=1e-12)
    assert pick.grasp_controls == {}           # commented out in the file
    assert pick.line_of("Grasptransf:lateralgrasp3") == pick.line + 13
    assert spec.resolve_control(pick.cont) == (WAREHOUSE / "controls" /
                                               "tiago_warehouse_arm_torso_gripper_counterB.cntr")


def test_warehouse_can_place_pose_region_is_a_box():
    place = parse_tampconfig(corpus(CAN)).find_entry(("place", "tiago", "redcan", "counterc"))
    r = place.pose_region
    assert r.is_box
    assert (r.x_range, r.y_range, r.z, r.orientation) == ((4.2875, 4.4875), (4.8225, 5.0225), 0.78,
                                                          (1.0, 0.0, 0.0, 0.0))
    assert place.pose == (4.3875, 4.9225, 0.78, 1.0, 0.0, 0.0, 0.0)


def test_warehouse_can_plan_matches_in_document_order():
    spec = parse_tampconfig(corpus(CAN))
    for step in plan_steps(corpus(WAREHOUSE / "ff-domains" / "manipulation_problem_warehouse_can.ff")):
        e = spec.find_entry(step)
        assert [v.upper() for v in e.args] == list(step[1:]) and not e.reversed


def test_reverse_move_swaps_init_and_goal():
    spec = parse_tampconfig(corpus(CAN))
    e = spec.find_entry(("move", "tiago", "counterb", "countera"))
    assert e.reversed and e.tag == "Move"
    assert e.init_controls == (0.467, 0.449, 0.0) and e.goal_controls == (0.722, 0.555, 0.75)
    assert e.line_of("InitControls") == spec.find_entry(("move", "tiago", "countera", "counterb")) \
        .line_of("GoalControls")
    assert "(reversed)" in e.label()
    # the same with the domain's parameter names
    e2 = spec.find_entry(("move", "tiago", "counterb", "countera"), param_names=("?rob", "?from", "?to"))
    assert e2 == e


def test_missing_entry_names_the_step_and_nearest_entries():
    spec = parse_tampconfig(corpus(CAN))
    with pytest.raises(EntryMatchError) as ei:
        spec.find_entry(("MOVE", "TIAGO", "COUNTERA", "COUNTERD"))
    msg = str(ei.value)
    assert "(MOVE TIAGO COUNTERA COUNTERD)" in msg and str(CAN) in msg
    near = msg.split("nearest entries:")[1]
    first, second, third = near.split("; ")
    assert 'region_from="COUNTERA" region_to="COUNTERB"' in first        # same tag, 2 shared arguments
    assert 'region_from="COUNTERB" region_to="COUNTERC"' in second       # same tag, 1 shared argument
    assert "<Move" not in third and "(line " in third
    with pytest.raises(EntryMatchError, match=r"\(wipe_table MADAR\).*nearest"):
        spec.find_entry(("wipe_table", "MADAR"))


# --------------------------------------------------------------------------- Kautham's counterABC

def test_counter_abc_parses_every_entry():
    spec = parse_tampconfig(corpus(ABC))
    assert len(spec.entries) == 15
    assert sum(e.tag == "Pick" for e in spec.entries) == 6
    assert [k for k, _ in spec.entries[0].attributes] == ["object", "region", "robot"]
    place = spec.entries[6]
    assert place.tag == "Place" and len(place.pose_region.values) == 14 and not place.pose_region.is_box
    with pytest.raises(FormatError, match="14 numbers"):
        place.pose_region.x_range
    assert [o.kthname for o in spec.objects] == ["pawnW1", "pawnW2", "pawnB1"]
    assert spec.robots[0].controls == (0.722, 0.582, 0.75)
    assert check_tampconfig(spec) == []


def test_counter_abc_alphabetical_attributes_match_the_real_plan():
    spec = parse_tampconfig(corpus(ABC))
    params = domain_params(corpus(WAREHOUSE / "ff-domains" / "manipulationdomain.pddl"))
    assert params["move"] == ("rob", "from", "to")
    steps = plan_steps(corpus(WAREHOUSE / "ff-domains" / "manipulation_problem_picklist.ff"))
    assert len(steps) == 12
    for step in steps:
        e = spec.find_entry(step, param_names=params[step[0].lower()])
        assert not e.reversed
        if step[0] == "MOVE":
            assert (e.attr("robot"), e.attr("region_from"), e.attr("region_to")) == step[1:]
        else:
            assert (e.attr("robot"), e.attr("object"), e.attr("region")) == step[1:]
    e = spec.find_entry(("move", "tiago", "counterA", "counterB"), param_names=("rob", "from", "to"))
    assert e.goal_controls == (0.506, 0.464, 1.0)


def test_counter_abc_without_parameter_names():
    spec = parse_tampconfig(corpus(ABC))
    # Pick/Place: the values identify the entry whatever the attribute order
    e = spec.find_entry(("PICK", "TIAGO", "PAWNB1", "COUNTERB"))
    assert (e.attr("object"), e.attr("region")) == ("PAWNB1", "COUNTERB")
    # Move: A->C and C->A hold the same values; only the parameter names can tell them apart
    with pytest.raises(EntryMatchError, match="parameter names") as ei:
        spec.find_entry(("MOVE", "TIAGO", "COUNTERA", "COUNTERC"))
    assert 'region_from="COUNTERA"' in str(ei.value) and 'region_from="COUNTERC"' in str(ei.value)


def test_key_assignment_rule():
    assert assign_keys(("robot", "region_from", "region_to"), ("rob", "from", "to")) == (0, 1, 2)
    assert assign_keys(("region_from", "region_to", "robot"), ("rob", "from", "to")) == (1, 2, 0)
    assert assign_keys(("object", "region", "robot"), ("rob", "obs", "from")) == (1, 2, 0)
    assert assign_keys(("robot", "hand", "location", "section"), ("r", "h", "l", "s")) == (0, 1, 2, 3)
    assert assign_keys(("section", "glass", "robot"), ("r", "o", "s")) == (2, 1, 0)
    assert assign_keys(("a", "b"), ("x", "y")) is None          # nothing to go on: document order
    assert assign_keys(("a",), ("x", "y")) is None


# --------------------------------------------------------------------------- the seed dialect (ours)

def test_bar_fixture_seed_dialect():
    spec = parse_tampconfig(BAR)
    assert spec.files.directory == BAR.parent              # '/tests/data/tamp_bar/' found walking up
    assert spec.files.graspit.text == "DUMMY NO GRASPIT TO BE USED HERE"
    assert [e.tag for e in spec.entries] == ["Move", "Move", "Pick", "Place", "Prepare_drink"]
    pick = spec.entries[2]
    assert pick.grasp_controls == {"1": (0.24, 0.395, 0.274, 0.620, 0.774, 0.632)}
    assert pick.init_controls == (0.45, 0.58, 0.13, 0.5, 0.5, 0.7)
    prep = spec.entries[4]
    assert prep.cont is None and prep.obj == "bottle" and prep.link == 7
    assert [c.tag for c in prep.extra] == ["ArmCont", "HandCont", "GlassPosition"]
    assert prep.child("armcont").text.strip() == "controls/bar_arm.cntr"
    assert prep.child("GlassPosition").floats() == (0.229, 0.391, 0.447, 0.5, 0.737, 0.861)
    assert prep.child("GlassPosition").line == prep.line + 8
    issues = check_tampconfig(spec)
    assert errors(issues) == []
    assert {i.element for i in issues} == {"graspit", "Prepare_drink"}      # two warnings


def test_bar_fixture_plan_steps_case_and_underscores():
    spec = parse_tampconfig(BAR)
    params = domain_params(BAR.parent / "bar_domain.pddl")
    steps = [("move", "madar", "home", "shelf"), ("PICK", "MADAR", "LEFT-HAND", "glass1", "shelf_1"),
             ("move", "MADAR", "SHELF", "TABLE1"), ("place", "MADAR", "LEFT-HAND", "GLASS1", "TABLE1_LEFT"),
             ("PREPAREDRINK", "MADAR", "GLASS1", "PREP_SECTION1")]
    for step in steps:
        for names in (None, params[{"preparedrink": "prepare_drink"}.get(step[0].lower(), step[0].lower())]):
            e = spec.find_entry(step, param_names=names)
            assert [a.casefold() for a in e.args] == [a.casefold() for a in step[1:]]
    back = spec.find_entry(("move", "MADAR", "TABLE1", "SHELF"), param_names=params["move"])
    assert back.reversed and back.goal_controls == (0.75, 0.75, 0.25)
    assert spec.entries_for("prepare-drink") == (spec.entries[4],)
    with pytest.raises(EntryMatchError, match="3 parameter names"):
        spec.find_entry(("move", "a", "b"), param_names=params["move"])


def test_find_entry_accepts_a_ground_action_like_object():
    class Step:
        name, args = "move", ("MADAR", "HOME", "SHELF")

    spec = parse_tampconfig(BAR)
    assert spec.find_entry(Step()).goal_controls == (0.75, 0.75, 0.25)
    assert spec.find_entry("(MOVE MADAR HOME SHELF)") == spec.entries[0]


def test_named_order_beats_a_misleading_document_order(tmp_path):
    # the keys say from=A, to=B even though the values are written B before A
    p = write(tmp_path, minimal('<Move robot="R" region_to="B" region_from="A">'
                                "<InitControls>0.1</InitControls><GoalControls>0.9</GoalControls></Move>"))
    spec = parse_tampconfig(p)
    plain = spec.find_entry(("move", "R", "B", "A"))                     # ktmpb's positional rule
    assert not plain.reversed
    named = spec.find_entry(("move", "R", "B", "A"), param_names=("rob", "from", "to"))
    assert named.reversed and named.init_controls == (0.9,)
    assert not spec.find_entry(("move", "R", "A", "B"), param_names=("rob", "from", "to")).reversed


def test_single_alphabetical_move_without_names_is_ambiguous(tmp_path):
    p = write(tmp_path, minimal('<Move region_from="A" region_to="B" robot="R">'
                                "<InitControls>0.1</InitControls><GoalControls>0.9</GoalControls></Move>"
                                '<Pick object="O" region="A" robot="R"/>'))
    spec = parse_tampconfig(p)
    with pytest.raises(EntryMatchError, match="forwards or as the reverse move"):
        spec.find_entry(("move", "R", "A", "B"))
    assert spec.find_entry(("pick", "R", "O", "A")).tag == "Pick"


# --------------------------------------------------------------------------- directory and control files

def test_directory_leading_slash_walks_up(tmp_path):
    tree = tmp_path / "share"
    (tree / "demos" / "x" / "y").mkdir(parents=True)
    cfgdir = tree / "demos" / "x" / "y" / "configs"
    cfgdir.mkdir()
    cfg = cfgdir / "t.xml"
    assert resolve_directory("/demos/x/y/", cfg) == tree / "demos" / "x" / "y"
    assert resolve_directory("", cfg) == cfgdir
    assert resolve_directory("..", cfg) == tree / "demos" / "x" / "y"
    assert resolve_directory("/demos/nowhere/", cfg) is None


def test_unresolved_directory_falls_back_with_a_warning(tmp_path):
    p = write(tmp_path, minimal(problemfiles='<pddldomain name="d.pddl"/><pddlproblem name="p.pddl"/>'
                                '<kautham name="k.xml"/><directory name="/demos/nowhere/"/>'))
    spec = parse_tampconfig(p)
    assert spec.files.directory == tmp_path
    assert "/demos/nowhere/" in spec.warnings[0] and "has no entries" in spec.warnings[1]
    issues = check_tampconfig(spec)
    assert [i.level for i in issues].count("warning") == 2
    assert [i.element for i in errors(issues)] == ["pddldomain", "pddlproblem", "kautham"]
    assert "d.pddl" in str(errors(issues)[0]) and f"{p}:3" in str(errors(issues)[0])


def test_cont_resolves_beside_the_kautham_problem_first(tmp_path):
    (tmp_path / "sub").mkdir()
    (tmp_path / "sub" / "k.xml").write_text("<Problem/>")
    only_dir = cntr(tmp_path / "controls" / "a.cntr", 2)
    beside = cntr(tmp_path / "sub" / "controls" / "b.cntr", 2)
    cntr(tmp_path / "controls" / "b.cntr", 5)
    p = write(tmp_path, minimal(problemfiles='<pddldomain name="d"/><pddlproblem name="p"/>'
                                '<kautham name="sub/k.xml"/><directory name=""/>'))
    spec = parse_tampconfig(p)
    assert spec.resolve_control("controls/a.cntr") == only_dir
    assert spec.resolve_control("controls/b.cntr") == beside
    assert spec.resolve_control("controls/none.cntr") is None
    with pytest.raises(MissingFileError, match="none.cntr"):
        spec.require_control("controls/none.cntr", line=4)


# --------------------------------------------------------------------------- bad input

def test_missing_problemfiles_child(tmp_path):
    p = write(tmp_path, minimal(problemfiles='\n<pddldomain name="d"/><pddlproblem name="p"/>'
                                '<directory name=""/>'))
    with pytest.raises(FormatError) as ei:
        parse_tampconfig(p)
    e = ei.value
    assert e.file == str(p) and e.line == 3 and e.element == "Problemfiles" and "<kautham>" in e.message


def test_missing_name_and_missing_sections(tmp_path):
    p = write(tmp_path, minimal(problemfiles='<pddldomain/><pddlproblem name="p"/><kautham name="k"/>'
                                '<directory name=""/>'))
    with pytest.raises(FormatError, match="pddldomain.*name") as ei:
        parse_tampconfig(p)
    assert ei.value.line == 3
    p = write(tmp_path, '<Config><Problemfiles><pddldomain name="d"/><pddlproblem name="p"/>'
              '<kautham name="k"/><directory name=""/></Problemfiles></Config>')
    with pytest.raises(FormatError, match="no <Actions>"):
        parse_tampconfig(p)
    p = write(tmp_path, "<Problem/>")
    with pytest.raises(FormatError, match="expected root element <Config>"):
        parse_tampconfig(p)
    with pytest.raises(MissingFileError):
        parse_tampconfig(tmp_path / "absent.xml")
    p = write(tmp_path, "<Config><Actions></Config>")
    with pytest.raises(FormatError, match="malformed XML"):
        parse_tampconfig(p)


@pytest.mark.parametrize("child, message", [
    ("<InitControls>0.5 abc 0.1</InitControls>", r"value 2 is 'abc', not a number"),
    ("<GoalControls>0.5 nan</GoalControls>", r"value 2 is 'nan', not a number"),
    ("<Pose>1 2 3 0 0 1</Pose>", "expected 7 numbers, found 6"),
    ("<Grasptransf grasp='g'>1 2 3 0 0 0 1 5</Grasptransf>", "grasp 'g'.*expected 7 numbers, found 8"),
    ("<Poseregion>1 2 3 4 5</Poseregion>", "expected 9 numbers.*found 5"),
    ("<Rob>O</Rob>", r"<Rob>: expected an integer >= 0, found 'O'"),
    ("<Link>-1</Link>", "expected an integer"),
    ("<Obj> </Obj>", "<Obj> is empty"),
    ("<Cont>a.cntr</Cont><Cont>b.cntr</Cont>", "<Cont> appears twice"),
    ("<Graspcontrols grasp='g'>0.1</Graspcontrols><Graspcontrols grasp='g'>0.2</Graspcontrols>",
     "two <Graspcontrols> with grasp 'g'"),
    ("<InitControls>0.1 <b/></InitControls>", "unexpected element <b>"),
    ("<Grasptransf grasp='g'>1 2 3 0 0 0 0</Grasptransf>", "grasp 'g': the quaternion qx qy qz qw is zero"),
    ("<Pose>1e308 2 3 0 0 1 0</Pose>", r"value 1 \('1e308'\) is out of range \(at most 1e\+06 in size\)"),
])
def test_malformed_entry_children_name_file_and_line(tmp_path, child, message):
    p = write(tmp_path, minimal(f'<Pick robot="R" object="O" region="A">\n  {child}\n</Pick>'))
    with pytest.raises(FormatError, match=message) as ei:
        parse_tampconfig(p)
    assert ei.value.file == str(p)
    assert ei.value.line == 7                                  # the child's line, not the entry's


def test_malformed_initial_state(tmp_path):
    p = write(tmp_path, minimal(states='<Object name="A" kthname="a">1 2 3</Object>'))
    with pytest.raises(FormatError, match="<Object name='A'> pose.*expected 7 numbers, found 3"):
        parse_tampconfig(p)
    p = write(tmp_path, minimal(states='<Object name="A">1 2 3 0 0 1 0</Object>'))
    with pytest.raises(FormatError, match="missing attribute 'kthname'"):
        parse_tampconfig(p)
    p = write(tmp_path, minimal(states='<Robot name="R">0.5</Robot>'))
    with pytest.raises(FormatError, match="missing attribute 'controlfile'"):
        parse_tampconfig(p)


def test_an_initial_object_named_twice_is_an_error(tmp_path):
    p = write(tmp_path, minimal(states='<Object name="A" kthname="a">1 2 3 0 0 1 0</Object>\n'
                                       '<Object name="a" kthname="b">1 2 3 0 0 1 0</Object>'))
    with pytest.raises(FormatError, match=r"<Object name='a'> appears twice in <Initial> \(lines 4 and 5\)"):
        parse_tampconfig(p)


def test_two_objects_on_one_obstacle_and_an_inverted_region(tmp_path):
    p = write(tmp_path, minimal(
        '<Place robot="R" object="A" region="T">\n  <Poseregion>2 1 0 1 0.8 0 0 1 0</Poseregion>\n</Place>',
        states='<Object name="A" kthname="can">1 2 3 0 0 1 0</Object>\n'
               '<Object name="B" kthname="can">1 2 3 0 0 1 0</Object>'))
    issues = check_tampconfig(parse_tampconfig(p))
    twin = [i for i in issues if "both name" in i.message]
    assert len(twin) == 1 and twin[0].level == "error" and twin[0].line == 5
    assert "<Object name='B'> and <Object name='A'> (line 4) both name the Kautham obstacle 'can'" in twin[0].message
    region = [i for i in issues if "Poseregion" in i.message]
    assert len(region) == 1 and region[0].level == "warning" and region[0].line == 8
    assert "xmin 2 is above xmax 1; the region is read as [1, 2]" in region[0].message


def test_grasp_quaternions_are_normalized(tmp_path):
    p = write(tmp_path, minimal('<Pick robot="R" object="O" region="A">\n'
                                "  <Grasptransf grasp='a'>0 0 0.1 0 0 0 2</Grasptransf>\n"
                                "  <Grasptransf grasp='b'>0 0 0.1 0.7071 0 0 0.7071</Grasptransf>\n</Pick>"))
    spec = parse_tampconfig(p)
    tf = spec.entries[0].grasp_transf
    assert tf["a"] == (0.0, 0.0, 0.1, 0.0, 0.0, 0.0, 1.0)
    assert abs(sum(v * v for v in tf["b"][3:]) - 1.0) < 1e-12
    assert [w for w in spec.warnings if "norm" in w] == [f"{p}:7: <Pick robot=\"R\" object=\"O\" region=\"A\"> "
                                                         "<Grasptransf> grasp 'a': the quaternion's norm is 2, not 1; "
                                                         "it is normalized"]


def test_control_vector_that_does_not_fit_its_control_file(tmp_path):
    cntr(tmp_path / "controls" / "base.cntr", 3)
    for name in ("d.pddl", "p.pddl", "k.xml"):
        (tmp_path / name).write_text("")
    p = write(tmp_path, minimal(
        '<Move robot="R" region_from="A" region_to="B">\n'
        "  <Cont>controls/base.cntr</Cont>\n"
        "  <InitControls>0.5 0.5 0.5</InitControls>\n"
        "  <GoalControls>0.5 0.5</GoalControls>\n"
        "  <Regioncontrols>0.5 1.5 0.5</Regioncontrols>\n"
        "</Move>\n"
        '<Pick robot="R" object="O" region="A"><Cont>controls/missing.cntr</Cont></Pick>',
        states='<Robot name="R" controlfile="controls/base.cntr">0.5 0.5 0.5 0.5</Robot>'))
    issues = check_tampconfig(parse_tampconfig(p))
    errs = errors(issues)
    assert len(errs) == 4, [str(i) for i in issues]
    robot, goal, region, missing = errs
    assert "<Robot name='R'> controls has 4 values but its control file base.cntr has 3" in robot.message
    assert goal.line == 9 and goal.element == "GoalControls"
    assert "<GoalControls> has 2 values but its control file base.cntr has 3 controls" in goal.message
    assert region.line == 10 and "control 2 is 1.5, outside [0, 1]" in region.message
    assert missing.element == "Cont" and "controls/missing.cntr" in missing.message
    assert str(goal).startswith(f"{p}:9 <GoalControls>: ")
    assert isinstance(goal.to_error(), KauthpyError)


def test_duplicate_entries_are_warned(tmp_path):
    e = '<Pick robot="R" object="O" region="A"/>'
    spec = parse_tampconfig(write(tmp_path, minimal(e + "\n" + e.lower().replace("pick", "PICK"))))
    warns = [i for i in check_tampconfig(spec) if "repeats" in i.message]
    assert len(warns) == 1 and warns[0].line == 7 and "line 6" in warns[0].message


def test_entries_are_frozen_and_keep_lines():
    spec = parse_tampconfig(BAR)
    e = spec.entries[0]
    assert isinstance(spec, TampConfigSpec) and isinstance(e, ActionEntry)
    with pytest.raises(AttributeError):
        e.rob = 3
    with pytest.raises(TypeError):
        spec.entries[2].grasp_controls["x"] = (0.0,)
    hash(e)
    assert [x.line for x in spec.entries] == [21, 27, 33, 43, 51]
