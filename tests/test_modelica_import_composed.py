"""Composed user models become subsystems: their instances' components appear as <sub>.<comp>,
their connectors as exposed ports, their parameter modifiers as inner overrides."""

from __future__ import annotations

from pathlib import Path

import numpy as np
import pytest

from sra_aug.errors import InputError
from sra_aug.netlist.io import dumps, load, loads, to_document
from sra_aug.scenario import run

SOURCE = """\
package Drives
  model Drive "inertia on a torsion spring"
    import SI = Modelica.Units.SI;
    parameter SI.Inertia J = 1;
    Modelica.Mechanics.Rotational.Interfaces.Flange_a flange_a;
    Modelica.Mechanics.Rotational.Components.Spring spring(c=100);
    Modelica.Mechanics.Rotational.Components.Inertia inertia(J=J, phi(fixed=true, start=0.1), w(fixed=true));
  equation
    connect(flange_a, spring.flange_a);
    connect(spring.flange_b, inertia.flange_a);
  end Drive;
  model Two
    Modelica.Mechanics.Rotational.Components.Fixed fixed;
    Drive d1;
    Drive d2(J=4);
  equation
    connect(fixed.flange, d1.flange_a);
    connect(fixed.flange, d2.flange_a);
    annotation(experiment(StopTime=1, Tolerance=1e-9));
  end Two;
end Drives;
"""


@pytest.fixture()
def source(tmp_path: Path) -> Path:
    path = tmp_path / "Drives.mo"
    path.write_text(SOURCE)
    return path


def test_composed_model_is_a_subsystem_with_its_parameters(source: Path) -> None:
    netlist = load(source)
    assert [s.model for s in netlist.subsystems] == ["Drives.Drive", "Drives.Drive"]
    assert netlist.subsystems[1].params == {"inertia.J": 4.0}  # d2(J=4) reaches inertia(J=J)
    assert netlist.subsystems[0].expose == {"flange_a": "spring.flange_a"}
    result = run(netlist, outputs=["d1.inertia.phi", "d2.inertia.phi"], interval=1e-3, atol=1e-12)
    for name, inertia in (("d1.inertia.phi", 1.0), ("d2.inertia.phi", 4.0)):
        closed = 0.1 * np.cos(np.sqrt(100.0 / inertia) * result.time)  # a free torsion oscillator
        assert np.max(np.abs(result[name] - closed)) <= 1e-4 * 0.2


def test_composed_model_survives_yaml_and_xml(source: Path, tmp_path: Path) -> None:
    netlist = load(source)
    text = dumps(netlist, "xml")
    assert 'model="Drives.Drive"' in text
    again = loads(text, "xml", str(tmp_path / "two.xml"))
    assert to_document(again) == to_document(netlist)


def test_unknown_modifier_of_a_subsystem_is_located(tmp_path: Path) -> None:
    path = tmp_path / "Bad.mo"
    path.write_text(SOURCE.replace("Drive d2(J=4);", "Drive d2(Jx=4);"))
    with pytest.raises(InputError, match="unknown modifier 'Jx'") as err:
        load(path)
    assert err.value.pos.line == 15


def test_package_folder_with_files_within_it(tmp_path: Path) -> None:
    """A package folder: package.mo (with the package's import) and one file per class."""
    pkg = tmp_path / "Drives"
    pkg.mkdir()
    (pkg / "package.mo").write_text("package Drives\n  import SI = Modelica.Units.SI;\nend Drives;\n")
    drive, two = SOURCE.split("  model Two")
    body = drive.split("package Drives\n", 1)[1].replace("    import SI = Modelica.Units.SI;\n", "")
    (pkg / "Drive.mo").write_text("within Drives;\n" + body)
    (pkg / "Two.mo").write_text("within Drives;\n  model Two" + two.replace("end Drives;\n", ""))
    netlist = load(pkg)  # Drives.Two: the only model no other model instantiates
    assert netlist.model == "Two" and netlist.subsystems[0].file == "."
    assert load(pkg, "Drive").model == "Drive"
    result = run(netlist, outputs=["d2.inertia.phi"], interval=1e-3, atol=1e-12)
    assert np.max(np.abs(result["d2.inertia.phi"] - 0.1 * np.cos(5.0 * result.time))) <= 2e-5


def test_msl_default_that_follows_another_parameter() -> None:
    """Blocks.Nonlinear.Limiter declares uMin = -uMax: given uMax alone, uMin follows."""
    text = ("model L\n  Modelica.Blocks.Sources.Sine s(amplitude=5);\n  Modelica.Blocks.Nonlinear.Limiter lim(uMax=2);\n"
            "equation\n  connect(s.y, lim.u);\nend L;\n")
    from sra_aug.netlist.modelica import loads as mo_loads

    assert mo_loads(text, "L.mo").component("lim").params == {"uMax": 2.0, "uMin": -2.0}
