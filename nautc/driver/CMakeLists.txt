# The nautc executable: every stage linked together, plus the command line (CLI11).
naut_stage(driver
  SOURCES files.cpp process.cpp frontend.cpp build.cpp project.cpp commands.cpp
  DEPS naut_lower naut_codegen naut_ast naut_diag fmt::fmt Threads::Threads)
target_compile_definitions(naut_driver PRIVATE NAUT_VERSION="${PROJECT_VERSION}")

# Stages written in parallel may not exist yet: link what is there, say so to the code.
foreach(stage parse sema import)
  if(TARGET naut_${stage})
    target_link_libraries(naut_driver PUBLIC naut_${stage})
    string(TOUPPER ${stage} upper)
    target_compile_definitions(naut_driver PRIVATE NAUT_HAVE_${upper})
  endif()
endforeach()
if(EXISTS ${PROJECT_SOURCE_DIR}/nautc/ast/printer.cpp)
  target_compile_definitions(naut_driver PRIVATE NAUT_HAVE_PRINTER)
endif()

add_executable(nautc main.cpp)
target_link_libraries(nautc PRIVATE naut_driver CLI11::CLI11)
target_compile_definitions(nautc PRIVATE NAUT_VERSION="${PROJECT_VERSION}")
naut_warnings(nautc)
# bin/nautc needs libnrt.a beside it in ../lib (the build tree already has it there).
add_dependencies(nautc nrt)

# The precompiled runtime header for the default flags (lib/pch/, ~50 MB): `nautc prepare`,
# again whenever nautc or a runtime header changes (its directory is keyed by their contents, so a
# stale one is never used; driver/build.hpp).
file(GLOB_RECURSE naut_runtime_headers CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/runtime/nrt/*.hpp)
set(naut_pch_stamp ${CMAKE_BINARY_DIR}/lib/pch.stamp)
add_custom_command(OUTPUT ${naut_pch_stamp}
  COMMAND nautc prepare
  COMMAND ${CMAKE_COMMAND} -E touch ${naut_pch_stamp}
  DEPENDS nautc ${naut_runtime_headers}
  COMMENT "Precompiling the runtime header for case builds (nautc prepare)"
  VERBATIM)
add_custom_target(nautc_pch ALL DEPENDS ${naut_pch_stamp})

install(TARGETS nautc RUNTIME DESTINATION bin)
install(TARGETS nrt ARCHIVE DESTINATION lib)
install(TARGETS nrt_hdf5 LIBRARY DESTINATION lib)
install(CODE "execute_process(COMMAND \"\${CMAKE_INSTALL_PREFIX}/bin/nautc\" prepare)")
