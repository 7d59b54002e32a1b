cmake_minimum_required(VERSION 3.25)
project(nauticle VERSION 0.1.0 DESCRIPTION "A compiler for particle simulations" LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(NAUT_WERROR "Treat warnings in Nauticle's own code as errors" OFF)
option(NAUT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(NAUT_BUILD_TESTS "Build the test suite" ON)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
# MPI first: with NAUT_WITH_MPI it selects parallel HDF5 before anything else finds HDF5.
include(NautMPI)
include(NautDependencies)
include(NautWarnings)

# The build tree mirrors the install tree (bin/, share/nauticle/{runtime,lib}, lib/) so that
# bin/nautc finds its runtime and library relative to itself in both.
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
set(CMAKE_ARCHIVE_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(CMAKE_LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/lib)
set(NAUT_SHARE_DIR ${CMAKE_BINARY_DIR}/share/nauticle)
file(MAKE_DIRECTORY ${NAUT_SHARE_DIR})
file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/runtime ${NAUT_SHARE_DIR}/runtime SYMBOLIC)
file(CREATE_LINK ${CMAKE_CURRENT_SOURCE_DIR}/lib ${NAUT_SHARE_DIR}/lib SYMBOLIC)

add_subdirectory(grammar)
add_subdirectory(runtime)
add_subdirectory(nautc)
if(NAUT_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

install(DIRECTORY runtime/nrt runtime/src DESTINATION share/nauticle/runtime)
install(FILES runtime/CMakeLists.txt DESTINATION share/nauticle/runtime)
install(DIRECTORY lib/ DESTINATION share/nauticle/lib FILES_MATCHING PATTERN "*.ntl")
