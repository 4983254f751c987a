coroute: 1
mission: U45G15-0006
solver: drl-sample
seed: 0
mission_time_s: 19452.429814065592
sorties:
  - {start: R6, visits: [A5, A37, A4, A42, A21, A2], end: R4, ugv_route: [R6, R5, R4]}
  - {start: R4, visits: [A30, A20], end: R6, ugv_route: [R4, R5, R6]}
  - {start: R6, visits: [A16, A22, A32, A6, A3, A28, A15], end: R24, ugv_route: [R6, R5, R4, N3, N2, N1, N0, N18, R19, N20, N21, R22, N23, R24]}
  - {start: R24, visits: [A34, A38, A19, A0, A35, A10, A26, A12], end: R27, ugv_route: [R24, N25, R26, R27]}
  - {start: R27, visits: [A24], end: R27, ugv_route: [R27]}
  - {start: R27, visits: [A9, A14, A17, A27, A13, A43], end: R22, ugv_route: [R27, R26, N25, R24, N23, R22]}
  - {start: R22, visits: [A36, A18, A44, A39, A11, A40, A8], end: R8, ugv_route: [R22, N21, N20, R19, N18, N0, R7, R8]}
  - {start: R8, visits: [A41, A31, A29, A25, A1, A23], end: R17, ugv_route: [R8, R9, R10, N11, N12, N13, R14, N15, R16, R17]}
  - {start: R17, visits: [A33, A7], end: R17, ugv_route: [R17]}
