# The fuzz dictionaries' key words, from the settings tables (scripts/fuzz.sh runs it).
add_executable(codrive_settings_dict main.cpp)
target_link_libraries(codrive_settings_dict PRIVATE codrive_planning codrive_control codrive_sim)
