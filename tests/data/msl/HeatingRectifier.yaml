sra: 1
model: HeatingRectifier
description: "Modelica.Electrical.Analog.Examples.HeatingRectifier (MSL 4.0.0, BSD-3, see LICENSE): a temperature-dependent diode with a heat port rectifies a 1 V, 1 Hz sine onto a 1 F capacitor with a 1 Ohm load; its loss heats a 1 J/K mass through 10 W/K."
components:
  - {name: HeatingDiode1, type: electrical.Diode, params: {useTemperatureDependency: true, useHeatPort: true}}
  - {name: G, type: electrical.Ground}
  - {name: SineVoltage1, type: electrical.SineVoltage, params: {V: 1, f: 1}}
  - {name: Capacitor1, type: electrical.Capacitor, params: {C: 1}, init: {v: 0}}
  - {name: HeatCapacitor1, type: thermal.HeatCapacitor, params: {C: 1}, init: {T: 293.15}}
  - {name: ThermalConductor1, type: thermal.ThermalConductor, params: {G: 10}}
  - {name: R, type: electrical.Resistor, params: {R: 1}}
connections:
  - [SineVoltage1.p, HeatingDiode1.p]
  - [SineVoltage1.n, G.p, Capacitor1.n, R.n]
  - [HeatingDiode1.n, Capacitor1.p, R.p]
  - [HeatingDiode1.heatPort, ThermalConductor1.port_a]
  - [ThermalConductor1.port_b, HeatCapacitor1.port]
outputs: [Capacitor1.v, HeatCapacitor1.T]
experiment: {t_end: 5}
