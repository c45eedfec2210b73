file(GLOB HEXRAY_BENCH_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
foreach(src ${HEXRAY_BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE hexray_lib hexray_warnings benchmark::benchmark)
  target_compile_definitions(${name} PRIVATE
    HEXRAY_SHARED_DATA="${CMAKE_SOURCE_DIR}/../shared/data"
    HEXRAY_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
endforeach()
