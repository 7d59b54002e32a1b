# Runtime tests: nrt::io (io/, by rt-io), the header-only core (unit) and hand-written cases in
# the generated shape run as executables (e2e).
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/io/CMakeLists.txt)
  add_subdirectory(io)
endif()

# A hand-written case, built like a generated one: one source, the runtime headers, libnrt.
function(nrt_hand_case name)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE nrt)
  target_compile_definitions(${name} PRIVATE NAUT_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  naut_warnings(${name})
endfunction()
nrt_hand_case(hand_case)
