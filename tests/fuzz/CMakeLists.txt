# libFuzzer harnesses for every reader (configure with clang and
# -DHEXRAY_FUZZ=ON; scripts/fuzz does it in build-fuzz/). Each fuzz_NAME.cpp
# is one harness; its seed corpus is corpus/NAME/.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "HEXRAY_FUZZ needs clang (libFuzzer): configure with -DCMAKE_CXX_COMPILER=clang++-14")
endif()

# The library is instrumented for coverage and checked by ASan and UBSan; only
# the harnesses link libFuzzer's main.
set(HEXRAY_FUZZ_SANITIZERS -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
foreach(layer ${HEXRAY_LAYERS})
  get_target_property(type hexray_${layer} TYPE)
  if(NOT type STREQUAL "INTERFACE_LIBRARY")
    target_compile_options(hexray_${layer} PRIVATE -fsanitize=fuzzer-no-link ${HEXRAY_FUZZ_SANITIZERS})
  endif()
endforeach()

file(GLOB HEXRAY_FUZZ_HARNESSES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/fuzz_*.cpp)
set(HEXRAY_FUZZ_TARGETS "")
foreach(source ${HEXRAY_FUZZ_HARNESSES})
  get_filename_component(name ${source} NAME_WE)
  add_executable(${name} ${source})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer ${HEXRAY_FUZZ_SANITIZERS})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer ${HEXRAY_FUZZ_SANITIZERS})
  target_link_libraries(${name} PRIVATE hexray_lib hexray_warnings tomlplusplus::tomlplusplus ZLIB::ZLIB)
  set_target_properties(${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
  list(APPEND HEXRAY_FUZZ_TARGETS ${name})
endforeach()
add_custom_target(fuzz_all DEPENDS ${HEXRAY_FUZZ_TARGETS})

# Writes the seed corpora with hexray's own writers (run by hand: it is how
# corpus/ was made, not part of the fuzz runs).
add_executable(fuzz_seeds make_seeds.cpp)
target_link_libraries(fuzz_seeds PRIVATE hexray_lib hexray_warnings)
target_link_options(fuzz_seeds PRIVATE ${HEXRAY_FUZZ_SANITIZERS})
set_target_properties(fuzz_seeds PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/fuzz)
