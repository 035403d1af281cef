"""Modelica source as a model format: the writer (``writer.py``) turns a netlist into Modelica,
with the MSL class map (``msl_map.py``) naming the MSL classes that the library's types are."""
