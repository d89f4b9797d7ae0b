# Fuzz targets (libFuzzer). With HIPBOT_FUZZ=ON (clang only) they link libFuzzer for campaigns
# (scripts/fuzz.sh); otherwise they link a replay main, and ctest runs each over its seed corpus
# in tests/fuzz/corpus/<target>/ — deterministic, in the plain and the sanitizer builds alike.
# HIPBOT_FUZZ itself is declared in the top-level CMakeLists.txt: the libraries need libFuzzer's
# coverage instrumentation too (-fsanitize=fuzzer-no-link), not only the targets.
foreach(target solve_json experiment_config)
  add_executable(${target}_fuzz ${target}_fuzz.cc)
  target_link_libraries(${target}_fuzz PRIVATE hipbot::experiments)
  target_include_directories(${target}_fuzz PRIVATE ${PROJECT_SOURCE_DIR})
  hipbot_target_defaults(${target}_fuzz)
  if(HIPBOT_FUZZ)
    target_compile_options(${target}_fuzz PRIVATE -fsanitize=fuzzer)
    target_link_options(${target}_fuzz PRIVATE -fsanitize=fuzzer)
  else()
    target_sources(${target}_fuzz PRIVATE replay_main.cc)
    add_test(NAME fuzz_corpus_${target}
             COMMAND ${target}_fuzz ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target})
    set_tests_properties(fuzz_corpus_${target} PROPERTIES PASS_REGULAR_EXPRESSION "replayed [1-9]")
  endif()
endforeach()
