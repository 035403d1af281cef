"""Nominal components by domain, named after the Modelica Standard Library."""

from sra_aug.library.components import electrical  # noqa: F401  (registers types)
from sra_aug.library.components import electrical_ideal  # noqa: F401
from sra_aug.library.components import translational  # noqa: F401
from sra_aug.library.components import rotational  # noqa: F401
from sra_aug.library.components import hydraulic  # noqa: F401
from sra_aug.library.components import thermal  # noqa: F401
from sra_aug.library.components import signal  # noqa: F401
from sra_aug.library.components import logical  # noqa: F401
from sra_aug.library.components import controllers  # noqa: F401
from sra_aug.library.components import tables  # noqa: F401
