# casadyn_add_qhull(TARGET): qhull (a mesh's convex hull, as MuJoCo computes it; the MJCF
# reader's src/mjcf/convex_hull.cpp) compiled into TARGET itself, so that what links casadyn_core,
# the Python extension above all, needs no qhull of its own, shared or static. Debian's static
# libqhullstatic_r.a (libqhull-dev) is compiled -fPIE, not -fPIC: its code can go into a shared
# object only where each symbol it names resolves inside that object. So its objects are joined
# into one (ld -r) in which
#  - every qhull symbol is local, except the entry points src/mjcf/convex_hull.cpp calls,
#    renamed casadyn_qh_* (no other qhull in a process can bind to them, nor they to it);
#  - glibc's stdin and stderr, which PIE code reads through a direct (copy-relocated)
#    reference, are renamed casadyn_qhull_stdin and casadyn_qhull_stderr, which
#    convex_hull.cpp defines (hidden) as glibc's.
# Used by the root CMakeLists.txt and fuzz/CMakeLists.txt.
function(casadyn_add_qhull target)
  find_package(Qhull CONFIG REQUIRED)
  get_target_property(archive Qhull::qhullstatic_r LOCATION)
  if(NOT CMAKE_LINKER OR NOT CMAKE_OBJCOPY)
    message(FATAL_ERROR "ld and objcopy (binutils) are needed to compile qhull into ${target}")
  endif()
  set(object ${PROJECT_BINARY_DIR}/qhull/qhull_r.o)
  set(rename --redefine-sym stdin=casadyn_qhull_stdin --redefine-sym stderr=casadyn_qhull_stderr)
  set(keep)
  foreach(entry qh_zero qh_init_A qh_initflags qh_init_B qh_qhull qh_triangulate qh_pointid
      qh_freeqhull qh_memfreeshort)
    list(APPEND rename --redefine-sym ${entry}=casadyn_${entry})
    list(APPEND keep --keep-global-symbol=casadyn_${entry})
  endforeach()
  add_custom_command(OUTPUT ${object}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${PROJECT_BINARY_DIR}/qhull
    COMMAND ${CMAKE_LINKER} -r -o ${object}.all --whole-archive ${archive}
    COMMAND ${CMAKE_OBJCOPY} ${rename} ${object}.all ${object}.renamed
    COMMAND ${CMAKE_OBJCOPY} ${keep} ${object}.renamed ${object}
    DEPENDS ${archive}
    COMMENT "qhull: Debian's static qhull as one object, its symbols local or renamed")
  set_source_files_properties(${object} PROPERTIES EXTERNAL_OBJECT TRUE GENERATED TRUE)
  target_sources(${target} PRIVATE ${object})
  target_include_directories(${target} SYSTEM PRIVATE
    $<TARGET_PROPERTY:Qhull::qhullstatic_r,INTERFACE_INCLUDE_DIRECTORIES>)
endfunction()
