instances:
  U150G28-0000:
    mission_time_s: 35626.20916344407
    mission_time_min: 593.7701527240679
    lower_bound_s: 20272.259309077268
    status: feasible
    solver: toursplit
    version: "0.1.0@f624220+dirty"
    runtime_s: 30.007432176000293
    seed: 0
    stop: "TimeLimit(seconds=30.0)"
    machine: vm-x86_64-2cpu-py3.11.7
    date: "2026-12-15T22:10:05Z"
    bound_solver: exact
    bench: "/tmp/ts-best-out"
    plan:
      - {start: R1, visits: [A51, A19, A24, A60, A142, A0, A36, A113], end: R26, ugv_route: [R1, R0, R18, R19, R20, R21, R22, R23, R24, R25, R26]}
      - {start: R26, visits: [A79, A110, A132, A95, A17], end: R27, ugv_route: [R26, R27]}
      - {start: R27, visits: [A97, A117, A3, A22, A133, A118], end: R27, ugv_route: [R27]}
      - {start: R27, visits: [A5, A140, A48, A40], end: R27, ugv_route: [R27]}
      - {start: R27, visits: [A96, A67, A137, A84, A15], end: R26, ugv_route: [R27, R26]}
      - {start: R26, visits: [A27, A58, A21, A23, A75, A145, A12, A83, A42, A8, A62, A109, A77, A65, A136, A85], end: R13, ugv_route: [R26, R25, R24, R23, R22, R21, R20, R19, R18, R0, R7, R8, R9, R10, R11, R12, R13]}
      - {start: R13, visits: [A55, A129, A131, A81, A54, A11, A123, A66], end: R17, ugv_route: [R13, R14, R15, R16, R17]}
      - {start: R17, visits: [A119, A50, A98, A90, A73, A25, A16, A69, A107, A31], end: R17, ugv_route: [R17]}
      - {start: R17, visits: [A29, A10, A74], end: R17, ugv_route: [R17]}
      - {start: R17, visits: [A6, A34, A59, A4, A120, A82, A39, A45, A63, A9, A124, A18, A2, A37, A103, A43, A100, A147], end: R0, ugv_route: [R17, R16, R15, R14, R13, R12, R11, R10, R9, R8, R7, R0]}
      - {start: R0, visits: [A130, A143, A125, A111, A144, A70, A26, A76, A112, A122, A53, A104], end: R13, ugv_route: [R0, R7, R8, R9, R10, R11, R12, R13]}
      - {start: R13, visits: [A115, A46, A105, A49, A44, A68, A20, A13, A149, A72, A135, A7, A128, A127], end: R4, ugv_route: [R13, R12, R11, R10, R9, R8, R7, R0, R1, R2, R3, R4]}
      - {start: R4, visits: [A102, A126, A101, A64, A108, A141, A14], end: R6, ugv_route: [R4, R5, R6]}
      - {start: R6, visits: [A99, A87, A148, A1, A91, A35, A80, A28, A121, A138], end: R6, ugv_route: [R6]}
      - {start: R6, visits: [A106, A86, A32, A78, A52, A61, A30], end: R6, ugv_route: [R6]}
      - {start: R6, visits: [A114, A116, A41, A93], end: R6, ugv_route: [R6]}
      - {start: R6, visits: [A33, A89, A134, A38, A139, A94, A56, A57, A71, A92, A146, A88, A47], end: R10, ugv_route: [R6, R5, R4, R3, R2, R1, R0, R7, R8, R9, R10]}
  U150G28-0001:
    mission_time_s: 29814.910384994677
    mission_time_min: 496.9151730832446
    lower_bound_s: 19326.5049583082
    status: feasible
    solver: toursplit
    version: "0.1.0@f624220+dirty"
    runtime_s: 30.00782166799945
    seed: 0
    stop: "TimeLimit(seconds=30.0)"
    machine: vm-x86_64-2cpu-py3.11.7
    date: "2026-12-15T22:10:05Z"
    bound_solver: exact
    bench: "/tmp/ts-best-out"
    plan:
      - {start: R26, visits: [A26, A112, A116, A24, A137, A95, A47, A131, A123], end: R27, ugv_route: [R26, R27]}
      - {start: R27, visits: [A49, A141, A140, A57, A5, A54, A12, A65], end: R26, ugv_route: [R27, R26]}
      - {start: R26, visits: [A105, A127, A107, A103, A44, A55, A144, A113, A33, A92], end: R3, ugv_route: [R26, R25, R24, R23, R22, R21, R20, R19, R18, R0, R1, R2, R3]}
      - {start: R3, visits: [A102, A91, A3, A40, A72, A51, A63, A90, A42, A56, A36, A79, A97, A32, A136], end: R8, ugv_route: [R3, R2, R1, R0, R7, R8, R9, R8]}
      - {start: R8, visits: [A106, A129, A149, A31, A20, A128, A38, A143, A89, A108], end: R22, ugv_route: [R8, R7, R0, R18, R19, R20, R21, R22]}
      - {start: R22, visits: [A8, A53, A88, A76, A101, A52, A126], end: R6, ugv_route: [R22, R21, R20, R19, R18, R0, R1, R2, R3, R4, R5, R6]}
      - {start: R6, visits: [A11, A87, A99, A69, A60, A135, A48, A73, A4, A104, A121, A16, A94], end: R6, ugv_route: [R6]}
      - {start: R6, visits: [A145, A139, A77, A22, A61, A83, A37], end: R6, ugv_route: [R6]}
      - {start: R6, visits: [A119, A110, A148, A29, A45, A146, A82, A132, A15, A111, A9], end: R5, ugv_route: [R6, R5]}
      - {start: R5, visits: [A68, A13, A43, A59, A46, A35, A28, A21, A62, A100, A70, A10, A19], end: R12, ugv_route: [R5, R4, R3, R2, R1, R0, R7, R8, R9, R10, R11, R12, R13, R12]}
      - {start: R12, visits: [A117, A67, A98, A138, A130, A7, A64, A81, A75, A23, A118, A14, A66, A78, A120, A27, A96], end: R14, ugv_route: [R12, R13, R14]}
      - {start: R14, visits: [A2, A50, A85, A71, A1, A17, A41, A58, A0, A93], end: R17, ugv_route: [R14, R15, R16, R17]}
      - {start: R17, visits: [A109, A147, A6, A86, A122, A25, A80, A142], end: R17, ugv_route: [R17]}
      - {start: R17, visits: [A39, A84, A124, A115, A133, A30, A34, A125, A74, A134, A114, A18], end: R15, ugv_route: [R17, R16, R15]}
  U150G28-0002:
    mission_time_s: 31947.17048449359
    mission_time_min: 532.4528414082265
    lower_bound_s: 19621.04396888076
    status: feasible
    solver: toursplit
    version: "0.1.0@f624220+dirty"
    runtime_s: 30.010750539000583
    seed: 0
    stop: "TimeLimit(seconds=30.0)"
    machine: vm-x86_64-2cpu-py3.11.7
    date: "2026-12-15T22:10:05Z"
    bound_solver: exact
    bench: "/tmp/ts-best-out"
    plan:
      - {start: R15, visits: [A23, A53, A82, A103, A147, A22, A128, A83, A37, A96], end: R17, ugv_route: [R15, R16, R17]}
      - {start: R17, visits: [A76, A64, A50, A85, A57, A113, A123, A119], end: R17, ugv_route: [R17]}
      - {start: R17, visits: [A32, A68, A1, A39, A137, A48, A55, A4], end: R14, ugv_route: [R17, R16, R15, R14]}
      - {start: R14, visits: [A36, A7, A5, A79, A89, A65, A129, A45, A115, A78, A107, A148], end: R4, ugv_route: [R14, R13, R12, R11, R10, R9, R8, R7, R0, R1, R2, R3, R4]}
      - {start: R4, visits: [A146, A135, A143, A91, A131, A44, A52, A97, A14, A10], end: R6, ugv_route: [R4, R5, R6]}
      - {start: R6, visits: [A94, A40], end: R6, ugv_route: [R6]}
      - {start: R6, visits: [A12, A125, A122, A71, A106, A62], end: R6, ugv_route: [R6]}
      - {start: R6, visits: [A139, A140, A61, A81, A95, A93, A142, A114, A56, A92, A127], end: R24, ugv_route: [R6, R5, R4, R3, R2, R1, R0, R18, R19, R20, R21, R22, R23, R24]}
      - {start: R24, visits: [A41, A98, A74, A86, A88, A133, A109, A130, A99, A132, A80, A59, A3, A29, A51, A33, A11, A73], end: R12, ugv_route: [R24, R23, R22, R21, R20, R19, R18, R0, R7, R8, R9, R10, R11, R12]}
      - {start: R12, visits: [A90, A24, A69, A54, A13, A6, A121, A134, A112, A46, A30, A67, A116, A35, A104, A118, A72, A43, A108, A28], end: R22, ugv_route: [R12, R11, R10, R9, R8, R7, R0, R18, R19, R20, R21, R22]}
      - {start: R22, visits: [A70, A8, A17, A136, A16, A26, A20], end: R27, ugv_route: [R22, R23, R24, R25, R26, R27]}
      - {start: R27, visits: [A2, A145, A25, A105, A111, A63, A42, A149, A15, A124, A58], end: R27, ugv_route: [R27]}
      - {start: R27, visits: [A18, A101, A31, A49, A102], end: R27, ugv_route: [R27]}
      - {start: R27, visits: [A9, A47, A120, A34, A60, A141, A126, A66, A0], end: R26, ugv_route: [R27, R26]}
      - {start: R26, visits: [A144, A138, A87, A117, A38, A21, A110, A19, A84, A27, A75, A100, A77], end: R2, ugv_route: [R26, R25, R24, R23, R22, R21, R20, R19, R18, R0, R1, R2]}
