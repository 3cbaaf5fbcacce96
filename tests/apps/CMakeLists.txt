aimpc_add_test(apps_cli_test SOURCES cli_test.cpp LIBS nlohmann_json::nlohmann_json)
target_compile_definitions(apps_cli_test PRIVATE AIMPC_BINARY="$<TARGET_FILE:aimpc>"
                                                  AIMPC_CONFIG_DIR="${AIMPC_CONFIG_DIR}"
                                                  AIMPC_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(apps_cli_test aimpc)
aimpc_add_test(apps_paper_targets_test SOURCES paper_targets_test.cpp LIBS aimpc_paper_targets)
aimpc_add_test(apps_data_safety_test SOURCES data_safety_test.cpp
  LIBS aimpc_app_output nlohmann_json::nlohmann_json)
target_compile_definitions(apps_data_safety_test PRIVATE AIMPC_BINARY="$<TARGET_FILE:aimpc>"
                                                         AIMPC_CONFIG_DIR="${AIMPC_CONFIG_DIR}")
add_dependencies(apps_data_safety_test aimpc)

# The experiment report (scripts/report.py) in headless Chromium: Debian's chromium, python3 with
# python3-matplotlib and python3-pil (tests/apps/report_browser_test.py).
find_program(AIMPC_TEST_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH)
if(NOT AIMPC_TEST_PYTHON)
  set(AIMPC_TEST_PYTHON python3)
endif()
add_test(NAME ReportInChromium.TableImagesAndScreenshot
  COMMAND ${AIMPC_TEST_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/report_browser_test.py
          ${PROJECT_SOURCE_DIR}/scripts/report.py chromium)
