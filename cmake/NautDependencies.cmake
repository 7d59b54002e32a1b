# Every dependency comes from a Debian 12 package (scripts/install-deps.sh installs them).
find_package(antlr4-runtime 4.9 CONFIG REQUIRED)
find_package(Java 17 COMPONENTS Runtime REQUIRED)
find_package(fmt 9 CONFIG REQUIRED)
find_package(Eigen3 3.4 CONFIG REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(pugixml CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(Threads REQUIRED)
if(NAUT_BUILD_TESTS)
  find_package(GTest REQUIRED)
  include(GoogleTest)
endif()

# The ANTLR runtime's imported targets carry no include directory: add it as SYSTEM.
add_library(naut_antlr4 INTERFACE)
target_link_libraries(naut_antlr4 INTERFACE antlr4_shared)
target_include_directories(naut_antlr4 SYSTEM INTERFACE ${ANTLR4_INCLUDE_DIR})

# The ANTLR 4.7.2 tool from Debian, run with an explicit class path (its jar has no Class-Path).
set(NAUT_ANTLR_CLASSPATH "")
foreach(jar antlr4 antlr4-runtime stringtemplate4 antlr3-runtime treelayout)
  if(NOT EXISTS /usr/share/java/${jar}.jar)
    message(FATAL_ERROR "missing /usr/share/java/${jar}.jar: run scripts/install-deps.sh")
  endif()
  string(APPEND NAUT_ANTLR_CLASSPATH "/usr/share/java/${jar}.jar:")
endforeach()
