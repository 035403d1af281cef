# Hand-written: `--domains mech --classes connector --kinds breakage,sticking --include 'm1' --include 'spring'`
# adds a two-pin breakage at each connected port of m1 and spring, and one sticking per connection
# that touches them, on the net the nominal model wrote (paper, Figure 4).
sra: 1
model: mech_chain
description: A force pushing two masses through a spring (Figure 4 style, nominal)
components:
  - {name: F, type: translational.ConstantForce, params: {F: 10}}
  - {name: m1, type: translational.Mass, params: {m: 1}}
  - {name: spring, type: translational.Spring, params: {c: 1000}}
  - {name: m2, type: translational.Mass, params: {m: 2}}
  - {name: wall, type: translational.Fixed}
  - {name: broken1, type: faults.translational.Breakage}
  - {name: broken2, type: faults.translational.Breakage}
  - {name: broken3, type: faults.translational.Breakage}
  - {name: broken4, type: faults.translational.Breakage}
  - {name: sticking1, type: faults.translational.Sticking}
  - {name: sticking2, type: faults.translational.Sticking}
  - {name: sticking3, type: faults.translational.Sticking}
connections:
  - [F.flange, broken1.flange_a, sticking1.flange]
  - [broken2.flange_a, broken3.flange_a, sticking2.flange]
  - [m2.flange_a, broken4.flange_a, sticking3.flange]
  - [m2.flange_b, wall.flange]
  - [broken1.flange_b, m1.flange_a]
  - [broken2.flange_b, m1.flange_b]
  - [broken3.flange_b, spring.flange_a]
  - [broken4.flange_b, spring.flange_b]
faults:
  - {name: broken1, class: connector, kind: breakage, domain: translational, target: m1.flange_a, element: broken1, active: false}
  - {name: broken2, class: connector, kind: breakage, domain: translational, target: m1.flange_b, element: broken2, active: false}
  - {name: broken3, class: connector, kind: breakage, domain: translational, target: spring.flange_a, element: broken3, active: false}
  - {name: broken4, class: connector, kind: breakage, domain: translational, target: spring.flange_b, element: broken4, active: false}
  - {name: sticking1, class: connector, kind: sticking, domain: translational, target: F.flange, element: sticking1, intensity: 0.0}
  - {name: sticking2, class: connector, kind: sticking, domain: translational, target: m1.flange_b, element: sticking2, intensity: 0.0}
  - {name: sticking3, class: connector, kind: sticking, domain: translational, target: m2.flange_a, element: sticking3, intensity: 0.0}
