"""Nominal components by domain, named after the Modelica Standard Library."""

from sra_aug.library.components import electrical  # noqa: F401  (registers types)
