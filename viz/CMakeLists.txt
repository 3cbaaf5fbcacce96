# Rendering (issue 13): the headless EGL context, MuJoCo's renderer with our cameras and overlay,
# the MP4 writer (ffmpeg), the video of a run, and the live GLFW viewer.
find_package(OpenGL REQUIRED COMPONENTS EGL)
find_package(glfw3 3.3 REQUIRED)
add_library(aimpc_viz
  src/gl_context.cpp
  src/scene_renderer.cpp
  src/video_writer.cpp
  src/overlay.cpp
  src/run_video.cpp
  src/viewer.cpp)
target_include_directories(aimpc_viz PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(aimpc_viz PUBLIC aimpc::sim mujoco::mujoco Eigen3::Eigen PRIVATE OpenGL::EGL glfw fmt::fmt)
add_library(aimpc::viz ALIAS aimpc_viz)
