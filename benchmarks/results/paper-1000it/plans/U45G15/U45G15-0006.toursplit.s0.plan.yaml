coroute: 1
mission: U45G15-0006
solver: toursplit
seed: 0
mission_time_s: 18653.42230227155
sorties:
  - {start: R6, visits: [A21, A42, A4, A37, A5], end: R6, ugv_route: [R6]}
  - {start: R6, visits: [A30, A20], end: R4, ugv_route: [R6, R5, R4]}
  - {start: R4, visits: [A18, A8, A40, A39, A11, A44, A16], end: R4, ugv_route: [R4]}
  - {start: R4, visits: [A2, A36, A22, A6, A32, A3, A43], end: R22, ugv_route: [R4, N3, N2, N1, N0, N18, R19, N20, N21, R22]}
  - {start: R22, visits: [A15, A28, A34, A38, A19, A0], end: R27, ugv_route: [R22, N23, R24, N25, R26, R27]}
  - {start: R27, visits: [A12, A26, A10, A24, A35], end: R26, ugv_route: [R27, R26]}
  - {start: R26, visits: [A13, A9, A27, A14, A17, A1, A25], end: R10, ugv_route: [R26, N25, R24, N23, R22, N21, N20, R19, N18, N0, R7, R8, R9, R10]}
  - {start: R10, visits: [A41, A29, A31, A23], end: R17, ugv_route: [R10, N11, N12, N13, R14, N15, R16, R17]}
  - {start: R17, visits: [A7, A33], end: R17, ugv_route: [R17]}
