coroute: 1
mission: U45G15-0000
solver: toursplit
seed: 0
mission_time_s: 15890.260609667352
sorties:
  - {start: R4, visits: [A1, A31, A44, A20, A15], end: R6, ugv_route: [R4, R5, R6]}
  - {start: R6, visits: [A18, A19, A2], end: R6, ugv_route: [R6]}
  - {start: R6, visits: [A37, A25, A33, A27, A43, A3, A7, A10, A5, A13], end: R22, ugv_route: [R6, R5, R4, R3, N2, R1, R0, N18, N19, R20, N21, R22]}
  - {start: R22, visits: [A32, A36, A8, A4, A26, A28], end: R9, ugv_route: [R22, N21, R20, N19, N18, R0, N7, N8, R9]}
  - {start: R9, visits: [A24, A38, A11, A34, A14, A40, A17], end: R16, ugv_route: [R9, R10, N11, R12, N13, N14, N15, R16, R17, R16]}
  - {start: R16, visits: [A16, A6, A0, A39, A21], end: R27, ugv_route: [R16, N15, N14, N13, R12, N11, R10, R9, N8, N7, R0, N18, N19, R20, N21, R22, N23, R24, N25, N26, R27]}
  - {start: R27, visits: [A23, A29, A35, A12], end: R27, ugv_route: [R27]}
  - {start: R27, visits: [A22, A9, A42, A41, A30], end: R3, ugv_route: [R27, N26, N25, R24, N23, R22, N21, R20, N19, N18, R0, R1, N2, R3]}
