"""The build step of the package (everything else is in pyproject.toml).

The netlist schemas are generated into the repository's top-level ``schemas/`` folder, their one
source of truth (``python -m sra_aug.netlist.schema``); building copies them into the package
(``sra_aug/schemas/``), so a wheel ships them beside the SSP schemas (docs/decisions.md).
"""

import shutil
from pathlib import Path

from setuptools import setup
from setuptools.command.build_py import build_py

class BuildWithSchemas(build_py):
    """build_py, then every file of ``schemas/`` copied into the built package's ``schemas/``."""

    def run(self):
        super().run()
        source = Path(__file__).resolve().parent / "schemas"
        target = Path(self.build_lib) / "sra_aug" / "schemas"
        target.mkdir(parents=True, exist_ok=True)
        for path in sorted(source.iterdir()):
            if path.is_file():
                shutil.copyfile(path, target / path.name)


setup(cmdclass={"build_py": BuildWithSchemas})
