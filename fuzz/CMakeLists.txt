# The fuzz targets (README.md here): one per reader, each a LLVMFuzzerTestOneInput in
# targets/<format>_fuzz.cpp.
#   <format>_replay   every build with tests: runs the target once on each file of
#                     corpus/<format> and regressions/<format>; the test suite runs it
#   <format>_fuzz     with SYNOPSIS_FUZZ (clang, with SYNOPSIS_SANITIZE): the libFuzzer program
if(SYNOPSIS_FUZZ AND NOT SYNOPSIS_SANITIZE)
  message(FATAL_ERROR "SYNOPSIS_FUZZ needs SYNOPSIS_SANITIZE: a fuzzer without ASan and UBSan misses most bugs")
endif()
file(GLOB fuzz_targets CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/targets/*_fuzz.cpp)
set(fuzz_libraries synopsis_motion synopsis_scene synopsis_aspects synopsis_rig synopsis_pipeline)
foreach(source IN LISTS fuzz_targets)
  get_filename_component(name ${source} NAME_WE)
  string(REGEX REPLACE "_fuzz$" "" format ${name})
  if(SYNOPSIS_FUZZ)
    add_executable(${name} ${source} ${SYNOPSIS_SANITIZER_SOURCES})
    target_link_libraries(${name} PRIVATE ${fuzz_libraries})
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
    target_compile_definitions(${name} PRIVATE SYNOPSIS_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
  endif()
  if(SYNOPSIS_BUILD_TESTS)
    add_executable(${format}_replay ${source} ${CMAKE_CURRENT_SOURCE_DIR}/replay_main.cpp ${SYNOPSIS_SANITIZER_SOURCES})
    target_link_libraries(${format}_replay PRIVATE ${fuzz_libraries})
    target_compile_options(${format}_replay PRIVATE ${SYNOPSIS_WARNINGS})
    target_compile_definitions(${format}_replay PRIVATE SYNOPSIS_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
    add_test(NAME Fuzz.${format}Corpus COMMAND ${format}_replay corpus/${format} regressions/${format}
             WORKING_DIRECTORY ${CMAKE_CURRENT_SOURCE_DIR})
  endif()
endforeach()
