# casadyn_core's sources (layers 1-4: the URDF and MJCF readers, spatial algebra, model,
# algorithms and catalogue on double), listed here once for the two builds that compile them:
# the root CMakeLists.txt and the libFuzzer build in fuzz/. Explicit on purpose (no
# file(GLOB)): a new source file is added to this list.
get_filename_component(_casadyn_root "${CMAKE_CURRENT_LIST_DIR}/.." ABSOLUTE)
set(CASADYN_CORE_SOURCES
  ${_casadyn_root}/src/algorithms/base_parameters.cpp
  ${_casadyn_root}/src/algorithms/instantiate.cpp
  ${_casadyn_root}/src/catalogue/catalogue.cpp
  ${_casadyn_root}/src/catalogue/instantiate.cpp
  ${_casadyn_root}/src/catalogue/names.cpp
  ${_casadyn_root}/src/catalogue/options.cpp
  ${_casadyn_root}/src/mjcf/compile.cpp
  ${_casadyn_root}/src/mjcf/convex_hull.cpp
  ${_casadyn_root}/src/mjcf/document.cpp
  ${_casadyn_root}/src/mjcf/geom_inertia.cpp
  ${_casadyn_root}/src/mjcf/mesh_file.cpp
  ${_casadyn_root}/src/mjcf/mesh_inertia.cpp
  ${_casadyn_root}/src/mjcf/mjcf.cpp
  ${_casadyn_root}/src/mjcf/reader.cpp
  ${_casadyn_root}/src/mjcf/rotation.cpp
  ${_casadyn_root}/src/model/joint.cpp
  ${_casadyn_root}/src/model/mjcf.cpp
  ${_casadyn_root}/src/model/mimic.cpp
  ${_casadyn_root}/src/model/model.cpp
  ${_casadyn_root}/src/urdf/inertia.cpp
  ${_casadyn_root}/src/urdf/numbers.cpp
  ${_casadyn_root}/src/urdf/reader.cpp
  ${_casadyn_root}/src/urdf/tree.cpp
  ${_casadyn_root}/src/urdf/urdf.cpp)
unset(_casadyn_root)
