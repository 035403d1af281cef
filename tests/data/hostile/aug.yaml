sra: 1
model: rc
description: "RC low-pass with one requirement (the hostile-input corpus' nominal model)"
components:
  - {name: V1, type: electrical.StepVoltage, params: {V: 10, t_start: 0.1}}
  - {name: R1, type: faults.electrical.Resistor, params: {R: 1 kOhm}}
  - {name: C1, type: electrical.Capacitor, params: {C: 100 uF}, init: {v: 0}}
  - {name: G, type: electrical.Ground}
  - {name: open1, type: faults.electrical.OpenContact}
  - {name: open2, type: faults.electrical.OpenContact}
  - {name: open3, type: faults.electrical.OpenContact}
  - {name: open4, type: faults.electrical.OpenContact}
  - {name: open5, type: faults.electrical.OpenContact}
  - {name: open6, type: faults.electrical.OpenContact}
  - {name: open7, type: faults.electrical.OpenContact}
  - {name: shortToGround1, type: faults.electrical.ShortToGround}
  - {name: shortToGround2, type: faults.electrical.ShortToGround}
  - {name: shortToGround3, type: faults.electrical.ShortToGround}
connections:
  - [open1.p, open3.p, shortToGround1.p]
  - [open4.p, open5.p, shortToGround2.p]
  - [open2.p, open6.p, open7.p, shortToGround3.p]
  - [open1.n, V1.p]
  - [open2.n, V1.n]
  - [open3.n, R1.p]
  - [open4.n, R1.n]
  - [open5.n, C1.p]
  - [open6.n, C1.n]
  - [open7.n, G.p]
outputs: [C1.v, R1.i]
faults:
  - {name: R1.open, class: component, kind: open, domain: electrical, target: R1, element: R1, scale: 1.0, active: false, doc: "open circuit: no current while active"}
  - {name: open1, class: connector, kind: open, domain: electrical, target: V1.p, element: open1, scale: 1.0, active: false, doc: "Open contact: the connection is broken while active (no current)."}
  - {name: open2, class: connector, kind: open, domain: electrical, target: V1.n, element: open2, scale: 1.0, active: false, doc: "Open contact: the connection is broken while active (no current)."}
  - {name: open3, class: connector, kind: open, domain: electrical, target: R1.p, element: open3, scale: 1.0, active: false, doc: "Open contact: the connection is broken while active (no current)."}
  - {name: open4, class: connector, kind: open, domain: electrical, target: R1.n, element: open4, scale: 1.0, active: false, doc: "Open contact: the connection is broken while active (no current)."}
  - {name: open5, class: connector, kind: open, domain: electrical, target: C1.p, element: open5, scale: 1.0, active: false, doc: "Open contact: the connection is broken while active (no current)."}
  - {name: open6, class: connector, kind: open, domain: electrical, target: C1.n, element: open6, scale: 1.0, active: false, doc: "Open contact: the connection is broken while active (no current)."}
  - {name: open7, class: connector, kind: open, domain: electrical, target: G.p, element: open7, scale: 1.0, active: false, doc: "Open contact: the connection is broken while active (no current)."}
  - {name: shortToGround1, class: connector, kind: short_to_ground, domain: electrical, target: V1.p, element: shortToGround1, scale: 1000.0, intensity: 0.0, doc: "Short to ground: a conductance a*scale from the node to ground."}
  - {name: shortToGround2, class: connector, kind: short_to_ground, domain: electrical, target: R1.n, element: shortToGround2, scale: 1000.0, intensity: 0.0, doc: "Short to ground: a conductance a*scale from the node to ground."}
  - {name: shortToGround3, class: connector, kind: short_to_ground, domain: electrical, target: V1.n, element: shortToGround3, scale: 1000.0, intensity: 0.0, doc: "Short to ground: a conductance a*scale from the node to ground."}
requirements:
  - {name: charged, assert: ["at(C1.v, 0.9) > 9"]}
changes:
  - {op: replace_component, rule: component.behavioural, target: R1, before: {type: electrical.Resistor}, after: {type: faults.electrical.Resistor}}
  - {op: insert_between, rule: connector.two-pin, target: V1.p, before: {node: [V1.p, R1.p]}, after: {element: open1, type: faults.electrical.OpenContact, node: [R1.p, open1.p], split: [open1.n, V1.p]}}
  - {op: insert_between, rule: connector.two-pin, target: V1.n, before: {node: [C1.n, V1.n, G.p]}, after: {element: open2, type: faults.electrical.OpenContact, node: [C1.n, G.p, open2.p], split: [open2.n, V1.n]}}
  - {op: insert_between, rule: connector.two-pin, target: R1.p, before: {node: [R1.p, open1.p]}, after: {element: open3, type: faults.electrical.OpenContact, node: [open1.p, open3.p], split: [open3.n, R1.p]}}
  - {op: insert_between, rule: connector.two-pin, target: R1.n, before: {node: [R1.n, C1.p]}, after: {element: open4, type: faults.electrical.OpenContact, node: [C1.p, open4.p], split: [open4.n, R1.n]}}
  - {op: insert_between, rule: connector.two-pin, target: C1.p, before: {node: [C1.p, open4.p]}, after: {element: open5, type: faults.electrical.OpenContact, node: [open4.p, open5.p], split: [open5.n, C1.p]}}
  - {op: insert_between, rule: connector.two-pin, target: C1.n, before: {node: [C1.n, G.p, open2.p]}, after: {element: open6, type: faults.electrical.OpenContact, node: [G.p, open2.p, open6.p], split: [open6.n, C1.n]}}
  - {op: insert_between, rule: connector.two-pin, target: G.p, before: {node: [G.p, open2.p, open6.p]}, after: {element: open7, type: faults.electrical.OpenContact, node: [open2.p, open6.p, open7.p], split: [open7.n, G.p]}}
  - {op: attach, rule: connector.one-pin, target: open1.p, before: {node: [open1.p, open3.p]}, after: {element: shortToGround1, type: faults.electrical.ShortToGround, node: [open1.p, open3.p, shortToGround1.p]}}
  - {op: attach, rule: connector.one-pin, target: open4.p, before: {node: [open4.p, open5.p]}, after: {element: shortToGround2, type: faults.electrical.ShortToGround, node: [open4.p, open5.p, shortToGround2.p]}}
  - {op: attach, rule: connector.one-pin, target: open2.p, before: {node: [open2.p, open6.p, open7.p]}, after: {element: shortToGround3, type: faults.electrical.ShortToGround, node: [open2.p, open6.p, open7.p, shortToGround3.p]}}
