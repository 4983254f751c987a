coroute: 1
mission: U45G15-0003
solver: toursplit
seed: 0
mission_time_s: 15831.355077062206
sorties:
  - {start: R2, visits: [A24, A39, A12, A41, A9, A16], end: R6, ugv_route: [R2, R3, R4, N5, R6]}
  - {start: R6, visits: [A0, A32, A40, A18, A19], end: R6, ugv_route: [R6]}
  - {start: R6, visits: [A15, A3, A33, A29, A25, A35, A30, A27, A28], end: R12, ugv_route: [R6, N5, R4, R3, R2, R1, R0, N7, R8, N9, N10, R11, R12]}
  - {start: R12, visits: [A38, A10, A1, A36], end: R16, ugv_route: [R12, R13, N14, N15, R16, R17, R16]}
  - {start: R16, visits: [A2], end: R17, ugv_route: [R16, R17]}
  - {start: R17, visits: [A22, A44, A26, A6, A8, A4, A37, A23, A31], end: R0, ugv_route: [R17, R16, N15, N14, R13, R12, R11, N10, N9, R8, N7, R0]}
  - {start: R0, visits: [A43, A34, A7, A11, A14, A5, A42], end: R27, ugv_route: [R0, N18, R19, N20, N21, N22, N23, R24, N25, N26, R27]}
  - {start: R27, visits: [A20, A21, A17, A13], end: R27, ugv_route: [R27]}
