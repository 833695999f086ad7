# The command line on hostile input: malformed and huge files and streams, killed generates,
# resource limits (pytest).
casadyn_add_pytest(hostile ${CMAKE_CURRENT_SOURCE_DIR} TIMEOUT 600)
