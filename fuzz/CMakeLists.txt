# libFuzzer targets, one per reader of user files (built with -DCODRIVE_BUILD_FUZZ=ON and clang;
# the top-level CMakeLists instruments every library for them). scripts/fuzz.sh builds and
# runs them; the seed inputs are in corpus/<target>/ plus the bundled tracks and config files.
set(codrive_fuzz_targets)
function(codrive_add_fuzzer name)
  add_executable(${name} ${name}.cpp)
  target_include_directories(${name} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_link_libraries(${name} PRIVATE ${ARGN})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  set(codrive_fuzz_targets ${codrive_fuzz_targets} ${name} PARENT_SCOPE)
endfunction()

codrive_add_fuzzer(centreline_csv_fuzz codrive_track)
codrive_add_fuzzer(cone_csv_fuzz codrive_track)
codrive_add_fuzzer(cone_yaml_fuzz codrive_track)
codrive_add_fuzzer(vehicle_yaml_fuzz codrive_model codrive_sim)
codrive_add_fuzzer(mpc_yaml_fuzz codrive_planning)
codrive_add_fuzzer(tro_yaml_fuzz codrive_planning)
codrive_add_fuzzer(llc_yaml_fuzz codrive_control)
codrive_add_fuzzer(study_yaml_fuzz codrive_study)
codrive_add_fuzzer(log_csv_fuzz codrive_identify)

add_custom_target(fuzz_all DEPENDS ${codrive_fuzz_targets})
