garcia_add_test(render_tests
  SOURCES
    render_test_scene.cc
    top_down_renderer_test.cc
  LIBS garcia_render
  LABELS render)
