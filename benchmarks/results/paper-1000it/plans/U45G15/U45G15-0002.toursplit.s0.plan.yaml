coroute: 1
mission: U45G15-0002
solver: toursplit
seed: 0
mission_time_s: 21721.053619584593
sorties:
  - {start: R17, visits: [A39, A30, A11, A40, A27], end: R17, ugv_route: [R17]}
  - {start: R17, visits: [A42, A9, A2], end: R17, ugv_route: [R17]}
  - {start: R17, visits: [A26, A6, A23, A0, A15, A44], end: R12, ugv_route: [R17, R16, N15, R14, N13, R12]}
  - {start: R12, visits: [A31, A5, A43, A33], end: R6, ugv_route: [R12, N11, R10, N9, R8, N7, N0, R1, N2, R3, N4, R5, R6]}
  - {start: R6, visits: [A19], end: R6, ugv_route: [R6]}
  - {start: R6, visits: [A7], end: R3, ugv_route: [R6, R5, N4, R3]}
  - {start: R3, visits: [A41], end: R3, ugv_route: [R3]}
  - {start: R3, visits: [A29, A12, A24, A35, A14, A17, A34, A10, A16], end: R8, ugv_route: [R3, N2, R1, N0, N7, R8]}
  - {start: R8, visits: [A22, A8, A1, A3, A37, A38, A25], end: R27, ugv_route: [R8, N7, N0, N18, N19, R20, R21, R22, R23, N24, N25, N26, R27]}
  - {start: R27, visits: [A18, A13, A21, A32], end: R21, ugv_route: [R27, N26, N25, N24, R23, R22, R21]}
  - {start: R21, visits: [A36, A28, A20, A4], end: R20, ugv_route: [R21, R20]}
