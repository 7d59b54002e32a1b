# Fuzzing (docs/reliability.md). In every build: test_fuzz_regressions replays the inputs the
# fuzzers found (regressions/<target>/) through the same entry points. With NAUT_FUZZ=ON (clang
# only; scripts/fuzz.sh configures it, instrumenting the whole tree with
# -fsanitize=fuzzer-no-link,address,undefined): the libFuzzer targets fuzz_ntl (parse + sema),
# fuzz_xml (importer + printer), fuzz_points (point files), fuzz_snapshot (VTK and HDF5 restart
# files), and fuzz_seeds, which writes the seed corpora from the tree.
option(NAUT_FUZZ "Build the libFuzzer targets (clang; see scripts/fuzz.sh)" OFF)

set(fuzz_case_dir ${CMAKE_CURRENT_BINARY_DIR}/case_dir)  # empty: `use` finds lib/ only
file(MAKE_DIRECTORY ${fuzz_case_dir})
set(fuzz_ntl_deps naut_sema naut_parse naut_diag)
set(fuzz_xml_deps naut_import naut_ast naut_diag)
set(fuzz_points_deps nrt)
set(fuzz_snapshot_deps nrt)
set(fuzz_targets ntl xml points snapshot)

function(naut_fuzz_common target)
  # runtime/src: fuzz_snapshot reads .h5 in-process through io_detail.hpp's read_h5 on request.
  target_include_directories(${target} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
                                               ${PROJECT_SOURCE_DIR}/runtime/src)
  target_compile_definitions(${target} PRIVATE NAUT_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
                                               NAUT_FUZZ_CASE_DIR="${fuzz_case_dir}")
  naut_warnings(${target})
endfunction()

set(replay_objects "")
set(replay_deps "")
foreach(t ${fuzz_targets})
  add_library(fuzz_${t}_replay OBJECT fuzz_${t}.cpp)
  target_link_libraries(fuzz_${t}_replay PRIVATE ${fuzz_${t}_deps})
  target_compile_definitions(fuzz_${t}_replay PRIVATE LLVMFuzzerTestOneInput=naut_fuzz_${t})
  naut_fuzz_common(fuzz_${t}_replay)
  list(APPEND replay_objects $<TARGET_OBJECTS:fuzz_${t}_replay>)
  list(APPEND replay_deps ${fuzz_${t}_deps})
endforeach()
list(REMOVE_DUPLICATES replay_deps)
naut_gtest(test_fuzz_regressions unit SOURCES replay_test.cpp ${replay_objects} DEPS ${replay_deps})

if(NAUT_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "NAUT_FUZZ=ON needs clang (CXX=clang++): libFuzzer is part of clang")
  endif()
  if(NOT CMAKE_CXX_FLAGS MATCHES "fuzzer-no-link")
    message(WARNING "NAUT_FUZZ=ON without -fsanitize=fuzzer-no-link in CMAKE_CXX_FLAGS: only the "
                    "fuzz entry points are instrumented (use scripts/fuzz.sh)")
  endif()
  # ANTLR 4.9's misc/InterpreterDataReader.h does not compile with clang 14 (a const member
  # deletes dfa::Vocabulary's default constructor); nothing here uses it, so a copy of
  # antlr4-runtime.h without that one include comes first for every target that uses ANTLR
  # (a plain -I is searched before the runtime's -isystem directory).
  set(antlr_shadow ${CMAKE_BINARY_DIR}/antlr4-shadow)
  file(READ ${ANTLR4_INCLUDE_DIR}/antlr4-runtime.h antlr_umbrella)
  string(REPLACE "#include \"misc/InterpreterDataReader.h\"" "" antlr_umbrella "${antlr_umbrella}")
  if(EXISTS ${antlr_shadow}/antlr4-runtime.h)
    file(READ ${antlr_shadow}/antlr4-runtime.h antlr_shadow_old)
  endif()
  if(NOT antlr_shadow_old STREQUAL antlr_umbrella)  # rewritten only on change: no rebuild
    file(WRITE ${antlr_shadow}/antlr4-runtime.h "${antlr_umbrella}")
  endif()
  target_include_directories(naut_antlr4 BEFORE INTERFACE ${antlr_shadow})
  foreach(t ${fuzz_targets})
    add_executable(fuzz_${t} fuzz_${t}.cpp)
    target_link_libraries(fuzz_${t} PRIVATE ${fuzz_${t}_deps})
    target_compile_options(fuzz_${t} PRIVATE -fsanitize=fuzzer,address,undefined)
    target_link_options(fuzz_${t} PRIVATE -fsanitize=fuzzer,address,undefined)
    naut_fuzz_common(fuzz_${t})
    add_dependencies(naut_sanitized fuzz_${t})
  endforeach()
  add_executable(fuzz_seeds fuzz_seeds.cpp)
  target_link_libraries(fuzz_seeds PRIVATE nrt)
  naut_fuzz_common(fuzz_seeds)
  add_dependencies(naut_sanitized fuzz_seeds)
endif()
