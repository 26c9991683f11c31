# Pinch: two-finger grasp planning for randomized bin-picking (Dupuis et al.), as C++20 libraries and programs.
cmake_minimum_required(VERSION 3.25)
project(pinch VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "" FORCE)
endif()
option(PINCH_BUILD_TESTS "Build tests and benchmarks" ON)
# Sanitizer builds for CI (scripts/test.sh): every target instrumented. "address,undefined" for the test suite,
# "thread" for the threaded paths (target pinch_thread_tests).
set(PINCH_SANITIZE "" CACHE STRING "sanitizers for every target, e.g. address,undefined or thread (empty: none)")
if(PINCH_SANITIZE)
  add_compile_options(-fsanitize=${PINCH_SANITIZE} -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=${PINCH_SANITIZE})
endif()
# what the code may ask of its build (gcc and clang name their sanitizers differently, so the build says it once)
if(PINCH_SANITIZE MATCHES "address" OR PINCH_FUZZ)
  add_compile_definitions(PINCH_ADDRESS_SANITIZED=1)
endif()
if(PINCH_SANITIZE MATCHES "thread")
  add_compile_definitions(PINCH_THREAD_SANITIZED=1)
endif()
# libFuzzer targets (clang only; tests/fuzz): the libraries they read with are instrumented for coverage, ASan, UBSan
option(PINCH_FUZZ "Build the libFuzzer targets (configure with clang)" OFF)
if(PINCH_FUZZ)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=all)
  add_link_options(-fsanitize=address,undefined)
  # no coverage in the child-process runner: how often its pipe loop runs depends on timing (partial reads, the
  # fuzzer's own SIGALRM interrupting poll), and timing in the coverage would make two runs of one seed differ
  set_source_files_properties(src/io/child_process.cpp PROPERTIES COMPILE_OPTIONS -fno-sanitize=fuzzer-no-link)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(assimp REQUIRED)
find_package(fcl REQUIRED)
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(nlohmann_json REQUIRED)
find_package(CLI11 REQUIRED)
find_package(OpenSSL REQUIRED)
find_package(CGAL REQUIRED)
find_package(Qhull REQUIRED)
find_package(Threads REQUIRED)

# the Python module links every library into one shared object (not in the sanitizer builds, which have no module:
# an instrumented module would need the sanitizer preloaded into python3)
option(PINCH_PYTHON "build the pinch Python module (pybind11) into build/python/" ON)
if(PINCH_SANITIZE OR PINCH_FUZZ)
  set(PINCH_PYTHON OFF)
endif()
# position-independent everywhere: the plugins below link these libraries into shared objects
set(CMAKE_POSITION_INDEPENDENT_CODE ON)

# one library per module; third-party libraries are linked PRIVATE so they cannot leak upwards
function(pinch_module name)
  cmake_parse_arguments(M "" "" "SOURCES;DEPS;PRIVATE_DEPS" ${ARGN})
  add_library(pinch_${name} STATIC ${M_SOURCES})
  target_include_directories(pinch_${name} PUBLIC ${PROJECT_SOURCE_DIR}/include)
  target_link_libraries(pinch_${name} PUBLIC ${M_DEPS} PRIVATE ${M_PRIVATE_DEPS})
  target_compile_options(pinch_${name} PRIVATE -Wall -Wextra -Wno-sign-compare)
endfunction()

pinch_module(core
  SOURCES src/core/mesh.cpp src/core/parallel.cpp src/core/skeleton.cpp src/core/gripper.cpp src/core/grasp.cpp src/core/grasp_set.cpp src/core/grasp_selection.cpp src/core/param_table.cpp
          src/core/backend.cpp src/core/atomic_file.cpp
  DEPS Eigen3::Eigen
  PRIVATE_DEPS Threads::Threads ${CMAKE_DL_LIBS})
# where a program that is not beside the plugins (tests/, python/) finds them: this build folder
set_source_files_properties(src/core/backend.cpp PROPERTIES COMPILE_DEFINITIONS PINCH_PLUGIN_DIR="${CMAKE_BINARY_DIR}")

# plugins: libraries that cost every process their loading and static initialisers (Open3D with VTK and embree,
# sdformat's regular expressions, Mesa's LLVM) are opened on first use instead (core/backend.h); OSMesa is a system
# library opened the same way. A plugin links what it needs of ours statically and exports only its entry points.
function(pinch_plugin name)
  cmake_parse_arguments(P "" "" "SOURCES;DEPS" ${ARGN})
  add_library(pinch_${name} MODULE ${P_SOURCES})
  target_link_libraries(pinch_${name} PRIVATE ${P_DEPS})
  target_link_options(pinch_${name} PRIVATE -Wl,--exclude-libs,ALL)
  target_compile_options(pinch_${name} PRIVATE -Wall -Wextra -Wno-sign-compare)
  set_target_properties(pinch_${name} PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
  add_dependencies(pinch_plugins pinch_${name})
endfunction()
add_custom_target(pinch_plugins)
# every program that may open a plugin: built after them
function(pinch_uses_plugins target)
  add_dependencies(${target} pinch_plugins)
endfunction()
pinch_module(io
  SOURCES src/io/mesh_import.cpp src/io/child_process.cpp src/io/sha256.cpp src/io/json_files.cpp
          src/io/hdf5_file.cpp src/io/grasp_db.cpp src/io/grasp_db_measures.cpp src/io/stl_writer.cpp src/io/collada_writer.cpp src/io/nominal_file.cpp src/io/grasp_selection_file.cpp
          src/io/pile_file.cpp src/io/field_formats.cpp src/io/acronym_file.cpp src/io/batch_manifest.cpp
  DEPS pinch_core
  PRIVATE_DEPS assimp::assimp ${HDF5_C_LIBRARIES} nlohmann_json::nlohmann_json OpenSSL::Crypto)
target_include_directories(pinch_io PRIVATE ${HDF5_C_INCLUDE_DIRS})
target_compile_definitions(pinch_io PRIVATE ${HDF5_C_DEFINITIONS})
# robot hands as their makers describe them: URDF through urdfdom, SDF through sdformat, our own xacro expander
find_package(urdfdom REQUIRED)
find_package(sdformat12 REQUIRED)
find_package(tinyxml2 REQUIRED)
pinch_module(describe
  SOURCES src/describe/xacro_expression.cpp src/describe/xacro.cpp src/describe/urdf_reader.cpp
          src/describe/gripper_description.cpp src/describe/gripper_model.cpp src/describe/gripper_file.cpp src/describe/box_gripper_urdf.cpp
  DEPS pinch_core pinch_io
  PRIVATE_DEPS nlohmann_json::nlohmann_json urdfdom::urdfdom_model tinyxml2::tinyxml2)
pinch_plugin(sdformat SOURCES src/describe/sdf_reader.cpp DEPS pinch_describe sdformat12::sdformat12)
pinch_module(collide
  SOURCES src/collide/gripper_collider.cpp src/collide/scene_collider.cpp src/collide/triangle_tree.cpp
  DEPS pinch_core
  PRIVATE_DEPS fcl Qhull::qhull_r)
pinch_module(geom
  SOURCES src/geom/weld.cpp src/geom/mesh_report.cpp src/geom/cross_section.cpp src/geom/triangle_index.cpp src/geom/inside.cpp
          src/geom/average_radius.cpp src/geom/sdf_mesher.cpp src/geom/ray_chord.cpp
          src/geom/hex_nut.cpp src/geom/messy_variants.cpp src/geom/hard_parts.cpp src/geom/skeleton_refine.cpp src/geom/repair_report.cpp
          src/geom/convex_hull_2d.cpp
  DEPS pinch_core pinch_io)
# the geometry that needs CGAL (each of its translation units takes about a minute and 1 GB to compile): the
# project's con-rod (exact CSG) and suggested skeletons (mean-curvature flow); the rest of geom builds without it
pinch_module(geom_cgal
  SOURCES src/geom/conrod.cpp src/geom/csg.cpp src/geom/skeleton_suggestion.cpp src/geom/mesh_repair.cpp
          src/geom/mesh_queries.cpp src/geom/stray_pieces.cpp src/geom/t_junctions.cpp src/geom/part.cpp
  DEPS pinch_geom
  PRIVATE_DEPS CGAL::CGAL)
# CGAL's templates take most of a sanitized build's time at -O2; -O1 is what sanitizers are usually run at
if(PINCH_SANITIZE OR PINCH_FUZZ)
  target_compile_options(pinch_geom_cgal PRIVATE -O1)
endif()
pinch_module(grasp
  SOURCES src/grasp/sampling_grid.cpp src/grasp/contacts.cpp src/grasp/generate.cpp src/grasp/quality.cpp src/grasp/expanding_polytope.cpp src/grasp/robustness.cpp src/grasp/score.cpp src/grasp/single_grasp.cpp src/grasp/diagnosis.cpp src/grasp/load_resistance.cpp src/grasp/contact_patch.cpp src/grasp/measures.cpp src/grasp/hold_probability.cpp
  DEPS pinch_core pinch_geom pinch_io
  PRIVATE_DEPS pinch_collide Qhull::qhull_r Threads::Threads)

find_package(PkgConfig REQUIRED)
pkg_check_modules(BULLET REQUIRED IMPORTED_TARGET bullet)
find_package(mujoco REQUIRED)
pinch_module(bin_picking
  SOURCES src/bin_picking/pile.cpp src/bin_picking/physics_world.cpp src/bin_picking/pick.cpp src/bin_picking/clear.cpp src/bin_picking/convex_pieces.cpp src/bin_picking/concave_split.cpp src/bin_picking/pieces_fit.cpp src/bin_picking/penetration_gauge.cpp src/bin_picking/hull_contact.cpp src/bin_picking/evaluate.cpp src/bin_picking/statistics.cpp src/bin_picking/prediction_statistics.cpp src/bin_picking/experiment.cpp src/bin_picking/pick_experiment.cpp src/bin_picking/grasp_loads.cpp src/bin_picking/turn_to_down.cpp src/bin_picking/pick_approach.cpp src/bin_picking/mujoco_pick.cpp src/bin_picking/mujoco_phases.cpp src/bin_picking/mujoco_box_hull.cpp
  DEPS pinch_core pinch_collide pinch_geom pinch_geom_cgal pinch_grasp
  PRIVATE_DEPS PkgConfig::BULLET mujoco::mujoco)

# render: OpenGL 3.3 core through a glad loader generated at build time (python3-glad, bundled Khronos spec, no
# download), GLSL from shaders/ embedded in the binary, OSMesa off-screen. No target links libGL: every GL entry
# point is loaded through the current context's get-proc-address, so OSMesa's and libGL's gl* symbols never clash.
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
find_program(GLAD_EXECUTABLE glad REQUIRED)
set(GLAD_DIR ${CMAKE_BINARY_DIR}/glad)
add_custom_command(OUTPUT ${GLAD_DIR}/src/gl.c ${GLAD_DIR}/include/glad/gl.h
  COMMAND ${GLAD_EXECUTABLE} --quiet --reproducible --api gl:core=3.3 --extensions= --out-path ${GLAD_DIR} c
  COMMENT "glad: OpenGL 3.3 core loader" VERBATIM)
add_library(pinch_glad STATIC ${GLAD_DIR}/src/gl.c)
target_include_directories(pinch_glad PUBLIC ${GLAD_DIR}/include)
file(GLOB PINCH_SHADERS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/shaders/*.vert ${PROJECT_SOURCE_DIR}/shaders/*.frag)
add_custom_command(OUTPUT ${CMAKE_BINARY_DIR}/shader_sources.cpp
  COMMAND ${CMAKE_COMMAND} "-DSHADERS=${PINCH_SHADERS}" -DOUT=${CMAKE_BINARY_DIR}/shader_sources.cpp
          -P ${PROJECT_SOURCE_DIR}/cmake/embed_shaders.cmake
  DEPENDS ${PINCH_SHADERS} ${PROJECT_SOURCE_DIR}/cmake/embed_shaders.cmake COMMENT "embedding shaders/" VERBATIM)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)
pkg_check_modules(GLFW REQUIRED IMPORTED_TARGET glfw3)
pinch_module(render
  SOURCES src/render/osmesa_context.cpp src/render/image.cpp src/render/colour_map.cpp src/render/draw_list.cpp
          src/render/renderer.cpp src/render/gl_targets.cpp src/render/scene.cpp src/render/scene_layers.cpp src/render/glyph_geometry.cpp src/render/view_options.cpp src/render/glfw_context.cpp ${CMAKE_BINARY_DIR}/shader_sources.cpp
  DEPS pinch_core pinch_geom pinch_geom_cgal
  PRIVATE_DEPS pinch_glad PkgConfig::GLFW PkgConfig::STB)
target_include_directories(pinch_render PRIVATE ${OSMESA_INCLUDE_DIRS})  # OSMesa's header; its library is opened on first use

# scene: a scene's file and the files it names, loaded for render (which reads no file itself)
pinch_module(scene
  SOURCES src/scene/scene_file.cpp
  DEPS pinch_render pinch_io pinch_describe pinch_geom_cgal
  PRIVATE_DEPS nlohmann_json::nlohmann_json)

# sensing: a depth camera over the pile (the renderer's depth read-back), its noise, and pose estimates through
# Open3D (Debian's libopen3d-dev: clouds, FPFH features, DBSCAN, ICP), kept in one translation unit
find_package(Open3D REQUIRED)
pinch_module(sensing
  SOURCES src/sensing/depth_camera.cpp src/sensing/depth_frame.cpp src/sensing/depth_noise.cpp src/sensing/pose_estimation_host.cpp
          src/sensing/sensed_pile.cpp src/sensing/sensed_rating.cpp src/sensing/sensed_files.cpp src/sensing/depth_filter.cpp src/sensing/sensed_experiment.cpp src/sensing/sensed_figures.cpp
  DEPS pinch_core pinch_io pinch_render pinch_geom_cgal pinch_bin_picking pinch_collide
  PRIVATE_DEPS nlohmann_json::nlohmann_json)
pinch_plugin(open3d SOURCES src/sensing/pose_estimation.cpp src/sensing/point_pair_features.cpp
  DEPS pinch_sensing pinch_geom_cgal pinch_core Open3D::Open3D gomp)
# gomp: Open3D's OpenMP runtime (GCC's), called directly to keep Open3D on one thread; a clang build that asked for
# OpenMP itself would get LLVM's runtime instead, whose setting does not reach Open3D's threads

# the pinch Python module, built against Debian's own python3 (not another interpreter on the PATH)
if(PINCH_PYTHON)
  find_program(PINCH_DEBIAN_PYTHON NAMES python3 PATHS /usr/bin NO_DEFAULT_PATH REQUIRED)
  set(Python_EXECUTABLE ${PINCH_DEBIAN_PYTHON})
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 CONFIG REQUIRED)
  pybind11_add_module(pinch_python NO_EXTRAS src/python/module.cpp src/python/offline.cpp src/python/databases.cpp src/python/online.cpp)
  set_target_properties(pinch_python PROPERTIES OUTPUT_NAME pinch LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)
  pinch_uses_plugins(pinch_python)
  target_link_libraries(pinch_python PRIVATE pinch_sensing pinch_scene pinch_render pinch_bin_picking pinch_grasp pinch_geom_cgal pinch_geom pinch_io pinch_describe
    nlohmann_json::nlohmann_json)
endif()

add_executable(pinch
  src/cli/main.cpp src/cli/progress.cpp src/cli/cmd_info.cpp src/cli/cmd_generate.cpp src/cli/cmd_export.cpp
  src/cli/cmd_make_conrod.cpp src/cli/cmd_make_test_parts.cpp src/cli/part_args.cpp src/cli/cmd_select.cpp src/cli/cmd_pile.cpp src/cli/cmd_pick.cpp src/cli/cmd_clear.cpp src/cli/cmd_describe_gripper.cpp src/cli/physics_flags.cpp src/cli/pick_frames.cpp src/cli/cmd_evaluate.cpp src/cli/cmd_experiment.cpp src/cli/experiment_picks.cpp src/cli/grasp_sets.cpp src/cli/cmd_render.cpp
  src/cli/cmd_suggest_skeleton.cpp src/cli/field_export.cpp src/cli/cmd_batch.cpp src/cli/batch_job.cpp
  src/cli/cmd_sense.cpp src/cli/sensing_args.cpp src/cli/cmd_sensed_experiment.cpp)
# pinch batch shares its jobs over MPI ranks (Debian's OpenMPI) when mpirun starts it
find_package(MPI REQUIRED COMPONENTS C)
target_link_libraries(pinch PRIVATE MPI::MPI_C)
target_link_libraries(pinch PRIVATE pinch_sensing pinch_scene pinch_render pinch_bin_picking pinch_grasp pinch_geom_cgal pinch_geom pinch_io pinch_describe CLI11::CLI11 nlohmann_json::nlohmann_json)
# -O1: the verbs only parse flags and call the libraries, and CLI11's templates cost -O3 a third more compile time
target_compile_options(pinch PRIVATE -Wall -Wextra -Wno-sign-compare -O1)
pinch_uses_plugins(pinch)

# pinch-studio: Dear ImGui (Debian's libimgui-dev) with the backend sources Debian ships, compiled here against
# glad so that the same UI renders in a GLFW window and under OSMesa
pkg_check_modules(IMGUI REQUIRED IMPORTED_TARGET imgui)
set(IMGUI_BACKENDS /usr/share/doc/libimgui-dev/examples/backends)
add_library(pinch_imgui_backends STATIC ${IMGUI_BACKENDS}/imgui_impl_glfw.cpp ${IMGUI_BACKENDS}/imgui_impl_opengl3.cpp)
target_compile_definitions(pinch_imgui_backends PRIVATE IMGUI_IMPL_OPENGL_LOADER_CUSTOM GLFW_INCLUDE_NONE)
set_source_files_properties(${IMGUI_BACKENDS}/imgui_impl_opengl3.cpp PROPERTIES COMPILE_OPTIONS "-include;glad/gl.h")
target_link_libraries(pinch_imgui_backends PUBLIC PkgConfig::IMGUI PkgConfig::GLFW pinch_glad)
target_include_directories(pinch_imgui_backends PUBLIC /usr/include/imgui PRIVATE /usr/include/imgui/backends)
add_library(pinch_studio STATIC src/studio/session_files.cpp src/studio/session_jobs.cpp src/studio/session_piles.cpp
  src/studio/generation_job.cpp src/studio/document.cpp src/studio/session_file.cpp src/studio/skeleton_editor.cpp
  src/studio/viewport.cpp src/studio/orbit_camera.cpp
  src/studio/panel_menu_and_browser.cpp src/studio/panel_parameters.cpp src/studio/panel_inspector.cpp src/studio/panel_skeleton_and_status.cpp
  src/studio/studio_app.cpp src/studio/commands.cpp src/studio/script.cpp)
target_include_directories(pinch_studio PUBLIC ${PROJECT_SOURCE_DIR}/src/studio)
target_link_libraries(pinch_studio PUBLIC pinch_sensing pinch_scene pinch_render pinch_bin_picking pinch_collide pinch_grasp pinch_geom_cgal pinch_imgui_backends Threads::Threads nlohmann_json::nlohmann_json)
target_compile_options(pinch_studio PRIVATE -Wall -Wextra -Wno-sign-compare)
add_executable(pinch-studio src/studio/main.cpp)
target_link_libraries(pinch-studio PRIVATE pinch_studio CLI11::CLI11)
pinch_uses_plugins(pinch-studio)
target_compile_options(pinch-studio PRIVATE -Wall -Wextra -Wno-sign-compare)

if(PINCH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(PINCH_FUZZ)
  add_subdirectory(tests/fuzz)
endif()
