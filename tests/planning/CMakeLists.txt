codrive_add_test(planning_tests
  SOURCES tro_circle_test.cpp speed_profile_test.cpp tro_track_test.cpp state_predictor_test.cpp
    grip_observer_test.cpp tyre_grip_observer_test.cpp mpc_start_test.cpp planning_grip_test.cpp tro_accuracy_test.cpp tro_solvers_agree_test.cpp tro_nlp_test.cpp
    settings_files_test.cpp tro_eufs_tracks_test.cpp
  LIBS codrive_planning)
codrive_add_test(mpc_tests
  SOURCES mpc_test.cpp
  LIBS codrive_loop)
# It replaces malloc to count allocations: an executable of its own, so that no other test runs
# (or is inlined) against the replacement.
codrive_add_test(mpc_allocation_tests
  SOURCES mpc_allocation_test.cpp
  LIBS codrive_loop)
