coroute: 1
mission: U45G15-0002
solver: drl-greedy
seed: 0
mission_time_s: 26889.595942963122
sorties:
  - {start: R17, visits: [A40, A27, A6, A0, A26], end: R17, ugv_route: [R17]}
  - {start: R17, visits: [A11, A30, A42, A39], end: R17, ugv_route: [R17]}
  - {start: R17, visits: [A23, A15, A31], end: R10, ugv_route: [R17, R16, N15, R14, N13, R12, N11, R10]}
  - {start: R10, visits: [A34, A17, A14, A35, A24, A5, A16], end: R3, ugv_route: [R10, N9, R8, N7, N0, R1, N2, R3]}
  - {start: R3, visits: [A43, A33], end: R6, ugv_route: [R3, N4, R5, R6]}
  - {start: R6, visits: [A19], end: R6, ugv_route: [R6]}
  - {start: R6, visits: [A7], end: R6, ugv_route: [R6]}
  - {start: R6, visits: [A29, A12, A10, A44, A2], end: R17, ugv_route: [R6, R5, N4, R3, N2, R1, N0, N7, R8, N9, R10, N11, R12, N13, R14, N15, R16, R17]}
  - {start: R17, visits: [A9, A1, A8, A22], end: R14, ugv_route: [R17, R16, N15, R14]}
  - {start: R14, visits: [A3, A37, A25, A38, A18], end: R27, ugv_route: [R14, N13, R12, N11, R10, N9, R8, N7, N0, N18, N19, R20, R21, R22, R23, N24, N25, N26, R27]}
  - {start: R27, visits: [A13, A21, A32, A28], end: R23, ugv_route: [R27, N26, N25, N24, R23]}
  - {start: R23, visits: [A36, A41, A4, A20], end: R20, ugv_route: [R23, R22, R21, R20]}
