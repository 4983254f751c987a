coroute: 1
mission: U15G5-0009
solver: drl-sample
seed: 0
mission_time_s: 12272.273988277248
sorties:
  - {start: R11, visits: [A3, A14], end: R17, ugv_route: [R11, N12, N13, N14, N15, N16, R17]}
  - {start: R17, visits: [A2], end: R17, ugv_route: [R17]}
  - {start: R17, visits: [A6, A11, A0, A10], end: R11, ugv_route: [R17, N16, N15, N14, N13, N12, R11]}
  - {start: R11, visits: [A9, A8, A4, A13], end: R23, ugv_route: [R11, N10, N9, N8, N7, N0, N18, N19, N20, N21, N22, R23]}
  - {start: R23, visits: [A12, A5], end: R27, ugv_route: [R23, N24, N25, N26, R27]}
  - {start: R27, visits: [A1], end: R23, ugv_route: [R27, N26, N25, N24, R23]}
  - {start: R23, visits: [A7], end: R6, ugv_route: [R23, N22, N21, N20, N19, N18, N0, N1, N2, N3, N4, N5, R6]}
