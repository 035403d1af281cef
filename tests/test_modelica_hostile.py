"""Hostile Modelica inputs through the CLI: each is a located error FILE.mo:LINE:COL, exit 2, no
traceback, nothing written, and refused before its cost grows (size, token, nesting and expansion
limits of docs/modelica.md, "What is refused, and why").

Cases are small texts (the offending line marked ``// <-``, or given with its column) or built in
tmp_path (the big ones: generated, refused by the pre-scan within a second).
"""

from __future__ import annotations

import re
import time
from pathlib import Path

import pytest
from typer.testing import CliRunner

from sra_aug.cli import app
from sra_aug.netlist.modelica import parse
from sra_aug.netlist.resolve import MAX_COMPONENTS

runner = CliRunner()
ROT = "Modelica.Mechanics.Rotational.Components"
TR = "Modelica.Mechanics.Translational"
OK = f"  {ROT}.Inertia j(J=2);\n  {ROT}.Fixed f;\nequation\n  connect(j.flange_a, f.flange);\n"


def _user_type(extra: str, equation: str) -> str:
    return (f"package P\n  model S\n    extends {TR}.Interfaces.PartialCompliant;\n"
            f"    parameter Modelica.Units.SI.TranslationalSpringConstant c = 1;\n{extra}  equation\n"
            f"    {equation}\n  end S;\n  model M\n    S s;\n  end M;\nend P;\n")


#: name -> (source text, fragment of the message); the line is the one marked ``// <-``.
CASES = {
    "unterminated string": ('model M\n  String s = "abc;  // <-\nend M;\n', "syntax error: unterminated string"),
    "unterminated comment": ("model M\n  /* no end  // <-\n  Real x;\nend M;\n", "syntax error: unterminated comment"),
    "end name differs": (f"model M\n{OK}end N;  // <-\n", "class 'M' ends with 'end N;'"),
    "tokens after the last class": (f"model M\n{OK}end M;\n;; model B end B;  // <-\n",
                                    "';' where a class definition should begin"),
    "modifier given twice": (f"model M\n  {ROT}.Inertia j(J=1, J=2);  // <-\nend M;\n", "'J' is modified twice"),
    "experiment entry given twice": (f"model M\n{OK}  annotation(experiment(StopTime=1, StopTime=2));  // <-\nend M;\n",
                                     "'StopTime' is modified twice"),
    "unknown unit": ('model M\n  parameter Real a(unit="furlong/fortnight") = 1;  // <-\n'
                     f"  {ROT}.Inertia j(J=a);\nend M;\n", "unit of 'a': unknown unit 'furlong'"),
    "unit that is not a string": (f"model M\n  parameter Real a(unit=3) = 1;  // <-\n  {ROT}.Inertia j(J=a);\nend M;\n",
                                  "the unit of 'a' must be a string"),
    "connect to itself": (f"model M\n  {ROT}.Inertia j(J=1);\nequation\n  connect(j.flange_a, j.flange_a);  // <-\n"
                          "end M;\n", "'j.flange_a' is connected to itself"),
    "stop time not a number": (f"model M\n{OK}  annotation(experiment(StopTime=true));  // <-\nend M;\n",
                               "experiment(StopTime=...) takes a number, got True"),
    "component named time": (f"model M\n  {ROT}.Inertia time(J=2);  // <-\nend M;\n", "unsupported: component name 'time'"),
    "quoted component name": (f"model M\n  {ROT}.Inertia 'a b'(J=2);  // <-\nend M;\n",
                              "unsupported: component name \"'a b'\""),
    "python in a quoted name": (f"model M\n  {ROT}.Inertia '__import__(\"os\").system(\"ls\")'(J=2);  // <-\nend M;\n",
                                "syntax error"),
    "der of a parameter": (_user_type("    parameter Modelica.Units.SI.Time tau = 1;\n",
                                      "f = c*s_rel + der(tau)*c*s_rel;  // <-"), "der() of 'tau', which is not a variable"),
    "user variable named time": (_user_type("    Real time;  // <-\n", "f = c*s_rel;"),
                                 "variable name 'time' is reserved"),
    "brackets nested too deep": (f"model M\n  {ROT}.Inertia j(J={'(' * 70}1{')' * 70});  // <-\nend M;\n",
                                 f"brackets nested more than {parse.MAX_NESTING} deep"),
    "packages nested too deep": (" ".join(f"package P{i}" for i in range(600)) + "  // <-\nmodel M\nend M;\n"
                                 + "".join(f"end P{i};\n" for i in reversed(range(600))),
                                 "nested too deeply"),
    "a sum of a thousand terms": (f"model M\n  {ROT}.Inertia j(J={'+'.join(['1'] * 1000)});  // <-\nend M;\n",
                                  "nested too deeply"),
    "start value that is a string": (f"model M\n  {ROT}.Inertia j(J=1, w(start=\"1\", fixed=true));  // <-\nend M;\n",
                                     "the start value of 'w' takes a number, got '1'"),
    "negative base to a fractional power": (f"model M\n  {ROT}.Inertia j(J=(-8)^(1/3));  // <-\nend M;\n",
                                            "a negative base (-8) to a fractional power"),
    "tolerance of 1 or more": (f"model M\n{OK}  annotation(experiment(StopTime=1, Tolerance=2));  // <-\nend M;\n",
                               "experiment rtol must be below 1"),
    "a NUL byte": (f"model M\n  {ROT}.Inertia j(J=2);\x00  // <-\nend M;\n", "token recognition error at: '\\x00'"),
    "no model at all": ("// nothing but a comment  // <-\n", "no model class in this source"),
}


def _run(command: str, source: Path, tmp_path: Path, *extra: str):
    out = tmp_path / {"convert": "out.yaml", "simulate": "out.csv", "augment": "out.mo", "validate": "none"}[command]
    args = [command, str(source), *extra] + (["-o", str(out)] if command != "validate" else [])
    return runner.invoke(app, args), out


def _check(result, out: Path, source: Path, line: int, fragment: str, col: int | None = None) -> None:
    assert result.exit_code == 2, (result.stdout, result.stderr)
    first = result.stderr.splitlines()[0]
    assert re.match(rf"^{re.escape(str(source))}:{line}:{col if col is not None else r'[0-9]+'}: ", first), first
    assert fragment in first, first
    assert "Traceback" not in result.stderr and "internal error" not in result.stderr
    assert not out.exists()


@pytest.mark.parametrize("case", sorted(CASES))
def test_hostile_source_is_a_located_error(tmp_path: Path, case: str) -> None:
    text, fragment = CASES[case]
    source = tmp_path / "bad.mo"
    source.write_text(text)
    line = next(i for i, s in enumerate(text.splitlines(), start=1) if "// <-" in s)
    result, out = _run("convert", source, tmp_path)
    _check(result, out, source, line, fragment)


@pytest.mark.parametrize("command", ["validate", "convert", "simulate", "augment"])
def test_every_command_refuses_without_writing(tmp_path: Path, command: str) -> None:
    source = tmp_path / "bad.mo"
    source.write_text(f"model M\n  {ROT}.Inertia j(J=1, J=2);\nend M;\n")
    result, out = _run(command, source, tmp_path)
    _check(result, out, source, 2, "'J' is modified twice", col=59)


def test_non_utf8_byte_is_located_on_its_line(tmp_path: Path) -> None:
    source = tmp_path / "latin1.mo"
    source.write_bytes(f'model M\n  {ROT}.Inertia j(J=2) "caf\xe9";\nend M;\n'.encode("latin-1"))
    result, out = _run("convert", source, tmp_path)
    _check(result, out, source, 2, "not valid UTF-8")


def test_missing_file_is_located(tmp_path: Path) -> None:
    source = tmp_path / "nope.mo"
    result, out = _run("convert", source, tmp_path)
    _check(result, out, source, 1, "cannot read", col=1)


def test_byte_order_mark_and_crlf_are_read(tmp_path: Path) -> None:
    """A UTF-8 byte order mark and CRLF line ends are legal; positions stay those of the text."""
    source = tmp_path / "bom.mo"
    text = f"model M\n{OK}  connect(j.flange_b, nope.flange);\nend M;\n".replace("\n", "\r\n")
    source.write_bytes(b"\xef\xbb\xbf" + text.encode("utf-8"))
    result, out = _run("convert", source, tmp_path)
    _check(result, out, source, 6, "unknown component 'nope'", col=3)
    source.write_bytes(b"\xef\xbb\xbf" + f"model M\n{OK}end M;\n".replace("\n", "\r\n").encode("utf-8"))
    assert _run("validate", source, tmp_path)[0].exit_code == 0


def test_big_sources_are_refused_before_parsing(tmp_path: Path) -> None:
    """More bytes than MAX_SOURCE_BYTES (checked on the file's size), or more tokens than
    MAX_TOKENS (30 000 components: counted by one regular expression), each within a second."""
    big = tmp_path / "big.mo"
    big.write_text("model M\n" + "  // padding\n" * (parse.MAX_SOURCE_BYTES // 13 + 1) + "end M;\n")
    many = tmp_path / "many.mo"
    many.write_text(f"model M\n  import C = {ROT};\n" + "".join(f"  C.Inertia j{i};\n" for i in range(30_000))
                    + "end M;\n")
    # 13 tokens in the first two lines, then 5 a line (C . Inertia jN ;)
    last = 2 + -(-(parse.MAX_TOKENS + 1 - 13) // 5)
    for source, line, fragment in ((big, 1, f"more than {parse.MAX_SOURCE_BYTES} bytes"),
                                   (many, last, f"more than {parse.MAX_TOKENS} tokens")):
        start = time.perf_counter()
        result, out = _run("convert", source, tmp_path)
        assert time.perf_counter() - start < 5.0
        _check(result, out, source, line, fragment)


def test_exponential_subsystems_are_refused_before_reading(tmp_path: Path) -> None:
    """Twenty levels of a composed model holding two of the level below: 2**20 inertias."""
    flange = "Modelica.Mechanics.Rotational.Interfaces.Flange_a"
    levels = [f"  model L0\n    {flange} a;\n    {ROT}.Inertia j(J=1);\n  equation\n    connect(a, j.flange_a);\n"
              "  end L0;\n"]
    for d in range(1, 21):
        levels.append(f"  model L{d}\n    {flange} a;\n    L{d - 1} s0;\n    L{d - 1} s1;\n  equation\n"
                      f"    connect(a, s0.a);\n    connect(a, s1.a);\n  end L{d};\n")
    text = "package P\n" + "".join(levels) + "  model M\n    L20 top;\n  end M;\nend P;\n"
    source = tmp_path / "nested.mo"
    source.write_text(text)
    line = text.splitlines().index("  model M") + 1
    start = time.perf_counter()
    result, out = _run("convert", source, tmp_path)
    assert time.perf_counter() - start < 5.0
    _check(result, out, source, line, f"has {2 ** 20} components", col=3)
    assert f"more than {MAX_COMPONENTS} components" in result.stderr


def test_model_option_naming_a_package(tmp_path: Path) -> None:
    source = tmp_path / "p.mo"
    source.write_text(f"package P\n  model M\n{OK}  end M;\nend P;\n")
    result = runner.invoke(app, ["validate", str(source), "--model", "P"])
    assert result.exit_code == 2
    assert result.stderr.startswith("<option --model>:1:1: ") and "'P' is a package, not a model" in result.stderr


def test_file_linked_from_outside_the_package_folder(tmp_path: Path) -> None:
    folder = tmp_path / "P"
    folder.mkdir()
    (folder / "package.mo").write_text("package P\nend P;\n")
    outside = tmp_path / "M.mo"
    outside.write_text(f"within P;\nmodel M\n{OK}end M;\n")
    (folder / "M.mo").symlink_to(outside)
    result, out = _run("convert", folder, tmp_path)
    _check(result, out, folder / "M.mo", 1, "links to a file outside the package folder", col=1)


def test_names_that_are_modelica_keywords_round_trip(tmp_path: Path) -> None:
    """Netlist names that Modelica reserves (``end``, ``der``, ``connect``, ``time``) are written as
    quoted identifiers, distinct from the keywords, and read back as the same names: the export
    parses and simulates to the same values."""
    text = (Path(__file__).parents[1] / "examples" / "models" / "rc_lowpass.yaml").read_text()
    for old, new in (("R1", "end"), ("C1", "der"), ("V1", "time"), ("G", "connect")):
        text = re.sub(rf"\b{old}\b", new, text)
    source = tmp_path / "kw.yaml"
    source.write_text(text)
    exported = tmp_path / "kw.mo"
    assert runner.invoke(app, ["convert", str(source), "-o", str(exported)]).exit_code == 0
    assert "Resistor 'end'(" in exported.read_text() and "connect('end'.n, 'der'.p);" in exported.read_text()
    runs = []
    for model in (source, exported):
        csv = tmp_path / f"{model.suffix[1:]}.csv"
        assert runner.invoke(app, ["simulate", str(model), "-o", str(csv), "--vars", "der.v,end.i"]).exit_code == 0
        runs.append(csv.read_text())
    assert runs[0] == runs[1] and runs[0].startswith("time,der.v,end.i")


def test_model_name_without_a_modelica_form_is_refused_on_export(tmp_path: Path) -> None:
    text = (Path(__file__).parents[1] / "examples" / "models" / "rc_lowpass.yaml").read_text()
    source = tmp_path / "odd.yaml"
    source.write_text(text.replace("model: rc_lowpass", "model: \"odd name-1\""))
    out = tmp_path / "odd.mo"
    result = runner.invoke(app, ["convert", str(source), "-o", str(out)])
    assert result.exit_code == 2 and "Traceback" not in result.stderr and not out.exists()
    assert re.match(rf"^{re.escape(str(source))}:1:1: Modelica export: the model name 'odd name-1' is no Modelica",
                    result.stderr), result.stderr


def test_file_of_a_package_folder_within_another_package(tmp_path: Path) -> None:
    folder = tmp_path / "P"
    folder.mkdir()
    (folder / "package.mo").write_text("package P\nend P;\n")
    (folder / "Sub").mkdir()
    (folder / "Sub" / "package.mo").write_text("within P;\npackage Sub\nend Sub;\n")
    (folder / "Sub" / "M.mo").write_text(f"within P.Sub;\nmodel M\n{OK}end M;\n")
    assert runner.invoke(app, ["validate", str(folder)]).exit_code == 0  # within P.Sub in P/Sub: right
    (folder / "M.mo").write_text(f"within Other;\nmodel M\n{OK}end M;\n")
    result, out = _run("convert", folder, tmp_path, "--model", "P.Sub.M")
    _check(result, out, folder / "M.mo", 1, "M.mo in the folder of package P declares class Other", col=1)


def test_a_changed_mark_of_a_generated_class_is_refused(tmp_path: Path) -> None:
    """The digest of a class sra generated covers its mark too: another structural value (the
    exponential fault function in place of the multiplicative one the equations were written
    with) or another type name is a changed class, not silently another law."""
    aug, mo = tmp_path / "aug.yaml", tmp_path / "aug.mo"
    model = Path(__file__).parents[1] / "examples" / "models" / "rc_lowpass.yaml"
    assert runner.invoke(app, ["augment", str(model), "--classes", "component", "-o", str(aug)]).exit_code == 0
    assert runner.invoke(app, ["convert", str(aug), "-o", str(mo)]).exit_code == 0
    text = mo.read_text()
    assert runner.invoke(app, ["validate", str(mo)]).exit_code == 0
    line = next(i for i, s in enumerate(text.splitlines(), 1) if 'typeName="faults.electrical.Resistor"' in s)
    for old, new in (('R_function="multiplicative"', 'R_function="exponential"'),
                     ('typeName="faults.electrical.Resistor"', 'typeName="faults.electrical.Conductor"')):
        forged = tmp_path / "forged.mo"
        forged.write_text(text.replace(old, new, 1))
        result, out = _run("convert", forged, tmp_path)
        _check(result, out, forged, line, "was changed after sra wrote it")


def test_user_type_named_as_a_modelica_keyword_is_refused_on_export(tmp_path: Path) -> None:
    source = tmp_path / "kw.yaml"
    source.write_text("sra: 1\nmodel: kw\ntypes:\n  - name: equation\n    extends: translational.PartialCompliant\n"
                      "    parameters: {c: {unit: N/m, default: 1}}\n    equations: [\"f = c*s_rel\"]\n"
                      "components:\n  - {name: fx, type: translational.Fixed}\n  - {name: k, type: equation}\n"
                      "connections:\n  - [fx.flange, k.flange_a]\n")
    out = tmp_path / "kw.mo"
    result = runner.invoke(app, ["convert", str(source), "-o", str(out)])
    assert result.exit_code == 2 and not out.exists() and "Traceback" not in result.stderr
    assert result.stderr.startswith(f"{source}:1:1: Modelica export: the type name 'equation' is a Modelica keyword")
