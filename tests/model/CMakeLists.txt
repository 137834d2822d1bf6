codrive_add_test(model_tests
  SOURCES derivatives_test.cpp bicycle_model_test.cpp vehicle_params_test.cpp second_order_jet_test.cpp rk4_test.cpp
  LIBS codrive_model)
