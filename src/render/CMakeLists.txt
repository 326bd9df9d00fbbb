# garcia_render: OSMesa off-screen context, MuJoCo top-down render with flat path overlays,
# PNG files, frame sequences and MP4 through an external ffmpeg.
add_library(garcia_render
  frame_sequence.cc
  mp4_encoder.cc
  gl_context.cc
  image.cc
  mj_text.cc
  overlay_painter.cc
  hatching.cc
  label_placer.cc
  legend.cc
  path_overlay.cc
  path_scene.cc
  png_io.cc
  render_size.cc
  robot_colours.cc
  target_marks.cc
  top_down_renderer.cc
  view_layout.cc
)
target_include_directories(garcia_render PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(garcia_render
  PUBLIC mujoco::mujoco garcia_core
  PRIVATE PkgConfig::OSMESA PNG::PNG garcia_warnings)
