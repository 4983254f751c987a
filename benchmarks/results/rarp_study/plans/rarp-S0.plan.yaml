coroute: 1
mission: rarp-S0
solver: toursplit
seed: 0
mission_time_s: 460.4602379206973
sorties:
  - {start: R3, visits: [A3, A1], end: R5, ugv_route: [R3, R2, R5]}
  - {start: R5, visits: [A6, A0], end: R0, ugv_route: [R5, R2, R1, R0]}
  - {start: R0, visits: [A8], end: R1, ugv_route: [R0, R1]}
  - {start: R1, visits: [A4, A2, A9, A5, A7], end: R8, ugv_route: [R1, R2, N7, R8]}
