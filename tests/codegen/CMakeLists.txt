# Layer 6: code generation. test_codegen (C++): the compiled functions against the numeric
# path, the plain C API (plain_c_main.c), the cache, --prefix. test_compile_policy: the -O
# levels by function size. codegen_python (pytest): `casadyn generate` used from Python, and
# the compiled functions of the robots up to ~20 DOF.
casadyn_add_test(test_codegen SOURCES test_codegen.cpp LIBS casadyn nlohmann_json::nlohmann_json)
casadyn_add_test(test_compile_policy SOURCES test_compile_policy.cpp LIBS casadyn)
casadyn_add_pytest(codegen_python ${CMAKE_CURRENT_SOURCE_DIR} TIMEOUT 300)
