instances:
  U300G28-0000:
    mission_time_s: 43633.98577259982
    mission_time_min: 727.233096209997
    lower_bound_s: 28581.773480627297
    status: feasible
    solver: toursplit
    version: "0.1.0@dcaf33f"
    runtime_s: 30.00201070299954
    seed: 0
    stop: "TimeLimit(seconds=30.0)"
    machine: vm-x86_64-2cpu-py3.11.7
    date: "2026-12-25T16:28:35Z"
    bound_solver: exact
    bench: out/bk30
    plan:
      - {start: R14, visits: [A261, A37, A101, A227, A108, A94], end: R15, ugv_route: [R14, R15]}
      - {start: R15, visits: [A267, A195, A18, A203, A288, A116, A239, A20, A66, A221, A49, A16, A228, A209, A168, A276, A282, A240, A77, A45, A285], end: R17, ugv_route: [R15, R16, R17]}
      - {start: R17, visits: [A219, A296, A158, A275, A112, A185, A152, A254, A150, A114, A283, A30], end: R17, ugv_route: [R17]}
      - {start: R17, visits: [A5, A281, A53, A17, A22, A9, A135, A241, A110, A87, A139, A231], end: R17, ugv_route: [R17]}
      - {start: R17, visits: [A28, A159, A105, A180, A61, A84, A47, A123, A133, A266], end: R17, ugv_route: [R17, R16, R15, R14, R13, R12, R11, R12, R13, R14, R15, R16, R17]}
      - {start: R17, visits: [A148, A165, A179, A273, A299, A79, A270, A23, A243, A255, A201, A212, A29, A14, A44], end: R12, ugv_route: [R17, R16, R15, R14, R13, R12]}
      - {start: R12, visits: [A144, A253, A58, A124, A157, A205, A60, A262, A119, A72, A62, A292, A99, A224, A55, A192, A147], end: R10, ugv_route: [R12, R11, R10]}
      - {start: R10, visits: [A21, A164, A188, A166, A33, A143, A297, A132, A269, A186, A85, A15, A230, A97, A218, A81, A251, A83, A289, A189, A107], end: R27, ugv_route: [R10, R9, R8, R7, R0, R18, R19, R20, R21, R22, R23, R24, R25, R26, R27]}
      - {start: R27, visits: [A226, A248, A181, A140, A109, A130, A197, A125, A26, A183, A156, A0, A272, A196, A265, A291, A190, A36, A187, A103], end: R7, ugv_route: [R27, R26, R25, R24, R23, R22, R21, R20, R19, R18, R0, R7]}
      - {start: R7, visits: [A137, A213, A118, A286, A202, A278, A113, A245, A43, A222, A34, A264, A111, A4, A1, A298, A216, A65, A106, A223, A3, A257, A280, A126, A295, A71, A27, A250, A42, A175], end: R1, ugv_route: [R7, R0, R1]}
      - {start: R1, visits: [A247, A39, A232, A145, A184, A68, A149, A70, A271, A95, A154, A153, A56, A170, A117, A235, A146, A102, A268, A279, A234, A207, A199, A100, A10, A178, A138, A90], end: R6, ugv_route: [R1, R2, R3, R4, R5, R6]}
      - {start: R6, visits: [A104, A24, A48, A198, A220, A162, A7, A141, A246, A169], end: R6, ugv_route: [R6]}
      - {start: R6, visits: [A75, A237, A287, A51, A249, A128, A252, A200, A194, A93, A91], end: R6, ugv_route: [R6]}
      - {start: R6, visits: [A204, A40, A89, A215, A214, A171, A78, A256, A229, A19, A244, A121, A59, A176, A225, A8], end: R6, ugv_route: [R6]}
      - {start: R6, visits: [A134, A151, A86, A6, A67, A217, A238, A80, A182, A13, A263], end: R4, ugv_route: [R6, R5, R4]}
      - {start: R4, visits: [A160, A242, A12, A11, A210, A174, A25, A277, A115, A274, A54, A294, A259, A211, A172, A127, A38, A50, A284, A136], end: R24, ugv_route: [R4, R3, R2, R1, R0, R18, R19, R20, R21, R22, R23, R24]}
      - {start: R24, visits: [A88, A120, A173, A131, A293, A142, A155, A96, A69, A76, A206, A236], end: R27, ugv_route: [R24, R25, R26, R27]}
      - {start: R27, visits: [A35, A46, A73, A32, A290, A208, A2, A98], end: R27, ugv_route: [R27]}
      - {start: R27, visits: [A82, A167, A92, A57, A191, A129, A52, A74, A193, A63], end: R27, ugv_route: [R27]}
      - {start: R27, visits: [A163, A122, A233, A31, A64, A161, A258, A41, A177, A260], end: R27, ugv_route: [R27]}
  U300G28-0001:
    mission_time_s: 49158.86518026157
    mission_time_min: 819.3144196710261
    lower_bound_s: 28561.00542484319
    status: feasible
    solver: toursplit
    version: "0.1.0@f624220+dirty"
    runtime_s: 30.003241174999857
    seed: 0
    stop: "TimeLimit(seconds=30.0)"
    machine: vm-x86_64-2cpu-py3.11.7
    date: "2026-12-15T22:10:06Z"
    bound_solver: exact
    bench: "/tmp/ts-best-out"
    plan:
      - {start: R10, visits: [A31, A119, A140, A285, A174, A35, A272, A105, A159, A211, A175, A145, A270, A5], end: R12, ugv_route: [R10, R11, R12]}
      - {start: R12, visits: [A63, A257, A152, A250, A186, A78, A20, A298, A252, A162, A224, A209, A72, A15, A237, A238, A123, A299, A266, A118], end: R15, ugv_route: [R12, R13, R14, R15]}
      - {start: R15, visits: [A207, A39, A197, A155, A49, A57, A41, A51, A180], end: R17, ugv_route: [R15, R16, R17]}
      - {start: R17, visits: [A125, A258, A108, A288, A124], end: R17, ugv_route: [R17]}
      - {start: R17, visits: [A69, A268, A261, A176, A274, A234, A55, A208, A122, A88, A109, A243], end: R17, ugv_route: [R17]}
      - {start: R17, visits: [A116, A17, A198, A127, A228, A1, A136, A269, A177, A45, A294, A157, A107, A244, A80, A185, A246], end: R14, ugv_route: [R17, R16, R15, R14]}
      - {start: R14, visits: [A279, A271, A240, A52, A68, A115, A267, A172, A106, A30, A22, A117, A67, A48, A160, A235], end: R25, ugv_route: [R14, R13, R12, R11, R10, R9, R8, R7, R0, R18, R19, R20, R21, R22, R23, R24, R25]}
      - {start: R25, visits: [A183, A100, A3, A87, A138, A214, A85, A281], end: R27, ugv_route: [R25, R26, R27]}
      - {start: R27, visits: [A210, A217, A154, A230, A26, A199, A24, A84, A114, A284, A2, A203, A205, A86], end: R23, ugv_route: [R27, R26, R25, R24, R23]}
      - {start: R23, visits: [A167, A71, A98, A146, A215, A79, A4, A193], end: R27, ugv_route: [R23, R24, R25, R26, R27]}
      - {start: R27, visits: [A168, A170, A149, A273, A93, A7, A129], end: R27, ugv_route: [R27, R26, R25, R24, R23, R24, R25, R26, R27]}
      - {start: R27, visits: [A134, A287, A141, A126, A254, A171, A142, A179, A54, A59, A64, A42, A28, A204, A76, A113, A178], end: R26, ugv_route: [R27, R26]}
      - {start: R26, visits: [A14, A280, A233, A132, A164, A200, A195, A188, A173, A135, A241, A295, A283, A60, A19, A212, A218, A220, A0, A40], end: R22, ugv_route: [R26, R25, R24, R23, R22]}
      - {start: R22, visits: [A110], end: R20, ugv_route: [R22, R21, R20]}
      - {start: R20, visits: [A101, A147, A143, A99, A58, A227, A249, A137, A47, A23, A248, A21, A196, A16, A187, A53, A190, A94, A38], end: R2, ugv_route: [R20, R19, R18, R0, R1, R2]}
      - {start: R2, visits: [A253, A131, A36, A61, A13, A226, A74, A239, A12, A77, A44, A6, A297, A82, A292, A265, A242], end: R11, ugv_route: [R2, R1, R0, R7, R8, R9, R10, R11]}
      - {start: R11, visits: [A291, A163, A128, A191, A97, A189, A166, A158, A103, A263, A251, A112, A282, A192, A277, A264, A260, A81, A153], end: R13, ugv_route: [R11, R12, R13]}
      - {start: R13, visits: [A46, A256, A89, A120, A75, A91, A27, A139, A202, A201, A223, A32, A290, A247, A56, A144, A10], end: R5, ugv_route: [R13, R12, R11, R10, R9, R8, R7, R0, R1, R2, R3, R4, R5]}
      - {start: R5, visits: [A34, A216, A219, A148, A130, A286, A221, A184, A8, A83, A169, A96, A255, A245, A229, A161, A181, A65], end: R6, ugv_route: [R5, R6]}
      - {start: R6, visits: [A66, A29, A231, A206, A102], end: R6, ugv_route: [R6]}
      - {start: R6, visits: [A92, A151, A104, A50, A289, A222, A262, A70], end: R6, ugv_route: [R6]}
      - {start: R6, visits: [A150, A259, A275, A25, A33, A194, A165, A182, A278, A43], end: R6, ugv_route: [R6]}
      - {start: R6, visits: [A121, A213, A156, A90, A18, A276, A293, A95, A9, A73, A236, A232, A133, A296, A111, A37, A62, A11, A225], end: R11, ugv_route: [R6, R5, R4, R3, R2, R1, R0, R7, R8, R9, R10, R11]}
  U300G28-0002:
    mission_time_s: 55920.352823511465
    mission_time_min: 932.0058803918578
    lower_bound_s: 29162.038811414805
    status: feasible
    solver: toursplit
    version: "0.1.0@f624220+dirty"
    runtime_s: 30.00178221399983
    seed: 0
    stop: "TimeLimit(seconds=30.0)"
    machine: vm-x86_64-2cpu-py3.11.7
    date: "2026-12-15T22:10:06Z"
    bound_solver: exact
    bench: "/tmp/ts-best-out"
    plan:
      - {start: R16, visits: [A264, A273, A36, A143, A298, A140, A250, A42, A39, A178, A240, A206, A148, A97, A7], end: R11, ugv_route: [R16, R15, R14, R13, R12, R11]}
      - {start: R11, visits: [A91, A81, A257, A187, A40, A182, A287, A177, A23, A70], end: R18, ugv_route: [R11, R10, R9, R8, R7, R0, R18]}
      - {start: R18, visits: [A225, A99, A150, A71, A108, A63, A161, A136, A86, A133, A1], end: R6, ugv_route: [R18, R0, R1, R2, R3, R4, R5, R6]}
      - {start: R6, visits: [A158, A84, A64, A14, A78, A41, A43], end: R6, ugv_route: [R6]}
      - {start: R6, visits: [A263, A60, A13, A290, A137, A153, A145, A38, A281, A20, A5, A27, A93], end: R4, ugv_route: [R6, R5, R4]}
      - {start: R4, visits: [A184, A255, A174, A248, A160, A152, A190, A49, A211, A4, A28, A6, A126, A110, A90, A232, A151, A292], end: R14, ugv_route: [R4, R3, R2, R1, R0, R7, R8, R9, R10, R11, R12, R13, R14]}
      - {start: R14, visits: [A157, A269, A62, A82, A227, A159, A166, A294, A21, A142, A33, A238, A185, A276], end: R9, ugv_route: [R14, R13, R12, R11, R10, R9]}
      - {start: R9, visits: [A168, A101, A12, A197, A3, A73, A53, A285, A92, A46, A16, A25, A117], end: R6, ugv_route: [R9, R8, R7, R0, R1, R2, R3, R4, R5, R6]}
      - {start: R6, visits: [A266, A176, A118, A134], end: R6, ugv_route: [R6]}
      - {start: R6, visits: [A254, A50, A55, A282, A114], end: R6, ugv_route: [R6]}
      - {start: R6, visits: [A44, A58, A274, A199, A146, A15, A113, A154, A47, A80, A181, A138, A284, A61, A8, A56, A116], end: R2, ugv_route: [R6, R5, R4, R3, R2]}
      - {start: R2, visits: [A164, A275, A96, A272, A48, A259, A111, A224, A180, A193, A219, A57, A155, A9, A0, A192, A262, A139], end: R27, ugv_route: [R2, R1, R0, R18, R19, R20, R21, R22, R23, R24, R25, R26, R27]}
      - {start: R27, visits: [A220, A241, A85, A130, A223, A173, A37, A228, A87, A149, A52, A19, A218, A226, A102, A17, A205, A75], end: R23, ugv_route: [R27, R26, R25, R24, R23]}
      - {start: R23, visits: [A120, A237, A195, A54, A265, A163, A119, A162, A194, A297, A22, A252, A188, A289, A271, A230, A128, A68, A279, A94, A79, A26], end: R16, ugv_route: [R23, R22, R21, R20, R19, R18, R0, R7, R8, R9, R10, R11, R12, R13, R14, R15, R16]}
      - {start: R16, visits: [A67, A222, A260, A175, A88, A51, A171, A31, A293, A89, A207], end: R17, ugv_route: [R16, R17]}
      - {start: R17, visits: [A233, A170, A124, A251, A189], end: R17, ugv_route: [R17]}
      - {start: R17, visits: [A253, A95, A147, A235, A156], end: R17, ugv_route: [R17]}
      - {start: R17, visits: [A45, A18, A167, A299, A280, A215, A249], end: R16, ugv_route: [R17, R16]}
      - {start: R16, visits: [A100, A278, A129, A202, A83, A104, A107, A77, A69, A268, A208, A239, A127, A186, A122, A221], end: R13, ugv_route: [R16, R17, R16, R15, R14, R13]}
      - {start: R13, visits: [A242, A283, A72, A261, A210, A216, A217, A247, A165, A201, A144, A183, A65, A135, A74, A35, A98, A32], end: R19, ugv_route: [R13, R12, R11, R10, R9, R8, R7, R0, R18, R19]}
      - {start: R19, visits: [A214, A10, A246, A24, A112, A203, A66, A169, A291, A229, A209, A196, A123, A236, A29, A121], end: R25, ugv_route: [R19, R20, R21, R22, R23, R24, R25]}
      - {start: R25, visits: [A213, A11, A131, A179, A132, A76, A141, A30, A2, A172, A267], end: R27, ugv_route: [R25, R24, R23, R22, R23, R24, R25, R26, R27]}
      - {start: R27, visits: [A245, A258, A256, A270, A198, A103, A244, A106, A105], end: R27, ugv_route: [R27]}
      - {start: R27, visits: [A212, A234, A34, A295, A200, A231, A109], end: R27, ugv_route: [R27]}
      - {start: R27, visits: [A125, A115, A286, A204, A296], end: R27, ugv_route: [R27]}
      - {start: R27, visits: [A243, A59, A288, A277, A191], end: R27, ugv_route: [R27]}
  U300G28-0003:
    mission_time_s: 52045.5691203988
    mission_time_min: 867.4261520066467
    lower_bound_s: null
    status: feasible
    solver: toursplit
    version: "0.1.0@dcaf33f"
    runtime_s: 30.005863767997653
    seed: 0
    stop: "TimeLimit(seconds=30.0)"
    machine: vm-x86_64-2cpu-py3.11.7
    date: "2026-12-25T16:28:35Z"
    bench: out/bk30
    plan:
      - {start: R23, visits: [A107, A249, A250, A258, A177, A66, A286, A90, A137, A132, A209, A124, A248, A231, A299, A155, A164, A64, A224, A148], end: R15, ugv_route: [R23, R22, R21, R20, R19, R18, R0, R7, R8, R9, R10, R11, R12, R13, R14, R15]}
      - {start: R15, visits: [A140, A188, A22, A244, A73, A262, A119, A160, A274, A86, A298, A279, A120, A61, A110, A104, A144], end: R15, ugv_route: [R15]}
      - {start: R15, visits: [], end: R16, ugv_route: [R15, R16]}
      - {start: R16, visits: [A152, A296, A264, A94, A15, A276, A118, A287, A81, A295], end: R17, ugv_route: [R16, R17]}
      - {start: R17, visits: [A218, A30, A256, A280, A69, A214, A50, A197], end: R17, ugv_route: [R17]}
      - {start: R17, visits: [A44, A19, A219, A82, A212], end: R17, ugv_route: [R17]}
      - {start: R17, visits: [A192, A4, A151, A83, A230, A113, A226, A55, A277, A21], end: R17, ugv_route: [R17]}
      - {start: R17, visits: [A182, A114, A12, A121, A27, A285, A143], end: R17, ugv_route: [R17]}
      - {start: R17, visits: [A92, A6, A18, A198, A167, A58, A115, A138, A14, A56, A168, A75, A71, A39, A10, A37, A77, A225, A210, A238, A42, A257, A0, A29, A57], end: R10, ugv_route: [R17, R16, R15, R14, R13, R12, R11, R10]}
      - {start: R10, visits: [A106, A88, A8, A272, A13, A2, A24, A23, A283, A130, A240, A25, A156], end: R6, ugv_route: [R10, R9, R8, R7, R0, R1, R2, R3, R4, R5, R6]}
      - {start: R6, visits: [A193, A95, A265, A60, A229, A234, A11, A125, A54, A175, A135, A52, A246, A67, A78, A9], end: R1, ugv_route: [R6, R5, R4, R3, R2, R1]}
      - {start: R1, visits: [A43, A16, A36, A157, A185, A101, A128, A239, A117], end: R11, ugv_route: [R1, R0, R7, R8, R9, R10, R11]}
      - {start: R11, visits: [A32, A28, A270, A241, A269, A26, A255, A70, A261, A187, A191, A5, A154, A99, A267, A79, A232], end: R6, ugv_route: [R11, R10, R9, R8, R7, R0, R1, R2, R3, R4, R5, R6]}
      - {start: R6, visits: [A150, A186, A109, A206, A111, A202], end: R6, ugv_route: [R6]}
      - {start: R6, visits: [A243, A291, A62, A133, A20, A170, A252, A200, A63, A40, A205, A203, A3], end: R6, ugv_route: [R6]}
      - {start: R6, visits: [A259, A236, A179, A253, A207, A288, A181, A290, A131, A85, A84, A247], end: R6, ugv_route: [R6]}
      - {start: R6, visits: [A145, A208, A116, A147, A100, A51, A215, A284, A139, A275, A141, A228, A227, A173, A153, A34, A112, A1], end: R6, ugv_route: [R6]}
      - {start: R6, visits: [A105, A17, A103, A273, A282, A278, A204, A271, A233, A166, A142, A216, A41, A251, A178], end: R8, ugv_route: [R6, R5, R4, R3, R2, R1, R0, R7, R8]}
      - {start: R8, visits: [A108, A59, A260, A189, A294, A201, A45, A126, A47, A76, A74, A149, A7, A237, A217, A80, A242], end: R26, ugv_route: [R8, R7, R0, R18, R19, R20, R21, R22, R23, R24, R25, R26]}
      - {start: R26, visits: [A68, A211, A245, A129, A223, A136, A33, A293, A165, A222, A184], end: R27, ugv_route: [R26, R27]}
      - {start: R27, visits: [A194, A98], end: R27, ugv_route: [R27]}
      - {start: R27, visits: [A46, A65, A161, A163, A263, A146, A162, A297, A89, A235], end: R27, ugv_route: [R27]}
      - {start: R27, visits: [A102, A180, A91, A159, A220, A221, A268, A292, A158, A213, A93], end: R27, ugv_route: [R27]}
      - {start: R27, visits: [A190, A38, A49, A289, A254, A266, A53, A48, A172, A127, A31, A174, A122, A72, A196, A176], end: R26, ugv_route: [R27, R26]}
      - {start: R26, visits: [A123, A134, A281, A97, A87, A195, A35, A183, A199, A171, A96, A169], end: R27, ugv_route: [R26, R27]}
  U300G28-0004:
    mission_time_s: 47507.713738655606
    mission_time_min: 791.7952289775934
    lower_bound_s: null
    status: feasible
    solver: toursplit
    version: "0.1.0@dcaf33f"
    runtime_s: 30.00516088900622
    seed: 0
    stop: "TimeLimit(seconds=30.0)"
    machine: vm-x86_64-2cpu-py3.11.7
    date: "2026-12-25T16:28:35Z"
    bench: out/bk30
    plan:
      - {start: R6, visits: [A102, A99, A13, A210, A204, A253, A60, A298, A142, A256, A4, A250, A262, A169, A146, A143, A171], end: R4, ugv_route: [R6, R5, R4]}
      - {start: R4, visits: [A75, A23, A226, A274, A257, A272, A79, A164, A8, A296, A119, A161, A45, A280, A282], end: R23, ugv_route: [R4, R3, R2, R1, R0, R18, R19, R20, R21, R22, R23, R24, R23]}
      - {start: R23, visits: [A261, A239, A131, A92, A208, A37, A203, A299, A12, A277, A184, A263, A145, A292], end: R3, ugv_route: [R23, R22, R21, R20, R19, R18, R0, R1, R2, R3]}
      - {start: R3, visits: [A90, A17, A234, A74, A297, A53, A150, A186, A154, A55, A209, A80, A19, A65, A6], end: R6, ugv_route: [R3, R4, R5, R6]}
      - {start: R6, visits: [A177, A207, A224, A232, A133, A129, A64, A148, A68, A132, A269, A173, A205, A188], end: R10, ugv_route: [R6, R5, R4, R3, R2, R1, R0, R7, R8, R9, R10]}
      - {start: R10, visits: [A153, A290], end: R11, ugv_route: [R10, R11]}
      - {start: R11, visits: [A52, A168, A49, A162, A15, A139, A254, A237, A125, A181, A3, A93, A243, A110, A197, A170], end: R13, ugv_route: [R11, R12, R13]}
      - {start: R13, visits: [A67, A103, A122, A101, A227, A235, A166, A25, A51, A28, A212, A83, A14, A156], end: R16, ugv_route: [R13, R14, R15, R16]}
      - {start: R16, visits: [A198, A151, A61, A276], end: R17, ugv_route: [R16, R17]}
      - {start: R17, visits: [A258, A144, A178, A126, A187, A211, A242, A73], end: R17, ugv_route: [R17]}
      - {start: R17, visits: [A118, A5, A56, A252, A136, A127, A281, A54, A230, A247, A32], end: R17, ugv_route: [R17]}
      - {start: R17, visits: [A191, A7, A44, A233, A288, A172], end: R17, ugv_route: [R17]}
      - {start: R17, visits: [A286, A27, A229, A115, A20], end: R17, ugv_route: [R17]}
      - {start: R17, visits: [A182, A260, A82, A50, A9, A185, A57, A165, A194, A2, A279, A33, A221, A18, A141, A223, A59, A71, A158, A30, A140, A138], end: R9, ugv_route: [R17, R16, R15, R14, R13, R12, R11, R10, R9]}
      - {start: R9, visits: [A29, A124, A87, A240, A225, A85, A109, A174, A213, A94, A218, A62, A157, A193, A249, A228, A295, A108, A39, A106], end: R4, ugv_route: [R9, R8, R7, R0, R1, R2, R3, R4]}
      - {start: R4, visits: [A0, A248, A66, A163, A246, A196, A22, A116, A107, A1, A271, A189, A278, A46, A202, A128], end: R6, ugv_route: [R4, R5, R6]}
      - {start: R6, visits: [A179, A81, A200, A245, A43, A270, A35, A275, A201], end: R1, ugv_route: [R6, R5, R4, R3, R2, R1]}
      - {start: R1, visits: [A264, A89, A155, A78, A152, A84, A287, A130, A159, A135, A195, A117, A123, A147, A76, A251, A114, A294, A111, A36, A105, A293, A86, A24, A21], end: R25, ugv_route: [R1, R0, R18, R19, R20, R21, R22, R23, R24, R25]}
      - {start: R25, visits: [A231, A255, A88, A273, A167, A285, A217, A97, A63], end: R27, ugv_route: [R25, R26, R27]}
      - {start: R27, visits: [A48, A69, A31, A11, A72, A216, A220, A42, A149, A160, A121, A34, A190, A176, A222, A283, A214, A134], end: R27, ugv_route: [R27]}
      - {start: R27, visits: [A96, A192, A236, A265, A266, A244, A267, A219], end: R27, ugv_route: [R27]}
      - {start: R27, visits: [A113, A175], end: R27, ugv_route: [R27]}
      - {start: R27, visits: [A215, A40, A241, A41, A47, A77, A238, A206, A183, A104, A268, A259, A38, A137, A284], end: R26, ugv_route: [R27, R26]}
      - {start: R26, visits: [A16, A26, A112, A95, A291, A100, A180, A70, A98, A58, A289, A91, A120, A199, A10], end: R24, ugv_route: [R26, R25, R24]}
  U300G28-0005:
    mission_time_s: 52875.21210906714
    mission_time_min: 881.2535351511191
    lower_bound_s: null
    status: feasible
    solver: toursplit
    version: "0.1.0@dcaf33f"
    runtime_s: 30.005094950996863
    seed: 0
    stop: "TimeLimit(seconds=30.0)"
    machine: vm-x86_64-2cpu-py3.11.7
    date: "2026-12-25T16:28:35Z"
    bench: out/bk30
    plan:
      - {start: R8, visits: [A82, A298, A92, A254, A253, A270, A295, A242, A142, A144, A234, A284, A151, A244, A261, A175, A268, A112], end: R14, ugv_route: [R8, R9, R10, R11, R12, R13, R14]}
      - {start: R14, visits: [A99, A211, A58, A293, A139, A173, A184, A79, A48, A249, A17, A167, A94, A201, A264, A198, A34, A81, A118, A247], end: R16, ugv_route: [R14, R15, R16]}
      - {start: R16, visits: [A53, A154, A260, A159, A52], end: R17, ugv_route: [R16, R17]}
      - {start: R17, visits: [A217, A106, A190, A210, A54, A31], end: R17, ugv_route: [R17]}
      - {start: R17, visits: [A88, A69, A166, A163, A67, A227, A21, A155, A27], end: R16, ugv_route: [R17, R16]}
      - {start: R16, visits: [A137, A180, A37, A265, A90, A176, A149, A146, A255, A135, A95, A152, A208, A203, A23, A183, A73, A64, A243, A262, A177, A223, A122], end: R25, ugv_route: [R16, R15, R14, R13, R12, R11, R10, R9, R8, R7, R0, R18, R19, R20, R21, R22, R23, R24, R25]}
      - {start: R25, visits: [A102, A45, A9, A278, A10, A296, A171, A56, A80, A256, A280, A134, A61, A193, A162, A138, A222, A47], end: R26, ugv_route: [R25, R26, R27, R26]}
      - {start: R26, visits: [A22, A233, A196, A191, A272, A281, A120, A283, A273, A291, A245, A15, A86, A104, A49, A93, A7, A145], end: R27, ugv_route: [R26, R27]}
      - {start: R27, visits: [A87, A258, A4, A209, A77, A205, A213], end: R27, ugv_route: [R27]}
      - {start: R27, visits: [A78, A111, A113, A232, A103, A282, A98], end: R27, ugv_route: [R27]}
      - {start: R27, visits: [A274, A84, A231, A197, A26], end: R27, ugv_route: [R27]}
      - {start: R27, visits: [A128, A63, A259, A5, A168, A125, A204, A124], end: R27, ugv_route: [R27]}
      - {start: R27, visits: [A42, A181, A263, A215, A107, A271, A121, A185, A85, A12, A218, A16, A117, A207], end: R22, ugv_route: [R27, R26, R25, R24, R23, R22]}
      - {start: R22, visits: [A109, A32, A130, A30, A51, A141, A229, A200, A65, A279, A6, A287, A25, A206, A62, A55, A276, A66, A19, A239, A36, A96, A76, A275], end: R13, ugv_route: [R22, R21, R20, R19, R18, R0, R7, R8, R9, R10, R11, R12, R13]}
      - {start: R13, visits: [A123, A100, A195, A89, A248, A24, A127, A228, A132, A202, A39, A20, A187, A115, A3, A101], end: R12, ugv_route: [R13, R12]}
      - {start: R12, visits: [A267], end: R12, ugv_route: [R12]}
      - {start: R12, visits: [A216, A74, A182, A220, A194, A131, A277, A294, A224, A129, A219, A165], end: R6, ugv_route: [R12, R11, R10, R9, R8, R7, R0, R1, R2, R3, R4, R5, R6]}
      - {start: R6, visits: [A157, A114, A33, A289, A13, A11, A161, A41, A71], end: R6, ugv_route: [R6]}
      - {start: R6, visits: [A110, A116, A59, A241, A292], end: R6, ugv_route: [R6]}
      - {start: R6, visits: [A299, A212, A143, A269, A8, A158], end: R6, ugv_route: [R6]}
      - {start: R6, visits: [A170, A297, A97, A285, A178, A38, A29, A43, A40, A169, A119], end: R6, ugv_route: [R6]}
      - {start: R6, visits: [A46, A60, A250, A50, A126, A1], end: R20, ugv_route: [R6, R5, R4, R3, R2, R1, R0, R18, R19, R20]}
      - {start: R20, visits: [A57, A105, A266, A189, A91, A2, A140, A214, A156, A240, A246, A72, A14, A251, A236, A288], end: R3, ugv_route: [R20, R19, R18, R0, R1, R2, R3]}
      - {start: R3, visits: [A199, A136, A174, A230, A148, A18, A221, A225, A150, A75, A147, A172], end: R5, ugv_route: [R3, R4, R5]}
      - {start: R5, visits: [A44, A179, A235, A252, A164, A238, A192, A153, A35, A83, A0, A188, A133, A68, A28, A226, A70, A237, A160, A286, A186, A108, A290, A257], end: R10, ugv_route: [R5, R4, R3, R2, R1, R0, R7, R8, R9, R10]}
  U300G28-0006:
    mission_time_s: 45899.432294382015
    mission_time_min: 764.9905382397003
    lower_bound_s: null
    status: feasible
    solver: toursplit
    version: "0.1.0@dcaf33f"
    runtime_s: 30.002781739000056
    seed: 0
    stop: "TimeLimit(seconds=30.0)"
    machine: vm-x86_64-2cpu-py3.11.7
    date: "2026-12-25T16:28:36Z"
    bench: out/bk30
    plan:
      - {start: R27, visits: [A174, A154, A255, A90, A118, A158, A120, A167, A114], end: R27, ugv_route: [R27]}
      - {start: R27, visits: [A112, A107, A119, A263, A171, A288, A3, A42, A247, A187, A218, A29, A166, A85, A290], end: R27, ugv_route: [R27]}
      - {start: R27, visits: [A281, A23, A239, A186, A66, A10, A185, A179, A105, A198, A24, A88, A145], end: R26, ugv_route: [R27, R26]}
      - {start: R26, visits: [A91, A94, A39, A30, A291, A175, A95, A221, A117, A32, A226, A34, A135, A28], end: R23, ugv_route: [R26, R25, R24, R23, R22, R23]}
      - {start: R23, visits: [A78, A138, A208, A60, A37, A170, A283, A35, A17, A205, A52, A298, A238, A248, A285, A31, A21, A57, A246, A264, A108, A53, A20, A50, A77], end: R9, ugv_route: [R23, R22, R21, R20, R19, R18, R0, R7, R8, R9, R10, R9]}
      - {start: R9, visits: [A245, A13, A252, A206, A148, A137, A289, A268, A73, A16, A237, A229, A124, A153, A92, A227, A47, A276, A4, A84, A164, A259], end: R6, ugv_route: [R9, R8, R7, R0, R1, R2, R3, R4, R5, R6]}
      - {start: R6, visits: [A193, A99, A182, A22, A140, A68, A217, A38, A131, A294, A80, A190, A113, A180, A297, A81, A2], end: R5, ugv_route: [R6, R5]}
      - {start: R5, visits: [A270, A155, A219, A200, A70, A71, A127, A104, A274, A11, A142, A279, A296, A25, A141], end: R6, ugv_route: [R5, R6]}
      - {start: R6, visits: [A14, A250, A223, A55, A194, A103, A216, A132, A260], end: R6, ugv_route: [R6]}
      - {start: R6, visits: [A196, A46, A26, A232, A63, A97, A136, A228, A214], end: R6, ugv_route: [R6]}
      - {start: R6, visits: [A271, A110, A111, A192, A72], end: R6, ugv_route: [R6]}
      - {start: R6, visits: [A116, A293, A150, A243, A203, A49, A121, A144, A177, A251, A234, A149, A43, A9, A126, A235], end: R1, ugv_route: [R6, R5, R4, R3, R2, R1]}
      - {start: R1, visits: [A236, A286, A254, A202, A130, A12, A189, A6, A101, A100, A261, A102, A267, A51, A278, A183, A93, A27, A277, A128, A19, A139, A173], end: R17, ugv_route: [R1, R0, R7, R8, R9, R10, R11, R12, R13, R14, R15, R16, R17]}
      - {start: R17, visits: [A280, A275, A79, A181, A244, A62, A272, A197, A69, A44, A147, A106], end: R17, ugv_route: [R17]}
      - {start: R17, visits: [A256, A122, A253, A7, A115, A58, A224, A230, A67, A1, A257, A134, A157], end: R17, ugv_route: [R17]}
      - {start: R17, visits: [A258, A295, A83, A61, A123, A152, A287], end: R17, ugv_route: [R17]}
      - {start: R17, visits: [A125, A266, A284, A33, A15, A162, A201, A169, A151, A48], end: R17, ugv_route: [R17]}
      - {start: R17, visits: [A233, A96, A146, A265, A241, A269, A225, A41, A240, A212, A165, A5, A0, A220, A163], end: R15, ugv_route: [R17, R16, R15]}
      - {start: R15, visits: [A109, A209, A273, A210, A215, A178, A195, A18, A75, A76, A87, A143, A36, A56, A8], end: R11, ugv_route: [R15, R14, R13, R12, R11]}
      - {start: R11, visits: [A211, A45, A89, A222, A282, A74, A213, A249, A242, A161, A172, A188, A98, A59, A292, A65, A262, A64, A156], end: R21, ugv_route: [R11, R10, R9, R8, R7, R0, R18, R19, R20, R21]}
      - {start: R21, visits: [A129, A160, A184, A168, A82, A86, A204, A133, A191, A199, A54, A231, A299, A176, A207, A159, A40], end: R5, ugv_route: [R21, R20, R19, R18, R0, R1, R2, R3, R4, R5]}
  U300G28-0007:
    mission_time_s: 45701.61418627363
    mission_time_min: 761.6935697712272
    lower_bound_s: null
    status: feasible
    solver: toursplit
    version: "0.1.0@dcaf33f"
    runtime_s: 30.003937935005524
    seed: 0
    stop: "TimeLimit(seconds=30.0)"
    machine: vm-x86_64-2cpu-py3.11.7
    date: "2026-12-25T16:28:36Z"
    bench: out/bk30
    plan:
      - {start: R5, visits: [A278, A109, A254, A90, A193, A171, A39, A67, A120, A159, A228, A0, A261, A238, A216, A58, A143], end: R6, ugv_route: [R5, R6]}
      - {start: R6, visits: [A97, A28, A110], end: R6, ugv_route: [R6]}
      - {start: R6, visits: [A77, A289, A160, A137, A18, A51, A139], end: R6, ugv_route: [R6]}
      - {start: R6, visits: [A94, A250, A86, A183, A23, A27, A121, A98, A54, A267], end: R6, ugv_route: [R6]}
      - {start: R6, visits: [A80, A270, A299, A12, A173, A124, A38, A59, A75, A185, A2, A243, A296, A263], end: R4, ugv_route: [R6, R5, R4]}
      - {start: R4, visits: [A128, A236], end: R3, ugv_route: [R4, R3]}
      - {start: R3, visits: [A49, A52, A188, A213, A30, A202, A84, A246, A283, A176, A208, A291, A285, A239, A231, A166, A165, A266, A200, A273, A14, A172, A174, A293, A126], end: R24, ugv_route: [R3, R2, R1, R0, R18, R19, R20, R21, R22, R23, R24]}
      - {start: R24, visits: [A10, A265, A123, A168, A70, A33, A192, A201, A214, A237, A286, A89, A169], end: R27, ugv_route: [R24, R25, R26, R27]}
      - {start: R27, visits: [A156, A118, A65, A245, A232, A281, A255, A206, A175, A207, A135, A253, A274, A79, A154], end: R27, ugv_route: [R27]}
      - {start: R27, visits: [A157, A4, A43, A150, A133, A44, A111, A195, A92, A74], end: R27, ugv_route: [R27]}
      - {start: R27, visits: [A7, A26, A73, A272, A248, A217, A42, A15], end: R27, ugv_route: [R27]}
      - {start: R27, visits: [A240, A167, A148, A284, A251, A181, A219, A196, A194, A32, A11, A8, A82, A276, A282, A288, A292], end: R1, ugv_route: [R27, R26, R25, R24, R23, R22, R21, R20, R19, R18, R0, R1]}
      - {start: R1, visits: [A152, A17, A144, A136, A68, A233, A177, A215, A69, A103, A78, A269, A125, A141, A35, A164, A210, A81, A6, A295, A220, A34, A64], end: R11, ugv_route: [R1, R0, R7, R8, R9, R10, R11]}
      - {start: R11, visits: [A182, A76, A204, A287, A138, A87, A298, A41, A280, A257, A170, A249, A268], end: R16, ugv_route: [R11, R12, R13, R14, R15, R16, R17, R16]}
      - {start: R16, visits: [A129, A234, A209, A146, A95, A197, A179, A122, A127, A106, A297], end: R17, ugv_route: [R16, R17]}
      - {start: R17, visits: [A114, A48, A262, A72, A119, A223, A221, A99, A85], end: R17, ugv_route: [R17]}
      - {start: R17, visits: [A191, A96, A108, A62, A189, A117, A162, A66, A199, A190, A134, A22], end: R17, ugv_route: [R17]}
      - {start: R17, visits: [A222, A55, A61, A180, A57, A264, A1, A5, A145, A140, A275, A149, A205, A83, A230, A247], end: R14, ugv_route: [R17, R16, R15, R14]}
      - {start: R14, visits: [A235, A46, A260, A31, A104, A113, A132, A56, A40, A252, A20, A163, A218, A13, A60, A102, A225, A178, A130, A63], end: R5, ugv_route: [R14, R13, R12, R11, R10, R9, R8, R7, R0, R1, R2, R3, R4, R5]}
      - {start: R5, visits: [A100, A101, A277, A142, A155, A186, A107, A198, A71, A184, A258, A259, A256, A16], end: R23, ugv_route: [R5, R4, R3, R2, R1, R0, R18, R19, R20, R21, R22, R23]}
      - {start: R23, visits: [A50, A226, A45, A244, A294, A116, A19, A161, A211, A212, A53, A36, A271, A88, A115, A93, A242, A131, A47, A227, A29], end: R20, ugv_route: [R23, R22, R21, R20]}
      - {start: R20, visits: [A105, A279, A24, A151, A112, A187, A91, A158, A224, A229, A37, A241, A9, A3, A147, A153, A21, A290, A203, A25], end: R27, ugv_route: [R20, R21, R22, R23, R24, R25, R26, R27]}
  U300G28-0008:
    mission_time_s: 48774.01644569455
    mission_time_min: 812.9002740949092
    lower_bound_s: null
    status: feasible
    solver: toursplit
    version: "0.1.0@dcaf33f"
    runtime_s: 30.002910144998168
    seed: 0
    stop: "TimeLimit(seconds=30.0)"
    machine: vm-x86_64-2cpu-py3.11.7
    date: "2026-12-25T16:28:36Z"
    bench: out/bk30
    plan:
      - {start: R15, visits: [A253, A86, A23, A76, A299, A256, A294, A268, A137, A32, A125, A289], end: R17, ugv_route: [R15, R16, R17]}
      - {start: R17, visits: [A162, A204, A30, A223, A135, A113, A252, A191], end: R17, ugv_route: [R17]}
      - {start: R17, visits: [A134, A20, A173, A33, A15, A119, A129, A102, A123, A13, A235, A85, A39], end: R17, ugv_route: [R17]}
      - {start: R17, visits: [A9, A70, A0, A93, A194, A89], end: R17, ugv_route: [R17]}
      - {start: R17, visits: [A165], end: R17, ugv_route: [R17]}
      - {start: R17, visits: [A74, A264, A283, A211, A217, A92, A120, A222, A177, A81], end: R16, ugv_route: [R17, R16]}
      - {start: R16, visits: [], end: R15, ugv_route: [R16, R15]}
      - {start: R15, visits: [A105, A155, A273, A48, A272, A5, A297, A167, A276, A210, A146, A24, A22, A182, A128, A290, A178, A266, A184, A247], end: R13, ugv_route: [R15, R14, R13]}
      - {start: R13, visits: [A18, A36, A71, A231, A260, A200, A261, A228, A183, A58, A43, A244, A4, A140, A139, A84, A151, A158, A224, A207, A286, A114, A149, A190], end: R12, ugv_route: [R13, R12]}
      - {start: R12, visits: [A25, A175, A229, A296, A109, A236, A40, A148, A47, A263, A31, A277, A189, A196, A49, A248, A52, A270, A37, A195], end: R6, ugv_route: [R12, R11, R10, R9, R8, R7, R0, R1, R2, R3, R4, R5, R6]}
      - {start: R6, visits: [A14, A288, A104, A60, A152, A262, A205, A213, A73, A6, A208, A170, A226, A221], end: R3, ugv_route: [R6, R5, R4, R3]}
      - {start: R3, visits: [A279, A90, A220, A56, A87, A126, A291, A287, A83, A199, A131, A3, A79, A225, A163, A219, A197, A237, A250, A95, A278, A227, A147], end: R20, ugv_route: [R3, R2, R1, R0, R18, R19, R20]}
      - {start: R20, visits: [A26, A180, A216, A44, A239, A295, A63, A45, A82, A2, A281, A122, A72, A249, A168, A19, A274, A215, A57, A16, A110, A269, A61, A97, A141, A169, A265], end: R27, ugv_route: [R20, R21, R22, R23, R24, R25, R26, R27]}
      - {start: R27, visits: [A117, A187, A42, A50, A232, A185, A133, A55, A240, A174, A234, A242, A51], end: R27, ugv_route: [R27]}
      - {start: R27, visits: [A106, A124, A154, A107], end: R27, ugv_route: [R27]}
      - {start: R27, visits: [A127, A230], end: R27, ugv_route: [R27]}
      - {start: R27, visits: [A233, A188, A130, A246, A186, A35, A156, A203, A164, A96], end: R27, ugv_route: [R27]}
      - {start: R27, visits: [A68, A132, A98, A78, A66, A94, A17, A138, A34, A198, A179, A255, A192, A202], end: R26, ugv_route: [R27, R26]}
      - {start: R26, visits: [A206, A181, A259, A77, A21, A254, A99, A201, A7, A142, A41, A284, A150, A118], end: R23, ugv_route: [R26, R25, R24, R23]}
      - {start: R23, visits: [A64, A218, A282, A27, A8, A59, A298, A100, A241, A116, A166, A144, A171, A271, A214], end: R5, ugv_route: [R23, R22, R21, R20, R19, R18, R0, R1, R2, R3, R4, R5]}
      - {start: R5, visits: [A172, A285, A143, A280, A111, A112, A176, A62, A212], end: R6, ugv_route: [R5, R6]}
      - {start: R6, visits: [A108, A53, A193, A136, A65, A28, A160, A157, A10, A115, A275], end: R6, ugv_route: [R6]}
      - {start: R6, visits: [A88, A11, A267, A153, A46, A75, A238, A292, A29, A145, A251], end: R5, ugv_route: [R6, R5]}
      - {start: R5, visits: [A161, A91, A243, A54, A293, A245, A80, A209, A67, A101, A159, A257, A12, A1, A69, A258, A103, A121, A38], end: R8, ugv_route: [R5, R4, R3, R2, R1, R0, R7, R8]}
  U300G28-0009:
    mission_time_s: 50447.174525574665
    mission_time_min: 840.786242092911
    lower_bound_s: null
    status: feasible
    solver: toursplit
    version: "0.1.0@dcaf33f"
    runtime_s: 30.003732236997166
    seed: 0
    stop: "TimeLimit(seconds=30.0)"
    machine: vm-x86_64-2cpu-py3.11.7
    date: "2026-12-25T16:28:36Z"
    bench: out/bk30
    plan:
      - {start: R16, visits: [A189, A291, A185, A195, A6, A101, A46, A67, A274, A94, A62, A225, A28, A36], end: R14, ugv_route: [R16, R15, R14]}
      - {start: R14, visits: [A154, A280, A65, A1, A297, A22, A27, A141, A60, A294, A13, A74, A190, A219, A279, A0], end: R17, ugv_route: [R14, R15, R16, R17]}
      - {start: R17, visits: [A285, A158, A250, A59, A118, A81, A44, A37, A109, A97, A295, A251, A30, A112, A296, A99], end: R18, ugv_route: [R17, R16, R15, R14, R13, R12, R11, R10, R9, R8, R7, R0, R18]}
      - {start: R18, visits: [A211, A93, A77, A229, A245, A143, A131, A194, A151, A21, A107, A267, A110, A255, A254, A286, A187, A92, A2, A179, A224, A24, A227], end: R17, ugv_route: [R18, R0, R7, R8, R9, R10, R11, R12, R13, R14, R15, R16, R17]}
      - {start: R17, visits: [A243, A175, A123, A19, A12, A268, A61, A53, A51, A161], end: R17, ugv_route: [R17]}
      - {start: R17, visits: [A85, A96, A86, A247, A49, A104, A139, A289, A277, A91, A47, A283, A70, A88], end: R17, ugv_route: [R17]}
      - {start: R17, visits: [A240, A64, A82, A177, A241, A163, A105, A176, A95, A87, A78, A282, A262, A23, A290, A156, A228], end: R27, ugv_route: [R17, R16, R15, R14, R13, R12, R11, R10, R9, R8, R7, R0, R18, R19, R20, R21, R22, R23, R24, R25, R26, R27]}
      - {start: R27, visits: [A278], end: R27, ugv_route: [R27]}
      - {start: R27, visits: [A281, A172, A40, A136, A114, A132, A84, A215, A164, A130], end: R27, ugv_route: [R27]}
      - {start: R27, visits: [A275, A223, A263], end: R27, ugv_route: [R27]}
      - {start: R27, visits: [A54, A276, A237, A155, A55, A144, A152], end: R27, ugv_route: [R27]}
      - {start: R27, visits: [A200, A137, A73, A270, A115, A266, A103, A239, A249, A108, A299, A90, A129, A217, A128], end: R26, ugv_route: [R27, R26]}
      - {start: R26, visits: [A18, A287, A76, A133, A209, A248, A230, A264, A208, A146, A183, A148], end: R20, ugv_route: [R26, R25, R24, R23, R22, R21, R20]}
      - {start: R20, visits: [A233, A203, A79, A52, A232, A135, A293, A252, A188, A50, A26, A35, A5, A9, A168, A182, A71], end: R5, ugv_route: [R20, R19, R18, R0, R1, R2, R3, R4, R5]}
      - {start: R5, visits: [A207, A157, A242, A14, A3, A140, A165, A170, A160, A33, A218, A284, A180, A15, A29], end: R25, ugv_route: [R5, R4, R3, R2, R1, R0, R18, R19, R20, R21, R22, R23, R24, R25]}
      - {start: R25, visits: [A201, A98, A272, A120, A116, A244, A10, A150, A32, A167, A191], end: R23, ugv_route: [R25, R24, R23]}
      - {start: R23, visits: [A214, A8, A210, A292, A119, A220, A159, A43, A102, A31, A236, A127, A134, A68, A222, A80, A34, A238], end: R11, ugv_route: [R23, R22, R21, R20, R19, R18, R0, R7, R8, R9, R10, R11]}
      - {start: R11, visits: [A124, A89, A75, A113, A261, A11, A117, A142, A271, A45, A125, A57, A126, A273, A256, A196, A66, A258, A38, A298, A169, A206, A100, A216], end: R5, ugv_route: [R11, R10, R9, R8, R7, R0, R1, R2, R3, R4, R5]}
      - {start: R5, visits: [A205, A246, A213, A56, A25, A83, A145, A41, A174, A186, A204, A269, A149, A17, A162, A106, A221, A166, A138, A63, A173, A4], end: R6, ugv_route: [R5, R6]}
      - {start: R6, visits: [A39, A147, A288, A202, A16, A171, A7, A198, A193, A235, A199, A153, A257, A122, A197, A231], end: R6, ugv_route: [R6]}
      - {start: R6, visits: [A121, A259, A260, A265, A69, A226, A58, A111, A178], end: R6, ugv_route: [R6]}
      - {start: R6, visits: [A234, A42, A184, A72, A181, A20], end: R6, ugv_route: [R6]}
      - {start: R6, visits: [A192, A253, A48, A212], end: R6, ugv_route: [R6]}
  U300G28-0010:
    mission_time_s: 47517.909220934154
    mission_time_min: 791.965153682236
    lower_bound_s: null
    status: feasible
    solver: toursplit
    version: "0.1.0@dcaf33f"
    runtime_s: 30.00195448100567
    seed: 0
    stop: "TimeLimit(seconds=30.0)"
    machine: vm-x86_64-2cpu-py3.11.7
    date: "2026-12-25T16:28:36Z"
    bench: out/bk30
    plan:
      - {start: R22, visits: [], end: R22, ugv_route: [R22]}
      - {start: R22, visits: [], end: R23, ugv_route: [R22, R23]}
      - {start: R23, visits: [A84, A11, A146, A13, A222, A287, A145, A198, A23, A14, A160, A83, A142, A174, A242], end: R27, ugv_route: [R23, R24, R25, R26, R27]}
      - {start: R27, visits: [A2, A267, A229, A243, A175, A207, A163, A86, A299, A201, A123, A20, A158], end: R27, ugv_route: [R27]}
      - {start: R27, visits: [A206, A298, A73, A288, A236, A12, A269, A148, A191, A275, A224], end: R27, ugv_route: [R27]}
      - {start: R27, visits: [A211, A204, A161, A266, A196, A172, A37, A113, A63, A291], end: R27, ugv_route: [R27]}
      - {start: R27, visits: [A62, A29, A69, A131, A97, A144, A101, A85, A178], end: R26, ugv_route: [R27, R26]}
      - {start: R26, visits: [A107, A237, A45, A126, A227, A253, A119, A248, A112, A147, A193, A17, A143, A200, A77, A150, A110, A10, A56, A95], end: R23, ugv_route: [R26, R25, R24, R23]}
      - {start: R23, visits: [A257, A240, A102, A270, A271, A225, A189, A210, A261, A121, A164, A292, A27, A254, A44, A96, A250, A218], end: R7, ugv_route: [R23, R22, R21, R20, R19, R18, R0, R7]}
      - {start: R7, visits: [A156, A41, A279, A81, A118, A155, A195, A138, A151, A230, A51, A256, A22, A98, A15, A8, A296, A235, A42], end: R17, ugv_route: [R7, R8, R9, R10, R11, R12, R13, R14, R15, R16, R17]}
      - {start: R17, visits: [A67, A58, A260, A32, A284, A106, A26, A48, A185], end: R17, ugv_route: [R17]}
      - {start: R17, visits: [A186, A217, A214, A209, A221, A280, A268, A247, A120], end: R17, ugv_route: [R17]}
      - {start: R17, visits: [A24, A149, A297, A241, A40, A159, A276, A66, A177, A92, A264, A246, A6, A43, A87, A168, A262, A52, A139, A184, A173, A72, A64], end: R12, ugv_route: [R17, R16, R15, R14, R13, R12]}
      - {start: R12, visits: [A258, A245, A127, A169, A286, A272, A234, A141, A263, A78, A219, A154, A212, A108, A16, A281, A116, A194, A36, A79, A122, A130, A188, A252], end: R0, ugv_route: [R12, R11, R10, R9, R8, R7, R0]}
      - {start: R0, visits: [A152, A55, A153, A134, A4, A232, A76, A88, A93, A59, A208], end: R21, ugv_route: [R0, R18, R19, R20, R21]}
      - {start: R21, visits: [A80, A157, A278, A166, A187, A190, A167, A274, A31, A180, A213, A28, A74, A128, A19, A202], end: R6, ugv_route: [R21, R20, R19, R18, R0, R1, R2, R3, R4, R5, R6]}
      - {start: R6, visits: [A136, A293, A205, A132, A105, A170, A109, A114, A295, A289, A35, A49, A70, A47, A25, A60, A39, A171], end: R5, ugv_route: [R6, R5]}
      - {start: R5, visits: [A182, A197, A117, A50, A3, A277, A140, A294, A285, A21, A228, A68, A1, A137, A181], end: R6, ugv_route: [R5, R6]}
      - {start: R6, visits: [A111, A251, A124, A46, A33, A199, A290, A183, A129, A162], end: R6, ugv_route: [R6]}
      - {start: R6, visits: [A223, A283, A165, A249, A91, A34, A5, A231, A238, A61, A18, A203, A38], end: R13, ugv_route: [R6, R5, R4, R3, R2, R1, R0, R7, R8, R9, R10, R11, R12, R13]}
      - {start: R13, visits: [A82, A233, A7, A54, A216, A220, A89, A75, A135, A99, A226, A192, A30, A0, A273, A259, A9, A103], end: R15, ugv_route: [R13, R14, R15]}
      - {start: R15, visits: [A90, A115, A133, A239, A179, A71, A94, A57, A65], end: R17, ugv_route: [R15, R16, R17]}
      - {start: R17, visits: [A125, A282, A255, A104, A53], end: R17, ugv_route: [R17]}
      - {start: R17, visits: [A176, A100, A215, A265, A244], end: R17, ugv_route: [R17]}
  U300G28-0011:
    mission_time_s: 50787.315712247975
    mission_time_min: 846.4552618707996
    lower_bound_s: null
    status: feasible
    solver: toursplit
    version: "0.1.0@dcaf33f"
    runtime_s: 30.00344375699933
    seed: 0
    stop: "TimeLimit(seconds=30.0)"
    machine: vm-x86_64-2cpu-py3.11.7
    date: "2026-12-25T16:28:36Z"
    bench: out/bk30
    plan:
      - {start: R11, visits: [A152, A85, A141, A60, A189, A32, A266, A150, A69, A243, A111, A42, A162, A49], end: R17, ugv_route: [R11, R12, R13, R14, R15, R16, R17]}
      - {start: R17, visits: [A5, A92, A274, A62, A241, A8, A55, A121], end: R17, ugv_route: [R17]}
      - {start: R17, visits: [A95, A284, A53, A79], end: R17, ugv_route: [R17]}
      - {start: R17, visits: [A119, A136, A40, A48, A281, A213, A80, A103, A137], end: R17, ugv_route: [R17]}
      - {start: R17, visits: [A43, A232, A128, A237, A186, A154, A173, A9, A219, A10, A147, A218], end: R17, ugv_route: [R17]}
      - {start: R17, visits: [A2, A261, A178, A142, A132, A298, A235, A181, A149, A44, A1, A22, A114, A58, A115, A165, A72, A227, A77, A231, A47], end: R15, ugv_route: [R17, R16, R15]}
      - {start: R15, visits: [A216, A169, A81, A130, A214, A195, A182, A98, A279, A262, A206, A101, A278, A170, A160, A135, A144, A11, A229, A267], end: R2, ugv_route: [R15, R14, R13, R12, R11, R10, R9, R8, R7, R0, R1, R2]}
      - {start: R2, visits: [A73, A221, A75, A234, A171, A209, A257, A199, A161, A258, A187, A167], end: R6, ugv_route: [R2, R3, R4, R5, R6]}
      - {start: R6, visits: [A46, A71, A131, A110, A106, A264, A113, A252], end: R6, ugv_route: [R6]}
      - {start: R6, visits: [A289, A33, A140, A82, A129, A205, A12, A6, A265, A263, A177, A285, A15], end: R6, ugv_route: [R6]}
      - {start: R6, visits: [A220, A76, A248, A291, A159, A52, A148, A125, A89, A86, A233, A277, A183], end: R6, ugv_route: [R6]}
      - {start: R6, visits: [A37, A105, A96, A143, A230, A194, A117, A193, A138, A155, A116, A45, A157], end: R4, ugv_route: [R6, R5, R4]}
      - {start: R4, visits: [A191, A90, A294, A51, A88, A102, A124, A59, A127, A14, A245, A269, A65], end: R22, ugv_route: [R4, R3, R2, R1, R0, R18, R19, R20, R21, R22]}
      - {start: R22, visits: [A57, A196, A99, A16, A38, A185, A288, A122, A226, A273, A272, A280, A203, A223, A174, A31, A175, A240, A282], end: R25, ugv_route: [R22, R23, R24, R25]}
      - {start: R25, visits: [A4, A34, A153, A168, A63, A239, A275, A7, A283, A299], end: R27, ugv_route: [R25, R26, R27]}
      - {start: R27, visits: [A118, A24, A247, A207, A35, A17, A56, A292, A210, A188], end: R27, ugv_route: [R27]}
      - {start: R27, visits: [A198, A158, A70, A197, A256, A286, A211, A123, A163], end: R27, ugv_route: [R27]}
      - {start: R27, visits: [A83, A238, A208], end: R27, ugv_route: [R27]}
      - {start: R27, visits: [A109, A217, A25, A295], end: R27, ugv_route: [R27]}
      - {start: R27, visits: [A19, A293, A50, A244, A26, A151, A18, A29, A268, A228, A296, A180, A93, A66, A225], end: R27, ugv_route: [R27]}
      - {start: R27, visits: [A133, A21, A104, A246, A94, A250, A61, A145, A212, A242, A30, A290, A254, A236, A184, A276, A270], end: R20, ugv_route: [R27, R26, R25, R24, R23, R22, R21, R20]}
      - {start: R20, visits: [A67, A27, A259, A23, A74, A146, A39, A271, A134, A224, A108, A112, A126, A164, A97, A253, A255, A28, A13, A156], end: R6, ugv_route: [R20, R19, R18, R0, R1, R2, R3, R4, R5, R6]}
      - {start: R6, visits: [A287, A78, A204, A84, A260, A3, A179, A68], end: R7, ugv_route: [R6, R5, R4, R3, R2, R1, R0, R7]}
      - {start: R7, visits: [A172, A201, A202, A64, A190, A251, A100, A249, A87, A41, A107, A36, A91, A120, A54, A139, A0, A166, A215, A176, A192, A297, A200, A222, A20], end: R9, ugv_route: [R7, R8, R9]}
  U300G28-0012:
    mission_time_s: 44156.93090554643
    mission_time_min: 735.9488484257739
    lower_bound_s: null
    status: feasible
    solver: toursplit
    version: "0.1.0@dcaf33f"
    runtime_s: 30.003523627005052
    seed: 0
    stop: "TimeLimit(seconds=30.0)"
    machine: vm-x86_64-2cpu-py3.11.7
    date: "2026-12-25T16:28:36Z"
    bench: out/bk30
    plan:
      - {start: R5, visits: [A281, A98, A295, A195, A290, A241, A166, A292, A42, A4, A112, A37, A14, A288, A130], end: R6, ugv_route: [R5, R4, R5, R6]}
      - {start: R6, visits: [A169, A51, A178, A104, A132, A220, A278, A187], end: R6, ugv_route: [R6]}
      - {start: R6, visits: [A44, A230, A64, A101, A233, A239, A256, A43, A111, A9, A207], end: R6, ugv_route: [R6]}
      - {start: R6, visits: [A6, A180, A5, A135, A258, A108, A167, A50, A84, A240, A284, A88, A122, A26], end: R3, ugv_route: [R6, R5, R4, R3]}
      - {start: R3, visits: [A289, A32, A136, A250, A153, A77, A179, A125, A20, A209, A24, A82, A161, A100, A139, A157, A65], end: R24, ugv_route: [R3, R2, R1, R0, R18, R19, R20, R21, R22, R23, R24]}
      - {start: R24, visits: [A31, A143, A217, A266, A216, A115, A128, A2, A49, A202, A189, A263, A3, A22, A138, A149, A242, A251, A11, A291, A175, A33, A91, A131], end: R4, ugv_route: [R24, R23, R22, R21, R20, R19, R18, R0, R1, R2, R3, R4]}
      - {start: R4, visits: [A163, A194, A159, A124, A171, A74, A200, A102, A165, A103, A249, A137, A177, A184, A282, A63], end: R12, ugv_route: [R4, R3, R2, R1, R0, R7, R8, R9, R10, R11, R12]}
      - {start: R12, visits: [A118, A283, A17, A297], end: R13, ugv_route: [R12, R13, R14, R15, R14, R13]}
      - {start: R13, visits: [A67, A15, A134, A39, A12, A94, A168, A274, A237, A257], end: R15, ugv_route: [R13, R14, R15]}
      - {start: R15, visits: [A80, A214, A48, A60, A93, A196, A252, A133, A152, A72, A185, A223, A248, A151, A219, A260, A25, A144, A204, A212, A224, A120, A190], end: R17, ugv_route: [R15, R16, R17]}
      - {start: R17, visits: [A87, A197, A176, A71, A113, A262, A293, A162], end: R17, ugv_route: [R17]}
      - {start: R17, visits: [A211, A182, A69, A254, A201, A154, A299, A264, A259, A245, A183], end: R17, ugv_route: [R17]}
      - {start: R17, visits: [A10, A0, A30, A231, A75, A206, A52, A268, A148, A41, A227, A123, A188, A56, A213], end: R11, ugv_route: [R17, R16, R15, R14, R13, R12, R11]}
      - {start: R11, visits: [A126, A255, A35, A222, A246, A294, A109, A243, A79, A145, A119, A232, A53, A89, A170, A140, A238, A181, A218, A150, A116, A29], end: R14, ugv_route: [R11, R12, R13, R14]}
      - {start: R14, visits: [A280, A73, A173, A141, A235, A66, A121, A18, A270, A54, A221, A13, A68, A21, A265, A226, A90, A261, A59, A156, A225, A97], end: R25, ugv_route: [R14, R13, R12, R11, R10, R9, R8, R7, R0, R18, R19, R20, R21, R22, R23, R24, R25]}
      - {start: R25, visits: [A57, A155, A78, A236, A86, A193, A203, A228, A164, A1, A70], end: R27, ugv_route: [R25, R26, R27]}
      - {start: R27, visits: [A271, A61, A210, A105, A208, A28, A46, A147, A83, A146, A296, A267, A81], end: R27, ugv_route: [R27]}
      - {start: R27, visits: [A7, A127, A172, A215, A279, A285, A76, A36, A275, A27, A273, A16, A62, A114, A107, A286, A247, A92, A272], end: R27, ugv_route: [R27]}
      - {start: R27, visits: [A158, A142, A55, A47, A198, A174, A269, A110, A186, A40, A129, A277, A244], end: R26, ugv_route: [R27, R26]}
      - {start: R26, visits: [A85, A8, A205, A99, A234, A58, A19, A253, A199, A95, A38, A191, A106, A160, A96, A287, A117, A23, A192, A45, A229, A298, A276, A34], end: R1, ugv_route: [R26, R25, R24, R23, R22, R21, R20, R19, R18, R0, R1]}
  U300G28-0013:
    mission_time_s: 49082.86810353786
    mission_time_min: 818.0478017256311
    lower_bound_s: null
    status: feasible
    solver: toursplit
    version: "0.1.0@dcaf33f"
    runtime_s: 30.004175217996817
    seed: 0
    stop: "TimeLimit(seconds=30.0)"
    machine: vm-x86_64-2cpu-py3.11.7
    date: "2026-12-25T16:28:36Z"
    bench: out/bk30
    plan:
      - {start: R18, visits: [A58, A123, A229, A48, A165, A270, A8, A299, A54, A29, A259, A286, A167], end: R4, ugv_route: [R18, R0, R1, R2, R3, R4]}
      - {start: R4, visits: [A37, A127, A73, A225, A97, A273, A1, A176, A231, A168, A241, A7, A250, A235, A86, A60], end: R9, ugv_route: [R4, R3, R2, R1, R0, R7, R8, R9]}
      - {start: R9, visits: [A131, A171, A221, A106, A188, A199, A175, A291, A215, A261, A10, A244, A206, A170, A53, A112, A276, A78, A294, A88, A251], end: R17, ugv_route: [R9, R10, R11, R12, R13, R14, R15, R16, R17]}
      - {start: R17, visits: [A201, A237, A130, A196, A232, A240, A194, A99, A120], end: R17, ugv_route: [R17]}
      - {start: R17, visits: [A156, A191, A239, A51, A228, A166], end: R16, ugv_route: [R17, R16]}
      - {start: R16, visits: [A217, A172, A254, A297, A94, A135, A139, A203, A243], end: R17, ugv_route: [R16, R17]}
      - {start: R17, visits: [A145, A9], end: R17, ugv_route: [R17]}
      - {start: R17, visits: [A226, A205, A218, A43, A92, A252, A279, A33, A267, A283, A230], end: R17, ugv_route: [R17]}
      - {start: R17, visits: [A108, A157, A74, A242, A52, A249, A262, A190, A32, A163, A2, A42, A68, A277, A154, A274, A22, A287], end: R11, ugv_route: [R17, R16, R15, R14, R13, R12, R11]}
      - {start: R11, visits: [A222], end: R12, ugv_route: [R11, R12]}
      - {start: R12, visits: [A119, A59, A62, A193, A162, A76, A17, A173, A77, A15, A263, A281, A207, A180, A247, A104, A256, A111, A280, A143, A61, A75, A89, A45, A185], end: R4, ugv_route: [R12, R11, R10, R9, R8, R7, R0, R1, R2, R3, R4]}
      - {start: R4, visits: [A181, A288, A64, A3, A87, A184, A11, A91, A296, A136, A128, A202, A25, A290], end: R6, ugv_route: [R4, R5, R6]}
      - {start: R6, visits: [A56, A293, A35, A210, A260, A208, A272, A18, A216], end: R6, ugv_route: [R6]}
      - {start: R6, visits: [A103, A6, A186, A142, A96, A134, A16, A12, A81, A257, A204, A121, A105, A295, A46, A69, A192, A122, A285], end: R20, ugv_route: [R6, R5, R4, R3, R2, R1, R0, R18, R19, R20]}
      - {start: R20, visits: [A118, A133, A151, A275, A224, A44, A50, A289, A271, A146, A20, A93, A284, A24, A160, A149, A124, A70, A255], end: R27, ugv_route: [R20, R21, R22, R23, R24, R25, R26, R27]}
      - {start: R27, visits: [A253, A0, A23, A63, A223, A40, A82, A268, A169, A182, A38, A155, A113, A55, A183, A85, A21], end: R25, ugv_route: [R27, R26, R25]}
      - {start: R25, visits: [A292, A13, A269, A79, A209, A27, A138, A34, A161, A72, A117, A67, A65, A26, A189, A41, A30], end: R22, ugv_route: [R25, R24, R23, R22]}
      - {start: R22, visits: [A28, A178, A137, A152, A150, A49, A14, A140, A158, A144, A100, A246, A258, A83, A95, A57], end: R27, ugv_route: [R22, R23, R24, R25, R26, R27]}
      - {start: R27, visits: [A148, A213, A198, A36, A233, A220, A200], end: R27, ugv_route: [R27]}
      - {start: R27, visits: [A47, A116, A102, A187, A164, A219, A227, A214, A177, A114, A66, A5, A71, A264], end: R26, ugv_route: [R27, R26]}
      - {start: R26, visits: [A197, A141, A84, A278, A212, A265, A236, A248, A101, A109, A153, A39, A4, A98, A19, A179, A266, A90, A125], end: R4, ugv_route: [R26, R25, R24, R23, R22, R21, R20, R19, R18, R0, R1, R2, R3, R4]}
      - {start: R4, visits: [A107, A147, A174, A115, A129, A159, A238, A195, A80, A31, A245], end: R6, ugv_route: [R4, R5, R6]}
      - {start: R6, visits: [A282, A234, A126, A132, A298, A110, A211], end: R6, ugv_route: [R6]}
  U300G28-0014:
    mission_time_s: 50344.51240530573
    mission_time_min: 839.0752067550955
    lower_bound_s: null
    status: feasible
    solver: toursplit
    version: "0.1.0@dcaf33f"
    runtime_s: 30.00639977800165
    seed: 0
    stop: "TimeLimit(seconds=30.0)"
    machine: vm-x86_64-2cpu-py3.11.7
    date: "2026-12-25T16:28:36Z"
    bench: out/bk30
    plan:
      - {start: R16, visits: [A64, A45, A210, A286, A264, A216, A82, A241, A56, A138, A298, A174, A99, A2, A119, A260, A270, A67, A34], end: R13, ugv_route: [R16, R15, R14, R13]}
      - {start: R13, visits: [A201, A188], end: R13, ugv_route: [R13]}
      - {start: R13, visits: [A291, A272, A184, A70, A57, A147, A175], end: R17, ugv_route: [R13, R14, R15, R16, R17]}
      - {start: R17, visits: [A126, A278, A14, A186, A100, A204, A62], end: R17, ugv_route: [R17]}
      - {start: R17, visits: [A245, A231, A163, A180, A149, A71, A92, A173, A211], end: R17, ugv_route: [R17]}
      - {start: R17, visits: [A248, A50, A143, A59], end: R17, ugv_route: [R17]}
      - {start: R17, visits: [A162, A13, A39, A29, A257, A49, A195, A274, A74, A158, A63, A47, A265], end: R17, ugv_route: [R17]}
      - {start: R17, visits: [A53, A69, A112, A239, A215, A103, A148, A65, A170, A145, A9, A44, A161, A146, A150, A193, A238, A21, A233, A43, A177], end: R14, ugv_route: [R17, R16, R15, R14]}
      - {start: R14, visits: [A283, A133, A17, A156, A81, A206, A3, A94, A269, A32, A102, A252, A58, A110, A12, A242, A244, A142, A96, A295, A151], end: R10, ugv_route: [R14, R13, R12, R11, R10]}
      - {start: R10, visits: [A240, A261, A255, A284, A136, A160, A124, A198, A152, A83, A155, A243, A179], end: R6, ugv_route: [R10, R9, R8, R7, R0, R1, R2, R3, R4, R5, R6]}
      - {start: R6, visits: [A109, A251, A294, A292, A115, A30, A91, A187, A277, A157], end: R6, ugv_route: [R6]}
      - {start: R6, visits: [A227, A289, A88, A95, A178, A254, A230, A35, A297, A8, A185, A105, A131, A153, A181], end: R6, ugv_route: [R6]}
      - {start: R6, visits: [A139, A15, A37, A141, A197, A299, A79, A154, A268], end: R5, ugv_route: [R6, R5]}
      - {start: R5, visits: [A72, A271, A78, A232, A221, A171, A18, A224, A28, A114, A55, A207, A106, A205, A229], end: R6, ugv_route: [R5, R6]}
      - {start: R6, visits: [A191, A246, A104, A176, A113, A169, A85, A61, A98], end: R2, ugv_route: [R6, R5, R4, R3, R2]}
      - {start: R2, visits: [A183, A73, A120, A249, A128, A192, A22, A287, A189, A137, A214, A219, A127, A282, A228, A75, A220, A263, A4, A209, A275, A116], end: R25, ugv_route: [R2, R1, R0, R18, R19, R20, R21, R22, R23, R24, R25]}
      - {start: R25, visits: [A87, A117, A280, A258, A31, A266, A293, A97, A199, A5, A42], end: R21, ugv_route: [R25, R24, R23, R22, R21]}
      - {start: R21, visits: [A129, A108, A25, A33, A200, A279, A250, A140, A40, A222, A262, A54, A285, A111, A89, A166, A134, A288], end: R8, ugv_route: [R21, R20, R19, R18, R0, R7, R8]}
      - {start: R8, visits: [A273, A267, A259, A26, A247, A60, A27, A167, A194, A51, A290, A190, A93, A24], end: R4, ugv_route: [R8, R7, R0, R1, R2, R3, R4]}
      - {start: R4, visits: [A0, A66, A213, A182, A130, A165, A38, A11, A159, A122, A46, A84, A135, A225, A168, A107], end: R23, ugv_route: [R4, R3, R2, R1, R0, R18, R19, R20, R21, R22, R23]}
      - {start: R23, visits: [A164], end: R24, ugv_route: [R23, R24]}
      - {start: R24, visits: [A196, A76, A132, A48, A41, A256, A208, A90, A212, A101, A7, A226], end: R27, ugv_route: [R24, R25, R26, R27]}
      - {start: R27, visits: [A234, A202, A281, A237, A276, A223, A80, A68, A125], end: R27, ugv_route: [R27]}
      - {start: R27, visits: [A19, A6, A10, A77, A121, A16, A118, A144, A253, A235, A217], end: R27, ugv_route: [R27]}
      - {start: R27, visits: [A203, A86, A236, A296, A52, A172, A123, A23, A36, A218, A20, A1], end: R26, ugv_route: [R27, R26]}
  U300G28-0015:
    mission_time_s: 49717.09328596508
    mission_time_min: 828.6182214327513
    lower_bound_s: null
    status: feasible
    solver: toursplit
    version: "0.1.0@dcaf33f"
    runtime_s: 30.006797016001656
    seed: 0
    stop: "TimeLimit(seconds=30.0)"
    machine: vm-x86_64-2cpu-py3.11.7
    date: "2026-12-25T16:28:36Z"
    bench: out/bk30
    plan:
      - {start: R6, visits: [A140, A106, A129, A111, A194], end: R6, ugv_route: [R6]}
      - {start: R6, visits: [A176, A123, A229, A58, A25, A160, A196, A135, A122, A113, A294, A200, A41], end: R6, ugv_route: [R6]}
      - {start: R6, visits: [A66, A259, A7, A17, A182, A23, A89, A172, A283, A137, A256, A5, A171, A0, A166, A24], end: R18, ugv_route: [R6, R5, R4, R3, R2, R1, R0, R18]}
      - {start: R18, visits: [A148, A162, A101, A161, A178, A187, A263, A70, A278, A44, A67, A120, A290, A275, A189, A139, A14, A240], end: R4, ugv_route: [R18, R0, R1, R2, R3, R4]}
      - {start: R4, visits: [A143, A128], end: R6, ugv_route: [R4, R5, R6]}
      - {start: R6, visits: [A170, A142, A243, A250, A133, A56, A118, A27, A108, A269, A164, A168], end: R6, ugv_route: [R6]}
      - {start: R6, visits: [A138, A16, A265, A76, A146, A86, A217, A3, A226, A220, A39, A190, A92, A117, A33, A96], end: R4, ugv_route: [R6, R5, R4]}
      - {start: R4, visits: [A114, A45, A125, A91, A46, A50, A242, A35, A286, A230, A206, A253, A105, A208, A204, A38, A195, A20, A276, A104, A52, A40, A185], end: R22, ugv_route: [R4, R3, R2, R1, R0, R18, R19, R20, R21, R22]}
      - {start: R22, visits: [A297, A279, A299, A152, A15, A201, A134, A285, A63, A69, A282, A97, A198, A207, A79, A112, A68, A87, A183, A22, A131, A271, A150, A151], end: R15, ugv_route: [R22, R21, R20, R19, R18, R0, R7, R8, R9, R10, R11, R12, R13, R14, R15]}
      - {start: R15, visits: [A236, A26, A266, A181, A159, A296, A270, A126, A82, A292, A18, A130, A225, A197, A81, A19, A2, A28], end: R13, ugv_route: [R15, R14, R13]}
      - {start: R13, visits: [A167, A74, A186, A31, A49, A273], end: R16, ugv_route: [R13, R14, R15, R16]}
      - {start: R16, visits: [A249, A244, A60, A213, A212, A245, A180, A251, A205, A145, A95, A37, A73], end: R17, ugv_route: [R16, R17]}
      - {start: R17, visits: [A6, A132, A216, A127, A177, A107], end: R17, ugv_route: [R17]}
      - {start: R17, visits: [A153, A77, A8, A115, A222, A274, A80, A293, A121, A88, A12, A30], end: R17, ugv_route: [R17]}
      - {start: R17, visits: [A289, A9, A99, A287, A295, A64, A280, A61, A227], end: R17, ugv_route: [R17]}
      - {start: R17, visits: [A188, A257, A175, A255, A163, A57, A36, A156, A110, A246, A4], end: R11, ugv_route: [R17, R16, R15, R14, R13, R12, R11]}
      - {start: R11, visits: [A155, A174, A254, A209, A154, A102, A42, A51, A234, A233, A90, A141, A281, A48], end: R3, ugv_route: [R11, R10, R9, R8, R7, R0, R1, R2, R3]}
      - {start: R3, visits: [A157, A78, A47, A144, A29, A193, A184, A247, A100, A248, A158, A237, A272, A241, A149, A252, A1, A231, A136, A43], end: R27, ugv_route: [R3, R2, R1, R0, R18, R19, R20, R21, R22, R23, R24, R25, R26, R27]}
      - {start: R27, visits: [A291, A267, A83, A147, A54, A169, A199, A203], end: R27, ugv_route: [R27]}
      - {start: R27, visits: [A221, A85, A232, A173, A192, A124, A98, A11], end: R27, ugv_route: [R27]}
      - {start: R27, visits: [A34, A288, A214, A264, A261, A211, A218, A284, A71, A103], end: R27, ugv_route: [R27]}
      - {start: R27, visits: [A268, A235, A93, A59, A10, A224, A109, A277, A32, A55, A215], end: R27, ugv_route: [R27]}
      - {start: R27, visits: [A228, A191, A262, A72], end: R25, ugv_route: [R27, R26, R25]}
      - {start: R25, visits: [A94, A202, A210, A260, A116, A219, A239, A258, A75, A84, A298, A53, A223, A21, A62, A119, A238, A65, A179, A165, A13], end: R27, ugv_route: [R25, R26, R27]}
  U300G28-0016:
    mission_time_s: 47760.534600081875
    mission_time_min: 796.0089100013646
    lower_bound_s: null
    status: feasible
    solver: toursplit
    version: "0.1.0@dcaf33f"
    runtime_s: 30.003597396003897
    seed: 0
    stop: "TimeLimit(seconds=30.0)"
    machine: vm-x86_64-2cpu-py3.11.7
    date: "2026-12-25T16:28:36Z"
    bench: out/bk30
    plan:
      - {start: R22, visits: [A2, A247, A97, A222, A71, A188, A225, A280, A198], end: R27, ugv_route: [R22, R23, R24, R25, R26, R27]}
      - {start: R27, visits: [A31, A167, A174, A299, A127, A223, A206, A164, A80, A39, A184, A144], end: R27, ugv_route: [R27]}
      - {start: R27, visits: [A61, A178, A296, A253, A217, A14, A49, A273, A243, A40, A264, A194, A236, A163, A207, A108], end: R27, ugv_route: [R27]}
      - {start: R27, visits: [A172], end: R26, ugv_route: [R27, R26]}
      - {start: R26, visits: [A171, A298, A291, A137, A63, A281, A96, A182, A95, A133, A9, A111, A128, A28, A218, A216, A262, A272, A101, A176, A244], end: R25, ugv_route: [R26, R25]}
      - {start: R25, visits: [A75, A226, A183, A45, A114, A26, A99, A94, A73, A129, A271, A278, A22, A46], end: R21, ugv_route: [R25, R24, R23, R22, R21]}
      - {start: R21, visits: [A89, A297, A200, A212, A116, A233, A213, A65, A66, A19, A209, A189, A237], end: R6, ugv_route: [R21, R20, R19, R18, R0, R1, R2, R3, R4, R5, R6]}
      - {start: R6, visits: [], end: R5, ugv_route: [R6, R5]}
      - {start: R5, visits: [A125, A93, A74, A277, A289, A162, A261, A43, A275, A270, A232, A175, A242, A195, A87, A34, A23, A54, A201, A138, A113, A76, A36, A107], end: R14, ugv_route: [R5, R4, R3, R2, R1, R0, R7, R8, R9, R10, R11, R12, R13, R14]}
      - {start: R14, visits: [A55, A35, A115, A156, A166, A88, A15, A241, A13, A106, A105, A29, A292, A249, A267, A288, A286, A185], end: R16, ugv_route: [R14, R15, R16, R17, R16]}
      - {start: R16, visits: [A60, A252, A135, A10, A82, A17, A103, A268, A4, A238], end: R17, ugv_route: [R16, R17]}
      - {start: R17, visits: [A208, A269, A84, A265, A64, A62, A221, A294, A58, A260, A235, A83, A86, A246, A229, A50, A59], end: R17, ugv_route: [R17]}
      - {start: R17, visits: [A32, A143, A251, A142, A199, A131, A228, A196], end: R17, ugv_route: [R17]}
      - {start: R17, visits: [A145, A52, A153, A284, A155, A98, A220, A12, A33], end: R13, ugv_route: [R17, R16, R15, R14, R13]}
      - {start: R13, visits: [A123, A57, A130, A154, A141, A77, A173, A159, A186, A132, A90, A69, A56, A224, A290, A38, A146, A25, A136, A47, A158], end: R23, ugv_route: [R13, R12, R11, R10, R9, R8, R7, R0, R18, R19, R20, R21, R22, R23]}
      - {start: R23, visits: [A44, A165, A85, A92, A139, A193, A1, A68, A3, A120, A118, A266, A122, A204, A147], end: R21, ugv_route: [R23, R22, R21]}
      - {start: R21, visits: [A160, A276, A279, A240, A293, A192, A67, A205, A245, A263, A210, A274, A117], end: R18, ugv_route: [R21, R20, R19, R18]}
      - {start: R18, visits: [A20, A7, A102, A255, A157, A21, A283, A170, A152, A104, A161, A27, A187, A5, A285, A219, A100, A150, A190], end: R6, ugv_route: [R18, R0, R1, R2, R3, R4, R5, R6]}
      - {start: R6, visits: [A70, A110, A121, A51, A18, A239, A227, A16, A295], end: R6, ugv_route: [R6]}
      - {start: R6, visits: [A181, A250, A282, A37, A230, A256, A149, A8], end: R6, ugv_route: [R6]}
      - {start: R6, visits: [A215, A112, A259, A126, A179, A24, A72, A11, A42, A180], end: R6, ugv_route: [R6]}
      - {start: R6, visits: [A211, A287, A81, A53, A197, A231, A168, A214, A91, A0, A177, A203], end: R3, ugv_route: [R6, R5, R4, R3]}
      - {start: R3, visits: [A78, A124, A234, A202, A258, A191, A169, A151, A30, A79, A119, A257, A140, A48, A248, A6, A134, A148, A41, A254, A109], end: R11, ugv_route: [R3, R2, R1, R0, R7, R8, R9, R10, R11]}
  U300G28-0017:
    mission_time_s: 48831.967294932096
    mission_time_min: 813.8661215822016
    lower_bound_s: null
    status: feasible
    solver: toursplit
    version: "0.1.0@dcaf33f"
    runtime_s: 30.008305882998684
    seed: 0
    stop: "TimeLimit(seconds=30.0)"
    machine: vm-x86_64-2cpu-py3.11.7
    date: "2026-12-25T16:28:36Z"
    bench: out/bk30
    plan:
      - {start: R24, visits: [A253, A71, A132, A181, A104, A256, A174, A277, A64, A109, A143, A164, A67, A49, A55], end: R16, ugv_route: [R24, R23, R22, R21, R20, R19, R18, R0, R7, R8, R9, R10, R11, R12, R13, R14, R15, R16]}
      - {start: R16, visits: [A203, A92, A144, A191, A188, A140, A97, A113, A182, A265], end: R17, ugv_route: [R16, R17]}
      - {start: R17, visits: [A87, A200, A290, A54], end: R17, ugv_route: [R17]}
      - {start: R17, visits: [A35, A102, A176, A96, A105, A230, A27, A177, A110, A121, A197], end: R17, ugv_route: [R17]}
      - {start: R17, visits: [A227, A116, A146, A43, A41, A15, A115], end: R17, ugv_route: [R17]}
      - {start: R17, visits: [A247, A151, A125, A100, A138, A7, A260, A133, A114, A155, A82], end: R14, ugv_route: [R17, R16, R15, R14]}
      - {start: R14, visits: [A272, A259, A251, A94, A218, A288, A192, A117, A165, A152, A234, A28], end: R10, ugv_route: [R14, R13, R12, R11, R10]}
      - {start: R10, visits: [A262, A221, A224, A148, A283, A124, A83, A225, A236, A42, A139, A134, A40, A296, A297, A212, A60, A129, A223, A108, A23, A185, A11, A295, A269, A208, A90], end: R6, ugv_route: [R10, R9, R8, R7, R0, R1, R2, R3, R4, R5, R6]}
      - {start: R6, visits: [A91, A161, A8, A250, A216, A118, A48, A170, A205, A183, A194, A292], end: R4, ugv_route: [R6, R5, R4]}
      - {start: R4, visits: [A175, A244, A232, A149, A270, A95, A13, A6, A160, A258, A163, A278, A17, A289, A184, A242, A33, A16, A167, A228, A47, A3, A180], end: R9, ugv_route: [R4, R3, R2, R1, R0, R7, R8, R9]}
      - {start: R9, visits: [A298, A119, A81, A238, A76, A214, A52, A111, A210, A57, A79, A131, A145, A171, A293, A299, A88, A106, A128, A38, A166, A5, A199, A196], end: R23, ugv_route: [R9, R8, R7, R0, R18, R19, R20, R21, R22, R23]}
      - {start: R23, visits: [A37, A63, A158, A257, A186, A70, A0, A34, A209, A126, A59, A24, A189, A284, A44], end: R21, ugv_route: [R23, R22, R21]}
      - {start: R21, visits: [A25, A127, A36, A229, A245, A75, A271, A62, A26, A172, A178, A291, A122], end: R27, ugv_route: [R21, R22, R23, R24, R25, R26, R27]}
      - {start: R27, visits: [A101, A80, A147, A136, A246, A99, A233, A85, A211, A39], end: R27, ugv_route: [R27]}
      - {start: R27, visits: [A68, A142, A32, A235, A56, A137, A213, A219], end: R27, ugv_route: [R27]}
      - {start: R27, visits: [A154, A179, A193, A130, A84, A249, A112, A248], end: R27, ugv_route: [R27]}
      - {start: R27, visits: [A241, A157, A53, A285, A123, A237, A78, A261, A30], end: R26, ugv_route: [R27, R26]}
      - {start: R26, visits: [A4, A14, A263, A282, A93, A73, A45, A141, A74, A222, A19, A173, A207, A187, A50, A22, A120, A268, A1, A252, A204, A226, A46, A255, A156, A61], end: R3, ugv_route: [R26, R25, R24, R23, R22, R21, R20, R19, R18, R0, R1, R2, R3]}
      - {start: R3, visits: [A280, A231, A217, A12, A169, A206, A281, A10, A162, A286, A107, A2, A18], end: R6, ugv_route: [R3, R4, R5, R6]}
      - {start: R6, visits: [A86, A273, A58, A29, A31, A103, A243, A150], end: R6, ugv_route: [R6]}
      - {start: R6, visits: [A215, A239, A274, A220, A294, A98, A9, A20], end: R6, ugv_route: [R6]}
      - {start: R6, visits: [A279, A135, A190, A69, A65, A159, A266, A66, A264, A168, A198, A195, A77, A202, A287], end: R6, ugv_route: [R6]}
      - {start: R6, visits: [A240, A89, A267, A51, A201, A254, A276, A72, A153, A275, A21], end: R6, ugv_route: [R6]}
  U300G28-0018:
    mission_time_s: 46295.336484324565
    mission_time_min: 771.5889414054094
    lower_bound_s: null
    status: feasible
    solver: toursplit
    version: "0.1.0@dcaf33f"
    runtime_s: 30.003900010997313
    seed: 0
    stop: "TimeLimit(seconds=30.0)"
    machine: vm-x86_64-2cpu-py3.11.7
    date: "2026-12-25T16:28:36Z"
    bench: out/bk30
    plan:
      - {start: R20, visits: [A22, A121, A294, A150, A80, A258, A216, A244, A145, A46, A48, A268, A204, A14, A163, A260, A148, A147, A259, A91, A191, A96], end: R12, ugv_route: [R20, R19, R18, R0, R7, R8, R9, R10, R11, R12, R13, R12]}
      - {start: R12, visits: [A152, A210, A291, A58, A176, A169, A82, A155, A285, A39, A106, A38, A292, A198, A117, A261, A8, A79, A62, A243, A92, A99], end: R8, ugv_route: [R12, R11, R10, R9, R8]}
      - {start: R8, visits: [A135, A57, A233, A139, A119, A219, A208, A190, A202, A59, A15, A97, A293, A144, A228, A36], end: R5, ugv_route: [R8, R7, R0, R1, R2, R3, R4, R5]}
      - {start: R5, visits: [A153, A283, A105, A138, A250, A167, A297], end: R6, ugv_route: [R5, R6]}
      - {start: R6, visits: [A266, A71, A220, A25, A274, A181], end: R6, ugv_route: [R6]}
      - {start: R6, visits: [A209, A195, A180, A197, A132, A245, A193], end: R6, ugv_route: [R6]}
      - {start: R6, visits: [A103, A2, A3, A241, A272, A44, A203, A267], end: R6, ugv_route: [R6]}
      - {start: R6, visits: [A20, A40, A255, A151, A41, A102, A89, A162, A189, A7, A114, A200, A1, A178, A217, A254], end: R4, ugv_route: [R6, R5, R4]}
      - {start: R4, visits: [A6, A247, A24, A226, A222, A104, A179, A238, A54, A165, A212, A120, A34, A295, A215, A5, A125, A172, A188, A32, A130], end: R22, ugv_route: [R4, R3, R2, R1, R0, R18, R19, R20, R21, R22]}
      - {start: R22, visits: [A288, A159, A63, A12, A87, A55, A168, A213, A98, A269, A234, A115, A166, A183, A156, A237, A242, A177], end: R25, ugv_route: [R22, R23, R24, R25]}
      - {start: R25, visits: [A83, A61, A230, A19, A174, A128, A284, A73, A88, A199, A279, A84, A30, A131, A173], end: R27, ugv_route: [R25, R26, R27]}
      - {start: R27, visits: [A207, A110, A264, A235, A35, A186, A194, A175, A253, A236, A281], end: R27, ugv_route: [R27]}
      - {start: R27, visits: [A249, A113, A270, A31, A43, A137, A282, A143, A68, A280], end: R27, ugv_route: [R27]}
      - {start: R27, visits: [A85, A78, A240, A76, A136, A93, A211, A16, A287, A246, A205, A37, A95, A33, A123, A60, A263, A218, A127, A64], end: R25, ugv_route: [R27, R26, R25, R24, R23, R22, R21, R22, R23, R24, R25]}
      - {start: R25, visits: [A225, A229, A248, A160, A140, A170, A42, A224, A28, A52, A142, A126, A56], end: R15, ugv_route: [R25, R24, R23, R22, R21, R20, R19, R18, R0, R7, R8, R9, R10, R11, R12, R13, R14, R15]}
      - {start: R15, visits: [A184, A112, A164, A109, A157, A100, A154, A26, A47, A296, A72, A81, A227, A265], end: R17, ugv_route: [R15, R16, R17]}
      - {start: R17, visits: [A239, A273, A90, A201, A257, A231], end: R17, ugv_route: [R17]}
      - {start: R17, visits: [A196, A161, A278, A221, A187, A122, A4, A256, A271, A0, A277, A50, A182], end: R17, ugv_route: [R17]}
      - {start: R17, visits: [A70, A107, A86, A192, A23, A149, A94, A10, A214, A18, A29, A9, A206, A108, A276], end: R16, ugv_route: [R17, R16]}
      - {start: R16, visits: [A289, A141, A118, A124, A66, A251, A65, A171, A158, A133, A13, A298, A129, A299, A101, A45, A21, A275], end: R3, ugv_route: [R16, R15, R14, R13, R12, R11, R10, R9, R8, R7, R0, R1, R2, R3]}
      - {start: R3, visits: [A51, A11, A286, A252, A17, A290, A67, A116, A75, A74, A53, A146, A134, A27, A77, A262, A185, A49, A232, A223, A69, A111], end: R23, ugv_route: [R3, R2, R1, R0, R18, R19, R20, R21, R22, R23]}
  U300G28-0019:
    mission_time_s: 47403.78289668836
    mission_time_min: 790.0630482781394
    lower_bound_s: null
    status: feasible
    solver: toursplit
    version: "0.1.0@dcaf33f"
    runtime_s: 30.002376604003075
    seed: 0
    stop: "TimeLimit(seconds=30.0)"
    machine: vm-x86_64-2cpu-py3.11.7
    date: "2026-12-25T16:28:36Z"
    bench: out/bk30
    plan:
      - {start: R7, visits: [A173, A44, A169, A137, A119, A129, A159, A7, A68, A189, A207, A200, A58], end: R6, ugv_route: [R7, R0, R1, R2, R3, R4, R5, R6]}
      - {start: R6, visits: [A151, A153, A66, A213, A279, A236, A49, A3, A9, A78], end: R6, ugv_route: [R6]}
      - {start: R6, visits: [A289, A72, A109, A87, A108, A164, A179, A284, A23, A262, A24, A56, A1, A197, A297, A172, A133, A260, A65, A226, A276, A234, A40, A258, A71], end: R4, ugv_route: [R6, R5, R4]}
      - {start: R4, visits: [A233, A13, A126, A188, A223, A296, A34, A59, A221, A128, A196, A264, A38], end: R19, ugv_route: [R4, R3, R2, R1, R0, R18, R19]}
      - {start: R19, visits: [A21, A271, A288, A195, A135, A206, A51, A61, A222, A166, A254, A67, A113, A64, A261], end: R12, ugv_route: [R19, R18, R0, R7, R8, R9, R10, R11, R12]}
      - {start: R12, visits: [A146, A175, A95, A76, A114, A165, A162, A110, A224, A273, A8, A69, A103, A93, A277, A192, A106, A154, A170, A138], end: R17, ugv_route: [R12, R13, R14, R15, R16, R17]}
      - {start: R17, visits: [A161, A20, A247, A294, A216, A97, A25, A60], end: R17, ugv_route: [R17]}
      - {start: R17, visits: [A96, A83, A19, A77, A11, A70, A141, A158, A144], end: R17, ugv_route: [R17]}
      - {start: R17, visits: [A270, A150, A230, A80, A291, A232, A140, A90, A102, A99], end: R17, ugv_route: [R17]}
      - {start: R17, visits: [A201, A238, A203, A198], end: R17, ugv_route: [R17]}
      - {start: R17, visits: [A217, A46, A84, A278, A47, A177, A33, A214, A55, A244, A225, A120, A212, A218, A91, A32, A10], end: R16, ugv_route: [R17, R16]}
      - {start: R16, visits: [A86, A184, A6, A209, A167, A272, A130, A94, A237, A36, A134, A31, A275], end: R15, ugv_route: [R16, R15]}
      - {start: R15, visits: [A48, A257, A163, A17, A22, A53, A194, A182, A268, A199, A210, A157, A240, A228, A215, A285, A186, A132, A101, A124], end: R9, ugv_route: [R15, R14, R13, R12, R11, R10, R9]}
      - {start: R9, visits: [A62, A117, A176, A183, A30, A248, A269, A39, A282, A63, A92, A290, A45, A26, A4, A14, A82, A286, A145, A168, A249, A27, A42, A123, A185, A35, A259], end: R27, ugv_route: [R9, R8, R7, R0, R18, R19, R20, R21, R22, R23, R24, R25, R26, R27]}
      - {start: R27, visits: [A283, A190, A142, A111, A299, A41, A116, A191, A263, A281, A28, A15, A57, A235, A148], end: R27, ugv_route: [R27]}
      - {start: R27, visits: [A54, A85, A18, A231, A287, A98, A220, A204, A73, A104, A255, A202, A147, A52], end: R27, ugv_route: [R27]}
      - {start: R27, visits: [A125, A274, A29, A16, A219, A89, A208, A251, A37, A115, A295, A211, A205, A155, A156, A292, A0, A241], end: R26, ugv_route: [R27, R26]}
      - {start: R26, visits: [A12, A2, A139, A267, A5, A243, A242, A178, A171, A252, A193, A266, A239, A187, A131, A181, A293, A298, A127, A74, A152, A250, A88, A265, A50, A174], end: R4, ugv_route: [R26, R25, R24, R23, R22, R21, R20, R19, R18, R0, R1, R2, R3, R4]}
      - {start: R4, visits: [A122, A143, A256, A107, A105, A121, A253, A227, A245, A43, A75], end: R6, ugv_route: [R4, R5, R6]}
      - {start: R6, visits: [A136, A229, A81, A112, A100, A180], end: R6, ugv_route: [R6]}
      - {start: R6, visits: [A149, A246, A79, A160, A118, A280], end: R6, ugv_route: [R6]}
