sra: 1
model: Friction
description: >-
  Modelica.Mechanics.Translational.Examples.Friction (MSL 4.0.0), masses with stops and Stribeck friction;
  the SupportFriction table is GenerateStribeckFrictionTable(F_prop=1, F_Coulomb=5, F_Stribeck=10, fexp=2,
  v_max=12, nTable=50) evaluated
components:
  - {name: stop1, type: translational.MassWithStopAndFriction, params: {L: 1, smax: 25, smin: -25, m: 1, F_prop: 1,
     F_Coulomb: 5, F_Stribeck: 10, fexp: 2}, init: {s: 0, v: 0}}
  - {name: force, type: translational.Force}
  - {name: sineForce, type: signal.Sine, params: {amplitude: 25, f: 0.25}}
  - {name: stop2, type: translational.MassWithStopAndFriction, params: {L: 1, smax: 0.9, smin: -0.9, F_Coulomb: 3,
     F_Stribeck: 5, m: 1, F_prop: 1, fexp: 2}, init: {s: 0, v: -5}}
  - {name: spring, type: translational.Spring, params: {s_rel0: 1, c: 500}}
  - {name: fixed2, type: translational.Fixed, params: {s0: -1.75}}
  - {name: force2, type: translational.Force}
  - {name: mass, type: translational.Mass, params: {m: 1, L: 1}, init: {s: 0, v: 0}}
  - {name: supportFriction, type: translational.SupportFriction, params: {f_pos: [[0, 15], [0.244897959184, 11.3724122866], [0.489795918367, 9.24443910159], [0.734693877551, 8.03535686749], [0.979591836735, 7.38932638007], [1.22448979592, 7.08830665712], [1.4693877551, 6.99869277443], [1.71428571429, 7.03861812323], [1.95918367347, 7.15791882174], [2.20408163265, 7.32585687949], [2.44897959184, 7.52359754881], [2.69387755102, 7.73959981106], [2.9387755102, 7.96679189055], [3.18367346939, 8.20084054659], [3.42857142857, 8.43909057972], [3.67346938776, 8.67991501269], [3.91836734694, 8.92231691285], [4.16326530612, 9.1656854083], [4.40816326531, 9.40964618638], [4.65306122449, 9.6539698865], [4.89795918367, 9.89851596762], [5.14285714286, 10.143198313], [5.38775510204, 10.3879641545], [5.63265306122, 10.6327811584], [5.87755102041, 10.8776295122], [6.12244897959, 11.1224970755], [6.36734693878, 11.3673764096], [6.61224489796, 11.6122629563], [6.85714285714, 11.8571539224], [7.10204081633, 12.1020475966], [7.34693877551, 12.3469429301], [7.59183673469, 12.5918392804], [7.83673469388, 12.8367362538], [8.08163265306, 13.0816336089], [8.32653061224, 13.3265311979], [8.57142857143, 13.5714289303], [8.81632653061, 13.8163267505], [9.0612244898, 14.0612246245], [9.30612244898, 14.3061225315], [9.55102040816, 14.5510204588], [9.79591836735, 14.7959183983], [10.0408163265, 15.0408163455], [10.2857142857, 15.2857142974], [10.5306122449, 15.530612252], [10.7755102041, 15.7755102085], [11.0204081633, 16.0204081659], [11.2653061224, 16.2653061241], [11.5102040816, 16.5102040826], [11.7551020408, 16.7551020414], [12, 17.0000000004]]}}
connections:
  - [spring.flange_b, stop2.flange_a]
  - [sineForce.y, force.u, force2.u]
  - [spring.flange_a, fixed2.flange]
  - [force.flange, stop1.flange_a]
  - [force2.flange, mass.flange_a]
  - [mass.flange_b, supportFriction.flange_a]
outputs: [mass.s, mass.v, stop1.s, stop1.v, stop2.s, stop2.v, stop1.mode, stop1.startBackward, stop1.startForward,
          stop2.mode, stop2.startBackward, stop2.startForward, supportFriction.mode, supportFriction.startBackward,
          supportFriction.startForward]
experiment: {t_end: 5.0, interval: 0.001}
