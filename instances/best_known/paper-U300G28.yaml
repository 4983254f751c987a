instances:
  U300G28-0000:
    mission_time_s: 46781.57123310256
    mission_time_min: 779.6928538850426
    lower_bound_s: 28581.773480627297
    status: feasible
    solver: toursplit
    version: "0.1.0@f624220+dirty"
    runtime_s: 30.00360029500007
    seed: 0
    stop: "TimeLimit(seconds=30.0)"
    machine: vm-x86_64-2cpu-py3.11.7
    date: "2026-12-15T22:10:05Z"
    bound_solver: exact
    bench: "/tmp/ts-best-out"
    plan:
      - {start: R14, visits: [A101, A267, A18, A253, A224, A55, A192, A147, A278, A202, A286, A118, A126, A280, A295, A257, A216, A65, A106, A223, A3, A71, A27, A250, A178], end: R4, ugv_route: [R14, R13, R12, R11, R10, R9, R8, R7, R0, R1, R2, R3, R4]}
      - {start: R4, visits: [A160, A242, A12, A11, A210, A174, A162, A7, A141, A246, A169, A263], end: R6, ugv_route: [R4, R5, R6]}
      - {start: R6, visits: [A91, A93, A194, A200, A252, A51, A287, A249, A128, A67, A6, A134], end: R6, ugv_route: [R6]}
      - {start: R6, visits: [A104, A24, A48, A198, A220, A277, A115, A274, A54, A294, A259, A25, A117, A235, A146, A102, A268, A207, A199, A100, A10], end: R3, ugv_route: [R6, R5, R4, R3]}
      - {start: R3, visits: [A138, A90, A13, A182, A80, A238, A217, A86, A151], end: R6, ugv_route: [R3, R4, R5, R6]}
      - {start: R6, visits: [A204, A75, A237, A256, A78, A229, A19, A171, A214, A215, A89, A40], end: R6, ugv_route: [R6]}
      - {start: R6, visits: [A8, A225, A176, A59, A121, A244, A1, A298, A4, A111, A264, A99, A34, A222, A43, A245, A113, A137, A213, A42, A175], end: R1, ugv_route: [R6, R5, R4, R3, R2, R1]}
      - {start: R1, visits: [A247, A39, A232, A234, A279, A184, A145, A68, A149, A70, A271, A95, A170, A56, A153, A154, A38, A50, A173, A140, A120, A181, A248], end: R27, ugv_route: [R1, R0, R18, R19, R20, R21, R22, R23, R24, R25, R26, R27]}
      - {start: R27, visits: [A76, A69, A96, A155, A172, A211, A127, A142, A293, A131], end: R25, ugv_route: [R27, R26, R25]}
      - {start: R25, visits: [A107, A189, A289, A83, A251, A81, A269, A132, A143, A297, A186, A85, A243, A179, A165, A255, A201, A212, A29, A14], end: R12, ugv_route: [R25, R24, R23, R22, R21, R20, R19, R18, R0, R7, R8, R9, R10, R11, R12]}
      - {start: R12, visits: [A37, A195, A203, A288, A116, A20, A66, A221, A49, A16, A228, A209, A168, A276, A282, A77, A45, A285], end: R17, ugv_route: [R12, R13, R14, R15, R16, R17]}
      - {start: R17, visits: [A231, A139, A87, A110, A241, A135, A9, A22, A17, A53, A281, A5], end: R17, ugv_route: [R17]}
      - {start: R17, visits: [A28, A159, A105, A180, A61, A84, A47, A123, A133], end: R17, ugv_route: [R17]}
      - {start: R17, visits: [A266, A94, A108, A227, A261, A33, A166, A188, A164, A21, A44], end: R12, ugv_route: [R17, R16, R15, R14, R13, R12]}
      - {start: R12, visits: [A144, A58, A124, A157, A292, A62, A72, A119, A262, A60, A205, A239, A240], end: R16, ugv_route: [R12, R13, R14, R15, R16]}
      - {start: R16, visits: [A296, A158, A275, A112, A185, A152, A254, A150, A114, A283, A219, A30], end: R17, ugv_route: [R16, R17]}
      - {start: R17, visits: [A148, A273, A299, A79, A270, A23, A15, A230, A97, A218, A161, A258, A41, A177, A260], end: R27, ugv_route: [R17, R16, R15, R14, R13, R12, R11, R10, R9, R8, R7, R0, R18, R19, R20, R21, R22, R23, R24, R25, R26, R27]}
      - {start: R27, visits: [A74, A52, A163, A122, A31, A64, A233, A63, A193], end: R27, ugv_route: [R27]}
      - {start: R27, visits: [A82, A167, A57, A191, A129, A92], end: R27, ugv_route: [R27]}
      - {start: R27, visits: [A98, A2, A46, A73, A208, A290, A32, A206, A236, A35], end: R27, ugv_route: [R27]}
      - {start: R27, visits: [A226, A88, A136, A109, A284, A130, A197, A125, A26, A103, A187, A36, A190, A291, A265, A196, A272, A0, A156, A183], end: R22, ugv_route: [R27, R26, R25, R24, R23, R22]}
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
