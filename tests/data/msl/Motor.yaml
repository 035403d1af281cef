sra: 1
model: Motor
description: "Modelica.Thermal.HeatTransfer.Examples.Motor (MSL 4.0.0, BSD-3, see LICENSE): second-order thermal model of a motor, winding and core losses from a periodic table with constant segments, convection to a 20 degC environment."
components:
  - {name: lossTable, type: signal.CombiTimeTable, params: {table: [[0, 100, 500], [360, 1000, 500], [600, 100, 500]], smoothness: ConstantSegments, extrapolation: Periodic}}
  - {name: windingLosses, type: thermal.PrescribedHeatFlow, params: {T_ref: 368.15, alpha: 3.03e-3}}
  - {name: winding, type: thermal.HeatCapacitor, params: {C: 2500}, init: {T: 293.15}}
  - {name: winding2core, type: thermal.ThermalConductor, params: {G: 10}}
  - {name: coreLosses, type: thermal.PrescribedHeatFlow}
  - {name: core, type: thermal.HeatCapacitor, params: {C: 25000}, init: {T: 293.15}}
  - {name: convectionConstant, type: signal.Constant, params: {k: 25}}
  - {name: convection, type: thermal.Convection}
  - {name: environment, type: thermal.FixedTemperature, params: {T: 293.15}}
  - {name: Twinding, type: thermal.CelsiusTemperatureSensor}
  - {name: Tcore, type: thermal.CelsiusTemperatureSensor}
connections:
  - [windingLosses.port, winding.port, winding2core.port_a, Twinding.port]
  - [coreLosses.port, core.port, winding2core.port_b, convection.solid, Tcore.port]
  - [convection.fluid, environment.port]
  - [convectionConstant.y, convection.Gc]
  - [lossTable.y1, windingLosses.Q_flow]
  - [lossTable.y2, coreLosses.Q_flow]
outputs: [core.T, winding.T]
experiment: {t_end: 7200, interval: 1}
