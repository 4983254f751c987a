coroute: 1
mission: U45G15-0008
solver: drl-greedy
seed: 0
mission_time_s: 24702.4210123446
sorties:
  - {start: R27, visits: [A15, A35, A31], end: R27, ugv_route: [R27]}
  - {start: R27, visits: [A7, A43, A30, A34, A20, A33, A42, A8], end: R6, ugv_route: [R27, N26, N25, R24, N23, R22, N21, N20, R19, R18, N0, R1, N2, R3, R4, N5, R6]}
  - {start: R6, visits: [A25, A10, A13, A26], end: R6, ugv_route: [R6]}
  - {start: R6, visits: [A28, A29, A36, A40], end: R6, ugv_route: [R6]}
  - {start: R6, visits: [A14, A32], end: R6, ugv_route: [R6]}
  - {start: R6, visits: [A18, A41, A22, A5], end: R17, ugv_route: [R6, N5, R4, R3, N2, R1, N0, R7, N8, N9, R10, R11, N12, R13, N14, R15, N16, R17]}
  - {start: R17, visits: [A21, A38, A44, A23, A11], end: R17, ugv_route: [R17]}
  - {start: R17, visits: [A16, A1, A4, A0], end: R17, ugv_route: [R17]}
  - {start: R17, visits: [A9, A37, A3], end: R13, ugv_route: [R17, N16, R15, N14, R13]}
  - {start: R13, visits: [A17, A19, A6, A24], end: R27, ugv_route: [R13, N12, R11, R10, N9, N8, R7, N0, R18, R19, N20, N21, R22, N23, R24, N25, N26, R27]}
  - {start: R27, visits: [A27, A12, A39, A2], end: R22, ugv_route: [R27, N26, N25, R24, N23, R22]}
