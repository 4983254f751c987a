coroute: 1
mission: rarp-S1
solver: toursplit
seed: 0
mission_time_s: 452.41941920652414
sorties:
  - {start: R8, visits: [A8], end: R8, ugv_route: [R8]}
  - {start: R8, visits: [A5, A1, A4, A7], end: R3, ugv_route: [R8, N7, R2, R3]}
  - {start: R3, visits: [A3, A6], end: R1, ugv_route: [R3, R2, R1]}
  - {start: R1, visits: [A0, A2, A9], end: R0, ugv_route: [R1, R0]}
