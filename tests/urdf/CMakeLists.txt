# Layer 1: the URDF reader (casadyn_core only). corpus/: the bad and warning URDFs, each with
# the line and message it must give (also the fuzzer's seeds, scripts/fuzz.sh).
casadyn_add_test(test_urdf SOURCES test_urdf.cpp LIBS casadyn_core)
