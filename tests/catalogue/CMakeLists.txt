# Layer 5: the catalogue on double: the name parser, the shapes, evaluate interleaved on one Data.
casadyn_add_test(test_catalogue SOURCES test_catalogue.cpp LIBS casadyn_core)
