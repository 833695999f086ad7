# Layer 7: the command line, `casadyn info` and `casadyn eval` (pytest).
casadyn_add_pytest(cli ${CMAKE_CURRENT_SOURCE_DIR} TIMEOUT 300)
