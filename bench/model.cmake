codrive_add_bench(bench_model_hessian SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/model_hessian.cpp LIBS codrive_model)
