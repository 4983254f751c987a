coroute: 1
mission: U45G15-0007
solver: toursplit
seed: 0
mission_time_s: 18861.654286323475
sorties:
  - {start: R4, visits: [A24, A14, A10, A0, A37], end: R27, ugv_route: [R4, N3, N2, R1, N0, R18, R19, N20, N21, N22, R23, N24, R25, N26, R27]}
  - {start: R27, visits: [A15], end: R27, ugv_route: [R27]}
  - {start: R27, visits: [A33, A20, A26, A25, A40, A22, A11], end: R19, ugv_route: [R27, N26, R25, N24, R23, N22, N21, N20, R19]}
  - {start: R19, visits: [A1], end: R23, ugv_route: [R19, N20, N21, N22, R23]}
  - {start: R23, visits: [A7, A36, A12, A31, A6, A8, A30, A27], end: R6, ugv_route: [R23, N22, N21, N20, R19, R18, N0, R1, N2, N3, R4, N5, R6]}
  - {start: R6, visits: [A35, A38, A39, A9, A5, A21], end: R6, ugv_route: [R6]}
  - {start: R6, visits: [A44, A43, A17, A19, A3, A23], end: R11, ugv_route: [R6, N5, R4, N3, N2, R1, N0, R7, N8, N9, R10, R11]}
  - {start: R11, visits: [A34, A29, A41, A16], end: R17, ugv_route: [R11, N12, N13, R14, R15, R16, R17]}
  - {start: R17, visits: [A2, A32, A13], end: R17, ugv_route: [R17]}
  - {start: R17, visits: [A42, A18], end: R17, ugv_route: [R17]}
  - {start: R17, visits: [A4, A28], end: R17, ugv_route: [R17]}
