// A shared library without the plugin entry point.
extern "C" int garcia_not_a_plugin(void) {
  return 42;
}
