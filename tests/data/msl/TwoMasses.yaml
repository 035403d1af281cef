sra: 1
model: TwoMasses
description: "Modelica.Thermal.HeatTransfer.Examples.TwoMasses (MSL 4.0.0, BSD-3, see LICENSE): two heat capacitors at 100 degC and 0 degC joined by a thermal conductor."
components:
  - {name: mass1, type: thermal.HeatCapacitor, params: {C: 15}, init: {T: 373.15}}
  - {name: mass2, type: thermal.HeatCapacitor, params: {C: 15}, init: {T: 273.15}}
  - {name: conduction, type: thermal.ThermalConductor, params: {G: 10}}
connections:
  - [mass1.port, conduction.port_a]
  - [conduction.port_b, mass2.port]
outputs: [mass1.T, mass2.T]
experiment: {t_end: 1.0, interval: 0.001}
