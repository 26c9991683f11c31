# Unit and end-to-end tests (GoogleTest, run by ctest) and benchmarks (Google Benchmark, not run by ctest).
find_package(GTest REQUIRED)
find_package(benchmark REQUIRED)
include(GoogleTest)

add_library(pinch_test_support STATIC support/test_paths.cpp)
target_include_directories(pinch_test_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_compile_definitions(pinch_test_support PUBLIC
  PINCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}" PINCH_BINARY="$<TARGET_FILE:pinch>" PINCH_STUDIO="$<TARGET_FILE:pinch-studio>")
target_link_libraries(pinch_test_support PUBLIC pinch_grasp pinch_geom pinch_io pinch_describe GTest::gtest)

set(PINCH_TESTS
  core/gripper_test.cpp core/param_table_test.cpp
  io/mesh_import_test.cpp io/units_guess_test.cpp io/child_process_test.cpp io/json_files_test.cpp io/grasp_db_test.cpp
  geom/mesh_report_test.cpp geom/cross_section_test.cpp geom/conrod_test.cpp geom/real_parts_test.cpp geom/skeleton_suggestion_test.cpp
  geom/mesh_repair_test.cpp geom/shell_union_test.cpp geom/skeleton_refine_test.cpp geom/hard_parts_test.cpp geom/triangle_index_test.cpp
  collide/gripper_collider_test.cpp collide/scene_collider_test.cpp
  grasp/sampling_grid_test.cpp grasp/contacts_test.cpp grasp/generate_test.cpp grasp/quality_test.cpp
  grasp/robustness_test.cpp grasp/conrod_quality_test.cpp grasp/load_resistance_test.cpp grasp/measures_test.cpp grasp/contact_patch_test.cpp
  describe/gripper_description_test.cpp describe/gripper_model_test.cpp bin_picking/evaluate_test.cpp bin_picking/pick_test.cpp bin_picking/turn_to_down_test.cpp bin_picking/mujoco_pick_test.cpp bin_picking/mujoco_box_hull_test.cpp bin_picking/clear_test.cpp bin_picking/prediction_statistics_test.cpp bin_picking/statistics_test.cpp bin_picking/pile_test.cpp bin_picking/hull_contact_test.cpp bin_picking/penetration_test.cpp
  render/render_test.cpp render/screenshot_test.cpp render/window_test.cpp render/scene_file_test.cpp
  studio/studio_test.cpp studio/studio_pick_test.cpp studio/studio_sensed_test.cpp studio/studio_gripper_test.cpp studio/session_file_test.cpp studio/session_test.cpp studio/inspect_filter_test.cpp studio/moving_view_test.cpp studio/document_test.cpp render/view_options_test.cpp render/image_quality_test.cpp
  cli/batch_test.cpp cli/cli_test.cpp cli/bad_input_test.cpp cli/determinism_test.cpp cli/real_meshes_test.cpp cli/edge_cases_test.cpp cli/any_part_test.cpp cli/pick_cli_test.cpp
  sensing/depth_camera_test.cpp sensing/pose_estimation_test.cpp sensing/sensed_rating_test.cpp)
add_executable(pinch_tests ${PINCH_TESTS})
pinch_uses_plugins(pinch_tests)
target_link_libraries(pinch_tests PRIVATE pinch_test_support pinch_sensing pinch_scene pinch_geom_cgal pinch_studio pinch_render pinch_bin_picking pinch_collide pinch_describe GTest::gtest_main)
add_dependencies(pinch_tests pinch pinch-studio)
# -O1: the work a test asserts on runs in the libraries (-O3); the test files' own code compiles in half the time
target_compile_options(pinch_tests PRIVATE -O1)
# the io module's child-process runner and the bin module's hull contacts are tested directly
target_include_directories(pinch_tests PRIVATE ${PROJECT_SOURCE_DIR}/src/io ${PROJECT_SOURCE_DIR}/src/bin_picking ${PROJECT_SOURCE_DIR}/src/describe)
# the hull-contact test compares with Bullet's own separating-axis test, the load test with COIN-OR's LP solver;
# the box-hull test loads its own MuJoCo scenes
find_package(PkgConfig REQUIRED)
pkg_check_modules(CLP REQUIRED IMPORTED_TARGET clp)
target_link_libraries(pinch_tests PRIVATE PkgConfig::BULLET PkgConfig::CLP mujoco::mujoco)
# 1200 s: the any-part loop runs 23 parts end to end, three times slower under AddressSanitizer
gtest_discover_tests(pinch_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 1200)

# the threaded paths alone, small enough to build and run under ThreadSanitizer (PINCH_SANITIZE=thread)
# no plugin: the threaded paths read no SDF hand and estimate no pose, and the ThreadSanitizer stage need not build them
add_executable(pinch_thread_tests threads/threads_test.cpp ${PROJECT_SOURCE_DIR}/src/studio/generation_job.cpp)
target_include_directories(pinch_thread_tests PRIVATE ${PROJECT_SOURCE_DIR}/src/studio)
target_link_libraries(pinch_thread_tests PRIVATE pinch_test_support pinch_bin_picking pinch_grasp pinch_io GTest::gtest_main Threads::Threads)
gtest_discover_tests(pinch_thread_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)

add_executable(pinch_bench bench/generate_bench.cpp bench/quality_bench.cpp bench/bin_picking_bench.cpp bench/render_bench.cpp
  bench/studio_bench.cpp bench/real_part_bench.cpp bench/pick_bench.cpp bench/sensing_bench.cpp bench/repair_bench.cpp)
target_link_libraries(pinch_bench PRIVATE pinch_test_support pinch_sensing pinch_scene pinch_studio pinch_render pinch_bin_picking benchmark::benchmark)
pinch_uses_plugins(pinch_bench)

# the README's and docs/' relative links and images resolve (a moved page or figure fails here, not for a reader)
find_package(Python3 COMPONENTS Interpreter REQUIRED)
add_test(NAME Docs.EveryRelativeLinkAndImageResolves COMMAND ${Python3_EXECUTABLE} ${CMAKE_SOURCE_DIR}/scripts/check-links.py)

# the exports read back with the field's own readers (h5py, numpy, PyYAML, ElementTree) under Debian's own python3
find_program(PINCH_DEBIAN_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
add_test(NAME Python.ExportsReadBackInTheFieldsOwnFrames COMMAND ${PINCH_DEBIAN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/python/test_exports.py)
set_tests_properties(Python.ExportsReadBackInTheFieldsOwnFrames PROPERTIES TIMEOUT 600
  ENVIRONMENT "PINCH_BINARY=$<TARGET_FILE:pinch>;PINCH_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
if(PINCH_PYTHON)
  add_test(NAME Python.TheModuleRunsThePipelineWithTheCommandLinesBytesAndErrors
    COMMAND ${PINCH_DEBIAN_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/python/test_module.py)
  set_tests_properties(Python.TheModuleRunsThePipelineWithTheCommandLinesBytesAndErrors PROPERTIES TIMEOUT 900
    ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python;PINCH_BINARY=$<TARGET_FILE:pinch>;PINCH_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
  add_test(NAME Python.TheExampleGeneratesSelectsAndReports COMMAND ${PINCH_DEBIAN_PYTHON} ${PROJECT_SOURCE_DIR}/python/examples/q_against_q.py
    ${CMAKE_CURRENT_BINARY_DIR}/q_against_Q.png)
  set_tests_properties(Python.TheExampleGeneratesSelectsAndReports PROPERTIES TIMEOUT 600 ENVIRONMENT "PYTHONPATH=${CMAKE_BINARY_DIR}/python"
    PASS_REGULAR_EXPRESSION "selected")
endif()
