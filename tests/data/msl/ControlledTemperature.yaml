sra: 1
model: ControlledTemperature
description: "Modelica.Thermal.HeatTransfer.Examples.ControlledTemperature (MSL 4.0.0, BSD-3, see LICENSE): an on-off controller switches a 10 V supply to a temperature-dependent 10 Ohm heating resistor (alpha = 1/255 1/K) on a 1 J/K mass that loses heat to 20 degC ambient through 0.1 W/K. MSL's Celsius sensor and reference ramp (25 degC + 25 K from 2 s over 6 s) are in kelvin here: the comparisons u < reference -+ bandwidth/2 do not change."
components:
  - {name: ground, type: electrical.Ground}
  - {name: constantVoltage, type: electrical.ConstantVoltage, params: {V: 10}}
  - {name: heatCapacitor, type: thermal.HeatCapacitor, params: {C: 1}, init: {T: 293.15}}
  - {name: resistor, type: electrical.Resistor, params: {R: 10, T_ref: 293.15, alpha: 0.00392156862745098, useHeatPort: true}}
  - {name: fixedTemperature, type: thermal.FixedTemperature, params: {T: 293.15}}
  - {name: temperatureSensor, type: thermal.TemperatureSensor}
  - {name: thermalConductor, type: thermal.ThermalConductor, params: {G: 0.1}}
  - {name: idealSwitch, type: electrical.IdealOpeningSwitch}
  - {name: ramp, type: signal.Ramp, params: {height: 25, duration: 6, offset: 298.15, start_time: 2}}
  - {name: onOffController, type: signal.OnOffController, params: {bandwidth: 2}}
  - {name: logicalNot, type: signal.Not}
connections:
  - [constantVoltage.n, resistor.n, ground.p]
  - [resistor.heatPort, thermalConductor.port_a, temperatureSensor.port, heatCapacitor.port]
  - [thermalConductor.port_b, fixedTemperature.port]
  - [constantVoltage.p, idealSwitch.p]
  - [idealSwitch.n, resistor.p]
  - [ramp.y, onOffController.reference]
  - [temperatureSensor.y, onOffController.u]
  - [onOffController.y, logicalNot.u]
  - [logicalNot.y, idealSwitch.control]
outputs: [heatCapacitor.T, onOffController.y]
experiment: {t_end: 10, interval: 0.001}
