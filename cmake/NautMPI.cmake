# NautMPI: the optional MPI build (issue #10). Off by default: the default build has no MPI.
#
# Include it before NautDependencies (it must choose parallel HDF5 before anything else finds
# HDF5: one executable cannot mix the serial and the parallel libhdf5). With NAUT_WITH_MPI=ON it
#   - finds MPI (C, CXX; the deprecated C++ bindings skipped) and *parallel* HDF5 (h5pcc), and
#     stops with a message when only the serial one is found (the cache keeps the first choice);
#   - puts MPI's include directories on every target (parallel H5public.h includes <mpi.h>, and
#     hdf5::hdf5 / HDF5_C_INCLUDE_DIRS do not carry them);
#   - keeps libnrt (target nrt, lib/libnrt.a) the serial flavour, against the serial HDF5 found
#     by pkg-config (NAUT_NRT_HDF5_*, read by runtime/CMakeLists.txt): `nautc` links it by
#     default in this build tree too;
#   - defines, at the end of the top-level directory (once nrt and naut_warnings exist), the MPI
#     flavour `nautc --mpi` links: nrt_par (libnrt's sources against parallel HDF5) and nrt_mpi
#     (runtime/mpi), both in lib/mpi/ (lib/mpi/libnrt.a, lib/mpi/libnrt_mpi.a).
# See shared/design/mpi.md for the measurements behind each choice.
option(NAUT_WITH_MPI "Build the MPI runtime layer (nrt_mpi) and its tests" OFF)

if(NAUT_WITH_MPI)
  set(MPI_CXX_SKIP_MPICXX ON CACHE BOOL "Skip the deprecated MPI C++ bindings" FORCE)
  find_package(MPI REQUIRED COMPONENTS C CXX)
  set(HDF5_PREFER_PARALLEL TRUE)
  find_package(HDF5 REQUIRED COMPONENTS C)
  # NautDependencies asks for C and CXX; there is no parallel h5c++, so its CXX search warns and
  # appends the serial include directory after the parallel one (harmless: the parallel hdf5.h
  # comes first and only the C library is linked). Asking there for C only would silence it.
  if(NOT HDF5_IS_PARALLEL)
    message(FATAL_ERROR
      "NAUT_WITH_MPI=ON needs parallel HDF5, but CMake found the serial one (${HDF5_C_INCLUDE_DIRS}). "
      "Install it (NAUTICLE_WITH_MPI=1 scripts/install-deps.sh, i.e. libhdf5-openmpi-dev) and "
      "configure a fresh build directory (or delete CMakeCache.txt): the cache keeps the first "
      "HDF5 it found.")
  endif()
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(NAUT_HDF5_SERIAL REQUIRED hdf5-serial)
  set(NAUT_NRT_HDF5_INCLUDE_DIRS ${NAUT_HDF5_SERIAL_INCLUDE_DIRS})
  set(NAUT_NRT_HDF5_LIBRARIES ${NAUT_HDF5_SERIAL_LINK_LIBRARIES})
  include_directories(SYSTEM ${MPI_CXX_INCLUDE_DIRS})
  add_compile_definitions(OMPI_SKIP_MPICXX=1)
  message(STATUS "Nauticle: MPI ${MPI_CXX_VERSION} (${MPIEXEC_EXECUTABLE}), parallel HDF5 "
                 "${HDF5_VERSION} (${HDF5_C_INCLUDE_DIRS})")
  cmake_language(DEFER DIRECTORY ${CMAKE_SOURCE_DIR} CALL naut_mpi_library)
endif()

# nrt_par + nrt_mpi: the MPI flavour of the runtime: libnrt's sources against parallel HDF5, and
# the MPI layer (runtime/mpi/nrt/mpi/*.hpp, runtime/mpi/src/*.cpp), both in lib/mpi/.
function(naut_mpi_library)
  set(mpi_lib_dir ${CMAKE_BINARY_DIR}/lib/mpi)
  file(GLOB nrt_sources CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/runtime/src/*.cpp)
  add_library(nrt_par STATIC ${nrt_sources})
  # Parallel HDF5 is linked anyway: io_hdf5.cpp is compiled in, not loaded (src/h5_module.hpp).
  target_compile_definitions(nrt_par PRIVATE NRT_HDF5_LINKED)
  target_include_directories(nrt_par PUBLIC ${CMAKE_SOURCE_DIR}/runtime)
  target_include_directories(nrt_par SYSTEM PUBLIC ${HDF5_C_INCLUDE_DIRS} ${MPI_CXX_INCLUDE_DIRS})
  target_link_libraries(nrt_par PUBLIC fmt::fmt Eigen3::Eigen ${HDF5_C_LIBRARIES}
                                       OpenMP::OpenMP_CXX MPI::MPI_CXX)
  set(dir ${CMAKE_SOURCE_DIR}/runtime/mpi)
  file(GLOB sources CONFIGURE_DEPENDS ${dir}/src/*.cpp)
  add_library(nrt_mpi STATIC ${sources})
  target_include_directories(nrt_mpi PUBLIC ${dir})
  # src/*.cpp use libnrt's internal headers (src/snapshot.hpp, src/io_detail.hpp).
  target_include_directories(nrt_mpi PRIVATE ${CMAKE_SOURCE_DIR}/runtime)
  target_link_libraries(nrt_mpi PUBLIC nrt_par MPI::MPI_CXX ${HDF5_C_LIBRARIES})
  set_target_properties(nrt_par PROPERTIES POSITION_INDEPENDENT_CODE ON OUTPUT_NAME nrt
                                           ARCHIVE_OUTPUT_DIRECTORY ${mpi_lib_dir})
  set_target_properties(nrt_mpi PROPERTIES POSITION_INDEPENDENT_CODE ON
                                           ARCHIVE_OUTPUT_DIRECTORY ${mpi_lib_dir})
  if(COMMAND naut_warnings)
    naut_warnings(nrt_par)
    naut_warnings(nrt_mpi)
  endif()
  install(TARGETS nrt_par nrt_mpi ARCHIVE DESTINATION lib/mpi)
  install(DIRECTORY ${dir}/nrt DESTINATION share/nauticle/runtime/mpi)
endfunction()
