"""Every schema the code loads lies inside the package and is shipped as its package data; the
generated netlist schemas are built into the package from the repository's ``schemas/``.

A wheel holds only the package folder, so a schema read from the repository root would be
missing after ``pip install``. The SSP schemas include one another; the set checked here is
followed from the two entry points the validator imports, not listed by hand.
"""

import glob
import subprocess
import sys
import tomllib
from importlib import resources
from pathlib import Path

from lxml import etree

import sra_aug
from sra_aug.netlist import schema as netlist_schema
from sra_aug.netlist.ssp import schema as ssp_schema
from sra_aug.netlist.ssp.mapping import VERSIONS

ROOT = Path(__file__).resolve().parents[1]
PACKAGE = Path(sra_aug.__file__).resolve().parent
XS = "{http://www.w3.org/2001/XMLSchema}"
SSP_ENTRY_POINTS = ("SystemStructureDescription.xsd", "SystemStructureParameterValues.xsd")


def _referenced_xsds(start: Path) -> set[Path]:
    """``start`` and every schema it includes or imports, transitively, as resolved paths."""
    seen: set[Path] = set()
    todo = [start.resolve()]
    while todo:
        path = todo.pop()
        if path in seen:
            continue
        seen.add(path)
        tree = etree.parse(str(path))
        for ref in tree.iter(f"{XS}include", f"{XS}import"):
            location = ref.get("schemaLocation")
            if location:
                todo.append((path.parent / location).resolve())
    return seen


def _loaded_files() -> set[Path]:
    """Each SSP version's schema closure and the SSP licence (the validator's files)."""
    files = set()
    for version in VERSIONS:
        for entry in SSP_ENTRY_POINTS:
            files |= _referenced_xsds(ssp_schema.SCHEMA_DIR / version / entry)
    files.add(ssp_schema.SCHEMA_DIR / "LICENSE.txt")
    return {f.resolve() for f in files}


def test_schema_folders_are_the_packages_own():
    assert netlist_schema.SCHEMA_DIR.resolve() == Path(str(resources.files("sra_aug") / "schemas")).resolve()
    assert netlist_schema.SCHEMA_DIR.resolve().is_relative_to(PACKAGE)
    assert ssp_schema.SCHEMA_DIR == netlist_schema.SCHEMA_DIR / "ssp"
    assert netlist_schema.SOURCE_DIR == ROOT / "schemas"


def test_every_loaded_schema_file_is_inside_the_package():
    files = _loaded_files()
    # per SSP version Description, ParameterValues and the Common both import + licence
    assert len(files) == 3 * len(VERSIONS) + 1
    traversable = resources.files("sra_aug")
    for f in files:
        relative = f.relative_to(PACKAGE)
        assert traversable.joinpath(*relative.parts).is_file(), relative


def test_every_loaded_schema_file_is_package_data():
    """Match pyproject's package-data globs the way setuptools expands them (recursive glob)."""
    config = tomllib.loads((ROOT / "pyproject.toml").read_text())
    patterns = config["tool"]["setuptools"]["package-data"]["sra_aug"]
    shipped = {(PACKAGE / p).resolve() for pat in patterns for p in glob.glob(pat, root_dir=PACKAGE, recursive=True)}
    missing = sorted(str(f.relative_to(PACKAGE)) for f in _loaded_files() - shipped)
    assert not missing, f"not shipped in a wheel: {missing}"


def test_a_build_puts_the_generated_schemas_into_the_package_as_they_are(tmp_path):
    """setup.py's build step (what a wheel is made of) copies schemas/ into sra_aug/schemas/;
    the built XSD validates what sra writes, beside the SSP schemas shipped as package data."""
    from sra_aug.netlist.io import dumps, load

    built = tmp_path / "lib"
    subprocess.run([sys.executable, "setup.py", "-q", "build_py", "--build-lib", str(built)], cwd=ROOT, check=True,
                   capture_output=True)
    schemas = built / "sra_aug" / "schemas"
    for name in netlist_schema.GENERATED:
        assert (schemas / name).read_bytes() == (netlist_schema.SOURCE_DIR / name).read_bytes(), name
    assert sorted(p.name for p in netlist_schema.SOURCE_DIR.iterdir()) == sorted(netlist_schema.GENERATED)
    xsd = etree.XMLSchema(etree.parse(str(schemas / "netlist.xsd")))
    assert xsd.validate(etree.fromstring(dumps(load(ROOT / "examples" / "models" / "rc_lowpass.yaml"), "xml").encode()))
    assert (schemas / "ssp" / "LICENSE.txt").is_file()
