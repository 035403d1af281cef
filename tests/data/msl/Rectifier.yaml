sra: 1
model: Rectifier
description: "Modelica.Electrical.Analog.Examples.Rectifier (MSL 4.0.0, BSD-3, see LICENSE): B6 diode bridge on a 400 V, 50 Hz three-phase line with 60 uH line inductors, ideal diodes (Ron = Goff = 1e-3, Vknee = 2 V), two 30 mF DC capacitors starting at the no-load voltage, 500 A load."
components:
  - {name: SineVoltage1, type: electrical.SineVoltage, params: {V: 326.59863237109045, f: 50}}
  - {name: SineVoltage2, type: electrical.SineVoltage, params: {V: 326.59863237109045, f: 50, phase: -2.0943951023931953}}
  - {name: SineVoltage3, type: electrical.SineVoltage, params: {V: 326.59863237109045, f: 50, phase: -4.1887902047863905}}
  - {name: Inductor1, type: electrical.Inductor, params: {L: 60e-6}}
  - {name: Inductor2, type: electrical.Inductor, params: {L: 60e-6}, init: {i: 0}}
  - {name: Inductor3, type: electrical.Inductor, params: {L: 60e-6}, init: {i: 0}}
  - {name: IdealDiode1, type: electrical.IdealDiode, params: {Ron: 1e-3, Goff: 1e-3, Vknee: 2}}
  - {name: IdealDiode2, type: electrical.IdealDiode, params: {Ron: 1e-3, Goff: 1e-3, Vknee: 2}}
  - {name: IdealDiode3, type: electrical.IdealDiode, params: {Ron: 1e-3, Goff: 1e-3, Vknee: 2}}
  - {name: IdealDiode4, type: electrical.IdealDiode, params: {Ron: 1e-3, Goff: 1e-3, Vknee: 2}}
  - {name: IdealDiode5, type: electrical.IdealDiode, params: {Ron: 1e-3, Goff: 1e-3, Vknee: 2}}
  - {name: IdealDiode6, type: electrical.IdealDiode, params: {Ron: 1e-3, Goff: 1e-3, Vknee: 2}}
  - {name: Capacitor1, type: electrical.Capacitor, params: {C: 30e-3}, init: {v: 282.842712474619}}
  - {name: Capacitor2, type: electrical.Capacitor, params: {C: 30e-3}, init: {v: 282.842712474619}}
  - {name: Ground1, type: electrical.Ground}
  - {name: SignalCurrent1, type: electrical.SignalCurrent}
  - {name: Constant1, type: signal.Constant, params: {k: 500}}
connections:
  - [SineVoltage1.n, SineVoltage2.n, SineVoltage3.n]
  - [SineVoltage1.p, Inductor1.p]
  - [SineVoltage2.p, Inductor2.p]
  - [SineVoltage3.p, Inductor3.p]
  - [Inductor1.n, IdealDiode1.p, IdealDiode4.n]
  - [Inductor2.n, IdealDiode2.p, IdealDiode5.n]
  - [Inductor3.n, IdealDiode3.p, IdealDiode6.n]
  - [IdealDiode1.n, IdealDiode2.n, IdealDiode3.n, Capacitor1.p, SignalCurrent1.p]
  - [IdealDiode4.p, IdealDiode5.p, IdealDiode6.p, Capacitor2.n, SignalCurrent1.n]
  - [Capacitor1.n, Capacitor2.p, Ground1.p]
  - [Constant1.y, SignalCurrent1.u]
outputs: [Capacitor1.v, Capacitor2.v, Inductor2.i, Inductor3.i]
experiment: {t_end: 0.1, interval: 1e-4}
