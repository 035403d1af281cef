sra: 1
model: CharacteristicIdealDiodes
description: "Modelica.Electrical.Analog.Examples.CharacteristicIdealDiodes (MSL 4.0.0, BSD-3, see LICENSE): the totally ideal diode (Ron = Goff = 0), a nearly ideal one and a displaced one on 10 V, 1 Hz sines."
components:
  - {name: Ideal, type: electrical.IdealDiode, params: {Ron: 0, Goff: 0, Vknee: 0}}
  - {name: With_Ron_Goff, type: electrical.IdealDiode, params: {Ron: 0.1, Goff: 0.1, Vknee: 0}}
  - {name: With_Ron_Goff_Vknee, type: electrical.IdealDiode, params: {Ron: 0.2, Goff: 0.2, Vknee: 5}}
  - {name: SineVoltage1, type: electrical.SineVoltage, params: {V: 10, offset: -9, f: 1}}
  - {name: SineVoltage2, type: electrical.SineVoltage, params: {V: 10, offset: 0, f: 1}}
  - {name: SineVoltage3, type: electrical.SineVoltage, params: {V: 10, offset: 0, f: 1}}
  - {name: Ground1, type: electrical.Ground}
  - {name: R1, type: electrical.Resistor, params: {R: 1e-3}}
  - {name: R2, type: electrical.Resistor, params: {R: 1e-3}}
  - {name: R3, type: electrical.Resistor, params: {R: 1e-3}}
connections:
  - [Ground1.p, SineVoltage1.n, R1.n, R2.n, R3.n, SineVoltage2.n, SineVoltage3.n]
  - [Ideal.n, R1.p]
  - [With_Ron_Goff.n, R2.p]
  - [With_Ron_Goff_Vknee.n, R3.p]
  - [SineVoltage2.p, Ideal.p]
  - [SineVoltage1.p, With_Ron_Goff.p]
  - [With_Ron_Goff_Vknee.p, SineVoltage3.p]
outputs: [Ideal.v, With_Ron_Goff.v, With_Ron_Goff_Vknee.v]
experiment: {t_end: 1}
