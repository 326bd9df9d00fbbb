garcia_add_test(render_tests
  SOURCES
    render_test_scene.cc
    frame_sequence_test.cc
    gl_context_test.cc
    hatching_test.cc
    label_placer_test.cc
    legend_test.cc
    path_scene_test.cc
    png_io_test.cc
    render_size_test.cc
    robot_colours_test.cc
    target_marks_test.cc
    top_down_renderer_test.cc
    view_layout_test.cc
  LIBS garcia_render
  LABELS render)
