# Layer 4: the algorithms on double: closed forms, identities on every test robot, numerics at
# the edges (test_edges also feeds NaN to the symbolic functions, hence casadyn).
casadyn_add_test(test_closed_forms SOURCES test_closed_forms.cpp LIBS casadyn_core)
casadyn_add_test(test_identities SOURCES test_identities.cpp LIBS casadyn_core)
casadyn_add_test(test_edges SOURCES test_edges.cpp LIBS casadyn)
casadyn_add_test(test_configuration SOURCES test_configuration.cpp LIBS casadyn_core)
casadyn_add_test(test_regressor SOURCES test_regressor.cpp LIBS casadyn_core)
