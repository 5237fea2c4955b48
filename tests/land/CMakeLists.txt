passage_add_test(NAME test_land SOURCES test_land_mask.cpp)
