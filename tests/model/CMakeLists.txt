# Layers 2-3: the model's conventions and checks (casadyn_core only).
casadyn_add_test(test_model SOURCES test_model.cpp LIBS casadyn_core)
