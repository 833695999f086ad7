# Layers 2-3: the model's conventions and checks, and the joint kinds (casadyn_core only).
casadyn_add_test(test_model SOURCES test_model.cpp LIBS casadyn_core)
casadyn_add_test(test_joints SOURCES test_joints.cpp LIBS casadyn_core)
