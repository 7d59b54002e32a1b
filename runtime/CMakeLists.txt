# The runtime that generated cases include and link. It never depends on the compiler.
# Works as a subdirectory of Nauticle and of a project written by `nautc --emit-project`.
if(NOT TARGET fmt::fmt)
  find_package(fmt 9 CONFIG REQUIRED)
endif()
if(NOT TARGET Eigen3::Eigen)
  find_package(Eigen3 3.4 CONFIG REQUIRED)
endif()
if(NOT HDF5_FOUND)
  find_package(HDF5 REQUIRED COMPONENTS C)
endif()
if(NOT TARGET OpenMP::OpenMP_CXX)
  find_package(OpenMP REQUIRED COMPONENTS CXX)
endif()

file(GLOB nrt_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
if(NOT nrt_sources)
  message(FATAL_ERROR "runtime/src has no sources")
endif()
# io_hdf5.cpp is the HDF5 module (src/h5_module.hpp): libnrt loads it on first use, so a case
# that neither writes nor reads .h5 does not map libhdf5 and its libraries (~8.4 MiB resident).
list(FILTER nrt_sources EXCLUDE REGEX "/io_hdf5\\.cpp$")
add_library(nrt STATIC ${nrt_sources})
target_include_directories(nrt PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# The MPI build (cmake/NautMPI.cmake) finds parallel HDF5 for its own flavour (lib/mpi/) and
# hands libnrt the serial one: libnrt is always the single-process runtime.
if(DEFINED NAUT_NRT_HDF5_INCLUDE_DIRS)
  set(nrt_hdf5_includes ${NAUT_NRT_HDF5_INCLUDE_DIRS})
  set(nrt_hdf5_libraries ${NAUT_NRT_HDF5_LIBRARIES})
else()
  set(nrt_hdf5_includes ${HDF5_C_INCLUDE_DIRS} ${HDF5_INCLUDE_DIRS})
  set(nrt_hdf5_libraries ${HDF5_C_LIBRARIES})
endif()
target_include_directories(nrt SYSTEM PUBLIC ${nrt_hdf5_includes})
target_link_libraries(nrt PUBLIC fmt::fmt Eigen3::Eigen OpenMP::OpenMP_CXX ${CMAKE_DL_LIBS})
set_target_properties(nrt PROPERTIES POSITION_INDEPENDENT_CODE ON)

# lib/libnrt_hdf5.so beside libnrt.a: io_hdf5.cpp and its own copy of io_common.cpp (hidden:
# only nrt_hdf5_module() is exported). Building libnrt builds it, and whatever links libnrt gets
# the module's directory as run path.
if(CMAKE_LIBRARY_OUTPUT_DIRECTORY)
  set(nrt_module_dir ${CMAKE_LIBRARY_OUTPUT_DIRECTORY})
else()
  set(nrt_module_dir ${CMAKE_CURRENT_BINARY_DIR})
endif()
add_library(nrt_hdf5 MODULE ${CMAKE_CURRENT_SOURCE_DIR}/src/io_hdf5.cpp
                            ${CMAKE_CURRENT_SOURCE_DIR}/src/io_common.cpp)
target_include_directories(nrt_hdf5 PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
target_include_directories(nrt_hdf5 SYSTEM PRIVATE ${nrt_hdf5_includes})
target_link_libraries(nrt_hdf5 PRIVATE fmt::fmt ${nrt_hdf5_libraries})
set_target_properties(nrt_hdf5 PROPERTIES PREFIX "lib" CXX_VISIBILITY_PRESET hidden
                                          VISIBILITY_INLINES_HIDDEN ON
                                          LIBRARY_OUTPUT_DIRECTORY ${nrt_module_dir})
add_dependencies(nrt nrt_hdf5)
# For tests that read .h5 files with libhdf5 themselves: the same (serial) libhdf5 the module uses.
add_library(nrt_hdf5_api INTERFACE)
target_include_directories(nrt_hdf5_api SYSTEM INTERFACE ${nrt_hdf5_includes})
target_link_libraries(nrt_hdf5_api INTERFACE ${nrt_hdf5_libraries})
target_link_options(nrt INTERFACE "LINKER:-rpath,${nrt_module_dir}")
if(COMMAND naut_warnings)
  naut_warnings(nrt)
  naut_warnings(nrt_hdf5)
endif()
