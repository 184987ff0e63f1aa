"""End-to-end tests of `kauthpy plan`, `kauthpy conf` and `kauthpy check` on real files."""

from __future__ import annotations

import json
import subprocess
import sys

import pytest

from kauthpy.cli.main import main
from kauthpy.formats.taskfile_xml import read_taskfile

from corpus import DEMOS, ROOT, needs_corpus

EXAMPLE = ROOT / "problems" / "bar_doorway.xml"


def run(*args) -> subprocess.CompletedProcess:
    """Run the real CLI in a fresh process (as a user would)."""
    return subprocess.run([sys.executable, "-m", "kauthpy.cli.main", *map(str, args)],
                          capture_output=True, text=True, timeout=300, cwd=ROOT)


def test_plan_writes_a_task_file_and_refuses_to_overwrite(tmp_path):
    out = tmp_path / "path.xml"
    r = run("plan", EXAMPLE, "-o", out, "--seed", 3)
    assert r.returncode == 0, r.stderr
    assert "solved:           yes" in r.stdout and "collision checks:" in r.stdout
    task = read_taskfile(out)
    assert [s.kind for s in task.segments] == ["Transit"]
    rows = task.segments[0].array()
    assert rows.shape[1] == 7 and len(rows) >= 2
    before = out.read_bytes()
    again = run("plan", EXAMPLE, "-o", out, "--seed", 3)
    assert again.returncode == 2 and "--force" in again.stderr
    assert out.read_bytes() == before


def test_same_seed_same_task_file(tmp_path):
    a, b = tmp_path / "a.xml", tmp_path / "b.xml"
    assert run("plan", EXAMPLE, "-o", a, "--seed", 11).returncode == 0
    assert run("plan", EXAMPLE, "-o", b, "--seed", 11).returncode == 0
    assert a.read_bytes() == b.read_bytes()


def test_plan_json_and_overrides(capsys):
    code = main(["plan", str(EXAMPLE), "--seed", "1", "--json", "--planner", "omplRRT",
                 "--param", "Range=0.2", "--time", "10"])
    assert code == 0
    d = json.loads(capsys.readouterr().out)
    assert d["planner"] == "omplRRT" and d["solved"] and d["validated"]
    assert d["params"]["Range"] == pytest.approx(0.2)


@pytest.mark.parametrize("args, words", [
    (["--planner", "omplNoSuch"], "omplNoSuch"),
    (["--param", "Range=-1"], "Range"),
    (["--param", "Rnage=0.1"], "Rnage"),
    (["--param", "Range"], "KEY=VALUE"),
    (["--time", "0"], "--time"),
])
def test_plan_bad_options_are_one_line_errors(args, words):
    r = run("plan", EXAMPLE, *args)
    assert r.returncode == 2
    assert words in r.stderr and "Traceback" not in r.stderr
    assert len(r.stderr.strip().splitlines()) == 1


@pytest.mark.parametrize("command", ["plan", "solve", "benchmark"])
def test_a_negative_or_non_integer_seed_is_refused(command, tmp_path):
    target = {"plan": EXAMPLE, "solve": ROOT / "tampconfigs" / "bartender.xml"}.get(command, tmp_path / "b.xml")
    for seed in ("-3", "x"):
        r = run(command, target, "-o", tmp_path / "out", "--seed", seed)
        assert r.returncode == 2 and "--seed: expected a non-negative integer" in r.stderr
        assert "Traceback" not in r.stderr and not (tmp_path / "out").exists()


def test_plan_checks_its_output_before_planning(tmp_path):
    r = run("plan", EXAMPLE, "-o", tmp_path / "no" / "path.xml")
    assert r.returncode == 2 and "directory" in r.stderr and "does not exist" in r.stderr
    assert "planner:" not in r.stdout                 # refused before any planning
    r = run("plan", EXAMPLE, "-o", tmp_path, "--force")
    assert r.returncode == 2 and "found a directory" in r.stderr and tmp_path.is_dir()
    r = run("check", tmp_path)
    assert r.returncode == 2 and "found a directory" in r.stderr and "Traceback" not in r.stderr


def test_conf_prints_row_and_verdict(capsys):
    assert main(["conf", str(EXAMPLE), "--controls", "0.2 0.5 0.25", "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert d["collision_free"] is True and len(d["conf"]) == 7
    assert d["conf"][0] == pytest.approx(0.8) and d["conf"][1] == pytest.approx(1.0)
    # the bar across the doorway wall
    assert main(["conf", str(EXAMPLE), "--controls", "0.5 0.5 0.25", "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert d["collision_free"] is False
    assert any(c["other"] == "two_rooms" for c in d["contacts"])


def test_conf_controls_file(tmp_path, capsys):
    f = tmp_path / "c.txt"
    f.write_text("0.2 0.5 0.25\n# a comment\n0.5 0.5 0.25\n")
    assert main(["conf", str(EXAMPLE), "--controls-file", str(f), "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert [x["collision_free"] for x in d] == [True, False]
    assert main(["conf", str(EXAMPLE), "--controls-file", str(f)]) == 0
    lines = capsys.readouterr().out.strip().splitlines()
    assert len(lines) == 2 and lines[0].endswith("collision-free") and "in collision" in lines[1]


def test_conf_control_file_is_found_from_the_current_directory(tmp_path):
    """--control-file is looked up on the problem's search path, then as typed (here relative to the
    working directory); a missing one is named, not the problem's <Controls>."""
    cntr = tmp_path / "x_only.cntr"
    cntr.write_text((ROOT / "controls" / "bar_planar.cntr").read_text().replace(
        '<Control name="yaw"', '<Control name="x"'))
    r = subprocess.run([sys.executable, "-m", "kauthpy.cli.main", "conf", str(EXAMPLE), "--controls",
                        "0.2 0.5 0.25", "--control-file", "x_only.cntr"], capture_output=True, text=True,
                       timeout=300, cwd=tmp_path)
    assert r.returncode == 0, r.stderr
    assert "<Control name='x'> repeats the name of the control at line 12" in r.stderr
    missing = run("conf", EXAMPLE, "--controls", "0.2 0.5 0.25", "--control-file", tmp_path / "none.cntr")
    assert missing.returncode == 2 and "Traceback" not in missing.stderr
    assert f"{tmp_path / 'none.cntr'}: robot control file not found (searched: " in missing.stderr
    assert "the current directory)" in missing.stderr
    assert "<Controls>" not in missing.stderr


def test_plan_and_conf_never_overwrite_a_file_the_problem_reads(tmp_path):
    """-o and --picture, even with --force, are refused when they name the problem's control file or
    robot URDF; the file stays as it was."""
    import shutil

    scene = tmp_path / "scene"
    shutil.copytree(EXAMPLE.parent / "models", scene / "models")
    shutil.copy(ROOT / "controls" / "bar_planar.cntr", scene / "bar_planar.cntr")
    problem = scene / "doorway.xml"
    problem.write_text(EXAMPLE.read_text().replace("../controls/bar_planar.cntr", "bar_planar.cntr"))
    # a --picture is a .png, which no problem reads: the name is refused for that before anything else
    reads, png = "is a file the problem reads", "pictures are written as PNG"
    for argv, target, says in ((["plan", problem, "--seed", 3, "-o"], scene / "bar_planar.cntr", reads),
                               (["plan", problem, "--seed", 3, "--picture"], scene / "models/robots/bar.urdf", png),
                               (["conf", problem, "--controls", "0.2 0.5 0.25", "--picture"], scene / "bar_planar.cntr",
                                png)):
        before = target.read_bytes()
        r = run(*argv, target, "--force")
        assert r.returncode == 2 and says in r.stderr, r.stderr
        assert target.read_bytes() == before


@pytest.mark.parametrize("vector, words", [
    ("0.2 0.5", "expected 3 values"),
    ("0.2 0.5 1.5", "outside [0, 1]"),
    ("0.2 nan 0.5", "finite"),
    ("0.2 abc 0.5", "abc"),
])
def test_conf_bad_vectors(vector, words):
    r = run("conf", EXAMPLE, "--controls", vector)
    assert r.returncode == 2 and words in r.stderr and "Traceback" not in r.stderr


def test_check_ok_and_colliding_query(tmp_path):
    r = run("check", EXAMPLE)
    assert r.returncode == 0 and r.stdout.strip().endswith("ok")
    bad = tmp_path / "bad.xml"
    text = EXAMPLE.read_text().replace("<Goal>0.8 0.5 0.25</Goal>", "<Goal>0.5 0.5 0.25</Goal>")
    bad.write_text(text)
    # keep the relative model and control paths working from tmp_path
    bad.write_text(text.replace('robot="models/', f'robot="{EXAMPLE.parent}/models/')
                   .replace('obstacle="models/', f'obstacle="{EXAMPLE.parent}/models/')
                   .replace('robot="../controls/', f'robot="{ROOT}/controls/'))
    for cmd in ("check", "plan"):
        r = run(cmd, bad, "-o", tmp_path / "never.xml") if cmd == "plan" else run(cmd, bad)
        assert r.returncode == 2, (cmd, r.stdout, r.stderr)
        assert "goal is in collision" in r.stderr and "two_rooms" in r.stderr
    assert not (tmp_path / "never.xml").exists()


def test_check_and_plan_same_message_on_bad_input(tmp_path):
    bad = tmp_path / "broken.xml"
    bad.write_text("<Problem><Robot robot='x.urdf'/>")
    a, b = run("check", bad), run("plan", bad)
    assert a.returncode == b.returncode == 2
    assert a.stderr == b.stderr and "malformed XML" in a.stderr


@needs_corpus
def test_missing_upstream_files_are_named():
    r = run("check", DEMOS / "chess" / "OMPL_RRTconnect_chess_ur3_gripper_1_bare.xml")
    assert r.returncode == 2 and "obstacles/chess/flat_support.urdf" in r.stderr
    r = run("plan", DEMOS / "MADAR" / "madar_chess.xml")
    assert r.returncode == 2 and "robots/MADAR/madar_arm_right.urdf" in r.stderr


@needs_corpus
def test_unsupported_planner_is_refused_with_alternatives():
    r = run("plan", DEMOS / "Cube-sPassage_R2" / "OMPL_pRRT_bigcube-s-passage_R2.xml")
    assert r.returncode == 2 and "omplpRRT" in r.stderr and "omplRRTConnect" in r.stderr


def test_a_reader_that_goes_away_ends_the_run_quietly(tmp_path):
    """`kauthpy plan ... --json | head -c 1`: a closed pipe is no internal error (exit 141, as a shell's)."""
    proc = subprocess.Popen([sys.executable, "-m", "kauthpy.cli.main", "plan", str(EXAMPLE), "--seed", "3",
                             "-o", str(tmp_path / "p.xml"), "--json"],
                            stdout=subprocess.PIPE, stderr=subprocess.PIPE, cwd=ROOT)
    proc.stdout.close()                       # gone before kauthpy prints anything
    err = proc.stderr.read().decode()
    assert proc.wait(timeout=120) == 141, err
    assert "internal error" not in err and "Traceback" not in err


@pytest.mark.parametrize("value, words", [("-1", "parameter 'Range' = '-1' is not valid"),
                                          ("1e-300", "Range 1e-300 is too small for this space")])
def test_check_and_plan_place_a_bad_file_parameter_at_its_line(tmp_path, value, words):
    bad = tmp_path / "bad.xml"
    text = EXAMPLE.read_text().replace('<Parameter name="Range">0.1</Parameter>',
                                       f'<Parameter name="Range">{value}</Parameter>')
    bad.write_text(text.replace('"models/', f'"{EXAMPLE.parent}/models/')
                   .replace("../controls/", f"{ROOT}/controls/"))
    line = text[:text.index('<Parameter name="Range">')].count("\n") + 1
    for command in ("check", "plan"):
        r = run(command, bad)
        assert r.returncode == 2 and f"{bad}:{line} <Parameter>: " in r.stderr and words in r.stderr, r.stderr
    r = run("plan", EXAMPLE, "--param", f"Range={value}")          # the user's override: not the file's fault
    assert r.returncode == 2 and words in r.stderr and str(EXAMPLE) not in r.stderr


def test_devices_are_named_as_devices_and_a_bom_is_read(tmp_path):
    r = run("validate", "/dev/null", "--problem", EXAMPLE)
    assert r.returncode == 2 and "/dev/null: task file expected, found a device" in r.stderr
    r = run("conf", EXAMPLE, "--controls-file", "/dev/zero")
    assert r.returncode == 2 and "found a device" in r.stderr
    f = tmp_path / "c.txt"
    f.write_bytes(b"\xef\xbb\xbf0.2 0.5 0.25\n")
    r = run("conf", EXAMPLE, "--controls-file", f)
    assert r.returncode == 0 and "collision-free" in r.stdout


@pytest.mark.parametrize("args, words", [
    (["--param", "Range=1_0"], "parameter 'Range' = '1_0' is not valid"),
    (["--time", "1_0"], "argument --time: expected a number, found '1_0'"),
    (["--seed", "\uff17"], "argument --seed: expected a non-negative integer"),
    (["--time", "\u0661"], "argument --time: expected a number"),
])
def test_option_numbers_are_ascii_decimals_as_in_files(args, words):
    r = run("plan", EXAMPLE, *args)
    assert r.returncode == 2 and words in r.stderr, r.stderr


def test_an_os_error_is_one_line_naming_the_file(monkeypatch, capsys):
    import errno

    from kauthpy.cli.commands import check

    def full(args):
        raise OSError(errno.ENOSPC, "No space left on device", "/results/out.xml")
    monkeypatch.setattr(check, "run", full)
    assert main(["check", "anything.xml"]) == 2
    err = capsys.readouterr().err
    assert err == "error: /results/out.xml: No space left on device\n"


def test_an_output_named_like_a_folder_or_a_dangling_link_is_refused_before_planning(tmp_path, capsys):
    assert main(["plan", str(EXAMPLE), "-o", str(tmp_path / "newdir") + "/", "--seed", "1"]) == 2
    assert "found a folder name (ending in '/')" in capsys.readouterr().err
    assert not (tmp_path / "newdir").exists()
    link = tmp_path / "out.xml"
    link.symlink_to(tmp_path / "missing" / "x.xml")
    assert main(["plan", str(EXAMPLE), "-o", str(link), "--seed", "1"]) == 2
    assert "a symbolic link to" in capsys.readouterr().err
    assert main(["plan", str(EXAMPLE), "-o", str(link), "--seed", "1", "--force"]) == 2
    assert "does not exist" in capsys.readouterr().err
    link.unlink()
    link.symlink_to(tmp_path / "target.xml")
    assert main(["plan", str(EXAMPLE), "-o", str(link), "--seed", "1", "--force"]) == 0
    assert link.is_symlink() and read_taskfile(tmp_path / "target.xml").segments


@pytest.mark.parametrize("links, ok", [(128, True), (129, False)])
def test_a_robot_past_pybullets_link_limit_is_named_with_the_limit(tmp_path, capsys, links, ok):
    box = '<visual><geometry><box size="0.001 0.001 0.001"/></geometry></visual>'
    rows = ['<?xml version="1.0"?>', '<robot name="arm">', f'<link name="l0">{box}</link>']
    for k in range(1, links):
        rows.append(f'<link name="l{k}">{box}</link><joint name="j{k}" type="revolute"><parent link="l{k - 1}"/>'
                    f'<child link="l{k}"/><origin xyz="0 0 0.01"/><axis xyz="0 0 1"/>'
                    '<limit lower="-1" upper="1"/></joint>')
    (tmp_path / "arm.urdf").write_text("\n".join(rows + ["</robot>"]))
    (tmp_path / "arm.cntr").write_text('<?xml version="1.0"?><ControlSet><Control name="c1" eigValue="1.0">'
                                       '<DOF name="arm/l1" value="1.0"/></Control></ControlSet>')
    (tmp_path / "p.xml").write_text(
        '<?xml version="1.0"?><Problem name="chain"><Robot robot="arm.urdf" scale="1.0">'
        '<Home X="0" Y="0" Z="0" WX="0" WY="0" WZ="1" TH="0"/></Robot><Controls robot="arm.cntr"/>'
        '<Planner><Parameters><Name>omplRRTConnect</Name></Parameters><Queries><Query><Init>0.5</Init>'
        '<Goal>0.6</Goal></Query></Queries></Planner></Problem>')
    code = main(["check", str(tmp_path / "p.xml")])
    err = capsys.readouterr().err
    assert (code == 0) if ok else (code == 2 and f"robot 'arm' has {links} links" in err and "at most 128" in err), err


def test_check_plans_a_benchmark_file_of_two_experiments_and_checks_its_problems(tmp_path, capsys):
    bench = tmp_path / "two.xml"
    bench.write_text(f"""<?xml version="1.0"?>
<Benchmark Name="a"><Problem File="{EXAMPLE}" PlannerAlias="RRTC"><Sweep Parameter="Range" Values="0.1 0.2"/>
</Problem><Parameter Name="runCount" Value="3"/></Benchmark>
<Benchmark Name="b"><Problem File="{EXAMPLE}" PlannerAlias="RRTC"/><Parameter Name="maxTime" Value="2"/></Benchmark>
""")
    assert main(["check", str(bench)]) == 0
    out = capsys.readouterr().out
    assert "experiment 'a': 2 planner configuration(s) x 3 run(s)" in out and "experiment 'b': 1 planner" in out
    assert "bar_doorway.xml: query goal: collision-free" in out and out.rstrip().endswith("ok")
    assert not list(tmp_path.glob("*.db"))                      # planned, nothing run or written
    bench.write_text(bench.read_text().replace('Values="0.1 0.2"', 'Values="0.1 -2"'))
    assert main(["check", str(bench)]) == 2
    assert "'Range' = '-2' is not valid" in capsys.readouterr().err


def test_check_reads_a_task_file_and_points_to_validate(tmp_path, capsys):
    out = tmp_path / "path.xml"
    assert main(["plan", str(EXAMPLE), "-o", str(out), "--seed", "1"]) == 0
    capsys.readouterr()
    assert main(["check", str(out)]) == 0
    text = capsys.readouterr().out
    assert "task file: 1 Transit;" in text and "kauthpy validate" in text
    out.write_text(out.read_text().replace("<Conf>", "<Conf>x ", 1))
    assert main(["check", str(out)]) == 2
    assert "expected a number" in capsys.readouterr().err


def test_benchmark_report_of_a_file_says_it_is_no_folder(tmp_path, capsys):
    f = tmp_path / "results"
    f.write_text("not a folder")
    assert main(["benchmark", "report", str(f)]) == 2
    assert "a results folder expected, found a file" in capsys.readouterr().err


@pytest.mark.parametrize("argv", [["check", "{missing}"], ["plan", "{example}", "--param", "Range=abc"],
                                  ["conf", "{example}", "--controls", "0.5 0.5"],
                                  ["validate", "{missing}", "--problem", "{example}"]])
def test_json_commands_print_one_json_object_even_when_they_fail(tmp_path, capsys, argv):
    argv = [a.format(missing=tmp_path / "none.xml", example=EXAMPLE) for a in argv] + ["--json"]
    code = main(argv)
    out, err = capsys.readouterr()
    data = json.loads(out)                               # exactly one object, nothing else on stdout
    assert code == 2 and data["ok"] is False and data["exit_code"] == 2
    assert data["error"] in err and err.startswith("error: ")


def test_check_json_of_a_failing_problem_is_its_report_alone(tmp_path, capsys):
    text = (EXAMPLE.read_text().replace('"models/', f'"{EXAMPLE.parent}/models/')
            .replace('"../controls/', f'"{EXAMPLE.parent.parent}/controls/'))
    start = text.index("<Goal>") + len("<Goal>")
    bad = tmp_path / "p.xml"
    bad.write_text(text[:start] + "0.5 0.5 0.25" + text[text.index("</Goal>"):])   # the bar in the wall
    assert main(["check", str(bad), "--json"]) == 2
    data = json.loads(capsys.readouterr().out)
    assert data["ok"] is False and "exit_code" not in data and any("goal" in e for e in data["errors"])


def test_benchmark_report_refuses_options_it_would_ignore(tmp_path, capsys):
    assert main(["benchmark", "report", str(tmp_path), "-o", str(tmp_path / "elsewhere"), "--seed", "3"]) == 2
    assert "-o, --seed: not options of 'benchmark report DIR'" in capsys.readouterr().err
    assert not (tmp_path / "elsewhere").exists()


@pytest.mark.parametrize("command", ["check", "solve"])
def test_a_missing_actions_folder_is_refused_before_any_work(tmp_path, capsys, command):
    with pytest.raises(SystemExit) as info:
        main([command, str(ROOT / "tampconfigs" / "bartender.xml"), "--actions", str(tmp_path / "none")])
    assert info.value.code == 2 and "argument --actions: not a directory" in capsys.readouterr().err


def test_plan_json_reports_the_time_limit_it_had_and_no_verdict_without_a_path(capsys):
    main(["plan", str(EXAMPLE), "--seed", "3", "--time", "0.000001", "--json"])
    d = json.loads(capsys.readouterr().out)
    assert d["params"]["_Max Planning Time"] == 1e-6 and d["solved"] is False and d["validated"] is None
    assert main(["plan", str(EXAMPLE), "--seed", "3", "--time", "2", "--param", "_Max Planning Time=3", "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert d["params"]["_Max Planning Time"] == 2.0 and d["validated"] is True


@pytest.mark.parametrize("command", [["plan", "{p}", "--seed", "1"], ["conf", "{p}", "--controls", "0.2 0.5 0.25"]])
def test_a_picture_not_named_png_is_refused_before_any_work(tmp_path, capsys, command):
    argv = [a.format(p=EXAMPLE) for a in command] + ["--picture", str(tmp_path / "scene.jpg")]
    assert main(argv) == 2
    assert "written as PNG" in capsys.readouterr().err and not list(tmp_path.iterdir())


def test_a_param_given_twice_warns_and_the_last_counts(capsys):
    assert main(["plan", str(EXAMPLE), "--seed", "1", "--param", "Range=0.5", "--param", "Range=0.2", "--json"]) == 0
    out, err = capsys.readouterr()
    assert "warning: --param Range is given twice (Range=0.5, then 0.2); the last counts" in err
    assert json.loads(out)["params"]["Range"] == 0.2


@pytest.mark.parametrize("closed, argv, code", [
    (">&-", ["plan", "{p}", "-o", "{o}", "--seed", "1"], 0),
    (">&-", ["solve", "{cfg}", "-o", "{o}", "--seed", "7", "--planner", "kauthpy-gbfs"], 0),
    ("2>&-", ["plan", "{missing}"], 2),
])
def test_a_closed_stdout_or_stderr_is_no_internal_error(tmp_path, closed, argv, code):
    import shlex

    argv = [a.format(p=EXAMPLE, o=tmp_path / "out.xml", cfg=ROOT / "tampconfigs" / "bartender.xml",
                     missing=tmp_path / "none.xml") for a in argv]
    line = " ".join(shlex.quote(a) for a in [sys.executable, "-m", "kauthpy.cli.main", *argv]) + " " + closed
    r = subprocess.run(line, shell=True, capture_output=True, text=True, timeout=300, cwd=ROOT)
    assert r.returncode == code and "internal error" not in r.stderr, r.stderr
    assert (tmp_path / "out.xml").exists() == (code == 0)


def _relocated(tmp_path, text: str):
    """A variant of the example problem in tmp_path whose model and control paths still resolve."""
    bad = tmp_path / "variant.xml"
    bad.write_text(text.replace('"models/', f'"{EXAMPLE.parent}/models/').replace("../controls/", f"{ROOT}/controls/"))
    return bad


@pytest.mark.parametrize("extra", [[], ["--param", "Range=0.2"]])
def test_an_unsupported_planner_in_the_file_is_placed_at_its_name_by_plan_as_by_check(tmp_path, extra):
    text = EXAMPLE.read_text().replace("<Name>omplRRTConnect</Name>", "<Name>omplpRRT</Name>")
    bad = _relocated(tmp_path, text)
    line = text[:text.index("<Name>")].count("\n") + 1
    for command in (["check", bad], ["plan", bad, *extra]):
        r = run(*command)
        assert r.returncode == 2 and f"{bad}:{line} <Name>: planner 'omplpRRT' is not supported" in r.stderr, r.stderr
    r = run("plan", EXAMPLE, "--planner", "omplFoo")           # the user's choice: not the file's fault
    assert r.returncode == 2 and "'omplFoo' is unknown" in r.stderr and str(EXAMPLE) not in r.stderr


def test_a_usage_error_with_json_still_prints_the_json_error_object():
    r = run("plan", EXAMPLE, "--time", "abc", "--json")
    assert r.returncode == 2 and "expected a number, found 'abc'" in r.stderr
    d = json.loads(r.stdout)
    assert d["ok"] is False and d["exit_code"] == 2 and "--time: expected a number" in d["error"]
    r = run("plan", EXAMPLE, "--time", "abc")
    assert r.returncode == 2 and r.stdout == ""


def test_a_full_stdout_is_named(tmp_path):
    line = f"{sys.executable} -m kauthpy.cli.main conf {EXAMPLE} --controls '0.2 0.5 0.25' > /dev/full"
    r = subprocess.run(line, shell=True, capture_output=True, text=True, timeout=300, cwd=ROOT)
    assert r.returncode == 2 and r.stderr.strip() == "error: standard output: No space left on device", r.stderr


def test_another_planner_keeps_the_files_parameters_it_has(capsys):
    assert main(["plan", str(EXAMPLE), "--seed", "3", "--planner", "omplRRT", "--json"]) == 0
    d = json.loads(capsys.readouterr().out)
    assert d["params"]["_Max Planning Time"] == 5.0 and d["params"]["Range"] == 0.1
    main(["plan", str(EXAMPLE), "--seed", "3", "--planner", "omplPRM", "--json"])
    out, err = capsys.readouterr()
    assert "warning: omplPRM has no Range: the file's value for omplRRTConnect is not used" in err
    assert json.loads(out)["params"]["_Max Planning Time"] == 5.0          # the file's; omplPRM's default is 10


def test_check_warns_about_a_visual_mesh_that_does_not_parse(tmp_path, capsys, monkeypatch):
    """Kautham would refuse the problem; kauthpy plans with the collision geometry and says so.  A
    visual mesh that parsed once is not parsed again (its verdict is in the cache)."""
    from kauthpy.geometry import meshes

    monkeypatch.setenv("KAUTHPY_CACHE", str(tmp_path / "cache"))
    rooms = (EXAMPLE.parent / "models" / "obstacles" / "two_rooms.urdf").read_text()
    (tmp_path / "look.stl").write_bytes(b"solid t\nfacet normal 0 0 1\n outer loop\n  vertex 0 0 0\n")   # cut short
    (tmp_path / "good.stl").write_bytes(b"solid t\nfacet normal 0 0 1\n outer loop\n  vertex 0 0 0\n  vertex 1 0 0\n"
                                        b"  vertex 0 1 0\n endloop\nendfacet\nendsolid t\n")
    looks = '<visual><geometry><mesh filename="look.stl"/></geometry></visual>' \
            '<visual><geometry><mesh filename="good.stl"/></geometry></visual>'
    (tmp_path / "rooms.urdf").write_text(rooms.replace('<link name="base">', f'<link name="base">{looks}', 1))
    text = EXAMPLE.read_text().replace('obstacle="models/obstacles/two_rooms.urdf"', f'obstacle="{tmp_path}/rooms.urdf"')
    problem = _relocated(tmp_path, text)
    assert main(["check", str(problem)]) == 0
    out = capsys.readouterr().out
    assert "link 'base': its visual mesh does not parse (Kautham would not load the problem" in out
    assert "look.stl" in out and "good.stl" not in out
    meshes.clear_cache()
    parsed = []
    monkeypatch.setattr(meshes, "_read_parts", lambda path, convention: parsed.append(path.name) or ())
    main(["check", str(problem)])
    assert parsed == ["look.stl"]                 # the good one's verdict came from the cache
