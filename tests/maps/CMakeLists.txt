# Tests of src/maps: compass facings and yaws.
garcia_add_test(maps_tests SOURCES compass_test.cc LIBS garcia_maps)
