instances:
  U150G28-0000:
    mission_time_s: 34324.21975073293
    mission_time_min: 572.0703291788822
    lower_bound_s: 20272.259309077268
    status: feasible
    solver: toursplit
    version: "0.1.0@dcaf33f"
    runtime_s: 29.614290053999866
    seed: 0
    stop: "TimeLimit(seconds=30.0)"
    machine: vm-x86_64-2cpu-py3.11.7
    date: "2026-12-25T16:28:35Z"
    bound_solver: exact
    bench: out/bk30
    plan:
      - {start: R1, visits: [A71, A56, A105, A129, A131, A55], end: R17, ugv_route: [R1, R0, R7, R8, R9, R10, R11, R12, R13, R14, R15, R16, R17]}
      - {start: R17, visits: [A66, A123, A11, A54, A81, A74, A10, A29], end: R17, ugv_route: [R17]}
      - {start: R17, visits: [A31, A50, A98, A107, A69, A16, A25, A73, A90, A109, A77, A65, A119], end: R17, ugv_route: [R17]}
      - {start: R17, visits: [A6, A136, A34, A59, A4, A75, A23, A120, A53, A104, A85], end: R14, ugv_route: [R17, R16, R15, R14]}
      - {start: R14, visits: [A115, A46, A49, A44, A68, A20, A13, A149, A72, A135, A7, A94, A57, A92, A146], end: R10, ugv_route: [R14, R13, R12, R11, R10]}
      - {start: R10, visits: [A47, A88, A43, A103, A37, A2, A18, A124, A9, A76, A63, A112, A122, A82, A39, A45, A26], end: R23, ugv_route: [R10, R9, R8, R7, R0, R18, R19, R20, R21, R22, R23]}
      - {start: R23, visits: [A70, A36, A142, A60, A24, A19, A108, A51, A64, A101, A126], end: R5, ugv_route: [R23, R22, R21, R20, R19, R18, R0, R1, R2, R3, R4, R5]}
      - {start: R5, visits: [A14, A121, A28, A141, A80, A35, A91, A1, A138], end: R6, ugv_route: [R5, R6]}
      - {start: R6, visits: [A148, A87, A99], end: R6, ugv_route: [R6]}
      - {start: R6, visits: [A93, A41, A116, A114], end: R6, ugv_route: [R6]}
      - {start: R6, visits: [A30, A61, A52, A78, A32, A86, A106], end: R6, ugv_route: [R6]}
      - {start: R6, visits: [A102, A127, A33, A89, A134, A38, A139, A128, A100, A147, A130, A143, A125], end: R19, ugv_route: [R6, R5, R4, R3, R2, R1, R0, R18, R19]}
      - {start: R19, visits: [A111, A144, A113, A0, A132, A95, A17, A110, A79], end: R27, ugv_route: [R19, R20, R21, R22, R23, R24, R25, R26, R27]}
      - {start: R27, visits: [A97, A133, A5, A118, A22, A3, A117], end: R27, ugv_route: [R27]}
      - {start: R27, visits: [A140, A67, A48, A40], end: R27, ugv_route: [R27]}
      - {start: R27, visits: [A96, A84, A137, A83, A42, A8, A62, A12, A145, A21, A15, A58, A27], end: R26, ugv_route: [R27, R26]}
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
  U150G28-0003:
    mission_time_s: 34072.354578397586
    mission_time_min: 567.8725763066265
    lower_bound_s: null
    status: feasible
    solver: toursplit
    version: "0.1.0@dcaf33f"
    runtime_s: 30.003765376000956
    seed: 0
    stop: "TimeLimit(seconds=30.0)"
    machine: vm-x86_64-2cpu-py3.11.7
    date: "2026-12-25T16:28:35Z"
    bench: out/bk30
    plan:
      - {start: R23, visits: [A92, A0, A93, A70, A135, A108, A21, A114, A132], end: R27, ugv_route: [R23, R24, R25, R26, R27]}
      - {start: R27, visits: [A25, A103, A127, A12], end: R27, ugv_route: [R27]}
      - {start: R27, visits: [A141, A35, A102, A40], end: R27, ugv_route: [R27]}
      - {start: R27, visits: [A34, A89, A62, A27, A100, A94], end: R27, ugv_route: [R27]}
      - {start: R27, visits: [A87, A80, A139, A57, A38, A123, A75, A104, A83, A53, A44, A148], end: R25, ugv_route: [R27, R26, R25]}
      - {start: R25, visits: [A124, A149, A145, A91, A8, A14, A39, A112, A31], end: R17, ugv_route: [R25, R24, R23, R22, R21, R20, R19, R18, R0, R7, R8, R9, R10, R11, R12, R13, R14, R15, R16, R17]}
      - {start: R17, visits: [A3, A79, A115, A13, A118, A73, A119, A129, A146], end: R17, ugv_route: [R17]}
      - {start: R17, visits: [A37, A86, A107, A143, A28, A85, A97, A30], end: R17, ugv_route: [R17]}
      - {start: R17, visits: [A41, A15, A144, A76, A98, A116, A43, A16, A58], end: R14, ugv_route: [R17, R16, R15, R14]}
      - {start: R14, visits: [A48, A59, A136, A96, A56, A106, A81, A60, A138, A84, A9, A52, A77, A17, A131], end: R9, ugv_route: [R14, R13, R12, R11, R10, R9]}
      - {start: R9, visits: [A82, A32, A61], end: R10, ugv_route: [R9, R10]}
      - {start: R10, visits: [A33, A69, A47, A26, A68, A78, A50, A2, A7, A109, A126, A24, A134, A88], end: R5, ugv_route: [R10, R9, R8, R7, R0, R1, R2, R3, R4, R5]}
      - {start: R5, visits: [A65, A113, A6, A133, A137, A19, A90, A95, A22, A125, A45, A36, A23, A111], end: R21, ugv_route: [R5, R4, R3, R2, R1, R0, R18, R19, R20, R21]}
      - {start: R21, visits: [A120, A101, A72, A140, A5, A10, A117, A46, A67, A105, A74, A122, A18, A63], end: R6, ugv_route: [R21, R20, R19, R18, R0, R1, R2, R3, R4, R5, R6]}
      - {start: R6, visits: [A71, A128, A1, A121, A51, A130, A11, A49, A20, A4, A29, A147, A54, A99], end: R6, ugv_route: [R6]}
      - {start: R6, visits: [A42, A66, A64, A55, A142, A110], end: R6, ugv_route: [R6]}
  U150G28-0004:
    mission_time_s: 33724.07878710123
    mission_time_min: 562.0679797850205
    lower_bound_s: null
    status: feasible
    solver: toursplit
    version: "0.1.0@dcaf33f"
    runtime_s: 30.000976925999566
    seed: 0
    stop: "TimeLimit(seconds=30.0)"
    machine: vm-x86_64-2cpu-py3.11.7
    date: "2026-12-25T16:28:35Z"
    bench: out/bk30
    plan:
      - {start: R24, visits: [A53, A33, A140, A19, A92, A38, A122, A83, A49], end: R27, ugv_route: [R24, R25, R26, R27]}
      - {start: R27, visits: [A43, A137, A98, A7, A93, A132, A58], end: R27, ugv_route: [R27]}
      - {start: R27, visits: [A28, A107, A60, A103, A74, A37, A29, A78, A21], end: R22, ugv_route: [R27, R26, R25, R24, R23, R22]}
      - {start: R22, visits: [A18, A2, A148, A135, A52, A39, A104, A106, A121, A42, A82, A89, A75], end: R22, ugv_route: [R22, R21, R22]}
      - {start: R22, visits: [A51, A100, A40, A131, A20, A146, A96, A14, A117, A0, A55, A112, A54, A119, A11, A80, A99, A63, A9], end: R1, ugv_route: [R22, R21, R20, R19, R18, R0, R7, R8, R9, R8, R7, R0, R1]}
      - {start: R1, visits: [A101, A46, A44, A65, A142, A105, A17, A111, A41, A97, A124, A110, A79], end: R6, ugv_route: [R1, R2, R3, R4, R5, R6]}
      - {start: R6, visits: [A66, A129, A144, A136, A31, A139, A22], end: R6, ugv_route: [R6]}
      - {start: R6, visits: [A87, A81, A118, A48], end: R6, ugv_route: [R6]}
      - {start: R6, visits: [A45, A13, A71, A8, A6, A24, A73], end: R4, ugv_route: [R6, R5, R4]}
      - {start: R4, visits: [A67, A5, A77, A27, A84, A123, A76, A114, A32, A1, A91, A50, A141, A59, A12, A57, A4, A62], end: R15, ugv_route: [R4, R3, R2, R1, R0, R7, R8, R9, R10, R11, R12, R13, R14, R15]}
      - {start: R15, visits: [A143, A64, A102, A85, A15, A70, A23, A147, A90, A68, A69, A10, A120, A47], end: R13, ugv_route: [R15, R14, R13]}
      - {start: R13, visits: [A109, A126, A25, A30], end: R17, ugv_route: [R13, R14, R15, R16, R17]}
      - {start: R17, visits: [A94, A56, A26, A130, A134], end: R17, ugv_route: [R17]}
      - {start: R17, visits: [A61, A138, A72, A88], end: R17, ugv_route: [R17]}
      - {start: R17, visits: [A95, A133, A34, A116, A108, A115, A113, A125, A128, A35, A127, A16, A149, A3, A86, A145, A36], end: R14, ugv_route: [R17, R16, R15, R14]}
  U150G28-0005:
    mission_time_s: 33673.48924998951
    mission_time_min: 561.2248208331584
    lower_bound_s: null
    status: feasible
    solver: toursplit
    version: "0.1.0@dcaf33f"
    runtime_s: 30.013727542995184
    seed: 0
    stop: "TimeLimit(seconds=30.0)"
    machine: vm-x86_64-2cpu-py3.11.7
    date: "2026-12-25T16:28:35Z"
    bench: out/bk30
    plan:
      - {start: R0, visits: [A80, A15, A55, A137, A102, A72, A16, A56, A132, A106, A42, A73], end: R17, ugv_route: [R0, R7, R8, R9, R10, R11, R12, R13, R14, R15, R16, R17]}
      - {start: R17, visits: [A8, A60, A131, A6, A130, A1, A144, A105, A82], end: R17, ugv_route: [R17]}
      - {start: R17, visits: [A12, A114, A0, A83, A94, A50], end: R17, ugv_route: [R17]}
      - {start: R17, visits: [A13, A53, A70, A46, A149, A74, A145, A135, A7, A141], end: R15, ugv_route: [R17, R16, R15]}
      - {start: R15, visits: [A76, A54], end: R13, ugv_route: [R15, R14, R13]}
      - {start: R13, visits: [A139, A22, A118, A52, A93, A71, A32, A17], end: R6, ugv_route: [R13, R12, R11, R10, R9, R8, R7, R0, R1, R2, R3, R4, R5, R6]}
      - {start: R6, visits: [A5, A117, A61, A29, A40, A44, A142, A34, A103, A36], end: R6, ugv_route: [R6]}
      - {start: R6, visits: [A25, A10, A133, A33, A67, A49, A100, A127, A111, A97, A123, A20], end: R6, ugv_route: [R6]}
      - {start: R6, visits: [A2, A31, A48, A107, A51, A148, A24, A59, A27], end: R23, ugv_route: [R6, R5, R4, R3, R2, R1, R0, R18, R19, R20, R21, R22, R23]}
      - {start: R23, visits: [A64, A35, A43, A112, A85, A108, A39, A21, A125], end: R27, ugv_route: [R23, R24, R25, R26, R27]}
      - {start: R27, visits: [A86, A57, A62, A68, A14, A140, A143, A129, A136, A128, A101], end: R27, ugv_route: [R27]}
      - {start: R27, visits: [A9, A45, A37, A121, A98], end: R27, ugv_route: [R27]}
      - {start: R27, visits: [A4, A79, A26, A104, A119, A18, A69, A28, A87, A109, A75, A99, A95, A92, A91], end: R9, ugv_route: [R27, R26, R25, R24, R23, R22, R21, R20, R19, R18, R0, R7, R8, R9]}
      - {start: R9, visits: [A65, A113, A41, A110, A124, A78, A134, A38], end: R4, ugv_route: [R9, R8, R7, R0, R1, R2, R3, R4]}
      - {start: R4, visits: [A81, A147, A115, A88, A3, A30, A23, A47, A63, A146], end: R22, ugv_route: [R4, R3, R2, R1, R0, R18, R19, R20, R21, R22]}
      - {start: R22, visits: [A116, A84, A11, A77, A96, A138, A90, A120, A19, A126, A122, A89, A66, A58], end: R25, ugv_route: [R22, R23, R24, R25]}
  U150G28-0006:
    mission_time_s: 35721.54276383278
    mission_time_min: 595.3590460638796
    lower_bound_s: null
    status: feasible
    solver: toursplit
    version: "0.1.0@dcaf33f"
    runtime_s: 29.99938671199925
    seed: 0
    stop: "TimeLimit(seconds=30.0)"
    machine: vm-x86_64-2cpu-py3.11.7
    date: "2026-12-25T16:28:35Z"
    bench: out/bk30
    plan:
      - {start: R13, visits: [A2, A100, A12, A83, A64, A138, A89, A93, A105, A38, A118, A145, A48, A6, A121], end: R20, ugv_route: [R13, R12, R11, R10, R9, R8, R7, R0, R18, R19, R20, R21, R20]}
      - {start: R20, visits: [A4, A55, A0, A101, A91, A18, A28, A59, A26, A130, A23, A25, A41, A56, A54, A16, A142], end: R6, ugv_route: [R20, R19, R18, R0, R1, R2, R3, R4, R5, R6]}
      - {start: R6, visits: [A34, A63, A14, A96, A37, A104, A53, A1], end: R6, ugv_route: [R6]}
      - {start: R6, visits: [A69, A17, A58, A22, A21, A102, A74, A11, A136], end: R6, ugv_route: [R6]}
      - {start: R6, visits: [A78, A77, A49, A87, A119, A67, A113], end: R6, ugv_route: [R6]}
      - {start: R6, visits: [A86, A103, A92, A70, A52, A9, A15, A98, A81, A146, A7], end: R2, ugv_route: [R6, R5, R4, R3, R2]}
      - {start: R2, visits: [A32, A3], end: R1, ugv_route: [R2, R1]}
      - {start: R1, visits: [A140, A65, A75, A45, A147, A60, A50, A80, A134, A108], end: R15, ugv_route: [R1, R0, R7, R8, R9, R10, R11, R12, R13, R14, R15]}
      - {start: R15, visits: [A112], end: R17, ugv_route: [R15, R16, R17]}
      - {start: R17, visits: [A139], end: R17, ugv_route: [R17]}
      - {start: R17, visits: [A71, A79, A62, A127, A110, A111], end: R17, ugv_route: [R17]}
      - {start: R17, visits: [A126, A84, A135, A13, A143, A5, A141, A88, A27], end: R12, ugv_route: [R17, R16, R15, R14, R13, R12]}
      - {start: R12, visits: [A114, A125, A47, A68, A39, A120, A85, A10, A51, A46, A97, A43, A144, A137, A132, A31, A128, A72], end: R24, ugv_route: [R12, R11, R10, R9, R8, R7, R0, R18, R19, R20, R21, R22, R23, R24]}
      - {start: R24, visits: [A44, A133, A106, A122, A148], end: R27, ugv_route: [R24, R25, R26, R27]}
      - {start: R27, visits: [A57, A107, A29, A123, A42], end: R27, ugv_route: [R27]}
      - {start: R27, visits: [A124, A94, A8, A66, A61, A109, A40, A149, A117, A24, A33], end: R27, ugv_route: [R27]}
      - {start: R27, visits: [A129, A82, A35, A131, A76, A95, A19, A73, A20, A115, A99, A116, A36, A90, A30], end: R27, ugv_route: [R27]}
  U150G28-0007:
    mission_time_s: 36469.69251775016
    mission_time_min: 607.8282086291694
    lower_bound_s: null
    status: feasible
    solver: toursplit
    version: "0.1.0@dcaf33f"
    runtime_s: 30.00400386199908
    seed: 0
    stop: "TimeLimit(seconds=30.0)"
    machine: vm-x86_64-2cpu-py3.11.7
    date: "2026-12-25T16:28:35Z"
    bench: out/bk30
    plan:
      - {start: R24, visits: [A57, A38, A85, A96, A78, A135], end: R26, ugv_route: [R24, R25, R26, R27, R26]}
      - {start: R26, visits: [A114, A84, A17, A122], end: R27, ugv_route: [R26, R27]}
      - {start: R27, visits: [A87, A8, A29, A2, A140], end: R27, ugv_route: [R27]}
      - {start: R27, visits: [A9, A35, A129, A42, A41, A66, A20, A100], end: R27, ugv_route: [R27]}
      - {start: R27, visits: [A86, A127], end: R27, ugv_route: [R27]}
      - {start: R27, visits: [A111, A118, A101], end: R27, ugv_route: [R27]}
      - {start: R27, visits: [A55, A132, A149, A107, A18, A58, A146, A143, A45, A46, A97], end: R23, ugv_route: [R27, R26, R25, R24, R23]}
      - {start: R23, visits: [A33, A54, A50, A15, A82, A68, A16, A69, A48, A83, A91, A136, A70, A72, A0], end: R0, ugv_route: [R23, R22, R21, R20, R19, R18, R0, R1, R0]}
      - {start: R0, visits: [A113, A19, A67, A3, A116, A75, A131], end: R11, ugv_route: [R0, R7, R8, R9, R10, R11]}
      - {start: R11, visits: [A25, A105, A95, A74, A79, A64, A71, A10, A11, A120], end: R6, ugv_route: [R11, R10, R9, R8, R7, R0, R1, R2, R3, R4, R5, R6]}
      - {start: R6, visits: [A137, A103, A28, A5, A81, A12, A61, A47, A106], end: R6, ugv_route: [R6]}
      - {start: R6, visits: [A31, A121, A60, A117, A125, A108, A93, A112, A26, A98, A56, A89], end: R4, ugv_route: [R6, R5, R4]}
      - {start: R4, visits: [A7, A92, A14, A99, A128, A23, A63, A62, A77, A22, A88, A90, A49, A37, A40, A147, A27, A138, A133], end: R12, ugv_route: [R4, R3, R2, R1, R0, R7, R8, R9, R10, R11, R12]}
      - {start: R12, visits: [A124], end: R12, ugv_route: [R12]}
      - {start: R12, visits: [A80, A13, A104, A32, A4, A119, A123, A51, A1, A141, A65, A145, A148, A52, A139, A36, A76], end: R17, ugv_route: [R12, R13, R14, R15, R16, R17]}
      - {start: R17, visits: [A24, A43, A115], end: R17, ugv_route: [R17]}
      - {start: R17, visits: [A142, A73, A39, A6, A30], end: R17, ugv_route: [R17]}
      - {start: R17, visits: [A44, A134, A34, A21, A144, A130, A94, A126, A102, A59], end: R16, ugv_route: [R17, R16]}
      - {start: R16, visits: [A109, A53, A110], end: R15, ugv_route: [R16, R15]}
  U150G28-0008:
    mission_time_s: 27922.915170753065
    mission_time_min: 465.38191951255106
    lower_bound_s: null
    status: feasible
    solver: toursplit
    version: "0.1.0@dcaf33f"
    runtime_s: 30.001586635997228
    seed: 0
    stop: "TimeLimit(seconds=30.0)"
    machine: vm-x86_64-2cpu-py3.11.7
    date: "2026-12-25T16:28:35Z"
    bench: out/bk30
    plan:
      - {start: R20, visits: [A77, A13, A72, A22, A117, A144, A81, A24, A56, A52, A127, A49, A61], end: R6, ugv_route: [R20, R19, R18, R0, R1, R2, R3, R4, R5, R6]}
      - {start: R6, visits: [A8, A15, A88, A128, A114, A119, A58, A98], end: R6, ugv_route: [R6]}
      - {start: R6, visits: [A131, A31, A75, A136, A34, A0, A59], end: R6, ugv_route: [R6]}
      - {start: R6, visits: [A100, A101, A29, A85, A103, A60, A9, A91, A142, A69, A115, A80, A12, A106, A27, A40, A123], end: R12, ugv_route: [R6, R5, R4, R3, R2, R1, R0, R7, R8, R9, R10, R11, R12]}
      - {start: R12, visits: [A84, A19, A111, A30, A74, A121, A64, A118, A23, A82, A135, A18, A147], end: R17, ugv_route: [R12, R13, R14, R15, R16, R17]}
      - {start: R17, visits: [A146, A124, A28, A41, A33, A108, A96], end: R17, ugv_route: [R17]}
      - {start: R17, visits: [A86, A38, A104, A139, A70, A89, A50, A130, A43, A14, A21, A7], end: R14, ugv_route: [R17, R16, R15, R14]}
      - {start: R14, visits: [A63, A126, A68, A47, A65, A54, A94, A4], end: R0, ugv_route: [R14, R13, R12, R11, R10, R9, R8, R7, R0]}
      - {start: R0, visits: [A87, A37, A10, A95, A39, A132, A73, A25, A149, A45, A32, A120, A138, A110, A11, A67], end: R26, ugv_route: [R0, R18, R19, R20, R21, R22, R23, R24, R25, R26]}
      - {start: R26, visits: [A97, A92, A113, A83, A107, A16, A93, A122, A2, A62, A99, A116, A105, A145, A140, A134, A17], end: R27, ugv_route: [R26, R27]}
      - {start: R27, visits: [A44, A125, A48, A51, A3, A5, A137, A1, A79], end: R27, ugv_route: [R27]}
      - {start: R27, visits: [A46, A66, A57, A36, A109, A42, A6, A53, A102, A148, A133, A78], end: R25, ugv_route: [R27, R26, R25]}
      - {start: R25, visits: [A141, A112, A35, A143, A90, A129, A26, A71, A76, A20, A55], end: R19, ugv_route: [R25, R24, R23, R22, R21, R20, R19]}
  U150G28-0009:
    mission_time_s: 38154.610022589564
    mission_time_min: 635.9101670431594
    lower_bound_s: null
    status: feasible
    solver: toursplit
    version: "0.1.0@dcaf33f"
    runtime_s: 30.000082309998106
    seed: 0
    stop: "TimeLimit(seconds=30.0)"
    machine: vm-x86_64-2cpu-py3.11.7
    date: "2026-12-25T16:28:35Z"
    bench: out/bk30
    plan:
      - {start: R17, visits: [A58, A8, A16, A65], end: R17, ugv_route: [R17]}
      - {start: R17, visits: [A102, A123], end: R17, ugv_route: [R17]}
      - {start: R17, visits: [A38, A23, A125, A117, A136], end: R17, ugv_route: [R17]}
      - {start: R17, visits: [A52, A70, A148, A145, A54, A69, A108, A99, A132, A44, A143, A92], end: R15, ugv_route: [R17, R16, R15]}
      - {start: R15, visits: [A95, A97, A98, A78, A10, A19, A18, A118, A84, A88, A68], end: R16, ugv_route: [R15, R16]}
      - {start: R16, visits: [A21, A42, A115, A51, A129, A124, A57, A20, A48, A93, A82, A71, A130, A33], end: R20, ugv_route: [R16, R15, R14, R13, R12, R11, R10, R9, R8, R7, R0, R18, R19, R20]}
      - {start: R20, visits: [A107, A29, A85, A96, A142, A122, A90, A41, A15, A3, A128, A138, A120, A53, A2], end: R12, ugv_route: [R20, R19, R18, R0, R7, R8, R9, R10, R11, R12]}
      - {start: R12, visits: [A101, A121, A87, A94, A141, A83, A104, A35, A137, A25], end: R6, ugv_route: [R12, R11, R10, R9, R8, R7, R0, R1, R2, R3, R4, R5, R6]}
      - {start: R6, visits: [A66, A26, A43, A134, A40, A63, A55, A133], end: R23, ugv_route: [R6, R5, R4, R3, R2, R1, R0, R18, R19, R20, R21, R22, R23]}
      - {start: R23, visits: [A7, A119, A14, A106, A59, A64, A24, A1], end: R27, ugv_route: [R23, R24, R25, R26, R27]}
      - {start: R27, visits: [A114, A73, A62], end: R27, ugv_route: [R27]}
      - {start: R27, visits: [A36, A111, A113, A91], end: R27, ugv_route: [R27]}
      - {start: R27, visits: [A45, A109, A135, A9, A110, A39, A76, A13], end: R24, ugv_route: [R27, R26, R25, R24]}
      - {start: R24, visits: [A47, A103, A6, A60, A79, A56, A146, A86, A131, A4, A22, A31, A46, A126, A75, A80, A77, A11, A81], end: R6, ugv_route: [R24, R23, R22, R21, R20, R19, R18, R0, R1, R2, R3, R4, R5, R6]}
      - {start: R6, visits: [A34, A67, A5, A127], end: R6, ugv_route: [R6]}
      - {start: R6, visits: [A72, A27, A50, A74, A144, A49, A17, A28, A32, A100, A61], end: R6, ugv_route: [R6]}
      - {start: R6, visits: [A149, A0, A30, A37, A147, A116, A12, A89, A112, A139], end: R3, ugv_route: [R6, R5, R4, R3]}
      - {start: R3, visits: [A140, A105], end: R4, ugv_route: [R3, R4]}
  U150G28-0010:
    mission_time_s: 36358.55080034045
    mission_time_min: 605.9758466723408
    lower_bound_s: null
    status: feasible
    solver: toursplit
    version: "0.1.0@dcaf33f"
    runtime_s: 30.001766994995705
    seed: 0
    stop: "TimeLimit(seconds=30.0)"
    machine: vm-x86_64-2cpu-py3.11.7
    date: "2026-12-25T16:28:35Z"
    bench: out/bk30
    plan:
      - {start: R12, visits: [A93, A119, A112, A63, A10, A86, A142, A149, A22, A62], end: R17, ugv_route: [R12, R13, R14, R15, R16, R17]}
      - {start: R17, visits: [A139, A100, A16, A20], end: R17, ugv_route: [R17]}
      - {start: R17, visits: [A46, A136], end: R17, ugv_route: [R17]}
      - {start: R17, visits: [A26, A84, A24, A49, A122, A110, A11, A9, A99], end: R16, ugv_route: [R17, R16]}
      - {start: R16, visits: [A50], end: R16, ugv_route: [R16]}
      - {start: R16, visits: [A15, A5, A34, A79, A19, A143, A82, A29, A90], end: R10, ugv_route: [R16, R15, R14, R13, R12, R11, R10]}
      - {start: R10, visits: [A116, A120, A96, A127, A126], end: R11, ugv_route: [R10, R11]}
      - {start: R11, visits: [A69, A92, A17, A81, A106, A141, A67, A59, A65, A30, A25, A38, A134], end: R25, ugv_route: [R11, R10, R9, R8, R7, R0, R18, R19, R20, R21, R22, R23, R24, R25]}
      - {start: R25, visits: [A103, A35, A32, A108, A27], end: R27, ugv_route: [R25, R26, R27]}
      - {start: R27, visits: [A21, A121, A73, A13, A105, A12, A125], end: R27, ugv_route: [R27]}
      - {start: R27, visits: [A107, A145, A146, A14, A147, A97, A4], end: R27, ugv_route: [R27]}
      - {start: R27, visits: [A131, A2, A39, A129, A23, A41, A76, A87, A53, A118, A47, A85, A104, A109, A40], end: R2, ugv_route: [R27, R26, R25, R24, R23, R22, R21, R20, R19, R18, R0, R1, R2]}
      - {start: R2, visits: [A124, A114, A138, A113, A55, A135, A61, A148], end: R6, ugv_route: [R2, R3, R4, R5, R6]}
      - {start: R6, visits: [A140, A37, A60, A64, A36, A42, A77, A133, A43, A8, A117, A54, A95, A128], end: R6, ugv_route: [R6]}
      - {start: R6, visits: [A70, A68, A88, A91, A89, A123, A111, A33, A28, A74], end: R6, ugv_route: [R6]}
      - {start: R6, visits: [A115, A31, A52, A1, A137], end: R4, ugv_route: [R6, R5, R4]}
      - {start: R4, visits: [A94, A48, A56, A83, A51, A6, A80, A45, A98, A18, A66, A72, A101, A58], end: R25, ugv_route: [R4, R3, R2, R1, R0, R18, R19, R20, R21, R22, R23, R24, R25]}
      - {start: R25, visits: [A144, A75, A7, A130, A132, A102, A78, A44, A57, A71, A3, A0], end: R7, ugv_route: [R25, R24, R23, R22, R21, R20, R19, R18, R0, R7]}
  U150G28-0011:
    mission_time_s: 30960.81768108161
    mission_time_min: 516.0136280180269
    lower_bound_s: null
    status: feasible
    solver: toursplit
    version: "0.1.0@dcaf33f"
    runtime_s: 30.00660406399402
    seed: 0
    stop: "TimeLimit(seconds=30.0)"
    machine: vm-x86_64-2cpu-py3.11.7
    date: "2026-12-25T16:28:35Z"
    bench: out/bk30
    plan:
      - {start: R8, visits: [A39, A41, A104, A68, A21, A19, A130, A44, A115, A51, A102, A92, A50, A81, A66], end: R1, ugv_route: [R8, R7, R0, R1, R2, R3, R4, R5, R4, R3, R2, R1]}
      - {start: R1, visits: [A36, A137, A122, A82, A13, A90], end: R5, ugv_route: [R1, R2, R3, R4, R5]}
      - {start: R5, visits: [A143, A35, A28, A56, A67, A77, A7, A1, A111, A54], end: R6, ugv_route: [R5, R6]}
      - {start: R6, visits: [A45, A78, A42, A131, A70, A106, A129, A136], end: R6, ugv_route: [R6]}
      - {start: R6, visits: [A121, A123, A84, A11, A87, A57, A46], end: R6, ugv_route: [R6]}
      - {start: R6, visits: [A140, A99, A4, A138, A32, A124, A60, A73, A8, A75], end: R23, ugv_route: [R6, R5, R4, R3, R2, R1, R0, R18, R19, R20, R21, R22, R23]}
      - {start: R23, visits: [A145, A125, A139, A109, A61, A0, A101, A18, A113, A127, A85, A103, A119, A20, A30, A34, A14, A74, A126], end: R15, ugv_route: [R23, R22, R21, R20, R19, R18, R0, R7, R8, R9, R10, R11, R12, R13, R14, R15]}
      - {start: R15, visits: [A80, A23, A95, A33, A69, A62, A147, A118, A53, A15], end: R17, ugv_route: [R15, R16, R17]}
      - {start: R17, visits: [A120, A38, A110, A83, A22, A105, A47, A144, A17, A86, A71, A9, A108], end: R13, ugv_route: [R17, R16, R15, R14, R13]}
      - {start: R13, visits: [A132, A49, A88, A24, A10, A27, A5, A29, A26, A93, A79, A91, A16], end: R8, ugv_route: [R13, R12, R11, R10, R9, R8]}
      - {start: R8, visits: [A134, A48, A94, A149, A97, A112, A146, A114, A31, A2, A100, A25, A98, A58], end: R26, ugv_route: [R8, R7, R0, R18, R19, R20, R21, R22, R23, R24, R25, R26]}
      - {start: R26, visits: [A117, A133, A141, A89, A148, A64, A12, A55, A6, A107, A37, A96, A116, A72, A76, A63, A52, A43], end: R26, ugv_route: [R26]}
      - {start: R26, visits: [A142, A128, A135, A59], end: R27, ugv_route: [R26, R27]}
      - {start: R27, visits: [A65, A3, A40], end: R27, ugv_route: [R27]}
  U150G28-0012:
    mission_time_s: 37140.6530941567
    mission_time_min: 619.0108849026117
    lower_bound_s: null
    status: feasible
    solver: toursplit
    version: "0.1.0@dcaf33f"
    runtime_s: 29.998603612002626
    seed: 0
    stop: "TimeLimit(seconds=30.0)"
    machine: vm-x86_64-2cpu-py3.11.7
    date: "2026-12-25T16:28:35Z"
    bench: out/bk30
    plan:
      - {start: R13, visits: [A148, A129, A95, A75, A82, A42, A13], end: R17, ugv_route: [R13, R14, R15, R16, R17]}
      - {start: R17, visits: [A115, A94, A58, A136, A119, A53, A91, A4, A144, A72], end: R17, ugv_route: [R17]}
      - {start: R17, visits: [A117], end: R17, ugv_route: [R17]}
      - {start: R17, visits: [A86, A63, A69, A24], end: R17, ugv_route: [R17]}
      - {start: R17, visits: [A87, A7, A79, A36, A132], end: R13, ugv_route: [R17, R16, R15, R14, R13]}
      - {start: R13, visits: [A122, A133, A137, A121, A125, A85, A8, A0, A78, A59], end: R6, ugv_route: [R13, R12, R11, R10, R9, R8, R7, R0, R1, R2, R3, R4, R5, R6]}
      - {start: R6, visits: [A37, A71, A118, A15, A19, A92, A146, A123, A40], end: R6, ugv_route: [R6]}
      - {start: R6, visits: [A98, A48, A89, A73, A112, A108, A56, A47, A140, A83, A138, A116], end: R11, ugv_route: [R6, R5, R4, R3, R2, R1, R0, R7, R8, R9, R10, R11]}
      - {start: R11, visits: [A96, A109, A145, A44, A99, A143, A46, A16, A131, A49, A106, A110], end: R22, ugv_route: [R11, R10, R9, R8, R7, R0, R18, R19, R20, R21, R22]}
      - {start: R22, visits: [A104, A5, A32, A20, A38, A41, A76, A61, A80, A39, A68, A54, A31], end: R27, ugv_route: [R22, R23, R24, R25, R26, R27]}
      - {start: R27, visits: [A105, A23, A9, A120, A111], end: R27, ugv_route: [R27]}
      - {start: R27, visits: [A57, A60, A67, A74, A45, A29, A50, A2], end: R27, ugv_route: [R27]}
      - {start: R27, visits: [A134, A102, A11, A26, A107, A17, A62, A25, A124, A43, A128, A22], end: R23, ugv_route: [R27, R26, R25, R24, R23]}
      - {start: R23, visits: [A21, A139, A55, A126, A3, A35, A103, A84, A28, A10, A149, A27, A51, A70], end: R20, ugv_route: [R23, R22, R21, R20]}
      - {start: R20, visits: [], end: R19, ugv_route: [R20, R19]}
      - {start: R19, visits: [A113, A141, A18, A33, A90, A66, A135, A1, A6], end: R6, ugv_route: [R19, R18, R0, R1, R2, R3, R4, R5, R6]}
      - {start: R6, visits: [A30, A130, A147, A127, A88], end: R6, ugv_route: [R6]}
      - {start: R6, visits: [A34, A93, A114, A14, A101, A52, A77, A81], end: R2, ugv_route: [R6, R5, R4, R3, R2]}
      - {start: R2, visits: [A64, A100, A97, A142, A65, A12], end: R7, ugv_route: [R2, R1, R0, R7]}
  U150G28-0013:
    mission_time_s: 33949.85046904088
    mission_time_min: 565.8308411506813
    lower_bound_s: null
    status: feasible
    solver: toursplit
    version: "0.1.0@dcaf33f"
    runtime_s: 30.00260406400048
    seed: 0
    stop: "TimeLimit(seconds=30.0)"
    machine: vm-x86_64-2cpu-py3.11.7
    date: "2026-12-25T16:28:35Z"
    bench: out/bk30
    plan:
      - {start: R21, visits: [], end: R20, ugv_route: [R21, R20]}
      - {start: R20, visits: [A30, A26, A73, A45, A88, A61, A140, A105, A28, A143, A112, A72, A107, A139, A122, A111, A25, A4, A115, A85], end: R16, ugv_route: [R20, R19, R18, R0, R7, R8, R9, R10, R11, R12, R13, R14, R15, R16]}
      - {start: R16, visits: [A40, A13, A42, A14], end: R17, ugv_route: [R16, R17]}
      - {start: R17, visits: [A130, A20], end: R17, ugv_route: [R17]}
      - {start: R17, visits: [A146, A17, A66, A104, A18], end: R17, ugv_route: [R17]}
      - {start: R17, visits: [A51, A22, A149, A3, A108, A144, A145, A31, A15], end: R14, ugv_route: [R17, R16, R15, R14]}
      - {start: R14, visits: [A10], end: R14, ugv_route: [R14]}
      - {start: R14, visits: [A118, A63, A136, A91, A60, A1, A137, A125, A49, A77, A79, A32], end: R8, ugv_route: [R14, R13, R12, R11, R10, R9, R8]}
      - {start: R8, visits: [A109, A70, A9, A132, A80, A82, A147, A47, A69, A19, A83, A96, A62, A134, A89, A29], end: R27, ugv_route: [R8, R7, R0, R18, R19, R20, R21, R22, R23, R24, R25, R26, R27]}
      - {start: R27, visits: [A133, A81, A135, A78, A103, A7, A16, A34, A33, A37, A46, A2, A138], end: R27, ugv_route: [R27]}
      - {start: R27, visits: [A12, A123, A54, A0, A117, A44, A71, A92, A41], end: R23, ugv_route: [R27, R26, R25, R24, R23]}
      - {start: R23, visits: [A95, A11, A126, A50, A56, A68, A131, A97, A128, A52, A106], end: R27, ugv_route: [R23, R24, R25, R26, R27]}
      - {start: R27, visits: [A8, A58, A141, A100, A114, A38, A43, A67, A64, A90, A113, A35], end: R3, ugv_route: [R27, R26, R25, R24, R23, R22, R21, R20, R19, R18, R0, R1, R2, R3]}
      - {start: R3, visits: [A93, A87, A39, A99, A86, A119, A55, A84, A116, A65, A127], end: R6, ugv_route: [R3, R4, R5, R6]}
      - {start: R6, visits: [A57, A59, A27, A36, A24, A124, A120, A53, A142], end: R6, ugv_route: [R6]}
      - {start: R6, visits: [A76, A101, A5, A6, A21, A23, A98], end: R6, ugv_route: [R6]}
      - {start: R6, visits: [A74, A75, A121, A94, A48, A102, A110, A129, A148], end: R5, ugv_route: [R6, R5]}
  U150G28-0014:
    mission_time_s: 33059.45421395027
    mission_time_min: 550.9909035658378
    lower_bound_s: null
    status: feasible
    solver: toursplit
    version: "0.1.0@dcaf33f"
    runtime_s: 29.999792363996676
    seed: 0
    stop: "TimeLimit(seconds=30.0)"
    machine: vm-x86_64-2cpu-py3.11.7
    date: "2026-12-25T16:28:35Z"
    bench: out/bk30
    plan:
      - {start: R24, visits: [A11, A47, A147, A88, A89, A55, A98, A146, A39, A16, A22, A62], end: R10, ugv_route: [R24, R23, R22, R21, R20, R19, R18, R0, R7, R8, R9, R10]}
      - {start: R10, visits: [A108, A124, A83, A90, A59, A82, A109, A95, A145, A75, A28], end: R17, ugv_route: [R10, R11, R12, R13, R14, R15, R16, R17]}
      - {start: R17, visits: [A119, A70, A50, A100, A51, A65, A126, A77, A93, A67, A73], end: R12, ugv_route: [R17, R16, R15, R14, R13, R12]}
      - {start: R12, visits: [A44, A87, A54, A9, A86, A63, A37], end: R17, ugv_route: [R12, R13, R14, R15, R16, R17]}
      - {start: R17, visits: [A113, A142, A78, A42, A19, A136, A61, A2], end: R17, ugv_route: [R17]}
      - {start: R17, visits: [A148, A123, A129, A30, A91, A3, A116, A4, A41, A140, A8, A106, A120], end: R14, ugv_route: [R17, R16, R15, R14]}
      - {start: R14, visits: [A12, A125, A110, A26, A53, A111, A149, A122, A104, A15, A96, A115, A13, A57, A80], end: R0, ugv_route: [R14, R13, R12, R11, R10, R9, R8, R7, R0]}
      - {start: R0, visits: [A43, A103, A121, A66, A105, A35, A144, A84], end: R27, ugv_route: [R0, R18, R19, R20, R21, R22, R23, R24, R25, R26, R27]}
      - {start: R27, visits: [A29, A85, A64, A94, A33, A137, A18, A132, A10], end: R27, ugv_route: [R27]}
      - {start: R27, visits: [A21, A32, A60, A107, A114, A34, A117, A1, A81, A6, A101, A38], end: R22, ugv_route: [R27, R26, R25, R24, R23, R22]}
      - {start: R22, visits: [A118, A139, A74, A92, A127, A72, A40, A138, A141, A56, A99, A7, A20, A102], end: R6, ugv_route: [R22, R21, R20, R19, R18, R0, R1, R2, R3, R4, R5, R6]}
      - {start: R6, visits: [A48, A52, A23, A79, A46, A130, A0, A14], end: R6, ugv_route: [R6]}
      - {start: R6, visits: [A112, A128, A49, A31], end: R6, ugv_route: [R6]}
      - {start: R6, visits: [A133, A68, A135, A69, A24, A25, A36], end: R6, ugv_route: [R6]}
      - {start: R6, visits: [A71, A5, A143, A45, A134, A131, A17, A27, A58, A76, A97], end: R6, ugv_route: [R6]}
  U150G28-0015:
    mission_time_s: 34739.960694740446
    mission_time_min: 578.9993449123408
    lower_bound_s: null
    status: feasible
    solver: toursplit
    version: "0.1.0@dcaf33f"
    runtime_s: 30.000089551998826
    seed: 0
    stop: "TimeLimit(seconds=30.0)"
    machine: vm-x86_64-2cpu-py3.11.7
    date: "2026-12-25T16:28:35Z"
    bench: out/bk30
    plan:
      - {start: R14, visits: [A57, A59, A1, A130, A41, A139, A118, A56, A36, A135], end: R17, ugv_route: [R14, R15, R16, R17]}
      - {start: R17, visits: [A98, A22, A114, A21], end: R17, ugv_route: [R17]}
      - {start: R17, visits: [A69, A77], end: R17, ugv_route: [R17]}
      - {start: R17, visits: [A143, A87, A18, A33, A88, A133, A61, A27, A85, A60, A26, A12, A46], end: R12, ugv_route: [R17, R16, R15, R14, R13, R12]}
      - {start: R12, visits: [A52, A10, A99, A29, A96, A74, A117, A137, A66, A129, A95], end: R6, ugv_route: [R12, R11, R10, R9, R8, R7, R0, R1, R2, R3, R4, R5, R6]}
      - {start: R6, visits: [A136, A3, A11, A97, A45, A113, A91, A80, A4], end: R6, ugv_route: [R6]}
      - {start: R6, visits: [A44, A65, A90, A2, A146, A106, A116, A108, A132, A101, A42, A120], end: R4, ugv_route: [R6, R5, R4]}
      - {start: R4, visits: [A13, A109, A92, A47, A127, A37, A38, A122, A149, A20, A107, A131, A72, A49, A31, A110], end: R27, ugv_route: [R4, R3, R2, R1, R0, R18, R19, R20, R21, R22, R23, R24, R25, R26, R27]}
      - {start: R27, visits: [A144, A5, A64, A40, A73], end: R27, ugv_route: [R27]}
      - {start: R27, visits: [A7, A0, A123, A34, A145, A138, A141], end: R27, ugv_route: [R27]}
      - {start: R27, visits: [A25, A148, A121, A112, A140, A53], end: R27, ugv_route: [R27]}
      - {start: R27, visits: [A119, A81, A67, A93, A19, A111], end: R27, ugv_route: [R27]}
      - {start: R27, visits: [A126, A50, A84, A89, A55, A28, A100, A39, A94, A75, A8, A6, A71, A142, A9, A51], end: R23, ugv_route: [R27, R26, R25, R24, R23]}
      - {start: R23, visits: [A48, A35, A115], end: R21, ugv_route: [R23, R22, R21]}
      - {start: R21, visits: [A78, A30, A134, A82, A23, A103, A54, A102, A147, A17, A83, A86], end: R1, ugv_route: [R21, R20, R19, R18, R0, R1]}
      - {start: R1, visits: [A62, A43, A124, A63, A128, A105, A70, A104, A24, A15, A32, A58, A76, A68, A16, A79, A14, A125], end: R2, ugv_route: [R1, R2]}
  U150G28-0016:
    mission_time_s: 33699.10623538413
    mission_time_min: 561.6517705897355
    lower_bound_s: null
    status: feasible
    solver: toursplit
    version: "0.1.0@dcaf33f"
    runtime_s: 29.997208818000217
    seed: 0
    stop: "TimeLimit(seconds=30.0)"
    machine: vm-x86_64-2cpu-py3.11.7
    date: "2026-12-25T16:28:35Z"
    bench: out/bk30
    plan:
      - {start: R9, visits: [A60], end: R12, ugv_route: [R9, R10, R11, R12]}
      - {start: R12, visits: [A90, A11, A82, A24, A83, A132, A62, A45, A59, A51, A63, A118, A130, A13, A1], end: R15, ugv_route: [R12, R13, R14, R15]}
      - {start: R15, visits: [A41, A48, A95, A55, A15, A123, A16, A23, A121, A9], end: R17, ugv_route: [R15, R16, R17]}
      - {start: R17, visits: [A87, A57, A77, A85, A88, A3, A50, A114, A91, A54], end: R17, ugv_route: [R17]}
      - {start: R17, visits: [A86, A61, A141, A98, A99, A52, A96, A73], end: R9, ugv_route: [R17, R16, R15, R14, R13, R12, R11, R10, R9]}
      - {start: R9, visits: [A43, A42, A29, A139, A127, A26, A38, A75, A66, A39, A145, A128, A138, A72, A35, A20, A135, A129, A110, A79], end: R27, ugv_route: [R9, R8, R7, R0, R18, R19, R20, R21, R22, R23, R24, R25, R26, R27]}
      - {start: R27, visits: [A70, A53, A81, A94, A101, A142, A27, A125], end: R27, ugv_route: [R27]}
      - {start: R27, visits: [A149, A93, A68, A147, A49, A6, A119, A84], end: R27, ugv_route: [R27]}
      - {start: R27, visits: [A0, A126, A100, A117, A40, A111], end: R25, ugv_route: [R27, R26, R25]}
      - {start: R25, visits: [A108, A7, A124, A131, A133, A134], end: R22, ugv_route: [R25, R24, R23, R22]}
      - {start: R22, visits: [A104, A22, A146, A4, A21, A69, A148, A37, A71, A106, A28], end: R8, ugv_route: [R22, R21, R20, R19, R18, R0, R7, R8]}
      - {start: R8, visits: [A113, A47, A12, A89, A5, A120, A44, A97, A136, A18, A56], end: R6, ugv_route: [R8, R7, R0, R1, R2, R3, R4, R5, R6]}
      - {start: R6, visits: [A112, A58, A92, A14, A109, A122, A32], end: R6, ugv_route: [R6]}
      - {start: R6, visits: [A105, A115, A78, A34, A67, A19, A107, A103], end: R6, ugv_route: [R6]}
      - {start: R6, visits: [A64, A46, A33, A31, A65, A116, A76], end: R6, ugv_route: [R6]}
      - {start: R6, visits: [A30, A17, A2, A137, A143, A80, A140, A102, A25, A10, A144, A8, A74], end: R3, ugv_route: [R6, R5, R4, R3]}
      - {start: R3, visits: [A36], end: R3, ugv_route: [R3]}
  U150G28-0017:
    mission_time_s: 35431.21743343083
    mission_time_min: 590.5202905571805
    lower_bound_s: null
    status: feasible
    solver: toursplit
    version: "0.1.0@dcaf33f"
    runtime_s: 30.00479211899801
    seed: 0
    stop: "TimeLimit(seconds=30.0)"
    machine: vm-x86_64-2cpu-py3.11.7
    date: "2026-12-25T16:28:35Z"
    bench: out/bk30
    plan:
      - {start: R25, visits: [A75, A134, A100, A31, A129, A82], end: R27, ugv_route: [R25, R26, R27]}
      - {start: R27, visits: [A20, A109, A99, A138], end: R27, ugv_route: [R27]}
      - {start: R27, visits: [A95, A125, A76, A38], end: R26, ugv_route: [R27, R26]}
      - {start: R26, visits: [A92, A39, A1, A84, A131, A30, A88, A67, A45, A40, A52], end: R22, ugv_route: [R26, R25, R24, R23, R22]}
      - {start: R22, visits: [A15, A9, A78, A147, A101, A146, A105, A113, A93, A137, A41, A112, A10, A130], end: R16, ugv_route: [R22, R21, R20, R19, R18, R0, R7, R8, R9, R10, R11, R12, R13, R14, R15, R16]}
      - {start: R16, visits: [A25, A97, A149, A8, A2, A34, A66], end: R17, ugv_route: [R16, R17]}
      - {start: R17, visits: [A28, A85, A148, A108], end: R17, ugv_route: [R17]}
      - {start: R17, visits: [A141, A5, A87, A36], end: R17, ugv_route: [R17]}
      - {start: R17, visits: [A50, A13, A7, A98, A94, A139], end: R15, ugv_route: [R17, R16, R15, R14, R15]}
      - {start: R15, visits: [A127, A72, A63, A65, A132, A23, A142, A3, A81, A27], end: R12, ugv_route: [R15, R14, R13, R12]}
      - {start: R12, visits: [A133, A48, A83, A119, A59, A73, A6, A61, A19, A115, A32, A64, A57, A123, A143, A145, A24, A120, A14, A117], end: R2, ugv_route: [R12, R11, R10, R9, R8, R7, R0, R1, R2]}
      - {start: R2, visits: [A43, A80, A135, A79, A124, A126, A37, A33, A69, A51, A91, A70], end: R6, ugv_route: [R2, R3, R4, R5, R6]}
      - {start: R6, visits: [A16, A104, A56, A12, A4, A11, A121, A55, A89, A0], end: R6, ugv_route: [R6]}
      - {start: R6, visits: [A71, A107, A102, A90, A58, A140], end: R6, ugv_route: [R6]}
      - {start: R6, visits: [A60, A77, A54, A74, A46, A118, A53, A18, A144, A47, A122], end: R19, ugv_route: [R6, R5, R4, R3, R2, R1, R0, R18, R19]}
      - {start: R19, visits: [A114, A116, A44, A17, A29, A68, A35, A136, A111, A42, A62, A26, A103, A86, A106, A96, A128, A22, A49, A110, A21], end: R14, ugv_route: [R19, R18, R0, R7, R8, R9, R10, R11, R12, R13, R14]}
  U150G28-0018:
    mission_time_s: 41010.542242177566
    mission_time_min: 683.5090373696261
    lower_bound_s: null
    status: feasible
    solver: toursplit
    version: "0.1.0@dcaf33f"
    runtime_s: 30.010430687994813
    seed: 0
    stop: "TimeLimit(seconds=30.0)"
    machine: vm-x86_64-2cpu-py3.11.7
    date: "2026-12-25T16:28:35Z"
    bench: out/bk30
    plan:
      - {start: R8, visits: [A137, A127, A88, A76, A97, A15, A139, A87, A45, A140, A34, A117, A68], end: R12, ugv_route: [R8, R9, R10, R11, R12]}
      - {start: R12, visits: [A64, A94, A53, A77, A65, A118, A31, A9, A91, A99, A16, A138], end: R15, ugv_route: [R12, R13, R14, R15, R16, R15]}
      - {start: R15, visits: [A51, A82, A61, A66, A119, A102, A111, A100, A28], end: R17, ugv_route: [R15, R16, R17]}
      - {start: R17, visits: [A33, A98, A103, A39, A67, A123, A70], end: R17, ugv_route: [R17]}
      - {start: R17, visits: [A112, A133, A141, A52, A20, A142, A86, A1], end: R15, ugv_route: [R17, R16, R15]}
      - {start: R15, visits: [A50, A60, A74, A25, A40, A78, A106, A135, A126, A62, A115, A136, A83, A59], end: R19, ugv_route: [R15, R14, R13, R12, R11, R10, R9, R8, R7, R0, R18, R19]}
      - {start: R19, visits: [A132, A0, A101, A134, A130, A29, A81, A104], end: R27, ugv_route: [R19, R20, R21, R22, R23, R24, R25, R26, R27]}
      - {start: R27, visits: [A24, A90, A80, A110], end: R27, ugv_route: [R27]}
      - {start: R27, visits: [A63], end: R27, ugv_route: [R27]}
      - {start: R27, visits: [A146, A21, A145], end: R27, ugv_route: [R27]}
      - {start: R27, visits: [A89, A129, A4, A147], end: R27, ugv_route: [R27]}
      - {start: R27, visits: [A47, A85, A79, A56, A72, A73, A37, A75, A113, A3], end: R26, ugv_route: [R27, R26]}
      - {start: R26, visits: [A11, A27, A10, A122, A35, A58, A71, A120, A19, A116, A8, A121, A49], end: R4, ugv_route: [R26, R25, R24, R23, R22, R21, R20, R19, R18, R0, R1, R2, R3, R4]}
      - {start: R4, visits: [A131, A42, A14, A124, A54, A92, A7, A43, A46, A36], end: R6, ugv_route: [R4, R5, R6]}
      - {start: R6, visits: [A5, A57, A144, A149], end: R6, ugv_route: [R6]}
      - {start: R6, visits: [A105, A2, A108, A6], end: R6, ugv_route: [R6]}
      - {start: R6, visits: [A44, A13, A128, A22, A23], end: R6, ugv_route: [R6]}
      - {start: R6, visits: [A38, A48, A26, A41, A17, A69], end: R23, ugv_route: [R6, R5, R4, R3, R2, R1, R0, R18, R19, R20, R21, R22, R23]}
      - {start: R23, visits: [A148, A55, A93, A96, A32, A12, A107, A114, A125, A18, A30, A109, A95, A84, A143], end: R11, ugv_route: [R23, R22, R21, R20, R19, R18, R0, R7, R8, R9, R10, R11]}
  U150G28-0019:
    mission_time_s: 37830.320745023084
    mission_time_min: 630.5053457503848
    lower_bound_s: null
    status: feasible
    solver: toursplit
    version: "0.1.0@dcaf33f"
    runtime_s: 30.000787713004684
    seed: 0
    stop: "TimeLimit(seconds=30.0)"
    machine: vm-x86_64-2cpu-py3.11.7
    date: "2026-12-25T16:28:35Z"
    bench: out/bk30
    plan:
      - {start: R20, visits: [A89, A99, A126, A23, A43, A19, A42, A36, A95, A38, A4, A129, A68, A115, A138, A73], end: R6, ugv_route: [R20, R19, R18, R0, R1, R2, R3, R4, R5, R6]}
      - {start: R6, visits: [A56, A83, A14, A9, A16, A0, A111, A67], end: R6, ugv_route: [R6]}
      - {start: R6, visits: [A24, A140, A102, A80], end: R6, ugv_route: [R6]}
      - {start: R6, visits: [A37, A25, A85, A86, A62], end: R6, ugv_route: [R6]}
      - {start: R6, visits: [A50, A93, A141, A120, A27, A94], end: R4, ugv_route: [R6, R5, R4]}
      - {start: R4, visits: [A148, A137, A51, A66, A53, A147, A104, A76], end: R8, ugv_route: [R4, R3, R2, R1, R0, R7, R8]}
      - {start: R8, visits: [A109, A15, A44, A46, A48, A90, A6, A101, A10, A118, A45], end: R17, ugv_route: [R8, R9, R10, R11, R12, R13, R14, R15, R16, R17]}
      - {start: R17, visits: [A139, A2, A131, A61, A122, A79, A13, A144], end: R17, ugv_route: [R17]}
      - {start: R17, visits: [A78, A8, A70, A58, A145, A35], end: R17, ugv_route: [R17]}
      - {start: R17, visits: [A98, A113, A55, A72, A91, A77], end: R15, ugv_route: [R17, R16, R15]}
      - {start: R15, visits: [A28, A31, A103, A74, A84, A88, A135, A133, A32], end: R2, ugv_route: [R15, R14, R13, R12, R11, R10, R9, R8, R7, R0, R1, R2]}
      - {start: R2, visits: [A116, A119, A5, A127, A30, A130, A34, A125, A128, A71, A121, A18, A1, A149, A20, A29, A146, A65, A106, A117], end: R24, ugv_route: [R2, R1, R0, R18, R19, R20, R21, R22, R23, R24]}
      - {start: R24, visits: [A108, A132, A21, A82, A11, A63, A105], end: R27, ugv_route: [R24, R25, R26, R27]}
      - {start: R27, visits: [A41, A100, A33, A54, A114, A3, A112, A87, A136], end: R27, ugv_route: [R27]}
      - {start: R27, visits: [A69, A123, A22, A92, A57, A75, A26, A40, A59, A60, A39, A134, A64], end: R27, ugv_route: [R27]}
      - {start: R27, visits: [A12, A96, A81, A17], end: R25, ugv_route: [R27, R26, R25]}
      - {start: R25, visits: [A47, A107, A97, A110, A52, A142, A49, A124, A7, A143], end: R13, ugv_route: [R25, R24, R23, R22, R21, R20, R19, R18, R0, R7, R8, R9, R10, R11, R12, R13]}
